package rayo.geometry.accel;

/**
 * A bounding volume hierarchy flattened into arrays, the layout of pbrt's
 * {@code LinearBVHNode}: nodes in depth-first order, so the first child of an inner node
 * is the next node and only the second child's index is stored. Built by
 * {@link BvhBuilder}. The scalar walks read it as it is; when the walks use the Vector API
 * ({@link VectorSupport}) it is collapsed into a {@link WideBvh} and dropped. Immutable once
 * built.
 *
 * <p>Node {@code i} takes
 * <ul>
 * <li>{@code bounds[6i .. 6i+5] = minX, minY, minZ, maxX, maxY, maxZ} as floats, rounded
 *     outward and then widened by one more float step, so the box strictly contains the
 *     double-precision box of its primitives (24 bytes);</li>
 * <li>{@code links[2i]}: for a leaf the first position in {@link #order}, for an inner node
 *     the index of its second child;</li>
 * <li>{@code links[2i+1]}: for a leaf the number of primitives ({@code ≥ 1}), for an inner
 *     node {@code −1 − axis − 4s} (so it is negative), {@code axis} that of its split (the
 *     second child holds the primitives with the larger centroids along it) and {@code s = 1}
 *     when the second child's box has the smaller area ({@link #secondIsSmaller}): the
 *     any-hit walk enters the smaller of two boxes first.</li>
 * </ul>
 * 32 bytes per node. {@code order[first .. first+count−1]} are the primitive ids of a leaf.
 *
 * <p><b>Why widen the boxes strictly.</b> A ray with a zero direction component whose origin
 * lies exactly on a box face gives {@code 0·∞ = NaN} in the slab test. With the box strictly
 * larger than its primitives, a ray on a face plane cannot touch any of them, so however
 * NaN is resolved no hit is lost.
 */
public final class BinaryBvh {

    /**
     * The relative widening of a slab test's exit distance, {@code 1 + 2γ₃} with
     * {@code γ₃ = 3u/(1 − 3u)} and {@code u = 2⁻⁵³} (pbrt-v4 §6.8.2): the rounding of
     * {@code (bound − o)·(1/d)} cannot make a ray that touches a box miss it.
     */
    public static final double EXIT_SCALE = 1 + 2 * (3 * 0x1p-53 / (1 - 3 * 0x1p-53));

    /**
     * The relative slack when a box's entry distance is compared with the nearest hit so far:
     * {@code 1 + 2⁻³⁰}. A triangle hit (by the triangle kernel) can come out a few ulps
     * before the computed entry of a box that contains it (for a hit on a box face, at a
     * shared vertex); without the slack the traversal could skip it for a hit a few ulps
     * farther, and differ from testing every triangle.
     */
    public static final double CULL_SCALE = 1 + 0x1p-30;

    /**
     * Half the surface area of box {@code node} of {@code bounds} (six floats a box, as
     * {@link #bounds}): {@code dx·dy + dy·dz + dz·dx}, the measure both the build's
     * smaller-child mark and the wide collapse's costs and slot order compare.
     */
    static double halfArea(float[] bounds, int node) {
        int o = 6 * node;
        double dx = (double) bounds[o + 3] - bounds[o], dy = (double) bounds[o + 4] - bounds[o + 1];
        double dz = (double) bounds[o + 5] - bounds[o + 2];
        return dx * dy + dy * dz + dz * dx;
    }

    /** An inner node's {@code links[2i+1]}: {@code −1 − axis − 4s} (see the class comment). */
    static int innerMeta(int axis, boolean secondSmaller) {
        return -1 - axis - (secondSmaller ? 4 : 0);
    }

    /** The split axis of an inner node whose {@code links[2i+1]} is {@code meta}. */
    public static int splitAxis(int meta) {
        return (-1 - meta) & 3;
    }

    /**
     * Whether the second child of an inner node whose {@code links[2i+1]} is {@code meta} has
     * the smaller box: the any-hit walk, which stops at any hit, enters it first when the ray
     * enters both (on raybench's shadow segments, 6 % fewer tests and 1.16× as fast as entering
     * the nearer first; docs/benchmarks.md, stop 13).
     */
    public static boolean secondIsSmaller(int meta) {
        return meta <= -5;
    }

    public final float[] bounds;
    public final int[] links;
    public final int[] order;
    /** The longest path from the root to a leaf, in edges: a walk keeps at most this many nodes pending. */
    public final int depth;

    BinaryBvh(float[] bounds, int[] links, int[] order, int depth) {
        this.bounds = bounds;
        this.links = links;
        this.order = order;
        this.depth = depth;
    }

    /**
     * The slab test of node {@code node} (Kay and Kajiya; the near and far face of each axis
     * chosen by the direction's sign, as pbrt does): the distance {@code t} at which the ray
     * {@code o + t·d}, with {@code i = 1/d} and {@code negative} holding bit {@code a} when
     * {@code d_a < 0}, enters the box, if it meets it at some {@code t} in {@code [0, best]};
     * otherwise {@code +∞}. The entry may be negative (the origin is inside). A NaN from
     * {@code 0·∞} counts as a miss on the x axis and as no constraint on y and z; the strict
     * widening of the boxes makes both safe.
     */
    public static double entry(float[] box, int node, double ox, double oy, double oz, double ix, double iy, double iz,
            int negative, double best) {
        int b = 6 * node;
        int nx = b + 3 * (negative & 1), ny = b + 1 + 3 * (negative >> 1 & 1), nz = b + 2 + 3 * (negative >> 2 & 1);
        int fx = 2 * b + 3 - nx, fy = 2 * b + 5 - ny, fz = 2 * b + 7 - nz;
        double t0 = (box[nx] - ox) * ix, t1 = (box[fx] - ox) * ix;
        double ty0 = (box[ny] - oy) * iy, ty1 = (box[fy] - oy) * iy;
        double tz0 = (box[nz] - oz) * iz, tz1 = (box[fz] - oz) * iz;
        if (ty0 > t0) {
            t0 = ty0;
        }
        if (tz0 > t0) {
            t0 = tz0;
        }
        if (ty1 < t1) {
            t1 = ty1;
        }
        if (tz1 < t1) {
            t1 = tz1;
        }
        return t0 <= t1 * EXIT_SCALE && t0 <= best * CULL_SCALE && t1 >= 0 ? t0 : Double.POSITIVE_INFINITY;
    }

    /** Bit {@code a} set when direction component {@code a} is negative, from the inverse direction. */
    public static int negativeMask(double ix, double iy, double iz) {
        return (ix < 0 ? 1 : 0) | (iy < 0 ? 2 : 0) | (iz < 0 ? 4 : 0);
    }

    /** The number of nodes. */
    public int nodeCount() {
        return links.length / 2;
    }
}
