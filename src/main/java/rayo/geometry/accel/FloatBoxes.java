package rayo.geometry.accel;

/**
 * The float box test of {@link VectorWalk#walk8Float}: which trees it takes and how much their
 * boxes are widened, which rays it takes and how it sets them up, and its cull (the proof is in
 * that method's comment). The slack lives in the boxes, widened once when the 8-wide tree is
 * built, so a visit costs what an unsafe float test costs. Plain arithmetic, apart from the
 * walk so that the tests can reach it without the Vector API module.
 *
 * <p>The rays it takes: every ray whose direction's components are each zero, within
 * {@code 2⁻⁴⁰} of its largest one (taken as zero: {@link #inverse}), or with {@code |1/d_a|} in
 * {@code [2⁻⁴⁰, 2⁴⁴]}: every ray whose direction's largest component is 1/16 to 2⁴⁰ in
 * magnitude, so every ray of a unit direction. An origin
 * within {@code ±4X} of the origin of coordinates is tested as it is ({@link #AS_IS}); one
 * farther is first tested, in doubles, against the root's box: a miss ends the query
 * ({@link #MISS}), otherwise the float test starts from the point where the ray enters the
 * root's box ({@link #MOVED}). Other rays take the double walk ({@link #DOUBLES}).
 */
final class FloatBoxes {

    /** The largest box coordinate {@code X} of a tree the float test takes: {@code 2⁵⁸}. */
    static final double COORDINATE_LIMIT = 0x1p58;
    /**
     * The largest {@code X} a tree the float test takes has, in sides of its root's box: the
     * widening grows with {@code X}, so a mesh far from the origin of its coordinates (against
     * its size) keeps the 4-wide tree and its double test instead.
     */
    static final double CENTRING_LIMIT = 8;
    /** The origins the float test takes lie within {@code ±L}, {@code L = 4X}: a camera outside a scene is taken too. */
    static final double ORIGIN_SCALE = 4;
    /** The least {@code |1/d_a|} the float test takes: {@code 2⁻⁴⁰}. */
    static final double INVERSE_LOW = 0x1p-40;
    /** The largest finite {@code |1/d_a|} the float test takes: {@code 2⁴⁴}. */
    static final double INVERSE_HIGH = 0x1p44;
    /** A direction component at most {@code 2⁻⁴⁰} times the largest one is taken as zero by the float test. */
    static final double PARALLEL = 0x1p-40;

    /** {@link #setUp}'s answer: the float test takes the ray from its own origin. */
    static final int AS_IS = 0;
    /** {@link #setUp}'s answer: the float test takes the ray from where it enters the root's box. */
    static final int MOVED = 1;
    /** {@link #setUp}'s answer: the ray meets no box of the tree within its maximum distance. */
    static final int MISS = 2;
    /** {@link #setUp}'s answer: the float test cannot take the ray, the double walk does. */
    static final int DOUBLES = 3;

    private FloatBoxes() {
    }

    /**
     * {@code W = 2⁻²¹·(X + L) + 2⁻¹⁰⁰}, what each box of an 8-wide tree whose coordinates are
     * within {@code ±X} is widened by on every side, in world units: twice what the rounding of
     * the origin, of the difference and of the product, and of {@code 1/d}, can move a float slab
     * distance, over the distance's own {@code |i_a|} (the {@code 2⁻¹⁰⁰} covers subnormals).
     */
    static double widening(double extent) {
        return 0x1p-21 * (extent + ORIGIN_SCALE * extent) + 0x1p-100;
    }

    /**
     * Whether a tree whose box coordinates lie within {@code ±X}, with a root box of largest side
     * {@code size}, is tested in floats: {@code X ≤ 2⁵⁸} and {@code X ≤ 8·size} (NaN never).
     */
    static boolean treeTaken(double extent, double size) {
        return extent <= COORDINATE_LIMIT && extent <= CENTRING_LIMIT * size;
    }

    /**
     * {@code î_a}, component {@code a} of the float test's inverse direction, for the direction
     * component {@code d} ({@code i = 1/d}) of a direction whose largest component is {@code dMax}
     * in magnitude: {@code ±∞} (the sign of {@code d}) when {@code |d| ≤ 2⁻⁴⁰·dMax}, as if the ray
     * were parallel to the slabs of that axis; {@code float(i)} when {@code |i|} is in
     * {@code [2⁻⁴⁰, 2⁴⁴]}; NaN otherwise (the float test cannot take the ray).
     */
    static float inverse(double d, double i, double dMax) {
        if (Math.abs(d) <= PARALLEL * dMax) {
            return Math.copySign(Float.POSITIVE_INFINITY, (float) d);
        }
        double a = Math.abs(i);
        return a >= INVERSE_LOW && a <= INVERSE_HIGH ? (float) i : Float.NaN;
    }

    /** Whether a point lies within {@code ±4X} on every axis, for a tree whose coordinates are within {@code ±X} (NaN never). */
    static boolean originTaken(double x, double y, double z, double extent) {
        double limit = ORIGIN_SCALE * extent;
        return Math.abs(x) <= limit && Math.abs(y) <= limit && Math.abs(z) <= limit;
    }

    /**
     * Sets up the ray {@code o + t·d}, {@code i = 1/d}, for the float test of the widened tree
     * {@code bvh} ({@link WideBvh#floatBoxes}): writes {@link TraversalStack#floatRay} and
     * {@link TraversalStack#floatShift}, and says which walk takes it: {@link #AS_IS},
     * {@link #MOVED}, {@link #MISS} or {@link #DOUBLES}.
     *
     * <p>A far origin ({@link #MOVED}): the root's box is tested in doubles
     * ({@link BinaryBvh#entry}, conservative); the ray's entry {@code t_e} gives
     * {@code t_s = max(0, t_e)} and the point {@code P = fma(t_s, d, o)}, within one double
     * rounding of the ray. Relative to it the float test's distances are {@code t − t_s}: it
     * takes {@code ô = float(P)}, the least exit {@code ↓(−t_s)} in place of 0 and the cull
     * {@link #cull(double, double)}. A ray that misses the root's box is a miss.
     */
    static int setUp(WideBvh bvh, double ox, double oy, double oz, double dx, double dy, double dz, double ix,
            double iy, double iz, double maxDistance, TraversalStack stacks) {
        double dMax = Math.max(Math.abs(dx), Math.max(Math.abs(dy), Math.abs(dz)));
        float fix = inverse(dx, ix, dMax), fiy = inverse(dy, iy, dMax), fiz = inverse(dz, iz, dMax);
        if (Float.isNaN(fix) || Float.isNaN(fiy) || Float.isNaN(fiz)) {
            return DOUBLES;
        }
        float[] ray = stacks.floatRay;
        ray[3] = fix;
        ray[4] = fiy;
        ray[5] = fiz;
        double extent = bvh.floatExtent;
        if (originTaken(ox, oy, oz, extent)) {
            ray[0] = (float) ox;
            ray[1] = (float) oy;
            ray[2] = (float) oz;
            ray[6] = 0;
            stacks.floatShift = 0;
            return AS_IS;
        }
        double entry = BinaryBvh.entry(bvh.rootBox, 0, ox, oy, oz, ix, iy, iz, BinaryBvh.negativeMask(ix, iy, iz),
                maxDistance);
        if (entry == Double.POSITIVE_INFINITY) {
            return MISS;
        }
        double shift = Math.max(0, entry);
        double px = Math.fma(shift, dx, ox), py = Math.fma(shift, dy, oy), pz = Math.fma(shift, dz, oz);
        if (!originTaken(px, py, pz, extent)) {
            return DOUBLES; // (an entry farther than the floats reach)
        }
        ray[0] = (float) px;
        ray[1] = (float) py;
        ray[2] = (float) pz;
        ray[6] = down(-shift);
        stacks.floatShift = shift;
        return MOVED;
    }

    /**
     * The cull of the float test for the best hit so far: the least float at or above
     * {@code best·CULL_SCALE} ({@code +∞} for an unbounded ray, or beyond the floats). The float
     * entries are at most the exact ones, so this is the double test's cull, rounded up.
     */
    static float cull(double best) {
        return up(best * BinaryBvh.CULL_SCALE);
    }

    /**
     * {@link #cull(double)} for distances measured from the point at {@code t_s = shift} on the
     * ray: a float at or above {@code best·CULL_SCALE − t_s} (the double difference stepped up
     * once, so its rounding cannot take it below), or {@link #cull(double)} itself when
     * {@code t_s = 0}.
     */
    static float cull(double best, double shift) {
        return shift == 0 ? cull(best) : up(Math.nextUp(best * BinaryBvh.CULL_SCALE - shift));
    }

    /** The least float {@code ≥ x}. */
    static float up(double x) {
        float f = (float) x;
        return f < x ? Math.nextUp(f) : f;
    }

    /** The greatest float {@code ≤ x}. */
    static float down(double x) {
        float f = (float) x;
        return f > x ? Math.nextDown(f) : f;
    }
}
