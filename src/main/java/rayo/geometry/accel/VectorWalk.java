package rayo.geometry.accel;

import jdk.incubator.vector.DoubleVector;
import jdk.incubator.vector.FloatVector;
import jdk.incubator.vector.VectorMask;
import jdk.incubator.vector.VectorOperators;
import jdk.incubator.vector.VectorSpecies;

/**
 * One visit of a {@link WideBvh} node with its box tests as one Vector API operation
 * ({@code jdk.incubator.vector}): four doubles (256 bits, AVX2) for a 4-wide node, eight
 * (512 bits, AVX-512) for an 8-wide one. The only class of rayo that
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
 * exactly the same arithmetic, and the same plain comparisons for the maximum and minimum).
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

    private VectorWalk() {
    }

    // visit4 and visit8 are one algorithm on two species: the Vector API compiles to vector
    // instructions only where the species is a constant, so each width has its own method.

    /**
     * Whether this machine runs four-double vectors natively (the preferred species holds at
     * least 256 bits): otherwise the Vector API would emulate them, slower than the scalar walk.
     */
    static boolean nativeWidth() {
        return DoubleVector.SPECIES_PREFERRED.vectorBitSize() >= D4.vectorBitSize();
    }

    /** The widest tree this machine tests in one vector operation: 8 with 512-bit vectors (AVX-512), else 4. */
    static int nativeTreeWidth() {
        return DoubleVector.SPECIES_PREFERRED.vectorBitSize() >= D8.vectorBitSize() ? 8 : 4;
    }

    /**
     * Tests the 4 child boxes of node {@code node} of {@code tree} (a 4-wide tree) and
     * pushes the children entered on {@code stack} (with their entry distances in
     * {@code entries}), sorted so that the nearest is on top; returns the new top.
     * {@code lanes} is scratch of at least 4 doubles.
     *
     * @param nx the near x face's offset, {@link WideBvh#nearX}; likewise {@code ny}, {@code nz}
     * @param fx the far x face's offset, {@link WideBvh#far}; likewise {@code fy}, {@code fz}
     * @param cull the farthest entry still worth entering: the best hit so far times
     *     {@link BinaryBvh#CULL_SCALE}
     * @param sorted whether the children pushed must be sorted nearest on top
     */
    public static int visit4(WideBvh tree, int node, double ox, double oy, double oz, double ix, double iy,
            double iz, int nx, int ny, int nz, int fx, int fy, int fz, double cull, boolean sorted, int[] stack,
            double[] entries, double[] lanes, int top) {
        float[] box = tree.boxes;
        int base = 6 * 4 * node;
        DoubleVector vox = DoubleVector.broadcast(D4, ox), voy = DoubleVector.broadcast(D4, oy);
        DoubleVector voz = DoubleVector.broadcast(D4, oz);
        DoubleVector vix = DoubleVector.broadcast(D4, ix), viy = DoubleVector.broadcast(D4, iy);
        DoubleVector viz = DoubleVector.broadcast(D4, iz);
        DoubleVector t0 = larger(larger(load4(box, base + nx).sub(vox).mul(vix),
                load4(box, base + ny).sub(voy).mul(viy)), load4(box, base + nz).sub(voz).mul(viz));
        DoubleVector t1 = smaller(smaller(load4(box, base + fx).sub(vox).mul(vix),
                load4(box, base + fy).sub(voy).mul(viy)), load4(box, base + fz).sub(voz).mul(viz));
        VectorMask<Double> entered = t0.compare(VectorOperators.LE, t1.mul(WideBvh.EXIT_SCALE))
                .and(t0.compare(VectorOperators.LE, cull))
                .and(t1.compare(VectorOperators.GE, 0));
        if (!entered.anyTrue()) {
            return top;
        }
        // The entries of the children entered, +∞ for the others. (Not the mask's bits: on JDK 17
        // VectorMask.toLong is not compiled to one instruction, and boxing the mask cost half the walk.)
        INFINITY4.blend(t0, entered).intoArray(lanes, 0);
        return push(tree.children, 4 * node, 4, sorted, stack, entries, lanes, top);
    }

    /**
     * Tests the 8 child boxes of node {@code node} of {@code tree} (a 8-wide tree) and
     * pushes the children entered on {@code stack} (with their entry distances in
     * {@code entries}), sorted so that the nearest is on top; returns the new top.
     * {@code lanes} is scratch of at least 8 doubles.
     *
     * @param nx the near x face's offset, {@link WideBvh#nearX}; likewise {@code ny}, {@code nz}
     * @param fx the far x face's offset, {@link WideBvh#far}; likewise {@code fy}, {@code fz}
     * @param cull the farthest entry still worth entering: the best hit so far times
     *     {@link BinaryBvh#CULL_SCALE}
     * @param sorted whether the children pushed must be sorted nearest on top
     */
    public static int visit8(WideBvh tree, int node, double ox, double oy, double oz, double ix, double iy,
            double iz, int nx, int ny, int nz, int fx, int fy, int fz, double cull, boolean sorted, int[] stack,
            double[] entries, double[] lanes, int top) {
        float[] box = tree.boxes;
        int base = 6 * 8 * node;
        DoubleVector vox = DoubleVector.broadcast(D8, ox), voy = DoubleVector.broadcast(D8, oy);
        DoubleVector voz = DoubleVector.broadcast(D8, oz);
        DoubleVector vix = DoubleVector.broadcast(D8, ix), viy = DoubleVector.broadcast(D8, iy);
        DoubleVector viz = DoubleVector.broadcast(D8, iz);
        DoubleVector t0 = larger(larger(load8(box, base + nx).sub(vox).mul(vix),
                load8(box, base + ny).sub(voy).mul(viy)), load8(box, base + nz).sub(voz).mul(viz));
        DoubleVector t1 = smaller(smaller(load8(box, base + fx).sub(vox).mul(vix),
                load8(box, base + fy).sub(voy).mul(viy)), load8(box, base + fz).sub(voz).mul(viz));
        VectorMask<Double> entered = t0.compare(VectorOperators.LE, t1.mul(WideBvh.EXIT_SCALE))
                .and(t0.compare(VectorOperators.LE, cull))
                .and(t1.compare(VectorOperators.GE, 0));
        if (!entered.anyTrue()) {
            return top;
        }
        // The entries of the children entered, +∞ for the others. (Not the mask's bits: on JDK 17
        // VectorMask.toLong is not compiled to one instruction, and boxing the mask cost half the walk.)
        INFINITY8.blend(t0, entered).intoArray(lanes, 0);
        return push(tree.children, 8 * node, 8, sorted, stack, entries, lanes, top);
    }

    /**
     * Pushes the children whose entry in {@code lanes} is finite, then, if {@code sorted}, sorts
     * them nearest on top (the any-hit walk, which stops at any hit, skips the sort).
     */
    private static int push(int[] kids, int first, int width, boolean sorted, int[] stack, double[] entries,
            double[] lanes, int top) {
        int pushed = 0;
        for (int c = 0; c < width; c++) {
            double entry = lanes[c];
            if (entry != Double.POSITIVE_INFINITY) {
                stack[top] = kids[first + c];
                entries[top++] = entry;
                pushed++;
            }
        }
        if (sorted && pushed > 1) {
            WideBvh.sortPushed(stack, entries, top, pushed);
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

    /** Four floats of a node's boxes, widened to doubles (exactly). */
    private static DoubleVector load4(float[] box, int offset) {
        return (DoubleVector) FloatVector.fromArray(F4, box, offset).convertShape(VectorOperators.F2D, D4, 0);
    }

    /** Eight floats of a node's boxes, widened to doubles (exactly). */
    private static DoubleVector load8(float[] box, int offset) {
        return (DoubleVector) FloatVector.fromArray(F8, box, offset).convertShape(VectorOperators.F2D, D8, 0);
    }
}
