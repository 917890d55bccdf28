package rayo.geometry.accel;

import java.util.Arrays;

/**
 * One hierarchy over the triangles of one or more triangle arrays ("parts"), each with its own
 * vertex positions: the triangles of one mesh, or of all the meshes of a scene placed as
 * they are (Embree builds one tree over the triangles of all its geometries). Array-only:
 * a part is {@code positions[part]} ({@code x, y, z} per vertex) and
 * {@code triangles[part]} (three vertex indices per triangle), shared, never copied.
 *
 * <p>The tree is the binary SAH tree of {@link BvhBuilder} walked with scalar slab tests, or,
 * when {@link VectorSupport#ENABLED}, the same tree collapsed 4 or 8 wide ({@link WideBvh}) and
 * walked with {@link VectorWalk}'s vector box tests: one kind per run, never both. Leaves are
 * tested with the watertight kernel ({@link Watertight}), the ray's sheared frame set up once
 * per walk. Both walks give the same {@code t} for every ray.
 *
 * <p><b>Leaf entries</b>: a leaf's primitives are {@code order[first .. first+count−1]} (in the
 * wide tree, its entries after its node), each {@code part << shift | triangle} in one int, so
 * one part or many cost the same 4 bytes a triangle and one lookup: {@code shift = 31 − ⌈log₂ parts⌉}, and every part has at most
 * {@code 2^shift} triangles ({@link #fits}).
 *
 * <p><b>Leaf vertices</b>: the wide walk reads a leaf's triangles from the leaf's entries, which
 * the wide tree holds right after the node that names the leaf ({@link WideBvh#withEntriesInline}):
 * each entry's id and, as its payload, the three vertex indices of its triangle packed in one
 * long ({@value #VERTEX_BITS} bits each: {@code a | b << 21 | c << 42}), so the corners are one
 * load away from the node instead of behind the part's index array: 8 more bytes a triangle,
 * which the wide tree's smaller nodes leave room for within 64 (the binary tree's do not, so
 * the scalar walk reads the index arrays). Without the packed indices too: a tree with a part
 * of more than {@code 2^21} vertices.
 *
 * <p><b>Corners in the leaves</b> (optional, {@link #build(double[][], int[][], long[][], boolean)}):
 * both walks read a leaf's triangles from {@code corners[9k .. 9k+8]}, the three corners of leaf
 * entry {@code k} copied in leaf order ({@code x, y, z} of {@code a}, then {@code b}, then
 * {@code c}; in the wide tree {@code k} is the entry's payload, its place in
 * {@link WideBvh#entryOrder()}), so a leaf's triangles lie side by side and one load from the
 * entry, with no index to follow: 72 bytes a triangle more (the lecture scene's memory goes
 * from 62.0 to 134.0 bytes a triangle). That was 1.04–1.10× on camera rays, 1.09× on
 * incoherent ones and 1.10–1.11× on shadow segments with the 4-wide walk (1.06, 1.13 and 1.09×
 * with the scalar one) in one JVM (docs/benchmarks.md, stop 19); with the entries after their
 * node (stop 28) the copy is one wait after the node, as the meshes' vertices are, and it
 * measured 0.85–1.09×. The same corners and the same kernel, so the same answers bit for bit.
 *
 * <p>Of hits at equal {@code t}, the walks keep the least leaf entry (the first part, then
 * the least triangle index), so the triangle named does not depend on the tree's shape.
 *
 * <p>A closest hit is left in this thread's winner record ({@link TraversalStack#hitPart},
 * {@link TraversalStack#hitTriangle}, its {@code t} and barycentrics). Immutable once built;
 * the walks allocate nothing.
 */
public final class TriangleBvh {

    private final double[][] positions;
    private final int[][] triangles;
    private final int shift;
    private final int mask;
    /** The scalar walk's tree, or null (the wide one is used, or nothing can be hit). */
    private final BinaryBvh binary;
    /** The vector walk's tree, its leaf entries inline ({@link WideBvh#withEntriesInline}), or null. */
    private final WideBvh wide;
    /** The binary tree's leaf order (the wide tree holds its entries itself), or null. */
    private final int[] order;
    /** Whether the wide tree's entries carry their vertex indices, packed ({@link #pack}). */
    private final boolean packed;
    /**
     * The leaf entries' corners, nine doubles each ({@link #copyCorners}), or null: in the binary
     * tree's leaf order, or in the wide tree's {@link WideBvh#entryOrder()}, whose entries name
     * their place in it.
     */
    private final double[] corners;

    /** The bits of one vertex index in a leaf entry's packed indices ({@link #pack}). */
    static final int VERTEX_BITS = 21;
    static final long VERTEX_MASK = (1L << VERTEX_BITS) - 1;

    private TriangleBvh(double[][] positions, int[][] triangles, int shift, BinaryBvh binary, WideBvh wide,
            boolean copyCorners) {
        this.positions = positions;
        this.triangles = triangles;
        this.shift = shift;
        this.mask = (int) ((1L << shift) - 1);
        this.binary = binary;
        this.order = binary != null ? binary.order : null;
        int[] leafOrder = wide != null ? wide.entryOrder() : order;
        this.corners = copyCorners && leafOrder != null ? copyCorners(leafOrder, positions, triangles, shift, mask) : null;
        long[] vertices = wide == null || corners != null ? null : pack(leafOrder, positions, triangles, shift, mask);
        this.packed = vertices != null;
        if (wide != null) {
            // Each entry's payload: its packed vertex indices, or its place in the corners' copy.
            long[] payload = vertices;
            if (payload == null) {
                payload = new long[leafOrder.length];
                Arrays.setAll(payload, k -> k);
            }
            wide = wide.entriesInline ? wide.withPayloads(payload) : wide.withEntriesInline(payload);
        }
        this.wide = wide;
    }

    /**
     * The vertex indices of the leaf entries {@code order}, one long each
     * ({@code a | b << 21 | c << 42}), or null when some part has more than {@code 2^21}
     * vertices.
     */
    private static long[] pack(int[] order, double[][] positions, int[][] triangles, int shift, int mask) {
        for (double[] p : positions) {
            if (p.length / 3 > VERTEX_MASK + 1) {
                return null;
            }
        }
        long[] packed = new long[order.length];
        for (int k = 0; k < order.length; k++) {
            int[] tri = triangles[order[k] >>> shift];
            int i = 3 * (order[k] & mask);
            packed[k] = tri[i] | (long) tri[i + 1] << VERTEX_BITS | (long) tri[i + 2] << 2 * VERTEX_BITS;
        }
        return packed;
    }

    /**
     * The corners of the leaf entries {@code order}, nine doubles each in leaf order: the
     * {@code x, y, z} of corner {@code a}, then {@code b}, then {@code c}.
     *
     * @throws IllegalArgumentException if they would not fit one array (more than
     *     {@code (2^31 − 1)/9} triangles)
     */
    private static double[] copyCorners(int[] order, double[][] positions, int[][] triangles, int shift, int mask) {
        if (!cornersFit(order.length)) {
            throw new IllegalArgumentException(order.length + " triangles are too many to copy their corners into"
                    + " the leaves (at most " + Integer.MAX_VALUE / 9 + ")");
        }
        double[] copy = new double[9 * order.length];
        for (int k = 0; k < order.length; k++) {
            int part = order[k] >>> shift, i = 3 * (order[k] & mask);
            int[] tri = triangles[part];
            for (int v = 0; v < 3; v++) {
                System.arraycopy(positions[part], 3 * tri[i + v], copy, 9 * k + 3 * v, 3);
            }
        }
        return copy;
    }

    /**
     * This hierarchy with the triangles' corners copied into its leaves, or not: the same trees
     * and leaf order (shared, they are immutable), only the leaves' copy of the corners or the
     * packed vertex indices made anew, so a scene can change the setting without a second
     * build. This hierarchy itself when it already has that setting, or has no triangle that
     * can be hit (nothing to copy).
     *
     * @param copy whether the leaves hold a copy of the corners
     * @return a hierarchy that walks the same trees and gives the same answers bit for bit
     * @throws IllegalArgumentException if {@code copy} and the corners do not fit one array
     */
    public TriangleBvh withCornersCopied(boolean copy) {
        return copy == copiesCorners() || wide == null && binary == null ? this
                : new TriangleBvh(positions, triangles, shift, binary, wide, copy);
    }

    /** Whether the corners of {@code triangles} triangles fit one array, nine doubles each, as the leaves' copy holds them. */
    public static boolean cornersFit(long triangles) {
        return triangles >= 0 && triangles <= Integer.MAX_VALUE / 9;
    }

    /** Whether the walks read the triangles' corners through the packed vertex indices of their leaf entries (not the parts' index arrays). */
    public boolean packsVertices() {
        return packed;
    }

    /** Whether the walks read the triangles' corners from their copy in the leaves ({@link #build(double[][], int[][], long[][], boolean)}). */
    public boolean copiesCorners() {
        return corners != null;
    }

    /** The bits a leaf entry leaves for the triangle index when there are {@code parts} parts. */
    private static int shiftFor(int parts) {
        return 31 - (parts <= 1 ? 0 : 32 - Integer.numberOfLeadingZeros(parts - 1));
    }

    /**
     * Whether {@code parts} parts of at most {@code largest} triangles each, {@code total} in
     * all, fit one hierarchy: the total within {@link BvhBuilder#MAX_PRIMITIVES} and each
     * triangle index within the bits a leaf entry leaves it.
     */
    public static boolean fits(int parts, int largest, long total) {
        return parts >= 1 && total <= BvhBuilder.MAX_PRIMITIVES && largest <= 1L << shiftFor(parts);
    }

    /**
     * The hierarchy over the triangles of the parts that {@code degenerate} does not mark
     * (bit {@code t} of {@code degenerate[part]} set: triangle {@code t} of that part is left
     * out, it can never be hit).
     *
     * @throws IllegalArgumentException if the parts do not {@link #fits fit} one hierarchy
     */
    public static TriangleBvh build(double[][] positions, int[][] triangles, long[][] degenerate) {
        return build(positions, triangles, degenerate, false);
    }

    /**
     * {@link #build(double[][], int[][], long[][])}, with the triangles' corners copied into the
     * leaves when {@code copyCorners} (see the class comment: 72 bytes a triangle, faster on rays
     * that wait on memory, the same answers).
     *
     * @throws IllegalArgumentException if the parts do not {@link #fits fit} one hierarchy, or
     *     their corners do not fit one array
     */
    public static TriangleBvh build(double[][] positions, int[][] triangles, long[][] degenerate,
            boolean copyCorners) {
        BinaryBvh tree = binaryTree(positions, triangles, degenerate);
        int shift = shiftFor(triangles.length);
        if (tree == null) {
            return new TriangleBvh(positions, triangles, shift, null, null, false);
        }
        return VectorSupport.ENABLED
                ? new TriangleBvh(positions, triangles, shift, null, wideTree(tree), copyCorners)
                : new TriangleBvh(positions, triangles, shift, tree, null, copyCorners);
    }

    /**
     * The wide tree the vector walk takes: {@link VectorSupport#WIDTH} wide; with
     * {@link VectorSupport#FLOAT_BOXES}, 8 wide and widened for the float test when
     * {@link FloatBoxes#treeTaken} takes the binary tree's root box, otherwise 4 wide (a mesh far
     * from the origin of its coordinates, for its size, is walked with double box tests).
     */
    static WideBvh wideTree(BinaryBvh tree) {
        if (!VectorSupport.FLOAT_BOXES) {
            return WideBvh.collapse(tree, VectorSupport.WIDTH);
        }
        float[] root = tree.bounds; // (node 0, the root: six floats)
        double extent = 0, size = 0;
        for (int axis = 0; axis < 3; axis++) {
            extent = Math.max(extent, Math.max(Math.abs(root[axis]), Math.abs(root[axis + 3])));
            size = Math.max(size, root[axis + 3] - (double) root[axis]);
        }
        return FloatBoxes.treeTaken(extent, size) ? WideBvh.collapse(tree, 8).widenedForFloatBoxes()
                : WideBvh.collapse(tree, 4);
    }

    /**
     * The binary SAH tree that {@link #build} walks or collapses, its {@code order} holding
     * leaf entries ({@code part << shift | triangle}); null when every triangle is degenerate.
     *
     * @throws IllegalArgumentException if the parts do not {@link #fits fit} one hierarchy
     */
    public static BinaryBvh binaryTree(double[][] positions, int[][] triangles, long[][] degenerate) {
        int parts = triangles.length;
        long total = 0;
        int largest = 0;
        for (int[] t : triangles) {
            total += t.length / 3;
            largest = Math.max(largest, t.length / 3);
        }
        if (!fits(parts, largest, total)) {
            throw new IllegalArgumentException(parts + " parts of up to " + largest + " triangles (" + total
                    + " in all) do not fit one hierarchy");
        }
        int shift = shiftFor(parts);
        int n = (int) total;
        int[] offset = new int[parts + 1];
        for (int part = 0; part < parts; part++) {
            offset[part + 1] = offset[part] + triangles[part].length / 3;
        }
        // Boxes by dense index (offset of the part + triangle), the builder's input.
        double[] boxes = new double[6 * n];
        int[] ids = new int[n];
        int count = 0;
        for (int part = 0; part < parts; part++) {
            double[] p = positions[part];
            int[] tri = triangles[part];
            long[] skip = degenerate[part];
            for (int t = 0, m = tri.length / 3; t < m; t++) {
                if ((skip[t >>> 6] & 1L << t) != 0) {
                    continue;
                }
                int id = offset[part] + t;
                ids[count++] = id;
                int a = 3 * tri[3 * t], b = 3 * tri[3 * t + 1], c = 3 * tri[3 * t + 2];
                for (int axis = 0; axis < 3; axis++) {
                    boxes[6 * id + axis] = BvhBuilder.min(p[a + axis], BvhBuilder.min(p[b + axis], p[c + axis]));
                    boxes[6 * id + 3 + axis] = BvhBuilder.max(p[a + axis], BvhBuilder.max(p[b + axis], p[c + axis]));
                }
            }
        }
        if (count == 0) {
            return null;
        }
        BinaryBvh tree = BvhBuilder.build(boxes, Arrays.copyOf(ids, count));
        if (parts > 1) {
            int[] order = tree.order;
            for (int k = 0; k < order.length; k++) {
                int part = Arrays.binarySearch(offset, order[k]);
                part = part >= 0 ? part : -part - 2; // the last part starting at or before the id
                while (offset[part + 1] == order[k]) {
                    part++; // (parts without triangles share an offset)
                }
                order[k] = part << shift | order[k] - offset[part];
            }
        }
        return tree;
    }

    /** The bits of a leaf entry below its part: the triangle index ({@link #mask}). */
    int shift() {
        return shift;
    }

    /** {@code 2^shift − 1}: a leaf entry's triangle index. */
    int mask() {
        return mask;
    }

    /** The tree walked: a {@link BinaryBvh}, a {@link WideBvh}, or null when no triangle can be hit. */
    public Object nodes() {
        return wide != null ? wide : binary;
    }

    /**
     * The nearest hit {@code t ≤ maxDistance} of the ray {@code o + t·d} ({@code i = 1/d}, which
     * the caller has at hand), or {@code +∞};
     * with {@code anyHit}, the first hit found. A closest hit is left in {@code stacks}'
     * winner record. When {@code cost} is not null, {@code cost[0]} counts the boxes and
     * triangles tested.
     */
    public double walk(double ox, double oy, double oz, double dx, double dy, double dz, double ix, double iy,
            double iz, double maxDistance, boolean anyHit, int[] cost, TraversalStack stacks) {
        return wide != null ? walkWide(ox, oy, oz, dx, dy, dz, ix, iy, iz, maxDistance, anyHit, cost, stacks)
                : binary != null ? walkBinary(ox, oy, oz, dx, dy, dz, ix, iy, iz, maxDistance, anyHit, cost, stacks)
                : Double.POSITIVE_INFINITY;
    }

    /**
     * The binary walk, front to back: at an inner node both children's boxes are tested, the
     * nearer entered first and the farther kept with its entry distance; a kept node is dropped
     * if the nearest hit so far comes before its box. The any-hit walk enters the smaller box
     * first instead ({@link BinaryBvh#secondIsSmaller}).
     */
    private double walkBinary(double ox, double oy, double oz, double dx, double dy, double dz, double ix, double iy,
            double iz, double maxDistance, boolean anyHit, int[] cost, TraversalStack stacks) {
        int kz = Watertight.axisZ(dx, dy, dz), kx = kz == 2 ? 0 : kz + 1, ky = kx == 2 ? 0 : kx + 1;
        double sz = 1 / Watertight.axis(kz, dx, dy, dz);
        double sx = -Watertight.axis(kx, dx, dy, dz) * sz, sy = -Watertight.axis(ky, dx, dy, dz) * sz;
        double okx = Watertight.axis(kx, ox, oy, oz), oky = Watertight.axis(ky, ox, oy, oz);
        double okz = Watertight.axis(kz, ox, oy, oz);
        int negative = BinaryBvh.negativeMask(ix, iy, iz);
        BinaryBvh bvh = binary;
        float[] box = bvh.bounds;
        int[] links = bvh.links;
        int[] order = this.order;
        double[] copy = corners;
        double[][] pos = positions;
        int[][] tris = triangles;
        int sh = shift, m = mask;
        int[] stack = stacks.triangles;
        double[] entries = stacks.triangleEntries;
        double[] found = anyHit ? null : stacks.foundBary;
        double best = maxDistance, b1 = 0, b2 = 0;
        int bestEntry = -1, tested = 1, top = 0, node = 0;
        if (BinaryBvh.entry(box, 0, ox, oy, oz, ix, iy, iz, negative, best) == Double.POSITIVE_INFINITY) {
            node = -1;
        }
        while (node >= 0) {
            int meta = links[2 * node + 1];
            if (meta < 0) {
                // Both children's boxes: go on into the nearer, keep the farther for later.
                int first = node + 1, second = links[2 * node];
                double t1 = BinaryBvh.entry(box, first, ox, oy, oz, ix, iy, iz, negative, best);
                double t2 = BinaryBvh.entry(box, second, ox, oy, oz, ix, iy, iz, negative, best);
                tested += 2;
                // The nearer first; an any-hit walk, where both are entered, the smaller box first.
                boolean firstFirst = anyHit && t1 != Double.POSITIVE_INFINITY && t2 != Double.POSITIVE_INFINITY
                        ? !BinaryBvh.secondIsSmaller(meta) : t1 <= t2;
                if (firstFirst) {
                    if (t1 != Double.POSITIVE_INFINITY) { // (both +∞ means both missed)
                        node = first;
                        if (t2 != Double.POSITIVE_INFINITY) {
                            stack[top] = second;
                            entries[top++] = t2;
                        }
                        continue;
                    }
                } else {
                    node = second;
                    if (t1 != Double.POSITIVE_INFINITY) {
                        stack[top] = first;
                        entries[top++] = t1;
                    }
                    continue;
                }
            } else {
                // (the wide walks' leaf loop without the packed indices: each walk keeps its loop inline, for the JIT.)
                for (int k = links[2 * node], end = k + meta; k < end; k++) {
                    int e = order[k];
                    double[] p;
                    int a, b, c;
                    if (copy != null) {
                        p = copy;
                        a = 9 * k;
                        b = a + 3;
                        c = a + 6;
                    } else {
                        int[] tri = tris[e >>> sh];
                        int i = 3 * (e & m);
                        p = pos[e >>> sh];
                        a = 3 * tri[i];
                        b = 3 * tri[i + 1];
                        c = 3 * tri[i + 2];
                    }
                    tested++;
                    double t = Watertight.intersect(p, a, b, c, kx, ky, kz, okx, oky, okz, sx, sy, sz, best, found);
                    if (t != Double.POSITIVE_INFINITY && wins(t, e, best, bestEntry)) {
                        best = t;
                        bestEntry = e;
                        if (anyHit) {
                            top = 0;
                            break;
                        }
                        b1 = found[0];
                        b2 = found[1];
                    }
                }
            }
            // Pop the nearest pending node that the ray still reaches before the best hit.
            node = -1;
            while (top > 0) {
                top--;
                if (entries[top] <= best * BinaryBvh.CULL_SCALE) {
                    node = stack[top];
                    break;
                }
            }
        }
        return finish(best, bestEntry, b1, b2, anyHit, tested, cost, stacks);
    }

    /**
     * The wide walk: the ray's watertight frame set up once, then the whole walk in
     * {@link VectorWalk#walk4} or {@link VectorWalk#walk8}, which test a node's child boxes in
     * one vector operation and go from each visit straight into the nearest child entered.
     */
    private double walkWide(double ox, double oy, double oz, double dx, double dy, double dz, double ix, double iy,
            double iz, double maxDistance, boolean anyHit, int[] cost, TraversalStack stacks) {
        int kz = Watertight.axisZ(dx, dy, dz), kx = kz == 2 ? 0 : kz + 1, ky = kx == 2 ? 0 : kx + 1;
        double sz = 1 / Watertight.axis(kz, dx, dy, dz);
        double sx = -Watertight.axis(kx, dx, dy, dz) * sz, sy = -Watertight.axis(ky, dx, dy, dz) * sz;
        double okx = Watertight.axis(kx, ox, oy, oz), oky = Watertight.axis(ky, ox, oy, oz);
        double okz = Watertight.axis(kz, ox, oy, oz);
        WideBvh bvh = wide;
        if (bvh.width == 4) {
            return VectorWalk.walk4(this, bvh, corners, packed, positions, triangles, ox, oy, oz, ix, iy, iz,
                    kx, ky, kz, okx, oky, okz, sx, sy, sz, maxDistance, anyHit, cost, stacks);
        }
        if (bvh.floatBoxes) {
            int path = FloatBoxes.setUp(bvh, ox, oy, oz, dx, dy, dz, ix, iy, iz, maxDistance, stacks);
            if (path == FloatBoxes.MISS) {
                return finish(maxDistance, -1, 0, 0, anyHit, 1, cost, stacks); // (one box tested: the root's)
            }
            if (path != FloatBoxes.DOUBLES) {
                return VectorWalk.walk8Float(this, bvh, corners, packed, positions, triangles, ix, iy, iz,
                        kx, ky, kz, okx, oky, okz, sx, sy, sz, maxDistance, anyHit, cost, stacks);
            }
        }
        return VectorWalk.walk8(this, bvh, corners, packed, positions, triangles, ox, oy, oz, ix, iy, iz,
                kx, ky, kz, okx, oky, okz, sx, sy, sz, maxDistance, anyHit, cost, stacks);
    }

    /**
     * Whether {@link #walkPacket} can take rays at all: whether the tree is 8 wide with float
     * boxes ({@link VectorSupport#FLOAT_BOXES}).
     */
    public boolean takesPackets() {
        return wide != null && wide.floatBoxes;
    }

    /**
     * The closest hits ({@code anyHit}: whether any) of rays {@code from .. from + n − 1} of the
     * arrays given (origins, directions, inverse directions {@code 1/d}), ray {@code from + r}
     * bounded by {@code packet.limit[r]} (which the caller sets), walked through the tree
     * together when they can be ({@link PacketWalk}): the answers are left in {@code packet}
     * ({@link RayPacket#t} and the rest, slot {@code r} for ray {@code from + r}) and equal those
     * of {@link #walk} ray by ray, bit for bit. Returns false, with nothing walked, when the
     * packet walk does not take these rays; then the caller walks them one by one. It takes them
     * when {@link #takesPackets}, {@code 1 ≤ n ≤ }{@value RayPacket#SIZE}, and every ray is
     * taken by the float test as it is ({@link FloatBoxes#AS_IS}), with no direction component
     * taken as zero, and has the same signs of its direction's components as the first, and the
     * directions make a compact bundle ({@link #compact}): the rays of a camera's tile, or of any
     * narrow bundle that leaves one region in one octant.
     */
    public boolean walkPacket(double[] ox, double[] oy, double[] oz, double[] dx, double[] dy, double[] dz,
            double[] ix, double[] iy, double[] iz, int from, int n, boolean anyHit, RayPacket packet) {
        WideBvh bvh = wide;
        if (!takesPackets() || n < 1 || n > RayPacket.SIZE) {
            return false;
        }
        double extent = bvh.floatExtent;
        int k = Watertight.axisZ(dx[from], dy[from], dz[from]), signs = -1;
        for (int r = 0; r < n;) {
            int i = from + r, got;
            if (r + 4 <= n && (got = PacketWalk.setUp4(packet, r, ox, oy, oz, dx, dy, dz, ix, iy, iz, i, extent, k))
                    != PacketWalk.ONE_BY_ONE) {
                r += 4;
            } else {
                got = packet.setUp(r, ox[i], oy[i], oz[i], dx[i], dy[i], dz[i], ix[i], iy[i], iz[i], packet.limit[r],
                        extent, k);
                r++;
            }
            if (got < 0 || signs >= 0 && got != signs) {
                return false;
            }
            signs = got;
        }
        if (!PacketWalk.bound(packet, n)) {
            return false;
        }
        PacketWalk.walk(bvh, corners, packed, positions, triangles, shift, packet, n, anyHit);
        for (int r = 0; r < n; r++) {
            int e = packet.bestEntry[r];
            packet.t[r] = e < 0 ? Double.POSITIVE_INFINITY : packet.best[r];
            packet.part[r] = e < 0 ? -1 : e >>> shift;
            packet.triangle[r] = e < 0 ? -1 : e & mask;
        }
        return true;
    }

    /**
     * Whether {@code n} rays whose directions' slopes {@code d_u/|d_k|}, {@code d_v/|d_k|} along
     * axis {@code k} (the first ray's largest component; {@link RayPacket#setUp} computes them)
     * span the ranges {@code R_u, R_v} make a compact bundle, one the packet walk serves faster
     * than single rays: both ranges are at most {@value #PACKET_SPREAD} (about 14°) and, for more
     * than 8 rays, within {@value #PACKET_ASPECT}× of each other (or both below {@code 2⁻²⁰}).
     * A camera's 8 × 8 tile is; 64 pixels of one row are not (their frustum is 64 times longer
     * than wide, and walked as one packet they ran at 0.80× single rays: docs/benchmarks.md,
     * stop 33).
     */
    static boolean compact(double ru, double rv, int n) {
        return ru <= PACKET_SPREAD && rv <= PACKET_SPREAD && (n <= 8 || Math.max(ru, rv) <= 0x1p-20
                || ru <= PACKET_ASPECT * rv && rv <= PACKET_ASPECT * ru);
    }

    /** The widest range of slopes a packet's directions may have ({@link #compact}). */
    static final double PACKET_SPREAD = 0.25;
    /** How much longer than wide a packet's bundle of directions may be ({@link #compact}). */
    static final double PACKET_ASPECT = 4;

    /**
     * Whether a hit at {@code t ≤ best} (the kernel admits {@code t = best}) of leaf entry
     * {@code entry} ({@code part << shift | triangle}) replaces the best so far: when nearer,
     * or at the same {@code t} when its entry is less. Among hits at equal {@code t} (a ray
     * through an edge or a vertex that triangles share) the winner is then the least entry,
     * whatever order the walk met them in: the binary walk and the 4- and 8-wide walks,
     * which meet them in different orders, name the same triangle.
     */
    static boolean wins(double t, int entry, double best, int bestEntry) {
        return t < best || bestEntry < 0 || entry < bestEntry;
    }

    /**
     * The end of a walk: counts its work, and for a closest hit leaves the winner in the
     * record, with the barycentrics {@code b1, b2} the kernel gave when it found the hit.
     */
    double finish(double best, int bestEntry, double b1, double b2, boolean anyHit, int tested, int[] cost,
            TraversalStack stacks) {
        if (cost != null) {
            cost[0] += tested;
        }
        if (bestEntry < 0) {
            return Double.POSITIVE_INFINITY;
        }
        if (!anyHit) {
            int part = bestEntry >>> shift;
            stacks.hitPart = part;
            stacks.hitGeometry = triangles[part];
            stacks.hitTriangle = bestEntry & mask;
            stacks.hitT = best;
            stacks.hitBary[0] = b1;
            stacks.hitBary[1] = b2;
        }
        return best;
    }
}
