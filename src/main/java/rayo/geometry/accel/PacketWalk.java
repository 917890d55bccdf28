package rayo.geometry.accel;

import jdk.incubator.vector.DoubleVector;
import jdk.incubator.vector.FloatVector;
import jdk.incubator.vector.VectorMask;
import jdk.incubator.vector.VectorOperators;
import jdk.incubator.vector.VectorSpecies;

/**
 * Up to {@value RayPacket#SIZE} rays walked through an 8-wide tree with float boxes together,
 * as one bundle ({@link TriangleBvh#walkPacket}): Embree's packets ({@code rtcIntersect16}),
 * with the packet's boxes tested as an interval ("frustum") test, so that a node costs one
 * box test for the whole packet instead of one per ray. Each ray still tests its own leaves'
 * boxes and triangles, with the same float test and the same kernel as the single-ray walk
 * ({@link VectorWalk#walk8Float}), so its answer is the same bit for bit.
 *
 * <p><b>The packet's box test.</b> The rays share the signs of their directions' components,
 * so the same near and far faces. Per axis {@code a}, let {@code O⁻, O⁺} be the least and the
 * largest float origin {@code ô_a} of the packet's rays and {@code I⁻, I⁺} the least and largest
 * float inverse direction {@code î_a}. For all eight children at once (float arithmetic):
 * <pre>
 * near:  D = near'_a − (î_a &gt; 0 ? O⁺ : O⁻),   t₀_a = D·(D ≥ 0 ? I⁻ : I⁺)
 * far:   D = far'_a − (î_a &gt; 0 ? O⁻ : O⁺),    t₁_a = D·(D ≥ 0 ? I⁺ : I⁻)
 * t₀ = max over axes of t₀_a,   t₁ = min over axes of t₁_a
 * child entered when t₀ ≤ t₁, t₀ ≤ max over rays of cull and t₁ ≥ 0
 * </pre>
 * <b>Why no ray loses a box.</b> For each ray, {@code D} is at most its own near difference
 * {@code near'_a − ô_a} when {@code î_a > 0} (and at least it when {@code î_a < 0}), and the
 * factor picked makes {@code D·factor ≤ D·î_a}; rounding is monotonic, so the packet's
 * {@code t₀_a} is at most the ray's own float {@code t₀_a}, and likewise its {@code t₁_a} at
 * least the ray's. So a child that some ray's own test ({@link VectorWalk#walk8Float}, proven
 * conservative there) enters, the packet's enters; the entries pushed are at most every ray's
 * own, and a node is popped while any ray's cull reaches it. Every inverse component is
 * finite (the rays with a component taken as zero are not taken), so no product is
 * {@code 0·∞}, and none overflows ({@code |D| ≤ 2⁶¹}, {@code |î| ≤ 2⁴⁴}).
 *
 * <p><b>A leaf.</b> Each ray of the packet tests the leaf's box on its own, eight rays a vector
 * (the same float arithmetic as its single walk, against its own cull), and the rays that enter
 * test the leaf's triangles with the watertight kernel against their own best hit, which
 * keeps the least leaf entry of equal hits ({@link TriangleBvh#wins}). Every triangle a ray
 * could hit before its answer is in a leaf it enters, so the answer (the least
 * {@code (t, entry)}) does not depend on the order of the walk. Up to four rays of a quad of
 * slots, whose frames permute the axes alike, test each triangle together, in four lanes of
 * doubles with the kernel's own operations in its order (so the same values bit for bit: the
 * edge functions, {@code det}, {@code t} and the barycentrics); each ray then only decides
 * whether the hit wins over its best. The rest of the test ({@link #finish}) is skipped when
 * the edge functions rule the triangle out for all four rays.
 *
 * <p>Each vector test here is written out in one method, with the Vector API's own methods
 * only: C2 always inlines those, but not a helper of ours once the method being compiled has
 * used its budget of nodes, and a vector handed to a call that is not inlined is an object
 * (the walk ran at a third of its speed so). The node test returns its lanes through memory,
 * entries and all, as {@link VectorWalk#walk8Float} does; the leaf's box test, which needs only
 * which rays entered, sums the entered lanes' bits in the vector.
 */
final class PacketWalk {

    private static final VectorSpecies<Float> F8 = FloatVector.SPECIES_256;
    private static final VectorSpecies<Double> D4 = DoubleVector.SPECIES_256;
    private static final DoubleVector ONE4 = DoubleVector.broadcast(D4, 1);
    private static final DoubleVector INFINITY4 = DoubleVector.broadcast(D4, Double.POSITIVE_INFINITY);
    private static final DoubleVector NAN4 = DoubleVector.broadcast(D4, Double.NaN);
    private static final FloatVector INFINITY8 = FloatVector.broadcast(F8, Float.POSITIVE_INFINITY);
    private static final FloatVector ZERO8 = FloatVector.zero(F8);
    /** Lane {@code k}'s bit, {@code 2^k}, as a float: a mask's lanes summed are its bits. */
    private static final FloatVector LANE_BITS = FloatVector.fromArray(F8, new float[] {1, 2, 4, 8, 16, 32, 64, 128}, 0);
    /** The bits of {@code +∞}: lanes not entered, compared as bits (see {@link VectorWalk#walk8Float}). */
    private static final int INFINITY_BITS = Float.floatToRawIntBits(Float.POSITIVE_INFINITY);

    private PacketWalk() {
    }

    /**
     * Walks the {@code n} rays set up in {@code p} through {@code bvh}, leaving each ray's best
     * {@code t} and leaf entry in {@link RayPacket#best} and {@link RayPacket#bestEntry}, and its
     * barycentrics in {@link RayPacket#b1}, {@link RayPacket#b2}. The triangles are read as
     * {@link VectorWalk#walk8Float} reads them ({@code copy}, {@code packed}, or the parts'
     * arrays); {@code shift} splits a leaf entry into its part and triangle.
     */
    static void walk(WideBvh bvh, double[] copy, boolean packed, double[][] pos, int[][] tris, int shift,
            RayPacket p, int n, boolean anyHit) {
        int nx = bvh.nearX(p.ix[0]), ny = bvh.nearY(p.iy[0]), nz = bvh.nearZ(p.iz[0]);
        int fx = bvh.far(nx), fy = bvh.far(ny), fz = bvh.far(nz);
        float[] nodes = bvh.nodes;
        int[] stack = p.stack, boxes = p.boxes;
        float[] entries = p.entries, lanes = p.childLanes;
        p.active = n;
        p.unbounded = 0;
        for (int r = 0; r < n; r++) {
            if (anyHit && !(p.best[r] > 0)) {
                p.cull[r] = Float.NEGATIVE_INFINITY; // blocked before the tree: no hit at t > 0 can count
                p.active--;
            }
            p.unbounded += p.cull[r] == Float.POSITIVE_INFINITY ? 1 : 0;
        }
        if (p.active == 0) {
            return;
        }
        float cull = largestCull(p);
        int top = 0, child = 0, box = 0;
        walk:
        while (true) {
            if (child >= 0) {
                // As walk8Float: the nearest child entered goes next, the others are pushed, the nearest on top.
                int base = WideBvh.NODE_ALIGN * child, first = base + 48; // (WideBvh.base: the children follow the boxes)
                int bits = children(nodes, base, nx, ny, nz, fx, fy, fz, p, cull);
                if (bits != 0) {
                    int pushed = top;
                    int c = Integer.numberOfTrailingZeros(bits);
                    bits &= bits - 1;
                    float near = lanes[c];
                    int next = Float.floatToRawIntBits(nodes[first + c]), nextBox = base + c;
                    while (bits != 0) {
                        c = Integer.numberOfTrailingZeros(bits);
                        bits &= bits - 1;
                        float e = lanes[c];
                        if (e < near) {
                            stack[top] = next;
                            boxes[top] = nextBox;
                            entries[top++] = near;
                            near = e;
                            next = Float.floatToRawIntBits(nodes[first + c]);
                            nextBox = base + c;
                        } else {
                            stack[top] = Float.floatToRawIntBits(nodes[first + c]);
                            boxes[top] = base + c;
                            entries[top++] = e;
                        }
                    }
                    if (top - pushed > 1) {
                        sortPushed(stack, entries, boxes, top, top - pushed);
                    }
                    child = next;
                    box = nextBox;
                    continue;
                }
            } else {
                boolean fell = leafRays(nodes, child, box, nx, ny, nz, fx, fy, fz, copy, packed, pos, tris, shift, p,
                        cull, anyHit);
                if (anyHit && p.active == 0) {
                    break walk; // every ray has found a hit
                }
                if (fell) {
                    cull = largestCull(p);
                }
            }
            // Pop the nearest pending node that some ray still reaches before its best hit.
            while (true) {
                if (top == 0) {
                    break walk;
                }
                top--;
                if (entries[top] <= cull) {
                    child = stack[top];
                    box = boxes[top];
                    break;
                }
            }
        }
    }

    /** {@link #setUp4}'s answer for four rays it leaves to {@link RayPacket#setUp}, one by one. */
    static final int ONE_BY_ONE = 8;

    /**
     * {@link RayPacket#setUp} for the four rays {@code i .. i + 3} of the arrays given, into slots
     * {@code r .. r + 3} of {@code p}, in four lanes of doubles: the same values bit for bit (the
     * same operations). Returns the signs
     * the four share, or −1 when the packet walk cannot take one of them or their signs differ,
     * or {@link #ONE_BY_ONE} when a ray's frame axis is not {@code k} (the packet's), which the
     * scalar set-up handles. One by one, the set-up took 23–29 ns a ray, an eighth of a camera
     * tile's time; four at a time, 12 (docs/benchmarks.md, stop 34).
     */
    static int setUp4(RayPacket p, int r, double[] ox, double[] oy, double[] oz, double[] dx, double[] dy,
            double[] dz, double[] ix, double[] iy, double[] iz, int i, double extent, int k) {
        DoubleVector vdx = DoubleVector.fromArray(D4, dx, i), vdy = DoubleVector.fromArray(D4, dy, i);
        DoubleVector vdz = DoubleVector.fromArray(D4, dz, i);
        DoubleVector ax = vdx.abs(), ay = vdy.abs(), az = vdz.abs();
        // Watertight.axisZ, lane by lane: ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2).
        VectorMask<Double> xy = ax.compare(VectorOperators.GT, ay), x = xy.and(ax.compare(VectorOperators.GT, az));
        VectorMask<Double> y = xy.not().and(ay.compare(VectorOperators.GT, az));
        if (!(k == 0 ? x : k == 1 ? y : x.or(y).not()).allTrue()) {
            return ONE_BY_ONE;
        }
        // FloatBoxes.inverse and originTaken: refused where a component is within PARALLEL of the
        // largest, or its inverse outside [INVERSE_LOW, INVERSE_HIGH], or the origin beyond the floats' reach.
        DoubleVector parallel = ax.max(ay).max(az).mul(FloatBoxes.PARALLEL);
        DoubleVector vix = DoubleVector.fromArray(D4, ix, i), viy = DoubleVector.fromArray(D4, iy, i);
        DoubleVector viz = DoubleVector.fromArray(D4, iz, i);
        DoubleVector vox = DoubleVector.fromArray(D4, ox, i), voy = DoubleVector.fromArray(D4, oy, i);
        DoubleVector voz = DoubleVector.fromArray(D4, oz, i);
        DoubleVector a = vix.abs(), b = viy.abs(), c = viz.abs();
        double reach = FloatBoxes.ORIGIN_SCALE * extent;
        VectorMask<Double> taken = ax.compare(VectorOperators.GT, parallel).and(ay.compare(VectorOperators.GT, parallel))
                .and(az.compare(VectorOperators.GT, parallel))
                .and(a.compare(VectorOperators.GE, FloatBoxes.INVERSE_LOW)).and(a.compare(VectorOperators.LE, FloatBoxes.INVERSE_HIGH))
                .and(b.compare(VectorOperators.GE, FloatBoxes.INVERSE_LOW)).and(b.compare(VectorOperators.LE, FloatBoxes.INVERSE_HIGH))
                .and(c.compare(VectorOperators.GE, FloatBoxes.INVERSE_LOW)).and(c.compare(VectorOperators.LE, FloatBoxes.INVERSE_HIGH))
                .and(vox.abs().compare(VectorOperators.LE, reach)).and(voy.abs().compare(VectorOperators.LE, reach))
                .and(voz.abs().compare(VectorOperators.LE, reach));
        if (!taken.allTrue()) {
            return -1;
        }
        // The signs (of 1/d, as of d: no component is zero here), the same for the four or refused.
        VectorMask<Double> nx = vdx.compare(VectorOperators.LT, 0), ny = vdy.compare(VectorOperators.LT, 0);
        VectorMask<Double> nz = vdz.compare(VectorOperators.LT, 0);
        int signs = (nx.allTrue() ? 1 : 0) | (ny.allTrue() ? 2 : 0) | (nz.allTrue() ? 4 : 0);
        if (nx.anyTrue() != nx.allTrue() || ny.anyTrue() != ny.allTrue() || nz.anyTrue() != nz.allTrue()) {
            return -1;
        }
        // The floats one by one: a vector of four floats, a species the walk does not use otherwise,
        // made C2 in JDK 17 box the walk's own float vectors (their profiles saw two classes).
        for (int j = 0; j < 4; j++) {
            p.ox[r + j] = (float) ox[i + j];
            p.oy[r + j] = (float) oy[i + j];
            p.oz[r + j] = (float) oz[i + j];
            p.ix[r + j] = (float) ix[i + j];
            p.iy[r + j] = (float) iy[i + j];
            p.iz[r + j] = (float) iz[i + j];
        }
        // The slopes along k and the frame (k_z = k), sharing the one division 1/|d_k|, as RayPacket.setUp.
        DoubleVector dk = k == 0 ? vdx : k == 1 ? vdy : vdz, dkx = k == 0 ? vdy : k == 1 ? vdz : vdx;
        DoubleVector dky = k == 0 ? vdz : k == 1 ? vdx : vdy;
        DoubleVector along = DoubleVector.broadcast(D4, 1).div(dk.abs());
        (k == 0 ? vdy : vdx).mul(along).intoArray(p.slopeU, r);
        (k == 2 ? vdy : vdz).mul(along).intoArray(p.slopeV, r);
        DoubleVector sz = along.blend(along.neg(), dk.compare(VectorOperators.LT, 0));
        (k == 0 ? voy : k == 1 ? voz : vox).intoArray(p.okx, r);
        (k == 0 ? voz : k == 1 ? vox : voy).intoArray(p.oky, r);
        (k == 0 ? vox : k == 1 ? voy : voz).intoArray(p.okz, r);
        dkx.neg().mul(sz).intoArray(p.sx, r);
        dky.neg().mul(sz).intoArray(p.sy, r);
        sz.intoArray(p.sz, r);
        DoubleVector.fromArray(D4, p.limit, r).intoArray(p.best, r);
        int kx = k == 2 ? 0 : k + 1, ky = kx == 2 ? 0 : kx + 1;
        for (int j = r; j < r + 4; j++) {
            p.kx[j] = kx;
            p.ky[j] = ky;
            p.kz[j] = k;
            p.bestEntry[j] = -1;
            p.cull[j] = FloatBoxes.cull(p.limit[j]);
        }
        return signs;
    }

    /**
     * Finishes setting up the {@code n} rays of {@code p} ({@link RayPacket#setUp}): sets
     * {@link RayPacket#range} to the bounds of their float origins and inverse directions, closes
     * the packet ({@link RayPacket#close}), and returns whether their directions make a compact
     * bundle ({@link TriangleBvh#compact} of the ranges of their slopes). Eight floats (four
     * doubles) a vector, the lanes reduced through memory: one by one, with 16 comparisons a
     * ray, it took 5–9 ns a ray, this 3–5 (docs/benchmarks.md, stop 34). (Written out in one
     * method, too long for C2 to inline into {@link TriangleBvh#walkPacket}: inlined there, its
     * vectors ran as objects, as the class comment tells.)
     */
    static boolean bound(RayPacket p, int n) {
        int full = n & ~7, quads = n & ~3;
        float[] lanes = p.reduced; // (per array of ô_x, ô_y, ô_z, î_x, î_y, î_z: 8 least lanes, 8 largest)
        double[] slopes = p.reducedSlopes;
        // The least and largest lanes so far are kept in memory, not in vectors carried around the
        // loop: C2 in JDK 17 boxed those (its stores of them failed as intrinsics).
        float[][] of = p.boxRay;
        if (full > 0) {
            for (int a = 0; a < 6; a++) {
                FloatVector first = FloatVector.fromArray(F8, of[a], 0);
                first.intoArray(lanes, 16 * a);
                first.intoArray(lanes, 16 * a + 8);
            }
            for (int r = 8; r < full; r += 8) {
                for (int a = 0; a < 6; a++) {
                    FloatVector v = FloatVector.fromArray(F8, of[a], r);
                    FloatVector.fromArray(F8, lanes, 16 * a).min(v).intoArray(lanes, 16 * a);
                    FloatVector.fromArray(F8, lanes, 16 * a + 8).max(v).intoArray(lanes, 16 * a + 8);
                }
            }
        }
        if (quads > 0) {
            DoubleVector u = DoubleVector.fromArray(D4, p.slopeU, 0), v = DoubleVector.fromArray(D4, p.slopeV, 0);
            u.intoArray(slopes, 0);
            u.intoArray(slopes, 4);
            v.intoArray(slopes, 8);
            v.intoArray(slopes, 12);
            for (int r = 4; r < quads; r += 4) {
                u = DoubleVector.fromArray(D4, p.slopeU, r);
                v = DoubleVector.fromArray(D4, p.slopeV, r);
                DoubleVector.fromArray(D4, slopes, 0).min(u).intoArray(slopes, 0);
                DoubleVector.fromArray(D4, slopes, 4).max(u).intoArray(slopes, 4);
                DoubleVector.fromArray(D4, slopes, 8).min(v).intoArray(slopes, 8);
                DoubleVector.fromArray(D4, slopes, 12).max(v).intoArray(slopes, 12);
            }
        }
        reduce(p, p.ox, 0, full, n);
        reduce(p, p.oy, 1, full, n);
        reduce(p, p.oz, 2, full, n);
        reduce(p, p.ix, 3, full, n);
        reduce(p, p.iy, 4, full, n);
        reduce(p, p.iz, 5, full, n);
        double lowU = p.slopeU[0], highU = lowU, lowV = p.slopeV[0], highV = lowV;
        if (quads > 0) {
            for (int j = 0; j < 4; j++) {
                lowU = Math.min(lowU, slopes[j]);
                highU = Math.max(highU, slopes[4 + j]);
                lowV = Math.min(lowV, slopes[8 + j]);
                highV = Math.max(highV, slopes[12 + j]);
            }
        }
        for (int r = quads; r < n; r++) {
            lowU = Math.min(lowU, p.slopeU[r]);
            highU = Math.max(highU, p.slopeU[r]);
            lowV = Math.min(lowV, p.slopeV[r]);
            highV = Math.max(highV, p.slopeV[r]);
        }
        p.close(n);
        return TriangleBvh.compact(highU - lowU, highV - lowV, n);
    }

    /**
     * {@link #bound}'s bounds of {@code values} ({@code a}: 0–5 for {@code ô_x, ô_y, ô_z, î_x,
     * î_y, î_z}) into {@link RayPacket#range}: the least and largest of its vectors' lanes (rays
     * {@code 0 .. full − 1}) and of the rays after them, one by one (no NaN here; where both
     * {@code ±0} occur, a bound may be either zero, which the box tests take alike).
     */
    private static void reduce(RayPacket p, float[] values, int a, int full, int n) {
        float[] lanes = p.reduced;
        float least = values[0], largest = values[0];
        if (full > 0) {
            for (int j = 0, at = 16 * a; j < 8; j++) {
                least = Math.min(least, lanes[at + j]);
                largest = Math.max(largest, lanes[at + 8 + j]);
            }
        }
        for (int r = full; r < n; r++) {
            least = Math.min(least, values[r]);
            largest = Math.max(largest, values[r]);
        }
        int at = a < 3 ? a : 3 + a; // (origins' least at 0..2, largest at 3..5; inverses' at 6..8 and 9..11)
        p.range[at] = least;
        p.range[at + 3] = largest;
    }

    /**
     * The packet's box test of the eight children of the node at {@code base}: the bits of the
     * children entered, their entries in {@link RayPacket#childLanes}.
     */
    private static int children(float[] nodes, int base, int nx, int ny, int nz, int fx, int fy, int fz, RayPacket p,
            float cull) {
        float[] o = p.range;
        int[] no = p.nearOrigin, fo = p.farOrigin;
        // Per axis D = face − origin bound, times the inverse bound its sign picks; then the
        // largest near and least far over the axes, by plain comparisons (written out: see the
        // class comment).
        FloatVector d = FloatVector.fromArray(F8, nodes, base + nx).sub(o[no[0]]);
        FloatVector t0 = d.mul(FloatVector.broadcast(F8, o[9]).blend(o[6], d.compare(VectorOperators.GE, 0f)));
        d = FloatVector.fromArray(F8, nodes, base + ny).sub(o[no[1]]);
        FloatVector a = d.mul(FloatVector.broadcast(F8, o[10]).blend(o[7], d.compare(VectorOperators.GE, 0f)));
        t0 = t0.blend(a, t0.compare(VectorOperators.LT, a));
        d = FloatVector.fromArray(F8, nodes, base + nz).sub(o[no[2]]);
        a = d.mul(FloatVector.broadcast(F8, o[11]).blend(o[8], d.compare(VectorOperators.GE, 0f)));
        t0 = t0.blend(a, t0.compare(VectorOperators.LT, a));
        d = FloatVector.fromArray(F8, nodes, base + fx).sub(o[fo[0]]);
        FloatVector t1 = d.mul(FloatVector.broadcast(F8, o[6]).blend(o[9], d.compare(VectorOperators.GE, 0f)));
        d = FloatVector.fromArray(F8, nodes, base + fy).sub(o[fo[1]]);
        a = d.mul(FloatVector.broadcast(F8, o[7]).blend(o[10], d.compare(VectorOperators.GE, 0f)));
        t1 = t1.blend(a, t1.compare(VectorOperators.GT, a));
        d = FloatVector.fromArray(F8, nodes, base + fz).sub(o[fo[2]]);
        a = d.mul(FloatVector.broadcast(F8, o[8]).blend(o[11], d.compare(VectorOperators.GE, 0f)));
        t1 = t1.blend(a, t1.compare(VectorOperators.GT, a));
        VectorMask<Float> entered = t0.compare(VectorOperators.LE, t1).and(t0.compare(VectorOperators.LE, cull))
                .and(t1.compare(VectorOperators.GE, 0f));
        if (!entered.anyTrue()) {
            return 0;
        }
        INFINITY8.blend(t0, entered).intoArray(p.childLanes, 0);
        return scan(p.childLanes, 0);
    }

    /**
     * Leaf {@code child}, whose box is slot {@code box} of its parent's boxes, for the rays of the
     * packet: each ray tests the box on its own ({@link #rays}), and the rays that enter test the
     * leaf's triangles, four rays at a time where their frames allow ({@link #quad}), one by one
     * otherwise ({@link #singles}). A ray whose best hit changes has its cull updated (any hit:
     * it is done, {@link RayPacket#active} counts down). Returns whether the packet's cull
     * {@code cull}, the largest of the rays', may have fallen: whether a ray that had it changed
     * (and, for {@code +∞}, the last ray that had it).
     */
    private static boolean leafRays(float[] nodes, int child, int box, int nx, int ny, int nz, int fx, int fy, int fz,
            double[] copy, boolean packed, double[][] pos, int[][] tris, int shift, RayPacket p, float cull,
            boolean anyHit) {
        long rays = rays(nodes, box, nx, ny, nz, fx, fy, fz, p);
        if (rays == 0) {
            return false;
        }
        int count = decode(nodes, child, copy, packed, pos, tris, shift, p);
        boolean fell = false;
        while (rays != 0) {
            int q = Long.numberOfTrailingZeros(rays) & ~3;
            int lanes = (int) (rays >>> q) & 15;
            rays &= ~(15L << q);
            int improved = (lanes & lanes - 1) != 0 ? quad(p, q, lanes, count, anyHit)
                    : singles(p, q, lanes, count, anyHit);
            for (; improved != 0; improved &= improved - 1) {
                int r = q + Integer.numberOfTrailingZeros(improved);
                float before = p.cull[r];
                if (anyHit) {
                    p.cull[r] = Float.NEGATIVE_INFINITY; // found: this ray needs nothing more
                    p.active--;
                } else {
                    p.cull[r] = FloatBoxes.cull(p.best[r]);
                }
                // A ray's cull only falls, so only the largest can lower the packet's, and +∞ only with the last ray at +∞.
                if (before >= cull) {
                    fell |= before != Float.POSITIVE_INFINITY || --p.unbounded == 0;
                }
            }
        }
        return fell;
    }

    /**
     * Reads leaf {@code child}'s triangles into {@code p}'s leaf scratch, as the single-ray walk's
     * leaf loop reads them: each one's leaf entry, vertex array and corner offsets. Returns their
     * number.
     */
    private static int decode(float[] nodes, int child, double[] copy, boolean packed, double[][] pos, int[][] tris,
            int shift, RayPacket p) {
        int k = 0;
        for (int at = WideBvh.leafFirst(child), end = at + WideBvh.ENTRY_FLOATS * WideBvh.leafCount(child);
                at < end; at += WideBvh.ENTRY_FLOATS, k++) {
            int e = child(nodes, at), a, b, c; // (WideBvh.withEntriesInline: the id, then the payload)
            double[] v;
            if (copy != null) {
                v = copy;
                a = 9 * child(nodes, at + 1);
                b = a + 3;
                c = a + 6;
            } else if (packed) {
                v = pos[e >>> shift];
                long i = WideBvh.payloadAt(nodes, at);
                a = 3 * (int) (i & TriangleBvh.VERTEX_MASK);
                b = 3 * (int) (i >>> TriangleBvh.VERTEX_BITS & TriangleBvh.VERTEX_MASK);
                c = 3 * (int) (i >>> 2 * TriangleBvh.VERTEX_BITS);
            } else {
                int[] tri = tris[e >>> shift];
                int i = 3 * (e & ((1 << shift) - 1));
                v = pos[e >>> shift];
                a = 3 * tri[i];
                b = 3 * tri[i + 1];
                c = 3 * tri[i + 2];
            }
            p.leafEntry[k] = e;
            p.leafVertices[k] = v;
            p.leafCorners[3 * k] = a;
            p.leafCorners[3 * k + 1] = b;
            p.leafCorners[3 * k + 2] = c;
        }
        return k;
    }

    /**
     * The leaf's {@code count} triangles (in {@code p}'s leaf scratch) tested against the rays
     * of {@code lanes} (bit {@code j}: ray {@code q + j}) one by one, with the watertight kernel;
     * returns the lanes whose best hit changed.
     */
    private static int singles(RayPacket p, int q, int lanes, int count, boolean anyHit) {
        int improved = 0;
        for (; lanes != 0; lanes &= lanes - 1) {
            int j = Integer.numberOfTrailingZeros(lanes);
            for (int k = 0; k < count; k++) {
                if (test(p, q + j, k, anyHit)) {
                    improved |= 1 << j;
                    if (anyHit) {
                        break;
                    }
                }
            }
        }
        return improved;
    }

    /**
     * {@link #singles} for two to four rays of one quad of slots, {@code q .. q + 3}, whose
     * watertight frames permute the axes alike: each triangle is tested against the four rays at
     * once by the kernel's own operations in its order ({@link Watertight#intersect}: the edge
     * functions, their signs, {@code det}, {@code t} and its bounds, the barycentrics), so each
     * lane's answer is the kernel's bit for bit; only the ray's win over its best hit
     * ({@link TriangleBvh#wins}) is decided ray by ray. A lane whose {@code det} lies outside the
     * kernel's safe range (zero, or products that may have under- or overflowed) is left to the
     * kernel itself, which rescales. Rays whose frames differ are tested by {@link #singles}.
     * Finishing the test in the lanes, instead of calling the kernel for each ray the edge
     * functions had not ruled out, made the batch on camera tiles 1.04–1.11× faster
     * (docs/benchmarks.md, stop 35).
     */
    private static int quad(RayPacket p, int q, int lanes, int count, boolean anyHit) {
        int kx = p.kx[q + Integer.numberOfTrailingZeros(lanes)], ky, kz;
        kz = p.kz[q + Integer.numberOfTrailingZeros(lanes)];
        for (int rest = lanes; rest != 0; rest &= rest - 1) {
            if (p.kz[q + Integer.numberOfTrailingZeros(rest)] != kz) {
                return singles(p, q, lanes, count, anyHit);
            }
        }
        ky = p.ky[q + Integer.numberOfTrailingZeros(lanes)];
        DoubleVector okx = DoubleVector.fromArray(D4, p.okx, q), oky = DoubleVector.fromArray(D4, p.oky, q);
        DoubleVector okz = DoubleVector.fromArray(D4, p.okz, q);
        DoubleVector sx = DoubleVector.fromArray(D4, p.sx, q), sy = DoubleVector.fromArray(D4, p.sy, q);
        int improved = 0, open = lanes;
        for (int k = 0; k < count && open != 0; k++) {
            double[] v = p.leafVertices[k];
            int a = p.leafCorners[3 * k], b = p.leafCorners[3 * k + 1], c = p.leafCorners[3 * k + 2];
            // Watertight.intersect, lane by lane: p' = p − o permuted, then sheared.
            DoubleVector az = DoubleVector.broadcast(D4, v[a + kz]).sub(okz);
            DoubleVector bz = DoubleVector.broadcast(D4, v[b + kz]).sub(okz);
            DoubleVector cz = DoubleVector.broadcast(D4, v[c + kz]).sub(okz);
            DoubleVector ax = DoubleVector.broadcast(D4, v[a + kx]).sub(okx).add(sx.mul(az));
            DoubleVector ay = DoubleVector.broadcast(D4, v[a + ky]).sub(oky).add(sy.mul(az));
            DoubleVector bx = DoubleVector.broadcast(D4, v[b + kx]).sub(okx).add(sx.mul(bz));
            DoubleVector by = DoubleVector.broadcast(D4, v[b + ky]).sub(oky).add(sy.mul(bz));
            DoubleVector cx = DoubleVector.broadcast(D4, v[c + kx]).sub(okx).add(sx.mul(cz));
            DoubleVector cy = DoubleVector.broadcast(D4, v[c + ky]).sub(oky).add(sy.mul(cz));
            DoubleVector e0 = bx.mul(cy).sub(by.mul(cx));
            DoubleVector e1 = cx.mul(ay).sub(cy.mul(ax));
            DoubleVector e2 = ax.mul(by).sub(ay.mul(bx));
            VectorMask<Double> negative = e0.compare(VectorOperators.LT, 0).or(e1.compare(VectorOperators.LT, 0))
                    .or(e2.compare(VectorOperators.LT, 0));
            VectorMask<Double> positive = e0.compare(VectorOperators.GT, 0).or(e1.compare(VectorOperators.GT, 0))
                    .or(e2.compare(VectorOperators.GT, 0));
            if (negative.and(positive).allTrue()) {
                continue; // outside the triangle for all four rays
            }
            // The rest of the kernel in its own method, the lanes handed over through memory:
            // in this one, C2 ran out of nodes to inline the Vector API's methods with.
            double[] lanes4 = p.quadLanes;
            e0.intoArray(lanes4, 0);
            e1.intoArray(lanes4, 4);
            e2.intoArray(lanes4, 8);
            az.intoArray(lanes4, 12);
            bz.intoArray(lanes4, 16);
            cz.intoArray(lanes4, 20);
            int won = finish(p, q, k, open, anyHit);
            improved |= won;
            if (anyHit) {
                open &= ~won;
            }
        }
        return improved;
    }

    /**
     * {@link #quad}'s test of triangle {@code k} for the rays {@code open} of the quad at
     * {@code q}, from the edge functions {@code e₀, e₁, e₂} and the vertices' {@code p'_z} in
     * {@link RayPacket#quadLanes}: the kernel's sign test, {@code det}, {@code t}, its bounds and
     * the barycentrics, in the lanes ({@link Watertight#intersect}'s operations, so its values),
     * then each ray's win over its best hit ({@link TriangleBvh#wins}). A lane whose {@code det}
     * is outside the kernel's safe range is tested by the kernel itself ({@link #test}). Returns
     * the lanes whose best hit changed.
     */
    private static int finish(RayPacket p, int q, int k, int open, boolean anyHit) {
        double[] in = p.quadLanes, lt = p.quadT, lb1 = p.quadB1, lb2 = p.quadB2;
        DoubleVector e0 = DoubleVector.fromArray(D4, in, 0), e1 = DoubleVector.fromArray(D4, in, 4);
        DoubleVector e2 = DoubleVector.fromArray(D4, in, 8);
        // quad's signs, computed again from the lanes: its mask, handed to this call, would be an
        // object (the class comment).
        VectorMask<Double> negative = e0.compare(VectorOperators.LT, 0).or(e1.compare(VectorOperators.LT, 0))
                .or(e2.compare(VectorOperators.LT, 0));
        VectorMask<Double> positive = e0.compare(VectorOperators.GT, 0).or(e1.compare(VectorOperators.GT, 0))
                .or(e2.compare(VectorOperators.GT, 0));
        DoubleVector det = e0.add(e1).add(e2);
        DoubleVector size = det.abs();
        DoubleVector scaled = e0.mul(DoubleVector.fromArray(D4, in, 12)).add(e1.mul(DoubleVector.fromArray(D4, in, 16)))
                .add(e2.mul(DoubleVector.fromArray(D4, in, 20))).mul(DoubleVector.fromArray(D4, p.sz, q));
        DoubleVector inv = ONE4.div(det);
        DoubleVector t = scaled.mul(inv);
        // For a det in the safe range, 1/det is finite, not zero and of det's sign, so t > 0 is
        // the kernel's test that scaled and det have one sign and its own t > 0 at once.
        VectorMask<Double> ahead = t.compare(VectorOperators.GT, 0)
                .and(t.compare(VectorOperators.LE, DoubleVector.fromArray(D4, p.best, q)));
        // Per lane: t (a hit within the ray's best), +∞ (a miss), NaN (det outside the safe range: the kernel's).
        NAN4.blend(INFINITY4.blend(t, ahead), size.compare(VectorOperators.GE, Watertight.SAFE_MIN)
                .and(size.compare(VectorOperators.LE, Watertight.SAFE_MAX))).blend(INFINITY4, negative.and(positive))
                .intoArray(lt, 0);
        if (!anyHit) {
            e1.mul(inv).intoArray(lb1, 0);
            e2.mul(inv).intoArray(lb2, 0);
        }
        int improved = 0, e = p.leafEntry[k];
        for (int rest = open; rest != 0; rest &= rest - 1) {
            int j = Integer.numberOfTrailingZeros(rest), r = q + j;
            double tj = lt[j];
            if (tj == Double.POSITIVE_INFINITY) {
                continue;
            }
            if (tj != tj) {
                improved |= test(p, r, k, anyHit) ? 1 << j : 0;
            } else if (TriangleBvh.wins(tj, e, p.best[r], p.bestEntry[r])) {
                p.best[r] = tj;
                p.bestEntry[r] = e;
                if (!anyHit) {
                    p.b1[r] = lb1[j];
                    p.b2[r] = lb2[j];
                }
                improved |= 1 << j;
            }
        }
        return improved;
    }

    /**
     * Triangle {@code k} of the leaf scratch tested against ray {@code r} with the watertight
     * kernel and the ray's best hit; on a win (nearer, or as near with a lesser leaf entry:
     * {@link TriangleBvh#wins}) the ray's best, entry and barycentrics are replaced. Returns
     * whether they were.
     */
    private static boolean test(RayPacket p, int r, int k, boolean anyHit) {
        int a = p.leafCorners[3 * k];
        double[] found = anyHit ? null : p.found;
        double best = p.best[r];
        double t = Watertight.intersect(p.leafVertices[k], a, p.leafCorners[3 * k + 1], p.leafCorners[3 * k + 2],
                p.kx[r], p.ky[r], p.kz[r], p.okx[r], p.oky[r], p.okz[r], p.sx[r], p.sy[r], p.sz[r], best, found);
        int e = p.leafEntry[k];
        if (t == Double.POSITIVE_INFINITY || !TriangleBvh.wins(t, e, best, p.bestEntry[r])) {
            return false;
        }
        p.best[r] = t;
        p.bestEntry[r] = e;
        if (!anyHit) {
            p.b1[r] = found[0];
            p.b2[r] = found[1];
        }
        return true;
    }

    /**
     * The rays of {@code p} that enter the box at slot {@code box}, as the bits of a long (bit
     * {@code r}: ray {@code r}), each by its own float test, eight rays a vector:
     * {@code t₀ = max (near' − ô)·î ≤ t₁ = min (far' − ô)·î}, {@code t₀ ≤} its cull and
     * {@code t₁ ≥ 0}, as {@link VectorWalk#walk8Float} tests a box for it. Every group of 8 is
     * tested: a test of each group's own bounds first (as {@link #children} tests the packet's)
     * took 2.07 of these tests a ray down to 0.84 and saved no time (docs/benchmarks.md, stop 33).
     * A group's bits are the sum of its entered lanes' powers of two ({@link #LANE_BITS}, exact in
     * floats), a reduction in the vector instead of eight lanes read back through memory
     * (0.99–1.05× the batch in two comparisons, about 1.02×: docs/benchmarks.md, stop 35).
     */
    private static long rays(float[] nodes, int box, int nx, int ny, int nz, int fx, int fy, int fz, RayPacket p) {
        FloatVector x0 = FloatVector.broadcast(F8, nodes[box + nx]), y0 = FloatVector.broadcast(F8, nodes[box + ny]);
        FloatVector z0 = FloatVector.broadcast(F8, nodes[box + nz]), x1 = FloatVector.broadcast(F8, nodes[box + fx]);
        FloatVector y1 = FloatVector.broadcast(F8, nodes[box + fy]), z1 = FloatVector.broadcast(F8, nodes[box + fz]);
        long rays = 0;
        for (int at = 0; at < p.size; at += 8) {
            FloatVector ox = FloatVector.fromArray(F8, p.ox, at), oy = FloatVector.fromArray(F8, p.oy, at);
            FloatVector oz = FloatVector.fromArray(F8, p.oz, at);
            FloatVector ix = FloatVector.fromArray(F8, p.ix, at), iy = FloatVector.fromArray(F8, p.iy, at);
            FloatVector iz = FloatVector.fromArray(F8, p.iz, at);
            FloatVector t0 = x0.sub(ox).mul(ix), a = y0.sub(oy).mul(iy);
            t0 = t0.blend(a, t0.compare(VectorOperators.LT, a));
            a = z0.sub(oz).mul(iz);
            t0 = t0.blend(a, t0.compare(VectorOperators.LT, a));
            FloatVector t1 = x1.sub(ox).mul(ix);
            a = y1.sub(oy).mul(iy);
            t1 = t1.blend(a, t1.compare(VectorOperators.GT, a));
            a = z1.sub(oz).mul(iz);
            t1 = t1.blend(a, t1.compare(VectorOperators.GT, a));
            VectorMask<Float> entered = t0.compare(VectorOperators.LE, t1)
                    .and(t0.compare(VectorOperators.LE, FloatVector.fromArray(F8, p.cull, at)))
                    .and(t1.compare(VectorOperators.GE, 0f));
            if (entered.anyTrue()) {
                rays |= (long) (int) ZERO8.blend(LANE_BITS, entered).reduceLanes(VectorOperators.ADD) << at;
            }
        }
        return rays;
    }

    /** The largest cull of the packet's rays: how far some ray still needs boxes (the padding's {@code −∞} aside). */
    private static float largestCull(RayPacket p) {
        FloatVector largest = FloatVector.fromArray(F8, p.cull, 0);
        for (int at = 8; at < p.size; at += 8) {
            largest = largest.max(FloatVector.fromArray(F8, p.cull, at));
        }
        return largest.reduceLanes(VectorOperators.MAX);
    }

    /**
     * The lanes entered as bits, lane 0 the lowest: the eight entries stored at
     * {@code lanes[at ..]}, {@code +∞} for a lane not entered (an entered lane's {@code t₀} is
     * never {@code +∞}), read back as {@link VectorWalk#walk8Float} reads them.
     */
    private static int scan(float[] lanes, int at) {
        int bits = 0;
        for (int k = 0; k < 8; k++) {
            bits |= (Float.floatToRawIntBits(lanes[at + k]) != INFINITY_BITS ? 1 : 0) << k;
        }
        return bits;
    }

    /** The child stored at {@code at} in a tree's nodes: the int of the float's bits. */
    private static int child(float[] nodes, int at) {
        return Float.floatToRawIntBits(nodes[at]);
    }

    /** {@link WideBvh#sortPushed} for the packet's float entries, moving the boxes' places along. */
    private static void sortPushed(int[] stack, float[] entries, int[] boxes, int top, int n) {
        for (int i = top - n + 1; i < top; i++) {
            float e = entries[i];
            int s = stack[i], b = boxes[i];
            int j = i - 1;
            while (j >= top - n && entries[j] < e) {
                entries[j + 1] = entries[j];
                stack[j + 1] = stack[j];
                boxes[j + 1] = boxes[j];
                j--;
            }
            entries[j + 1] = e;
            stack[j + 1] = s;
            boxes[j + 1] = b;
        }
    }
}
