package rayo.geometry.accel;

/**
 * Builds a {@link BinaryBvh} over primitives given by their boxes, with the surface area
 * heuristic evaluated on bins (Wald, "On fast Construction of SAH-based Bounding Volume
 * Hierarchies", 2007; pbrt-v4 §7.3.2). The scalar walks read the binary tree; the vector
 * walks read it collapsed 4 or 8 wide ({@link WideBvh#collapse}).
 *
 * <p>At a node of {@code n} primitives with box area {@code A}, the centroids are binned
 * into {@code b = min(}{@value #BINS}{@code , n)} equal slabs along each axis where they
 * spread, in one pass (as Embree bins; pbrt bins only along the axis of largest extent),
 * or, below {@value #ALL_AXES} primitives, along the widest axis only. For each of the
 * planes between bins, the cost of splitting there is
 * <pre>
 * C(split) = C_trav + (A_L·n_L + A_R·n_R) / A        (C_trav = 1, one primitive test = 1)
 * </pre>
 * and the cheapest plane is taken, unless a leaf, of cost {@code n}, is cheaper and
 * {@code n ≤ }{@value #MAX_LEAF}. {@code C_trav = 1} because here a node costs about what a
 * triangle costs: each is one slab or watertight triangle test on doubles. Nodes of fewer than
 * {@value #MIN_SPLIT} primitives are leaves without pricing: below that a split saves less
 * than it costs, and the nodes it adds are memory (32 bytes each). Nodes too large for a leaf that have no useful plane (all
 * centroids in one bin) are halved by position, and so are nodes below depth
 * {@value #MAX_SAH_DEPTH}, which bounds the depth at {@code MAX_SAH_DEPTH + log₂ n} whatever
 * the input.
 *
 * <p>The build works on flat arrays: a box per primitive ({@code double[6]} each), its
 * centroid, and a permutation of ids that is partitioned in place; nothing is allocated per
 * node beyond the final node arrays.
 */
public final class BvhBuilder {

    /**
     * Bins per axis. On the lecture scene, 32 bins on all three axes instead of 16 on the
     * widest one cut the tests per ray by 5 % (camera and incoherent rays) and 9 % (shadow
     * segments), for a build 1.24× longer (docs/benchmarks.md, stop 12).
     */
    public static final int BINS = 32;
    public static final int MAX_LEAF = 8;
    public static final int MIN_SPLIT = 5;
    public static final int MAX_SAH_DEPTH = 48;
    /**
     * The most primitives one hierarchy holds, {@code 2²⁷ − 1 = 134,217,727}: the node arrays of
     * {@code 2n − 1} nodes (six floats each) and the walk's stack bound stay within their sizes.
     */
    public static final int MAX_PRIMITIVES = (1 << 27) - 1;
    private static final double TRAVERSAL_COST = 1;
    /**
     * Nodes of at least this many primitives bin along all three axes, smaller ones along the
     * widest: binning the bottom levels on three axes as well cost a fifth of the build and
     * saved under 1 % of the tests.
     */
    public static final int ALL_AXES = 64;

    private final double[] boxes;
    private final double[] centroids;
    private final int[] order;
    private final float[] nodeBounds;
    private final int[] links;
    private int nodeCount;
    private int depth;

    // Scratch for the bins of the three axes (axis-major), reused at every node.
    private final int[] binCount = new int[3 * BINS];
    private final double[] binBox = new double[3 * 6 * BINS];
    private final double[] rightArea = new double[BINS];
    /** The axis of the plane {@link #sahSplit} chose. */
    private int splitAxis;

    private BvhBuilder(double[] boxes, int[] ids) {
        this.boxes = boxes;
        this.order = ids;
        int n = ids.length;
        this.centroids = new double[3 * (boxes.length / 6)];
        for (int id : ids) {
            for (int axis = 0; axis < 3; axis++) {
                centroids[3 * id + axis] = 0.5 * (boxes[6 * id + axis] + boxes[6 * id + 3 + axis]);
            }
        }
        this.nodeBounds = new float[6 * Math.max(1, 2 * n - 1)];
        this.links = new int[2 * Math.max(1, 2 * n - 1)];
    }

    /**
     * The hierarchy over the primitives {@code ids} (taken over, and permuted into leaf
     * order), whose boxes are {@code boxes[6·id .. 6·id+5] = min xyz, max xyz}.
     *
     * @throws IllegalArgumentException if {@code ids} is empty or longer than {@link #MAX_PRIMITIVES}
     */
    public static BinaryBvh build(double[] boxes, int[] ids) {
        if (ids.length == 0) {
            throw new IllegalArgumentException("a BVH needs at least one primitive");
        }
        if (ids.length > MAX_PRIMITIVES) {
            throw new IllegalArgumentException("a BVH holds at most " + MAX_PRIMITIVES + " primitives, not "
                    + ids.length);
        }
        BvhBuilder builder = new BvhBuilder(boxes, ids);
        builder.build(0, ids.length, 0);
        int nodes = builder.nodeCount;
        float[] bounds = builder.nodeBounds.length == 6 * nodes ? builder.nodeBounds
                : java.util.Arrays.copyOf(builder.nodeBounds, 6 * nodes);
        int[] links = builder.links.length == 2 * nodes ? builder.links : java.util.Arrays.copyOf(builder.links, 2 * nodes);
        return new BinaryBvh(bounds, links, ids, builder.depth);
    }

    /** Builds the subtree over {@code order[start .. end−1]} at node {@code nodeCount}; returns its index. */
    private int build(int start, int end, int level) {
        int node = nodeCount++;
        depth = Math.max(depth, level);
        double bx0 = Double.POSITIVE_INFINITY, by0 = bx0, bz0 = bx0, bx1 = -bx0, by1 = -bx0, bz1 = -bx0;
        double cx0 = Double.POSITIVE_INFINITY, cy0 = cx0, cz0 = cx0, cx1 = -cx0, cy1 = -cx0, cz1 = -cx0;
        for (int i = start; i < end; i++) {
            int id = order[i];
            int b = 6 * id, c = 3 * id;
            bx0 = min(bx0, boxes[b]); by0 = min(by0, boxes[b + 1]); bz0 = min(bz0, boxes[b + 2]);
            bx1 = max(bx1, boxes[b + 3]); by1 = max(by1, boxes[b + 4]); bz1 = max(bz1, boxes[b + 5]);
            cx0 = min(cx0, centroids[c]); cy0 = min(cy0, centroids[c + 1]); cz0 = min(cz0, centroids[c + 2]);
            cx1 = max(cx1, centroids[c]); cy1 = max(cy1, centroids[c + 1]); cz1 = max(cz1, centroids[c + 2]);
        }
        setBounds(node, bx0, by0, bz0, bx1, by1, bz1);
        int n = end - start;
        if (n < MIN_SPLIT) {
            return leaf(node, start, n);
        }
        double ex = cx1 - cx0, ey = cy1 - cy0, ez = cz1 - cz0;
        int axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
        int mid = -1;
        if ((ex > 0 || ey > 0 || ez > 0) && level < MAX_SAH_DEPTH) {
            mid = sahSplit(start, end, cx0, cy0, cz0, ex, ey, ez, area(bx0, by0, bz0, bx1, by1, bz1));
            if (mid == 0) {
                return leaf(node, start, n);
            }
            axis = mid > 0 ? splitAxis : axis;
        }
        if (mid <= start || mid >= end) {
            if (n <= MAX_LEAF) {
                return leaf(node, start, n);
            }
            mid = (start + end) >>> 1; // no useful plane: halve by position
        }
        build(start, mid, level + 1);
        int second = build(mid, end, level + 1);
        links[2 * node] = second;
        links[2 * node + 1] = BinaryBvh.innerMeta(axis,
                BinaryBvh.halfArea(nodeBounds, second) < BinaryBvh.halfArea(nodeBounds, node + 1));
        return node;
    }

    /**
     * Bins the centroids along each axis of positive extent ({@code e} from {@code c0}), finds
     * the cheapest plane of the three axes and partitions {@code order[start .. end−1]} by it
     * (its axis left in {@link #splitAxis}); returns the first position of the second half,
     * 0 when a leaf is cheaper, or −1 when no plane separates anything.
     */
    private int sahSplit(int start, int end, double cx0, double cy0, double cz0, double ex, double ey, double ez,
            double nodeArea) {
        int n = end - start, bins = Math.min(BINS, n); // (a small node needs no more bins than it has primitives)
        java.util.Arrays.fill(binCount, 0, 3 * bins, 0);
        for (int k = 0; k < 3 * bins; k++) {
            binBox[6 * k] = binBox[6 * k + 1] = binBox[6 * k + 2] = Double.POSITIVE_INFINITY;
            binBox[6 * k + 3] = binBox[6 * k + 4] = binBox[6 * k + 5] = Double.NEGATIVE_INFINITY;
        }
        double sx = ex > 0 ? bins / ex : 0, sy = ey > 0 ? bins / ey : 0, sz = ez > 0 ? bins / ez : 0;
        if (n < ALL_AXES) {
            // A small node bins along its widest axis only: the other two gained next to nothing.
            int widest = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
            sx = widest == 0 ? sx : 0;
            sy = widest == 1 ? sy : 0;
            sz = widest == 2 ? sz : 0;
        }
        for (int i = start; i < end; i++) {
            int b = 6 * order[i];
            double x0 = boxes[b], y0 = boxes[b + 1], z0 = boxes[b + 2];
            double x1 = boxes[b + 3], y1 = boxes[b + 4], z1 = boxes[b + 5];
            // (The centroids as the constructor computes them, bit for bit, for the partition.)
            if (sx > 0) {
                addToBin(bin(0.5 * (x0 + x1), cx0, sx, bins), x0, y0, z0, x1, y1, z1);
            }
            if (sy > 0) {
                addToBin(bins + bin(0.5 * (y0 + y1), cy0, sy, bins), x0, y0, z0, x1, y1, z1);
            }
            if (sz > 0) {
                addToBin(2 * bins + bin(0.5 * (z0 + z1), cz0, sz, bins), x0, y0, z0, x1, y1, z1);
            }
        }
        double bestCost = Double.POSITIVE_INFINITY;
        int bestPlane = -1, bestAxis = -1;
        for (int axis = 0; axis < 3; axis++) {
            if ((axis == 0 ? sx : axis == 1 ? sy : sz) == 0) {
                continue; // not binned
            }
            int first = axis * bins;
            // Sweep from the right: area and count of bins k..bins−1.
            double x0 = Double.POSITIVE_INFINITY, y0 = x0, z0 = x0, x1 = -x0, y1 = -x0, z1 = -x0;
            for (int k = bins - 1; k > 0; k--) {
                int o = 6 * (first + k);
                x0 = Math.min(x0, binBox[o]); y0 = Math.min(y0, binBox[o + 1]); z0 = Math.min(z0, binBox[o + 2]);
                x1 = Math.max(x1, binBox[o + 3]); y1 = Math.max(y1, binBox[o + 4]); z1 = Math.max(z1, binBox[o + 5]);
                rightArea[k] = area(x0, y0, z0, x1, y1, z1);
            }
            // Sweep from the left, pricing the plane between bin k−1 and bin k.
            x0 = Double.POSITIVE_INFINITY; y0 = x0; z0 = x0; x1 = -x0; y1 = -x0; z1 = -x0;
            int leftCount = 0;
            for (int k = 1; k < bins; k++) {
                int o = 6 * (first + k - 1);
                x0 = Math.min(x0, binBox[o]); y0 = Math.min(y0, binBox[o + 1]); z0 = Math.min(z0, binBox[o + 2]);
                x1 = Math.max(x1, binBox[o + 3]); y1 = Math.max(y1, binBox[o + 4]); z1 = Math.max(z1, binBox[o + 5]);
                leftCount += binCount[first + k - 1];
                int rightCount = n - leftCount;
                if (leftCount == 0 || rightCount == 0) {
                    continue;
                }
                double cost = area(x0, y0, z0, x1, y1, z1) * leftCount + rightArea[k] * rightCount;
                if (cost < bestCost) {
                    bestCost = cost;
                    bestPlane = k;
                    bestAxis = axis;
                }
            }
        }
        if (bestPlane < 0) {
            return -1;
        }
        double splitCost = TRAVERSAL_COST + (nodeArea > 0 ? bestCost / nodeArea : n);
        if (n <= MAX_LEAF && splitCost >= n) {
            return 0;
        }
        // Partition: ids whose bin is below the plane first.
        double lo = bestAxis == 0 ? cx0 : bestAxis == 1 ? cy0 : cz0, scale = bestAxis == 0 ? sx : bestAxis == 1 ? sy : sz;
        int i = start, j = end - 1;
        while (i <= j) {
            if (bin(centroids[3 * order[i] + bestAxis], lo, scale, bins) < bestPlane) {
                i++;
            } else {
                int swap = order[i];
                order[i] = order[j];
                order[j--] = swap;
            }
        }
        splitAxis = bestAxis;
        return i;
    }

    /** Adds a primitive's box to bin {@code k} (of the three axes' bins). */
    private void addToBin(int k, double x0, double y0, double z0, double x1, double y1, double z1) {
        binCount[k]++;
        int o = 6 * k;
        binBox[o] = Math.min(binBox[o], x0);
        binBox[o + 1] = Math.min(binBox[o + 1], y0);
        binBox[o + 2] = Math.min(binBox[o + 2], z0);
        binBox[o + 3] = Math.max(binBox[o + 3], x1);
        binBox[o + 4] = Math.max(binBox[o + 4], y1);
        binBox[o + 5] = Math.max(binBox[o + 5], z1);
    }

    // Plain comparisons rather than Math.min/max: those must order −0 and NaN, which bounds of
    // finite coordinates never meet, and measured about 2 ns each here against a fraction for
    // these (a running bound rarely changes, so the branch predicts well). The bins' bounds, which
    // a random primitive changes, use Math.min/max: branch-free, the build 1.3× faster there.
    public static double min(double a, double b) {
        return a < b ? a : b;
    }

    public static double max(double a, double b) {
        return a > b ? a : b;
    }

    /** The bin of centroid coordinate {@code c} among {@code bins} from {@code lo}, {@code scale} bins a unit. */
    private static int bin(double c, double lo, double scale, int bins) {
        int k = (int) ((c - lo) * scale);
        return k < 0 ? 0 : k >= bins ? bins - 1 : k;
    }

    private static double area(double x0, double y0, double z0, double x1, double y1, double z1) {
        double dx = x1 - x0, dy = y1 - y0, dz = z1 - z0;
        return 2 * (dx * dy + dy * dz + dz * dx);
    }

    private int leaf(int node, int start, int count) {
        links[2 * node] = start;
        links[2 * node + 1] = count;
        return node;
    }

    private void setBounds(int node, double x0, double y0, double z0, double x1, double y1, double z1) {
        int o = 6 * node;
        nodeBounds[o] = below(x0);
        nodeBounds[o + 1] = below(y0);
        nodeBounds[o + 2] = below(z0);
        nodeBounds[o + 3] = above(x1);
        nodeBounds[o + 4] = above(y1);
        nodeBounds[o + 5] = above(z1);
    }

    /**
     * The float one step below the largest float ≤ {@code d}: strictly below {@code d}. Near
     * zero that step would give a subnormal float ({@code nextDown(0) = −1.4e−45}), and
     * converting a subnormal to double costs a microcode assist of a hundred cycles or more
     * on x86 — on every box test of every box touching a coordinate plane. So a bound that
     * would be subnormal is moved out to {@code −Float.MIN_NORMAL} instead, still below.
     */
    public static float below(double d) {
        float f = (float) d;
        if (f > d) {
            f = Math.nextDown(f);
        }
        f = Math.nextDown(f);
        return Math.abs(f) < Float.MIN_NORMAL ? -Float.MIN_NORMAL : f;
    }

    /** The float one step above the smallest float ≥ {@code d}: strictly above it; never subnormal (see {@link #below}). */
    public static float above(double d) {
        float f = (float) d;
        if (f < d) {
            f = Math.nextUp(f);
        }
        f = Math.nextUp(f);
        return Math.abs(f) < Float.MIN_NORMAL ? Float.MIN_NORMAL : f;
    }
}
