package rayo.geometry.accel;

import jdk.incubator.vector.DoubleVector;
import jdk.incubator.vector.FloatVector;
import jdk.incubator.vector.VectorMask;
import jdk.incubator.vector.VectorOperators;
import jdk.incubator.vector.VectorSpecies;

/**
 * The box tests of a {@link WideBvh} node as one Vector API operation
 * ({@code jdk.incubator.vector}), in the whole walk of the tree: four doubles (256 bits) for a
 * 4-wide node ({@link #walk4}), eight floats (256 bits) for an 8-wide one ({@link #walk8Float},
 * the default: on AVX2 since stop 23, on AVX-512 since stop 29; conservative through boxes
 * widened once when the tree is built, so no box a ray meets is missed, and the answers are the
 * same bit for bit), or, asked for, eight doubles (512 bits, AVX-512) for an 8-wide one
 * ({@link #walk8}). With {@link PacketWalk}, the only class of rayo that
 * names the incubator module: it is loaded only when {@link VectorSupport#ENABLED} says the
 * module is there, so without {@code --add-modules jdk.incubator.vector} nothing of it runs
 * and the scalar binary walk is used instead.
 *
 * <p>For all the children {@code c} at once, with the ray {@code o + t·d}, {@code i = 1/d} and
 * the near and far faces picked by the direction's signs ({@link WideBvh#nearX} and the rest):
 * <pre>
 * t₀[c] = max over axes of (near_a[c] − o_a)·i_a,   t₁[c] = min over axes of (far_a[c] − o_a)·i_a
 * child c is entered when t₀[c] ≤ t₁[c]·(1 + 2γ₃), t₀[c] ≤ cull and t₁[c] ≥ 0
 * </pre>
 * the same test as {@link BinaryBvh#entry} on the same float boxes (widened to doubles, so
 * exactly the same arithmetic, and the same plain comparisons for the maximum and minimum;
 * {@link #walk8Float} makes it in floats, with its own bounds).
 * A NaN from {@code 0·∞} (a ray in a face plane of a box) is resolved as there: a miss on x,
 * no constraint on y and z; the boxes are strictly wider than what they hold, so no hit is
 * lost.
 */
public final class VectorWalk {

    private static final VectorSpecies<Float> F4 = FloatVector.SPECIES_128;
    private static final VectorSpecies<Double> D4 = DoubleVector.SPECIES_256;
    private static final VectorSpecies<Float> F8 = FloatVector.SPECIES_256;
    private static final VectorSpecies<Double> D8 = DoubleVector.SPECIES_512;
    private static final DoubleVector INFINITY4 = DoubleVector.broadcast(D4, Double.POSITIVE_INFINITY);
    private static final DoubleVector INFINITY8 = DoubleVector.broadcast(D8, Double.POSITIVE_INFINITY);
    private static final FloatVector FLOAT_INFINITY8 = FloatVector.broadcast(F8, Float.POSITIVE_INFINITY);
    /** The bits of {@code +∞}, which {@link #walk8Float}'s scan of the lanes compares with. */
    private static final int INFINITY_BITS = Float.floatToRawIntBits(Float.POSITIVE_INFINITY);

    private VectorWalk() {
    }

    // walk4 and walk8 test boxes the same way on two species (the Vector API compiles to vector
    // instructions only where the species is a constant, so each width has its own method); they
    // differ in how they pick the nearest child entered (see each).

    /**
     * Whether this machine runs four-double vectors natively (the preferred species holds at
     * least 256 bits): otherwise the Vector API would emulate them, slower than the scalar walk.
     */
    static boolean nativeWidth() {
        return DoubleVector.SPECIES_PREFERRED.vectorBitSize() >= D4.vectorBitSize();
    }

    /**
     * The whole walk of a 4-wide tree for {@link TriangleBvh#walk}: each visit tests the node's
     * four boxes in one vector operation and goes on at once into the nearest child entered,
     * pushing only the others; the walk pops only when a visit enters nothing or a leaf has
     * been tested. The ray is {@code o + t·d} with {@code i = 1/d}, and
     * {@code kx, ky, kz, okx, oky, okz, sx, sy, sz} its watertight frame ({@link Watertight}).
     *
     * <p>The entries are taken out of the vector lane by lane and sorted in registers (a network
     * of five compare-exchanges, farthest first), so the next node is known without a round trip
     * through the stack's memory: a walk that pushes every child entered and pops the nearest back
     * has a store and a load on every visit's critical path. On an AVX2 machine
     * (docs/benchmarks.md, stop 14) this walk was 1.13–1.15× as fast on camera rays, 1.2–1.29×
     * on incoherent ones and 1.15–1.31× on shadow segments in one JVM. The any-hit walk goes
     * into the last slot entered (the smallest box, {@link WideBvh}) and pushes the others in
     * slot order, as before.
     */
    static double walk4(TriangleBvh mesh, WideBvh bvh, double[] copy, boolean packed, double[][] pos,
            int[][] tris, double ox, double oy, double oz, double ix, double iy, double iz, int kx, int ky, int kz, double okx,
            double oky, double okz, double sx, double sy, double sz, double maxDistance, boolean anyHit, int[] cost,
            TraversalStack stacks) {
        int nx = bvh.nearX(ix), ny = bvh.nearY(iy), nz = bvh.nearZ(iz);
        int fx = bvh.far(nx), fy = bvh.far(ny), fz = bvh.far(nz);
        int sh = mesh.shift(), m = mesh.mask();
        float[] nodes = bvh.nodes;
        int[] stack = stacks.triangles;
        double[] entries = stacks.triangleEntries;
        double[] found = anyHit ? null : stacks.foundBary;
        DoubleVector vox = DoubleVector.broadcast(D4, ox), voy = DoubleVector.broadcast(D4, oy);
        DoubleVector voz = DoubleVector.broadcast(D4, oz);
        DoubleVector vix = DoubleVector.broadcast(D4, ix), viy = DoubleVector.broadcast(D4, iy);
        DoubleVector viz = DoubleVector.broadcast(D4, iz);
        double best = maxDistance, b1 = 0, b2 = 0;
        double cull = best * BinaryBvh.CULL_SCALE;
        int bestEntry = -1, tested = 0, top = 0, child = 0;
        walk:
        while (true) {
            if (child >= 0) {
                int node = child, base = WideBvh.NODE_ALIGN * node, first = base + 24; // (WideBvh.base: the children follow the boxes)
                DoubleVector t0 = larger(larger(load4(nodes, base + nx).sub(vox).mul(vix),
                        load4(nodes, base + ny).sub(voy).mul(viy)), load4(nodes, base + nz).sub(voz).mul(viz));
                DoubleVector t1 = smaller(smaller(load4(nodes, base + fx).sub(vox).mul(vix),
                        load4(nodes, base + fy).sub(voy).mul(viy)), load4(nodes, base + fz).sub(voz).mul(viz));
                VectorMask<Double> entered = t0.compare(VectorOperators.LE, t1.mul(WideBvh.EXIT_SCALE))
                        .and(t0.compare(VectorOperators.LE, cull))
                        .and(t1.compare(VectorOperators.GE, 0));
                if (cost != null) {
                    tested += WideBvh.childrenAt(nodes, first, 4);
                }
                if (entered.anyTrue()) {
                    DoubleVector entry = INFINITY4.blend(t0, entered);
                    double e0 = entry.lane(0), e1 = entry.lane(1), e2 = entry.lane(2), e3 = entry.lane(3);
                    int k0 = child(nodes, first), k1 = child(nodes, first + 1);
                    int k2 = child(nodes, first + 2), k3 = child(nodes, first + 3);
                    if (!anyHit) {
                        // Farthest first (a network of five compare-exchanges): the nearest ends in lane 3.
                        double t;
                        int k;
                        if (e0 < e1) { t = e0; e0 = e1; e1 = t; k = k0; k0 = k1; k1 = k; }
                        if (e2 < e3) { t = e2; e2 = e3; e3 = t; k = k2; k2 = k3; k3 = k; }
                        if (e0 < e2) { t = e0; e0 = e2; e2 = t; k = k0; k0 = k2; k2 = k; }
                        if (e1 < e3) { t = e1; e1 = e3; e3 = t; k = k1; k1 = k3; k3 = k; }
                        if (e1 < e2) { t = e1; e1 = e2; e2 = t; k = k1; k1 = k2; k2 = k; }
                    } else {
                        // Slot order (the smallest box last), the entered ones moved to the end.
                        if (e3 == Double.POSITIVE_INFINITY) { e3 = e2; k3 = k2; e2 = Double.POSITIVE_INFINITY; }
                        if (e3 == Double.POSITIVE_INFINITY) { e3 = e1; k3 = k1; e1 = Double.POSITIVE_INFINITY; }
                        if (e3 == Double.POSITIVE_INFINITY) { e3 = e0; k3 = k0; e0 = Double.POSITIVE_INFINITY; }
                    }
                    top = push(k0, e0, stack, entries, top);
                    top = push(k1, e1, stack, entries, top);
                    top = push(k2, e2, stack, entries, top);
                    child = k3; // lane 3 is entered: the nearest (or, any hit, the last entered slot)
                    continue;
                }
            } else {
                // The same leaf loop as walk8's (and, without the packed indices, the binary walk's): each walk keeps
                // its own copy inline, for the JIT (the loop as a method of its own: within the spread, stop 16).
                for (int at = WideBvh.leafFirst(child), end = at + WideBvh.ENTRY_FLOATS * WideBvh.leafCount(child);
                        at < end; at += WideBvh.ENTRY_FLOATS) {
                    int e = child(nodes, at), a, b, c; // (WideBvh.withEntriesInline: the id, then the payload)
                    double[] p;
                    if (copy != null) {
                        p = copy;
                        a = 9 * child(nodes, at + 1);
                        b = a + 3;
                        c = a + 6;
                    } else if (packed) {
                        p = pos[e >>> sh];
                        long v = WideBvh.payloadAt(nodes, at);
                        a = 3 * (int) (v & TriangleBvh.VERTEX_MASK);
                        b = 3 * (int) (v >>> TriangleBvh.VERTEX_BITS & TriangleBvh.VERTEX_MASK);
                        c = 3 * (int) (v >>> 2 * TriangleBvh.VERTEX_BITS);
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
                    if (t != Double.POSITIVE_INFINITY && TriangleBvh.wins(t, e, best, bestEntry)) {
                        best = t;
                        bestEntry = e;
                        if (anyHit) {
                            break walk;
                        }
                        cull = best * BinaryBvh.CULL_SCALE;
                        b1 = found[0];
                        b2 = found[1];
                    }
                }
            }
            // Pop the nearest pending child the ray still reaches before the best hit.
            while (true) {
                if (top == 0) {
                    break walk;
                }
                top--;
                if (entries[top] <= cull) {
                    child = stack[top];
                    break;
                }
            }
        }
        return mesh.finish(best, bestEntry, b1, b2, anyHit, tested, cost, stacks);
    }

    /**
     * The whole walk of an 8-wide tree for {@link TriangleBvh#walk}, as {@link #walk4} walks a
     * 4-wide one: each visit tests the node's eight boxes in one vector operation (eight doubles,
     * 512 bits: AVX-512) and goes on at once into the nearest child entered, pushing only the
     * others (sorted nearest on top); it pops only when a visit enters nothing or a leaf has been
     * tested. The any-hit walk goes into the last slot entered (the smallest box,
     * {@link WideBvh}) and pushes the others in slot order. The entries leave the vector in one
     * store; eight lanes are too many to sort in registers as {@link #walk4} does, so the nearest
     * is found in one scan of them and only the others go through the stack. On an AVX-512
     * machine (docs/benchmarks.md, stop 18) this was 1.03–1.08× as fast on camera rays and
     * 1.02–1.16× on incoherent ones as the walk it replaced, which pushed every child entered
     * and popped the nearest back (a store and a load on every visit's critical path), in one
     * JVM on a noisy host (a second copy of the old walk moved by up to 17 % in the same runs);
     * the same on shadow segments.
     */
    static double walk8(TriangleBvh mesh, WideBvh bvh, double[] copy, boolean packed, double[][] pos,
            int[][] tris, double ox, double oy, double oz, double ix, double iy, double iz, int kx, int ky, int kz, double okx,
            double oky, double okz, double sx, double sy, double sz, double maxDistance, boolean anyHit, int[] cost,
            TraversalStack stacks) {
        int nx = bvh.nearX(ix), ny = bvh.nearY(iy), nz = bvh.nearZ(iz);
        int fx = bvh.far(nx), fy = bvh.far(ny), fz = bvh.far(nz);
        int sh = mesh.shift(), m = mesh.mask();
        float[] nodes = bvh.nodes;
        int[] stack = stacks.triangles;
        double[] entries = stacks.triangleEntries;
        double[] lanes = stacks.lanes;
        double[] found = anyHit ? null : stacks.foundBary;
        DoubleVector vox = DoubleVector.broadcast(D8, ox), voy = DoubleVector.broadcast(D8, oy);
        DoubleVector voz = DoubleVector.broadcast(D8, oz);
        DoubleVector vix = DoubleVector.broadcast(D8, ix), viy = DoubleVector.broadcast(D8, iy);
        DoubleVector viz = DoubleVector.broadcast(D8, iz);
        double best = maxDistance, b1 = 0, b2 = 0;
        double cull = best * BinaryBvh.CULL_SCALE;
        int bestEntry = -1, tested = 0, top = 0, child = 0;
        walk:
        while (true) {
            if (child >= 0) {
                int node = child, base = WideBvh.NODE_ALIGN * node, first = base + 48; // (WideBvh.base: the children follow the boxes)
                DoubleVector t0 = larger(larger(load8(nodes, base + nx).sub(vox).mul(vix),
                        load8(nodes, base + ny).sub(voy).mul(viy)), load8(nodes, base + nz).sub(voz).mul(viz));
                DoubleVector t1 = smaller(smaller(load8(nodes, base + fx).sub(vox).mul(vix),
                        load8(nodes, base + fy).sub(voy).mul(viy)), load8(nodes, base + fz).sub(voz).mul(viz));
                VectorMask<Double> entered = t0.compare(VectorOperators.LE, t1.mul(WideBvh.EXIT_SCALE))
                        .and(t0.compare(VectorOperators.LE, cull))
                        .and(t1.compare(VectorOperators.GE, 0));
                if (cost != null) {
                    tested += WideBvh.childrenAt(nodes, first, 8);
                }
                if (entered.anyTrue()) {
                    INFINITY8.blend(t0, entered).intoArray(lanes, 0);
                    int pushed = top;
                    double near = Double.POSITIVE_INFINITY;
                    int next = 0;
                    for (int c = 0; c < 8; c++) {
                        double e = lanes[c];
                        if (e == Double.POSITIVE_INFINITY) {
                            continue; // not entered
                        }
                        if (near != Double.POSITIVE_INFINITY) {
                            if (anyHit || e < near) { // this one goes next: the one kept so far waits
                                stack[top] = next;
                                entries[top++] = near;
                            } else {
                                stack[top] = child(nodes, first + c);
                                entries[top++] = e;
                                continue;
                            }
                        }
                        near = e;
                        next = child(nodes, first + c);
                    }
                    if (near != Double.POSITIVE_INFINITY) { // else entered only at +∞: nothing there
                        if (!anyHit && top - pushed > 1) {
                            WideBvh.sortPushed(stack, entries, top, top - pushed);
                        }
                        child = next;
                        continue;
                    }
                }
            } else {
                // The same leaf loop as walk4's: each walk keeps its own copy inline, for the JIT.
                for (int at = WideBvh.leafFirst(child), end = at + WideBvh.ENTRY_FLOATS * WideBvh.leafCount(child);
                        at < end; at += WideBvh.ENTRY_FLOATS) {
                    int e = child(nodes, at), a, b, c; // (WideBvh.withEntriesInline: the id, then the payload)
                    double[] p;
                    if (copy != null) {
                        p = copy;
                        a = 9 * child(nodes, at + 1);
                        b = a + 3;
                        c = a + 6;
                    } else if (packed) {
                        p = pos[e >>> sh];
                        long v = WideBvh.payloadAt(nodes, at);
                        a = 3 * (int) (v & TriangleBvh.VERTEX_MASK);
                        b = 3 * (int) (v >>> TriangleBvh.VERTEX_BITS & TriangleBvh.VERTEX_MASK);
                        c = 3 * (int) (v >>> 2 * TriangleBvh.VERTEX_BITS);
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
                    if (t != Double.POSITIVE_INFINITY && TriangleBvh.wins(t, e, best, bestEntry)) {
                        best = t;
                        bestEntry = e;
                        if (anyHit) {
                            break walk;
                        }
                        cull = best * BinaryBvh.CULL_SCALE;
                        b1 = found[0];
                        b2 = found[1];
                    }
                }
            }
            // Pop the nearest pending child the ray still reaches before the best hit.
            while (true) {
                if (top == 0) {
                    break walk;
                }
                top--;
                if (entries[top] <= cull) {
                    child = stack[top];
                    break;
                }
            }
        }
        return mesh.finish(best, bestEntry, b1, b2, anyHit, tested, cost, stacks);
    }

    /**
     * {@link #walk8} with each visit's eight boxes tested as eight floats, one 256-bit operation
     * (AVX2 or AVX-512), where {@link #walk8} needs 512-bit vectors of doubles (AVX-512); chosen by
     * {@link VectorSupport#FLOAT_BOXES} (the default on every machine: on an AMD Zen 5 with
     * AVX-512 it ran 1.15–1.40× {@link #walk8} in one JVM, stop 29), for the trees {@link WideBvh#widenedForFloatBoxes}
     * makes and the rays {@link FloatBoxes#setUp} takes, which sets up once per ray the float
     * origin {@code ô}, inverse direction {@code î} and least exit {@code t_low}
     * ({@link TraversalStack#floatRay}). For all eight children at once
     * <pre>
     * t₀ = max over axes of (near'_a − ô_a)·î_a,   t₁ = min over axes of (far'_a − ô_a)·î_a    (float arithmetic)
     * child entered when t₀ ≤ t₁, t₀ ≤ cull and t₁ ≥ t_low
     * </pre>
     * on the tree's boxes, each widened on every side by
     * {@code W = 2⁻²¹·(X + L) + 2⁻¹⁰⁰} when it was built ({@link FloatBoxes#widening}; the
     * coordinates were within {@code ±X}, the float origins are within {@code ±L = 4X}).
     * For a ray taken {@link FloatBoxes#AS_IS}, {@code ô = float(o)}, {@code t_low = 0} and
     * {@code cull = ↑(best·CULL_SCALE)}. One whose origin is farther is {@link FloatBoxes#MOVED}:
     * the same test from the point {@code P = o + t_s·d} on the ray ({@code ô = float(fma(t_s, d, o))}),
     * whose distances are {@code t − t_s}, so {@code t_low = ↓(−t_s)} and
     * {@code cull ≥ best·CULL_SCALE − t_s} ({@link FloatBoxes#cull(double, double)}).
     * <b>Why nothing is lost.</b> Divided by {@code i_a}, a float distance is
     * {@code (x' − P_a + (P_a − ô_a))(1 + δ)} with {@code |P_a − ô_a| ≤ (2⁻²⁴ + 2⁻⁵³)L} (the
     * {@code fma}'s rounding, then the float's) and {@code |δ| ≤ 3·2⁻²⁴(1 + 2⁻²²)} (the
     * difference, the product, and {@code 1/d} rounded to double then to float), so it is within
     * {@code (2⁻²⁴ + 2⁻⁵³)L + 3·2⁻²⁴(1 + 2⁻²²)(X + W + 1.01L) < W} of the exact {@code x' − P_a}
     * (a subnormal product loses at most {@code 2⁻¹⁵⁰}, less than {@code 2⁻¹⁰⁰|i_a|}, as
     * {@code |î_a| ≥ 2⁻⁴⁰}). The widened near plane {@code x'} lies {@code W} before the box's
     * own, so its float distance is at most the exact distance of the box's own near plane, and
     * each far one at least the exact far one. So a box the ray meets in {@code [0, best]}
     * (exact {@code t₀* ≤ t₁*}, {@code t₁* ≥ 0}, {@code t₀* ≤ best·CULL_SCALE}) gives
     * {@code t₀ ≤ t₀* − t_s ≤ t₁* − t_s ≤ t₁}, {@code t₁ ≥ −t_s ≥ t_low} and {@code t₀ ≤ cull}: it
     * is entered. Nothing is added to a visit for it.
     * <b>Parallel axes.</b> With {@code d_a = 0}, {@code î_a = ±∞}: a point inside the slab
     * rounds into it and lies strictly inside the widened one, giving {@code ∓∞} and {@code ±∞}
     * (no constraint); a point outside it misses the box exactly, and whatever the float test
     * gives then ({@code ±∞}, or NaN, which no comparison passes) is conservative. A component
     * {@code 0 < |d_a| ≤ 2⁻⁴⁰·max|d|} is taken as zero too ({@link FloatBoxes#inverse}): where
     * the ray meets a box, within {@code ±X}, it is at most {@code X + L} from {@code P} along
     * the largest component's axis, so at most {@code 2⁻⁴⁰(X + L)} from {@code P_a} along this
     * one, and {@code ô_a} is within {@code (2⁻²⁴ + 2⁻⁵³)L + 2⁻⁴⁰(X + L) < W} of the box's slab:
     * strictly inside the widened one, no constraint, as for {@code d_a = 0}.
     * The entries pushed are the float {@code t₀}, at most the exact entries less {@code t_s};
     * the pops compare them with the same cull. An entered child's {@code t₀} is never
     * {@code +∞} (some axis is not parallel, and its distances are finite: at most
     * {@code 2⁶¹·2⁴⁴} in magnitude), so the lanes not entered are marked by {@code +∞}.
     */
    static double walk8Float(TriangleBvh mesh, WideBvh bvh, double[] copy, boolean packed, double[][] pos,
            int[][] tris, double ix, double iy, double iz, int kx, int ky, int kz, double okx,
            double oky, double okz, double sx, double sy, double sz, double maxDistance, boolean anyHit, int[] cost,
            TraversalStack stacks) {
        int nx = bvh.nearX(ix), ny = bvh.nearY(iy), nz = bvh.nearZ(iz);
        int fx = bvh.far(nx), fy = bvh.far(ny), fz = bvh.far(nz);
        int sh = mesh.shift(), m = mesh.mask();
        float[] nodes = bvh.nodes;
        int[] stack = stacks.triangles;
        double[] entries = stacks.triangleEntries;
        float[] lanes = stacks.floatLanes;
        double[] found = anyHit ? null : stacks.foundBary;
        float[] ray = stacks.floatRay;
        FloatVector vox = FloatVector.broadcast(F8, ray[0]), voy = FloatVector.broadcast(F8, ray[1]);
        FloatVector voz = FloatVector.broadcast(F8, ray[2]);
        FloatVector vix = FloatVector.broadcast(F8, ray[3]), viy = FloatVector.broadcast(F8, ray[4]);
        FloatVector viz = FloatVector.broadcast(F8, ray[5]);
        float low = ray[6];
        double shift = stacks.floatShift;
        double best = maxDistance, b1 = 0, b2 = 0;
        float cull = FloatBoxes.cull(best, shift);
        int bestEntry = -1, tested = 0, top = 0, child = 0;
        walk:
        while (true) {
            if (child >= 0) {
                int node = child, base = WideBvh.NODE_ALIGN * node, first = base + 48; // (WideBvh.base: the children follow the boxes)
                FloatVector t0 = larger(larger(FloatVector.fromArray(F8, nodes, base + nx).sub(vox).mul(vix),
                        FloatVector.fromArray(F8, nodes, base + ny).sub(voy).mul(viy)),
                        FloatVector.fromArray(F8, nodes, base + nz).sub(voz).mul(viz));
                FloatVector t1 = smaller(smaller(FloatVector.fromArray(F8, nodes, base + fx).sub(vox).mul(vix),
                        FloatVector.fromArray(F8, nodes, base + fy).sub(voy).mul(viy)),
                        FloatVector.fromArray(F8, nodes, base + fz).sub(voz).mul(viz));
                VectorMask<Float> entered = t0.compare(VectorOperators.LE, t1)
                        .and(t0.compare(VectorOperators.LE, cull))
                        .and(t1.compare(VectorOperators.GE, low));
                if (cost != null) {
                    tested += WideBvh.childrenAt(nodes, first, 8);
                }
                if (entered.anyTrue()) {
                    // The entered lanes as bits: their entries, the others +∞, stored and scanned.
                    // Compared as bits: a float comparison made into a value compiles, on JDK 17, to
                    // a fix-up of the flags for NaN with pushf and popf; VectorMask.toLong instead
                    // ran at 0.46× on JDK 17 and at 0.92–0.99× on JDK 25 (stop 23).
                    FLOAT_INFINITY8.blend(t0, entered).intoArray(lanes, 0);
                    int bits = 0;
                    for (int c = 0; c < 8; c++) {
                        bits |= (Float.floatToRawIntBits(lanes[c]) != INFINITY_BITS ? 1 : 0) << c;
                    }
                    int pushed = top;
                    int c = Integer.numberOfTrailingZeros(bits);
                    bits &= bits - 1;
                    double near = lanes[c];
                    int next = child(nodes, first + c);
                    while (bits != 0) {
                        c = Integer.numberOfTrailingZeros(bits);
                        bits &= bits - 1;
                        double e = lanes[c];
                        if (anyHit || e < near) {
                            stack[top] = next;
                            entries[top++] = near;
                            near = e;
                            next = child(nodes, first + c);
                        } else {
                            stack[top] = child(nodes, first + c);
                            entries[top++] = e;
                        }
                    }
                    if (!anyHit && top - pushed > 1) {
                        WideBvh.sortPushed(stack, entries, top, top - pushed);
                    }
                    child = next;
                    continue;
                }
            } else {
                // The same leaf loop as walk4's: each walk keeps its own copy inline, for the JIT.
                for (int at = WideBvh.leafFirst(child), end = at + WideBvh.ENTRY_FLOATS * WideBvh.leafCount(child);
                        at < end; at += WideBvh.ENTRY_FLOATS) {
                    int e = child(nodes, at), a, b, c; // (WideBvh.withEntriesInline: the id, then the payload)
                    double[] p;
                    if (copy != null) {
                        p = copy;
                        a = 9 * child(nodes, at + 1);
                        b = a + 3;
                        c = a + 6;
                    } else if (packed) {
                        p = pos[e >>> sh];
                        long v = WideBvh.payloadAt(nodes, at);
                        a = 3 * (int) (v & TriangleBvh.VERTEX_MASK);
                        b = 3 * (int) (v >>> TriangleBvh.VERTEX_BITS & TriangleBvh.VERTEX_MASK);
                        c = 3 * (int) (v >>> 2 * TriangleBvh.VERTEX_BITS);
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
                    if (t != Double.POSITIVE_INFINITY && TriangleBvh.wins(t, e, best, bestEntry)) {
                        best = t;
                        bestEntry = e;
                        if (anyHit) {
                            break walk;
                        }
                        cull = FloatBoxes.cull(best, shift);
                        b1 = found[0];
                        b2 = found[1];
                    }
                }
            }
            // Pop the nearest pending child the ray still reaches before the best hit.
            while (true) {
                if (top == 0) {
                    break walk;
                }
                top--;
                if (entries[top] <= cull) {
                    child = stack[top];
                    break;
                }
            }
        }
        return mesh.finish(best, bestEntry, b1, b2, anyHit, tested, cost, stacks);
    }

    /** The child stored at {@code at} in a tree's {@link WideBvh#nodes}: the int of the float's bits. */
    private static int child(float[] nodes, int at) {
        return Float.floatToRawIntBits(nodes[at]);
    }

    /** Pushes {@code child} with its entry distance if it was entered ({@code entry} finite); returns the new top. */
    private static int push(int child, double entry, int[] stack, double[] entries, int top) {
        if (entry != Double.POSITIVE_INFINITY) {
            stack[top] = child;
            entries[top++] = entry;
        }
        return top;
    }

    /**
     * {@code b} where {@code a < b}, else {@code a}: {@link BinaryBvh#entry}'s plain comparison
     * lane by lane. Not {@code max}, which must order NaN and −0 as {@code Math.max} does and
     * costs several instructions per vector on x86 (the walk is 1.03–1.08× faster without it).
     */
    private static DoubleVector larger(DoubleVector a, DoubleVector b) {
        return a.blend(b, a.compare(VectorOperators.LT, b));
    }

    /** {@code b} where {@code a > b}, else {@code a}: the comparison {@link BinaryBvh#entry} makes. */
    private static DoubleVector smaller(DoubleVector a, DoubleVector b) {
        return a.blend(b, a.compare(VectorOperators.GT, b));
    }

    /** {@code b} where {@code a < b}, else {@code a}: {@link #larger(DoubleVector, DoubleVector)} on floats. */
    private static FloatVector larger(FloatVector a, FloatVector b) {
        return a.blend(b, a.compare(VectorOperators.LT, b));
    }

    /** {@code b} where {@code a > b}, else {@code a}: {@link #smaller(DoubleVector, DoubleVector)} on floats. */
    private static FloatVector smaller(FloatVector a, FloatVector b) {
        return a.blend(b, a.compare(VectorOperators.GT, b));
    }

    /** Four floats of a node's boxes, widened to doubles (exactly). */
    private static DoubleVector load4(float[] box, int offset) {
        return (DoubleVector) FloatVector.fromArray(F4, box, offset).convertShape(VectorOperators.F2D, D4, 0);
    }

    /** Eight floats of a node's boxes, widened to doubles (exactly). */
    private static DoubleVector load8(float[] box, int offset) {
        return (DoubleVector) FloatVector.fromArray(F8, box, offset).convertShape(VectorOperators.F2D, D8, 0);
    }
}
