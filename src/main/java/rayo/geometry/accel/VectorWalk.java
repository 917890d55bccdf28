package rayo.geometry.accel;

import jdk.incubator.vector.DoubleVector;
import jdk.incubator.vector.FloatVector;
import jdk.incubator.vector.VectorMask;
import jdk.incubator.vector.VectorOperators;
import jdk.incubator.vector.VectorSpecies;

/**
 * One visit of a {@link WideBvh} node with its four box tests as one Vector API operation
 * ({@code jdk.incubator.vector}, four doubles: AVX2 or wider). The only class of rayo that
 * names the incubator module: it is loaded only when {@link VectorSupport#ENABLED} says the
 * module is there, so without {@code --add-modules jdk.incubator.vector} nothing of it runs
 * and the scalar binary walk is used instead.
 *
 * <p>For the four children {@code c} at once, with the ray {@code o + t·d}, {@code i = 1/d} and
 * the near and far faces picked by the direction's signs ({@link WideBvh#nearX} and the rest):
 * <pre>
 * t₀[c] = max over axes of (near_a[c] − o_a)·i_a,   t₁[c] = min over axes of (far_a[c] − o_a)·i_a
 * child c is entered when t₀[c] ≤ t₁[c]·(1 + 2γ₃), t₀[c] ≤ cull and t₁[c] ≥ 0
 * </pre>
 * the same test as {@link BinaryBvh#entry} on the same float boxes (widened to doubles, so
 * exactly the same arithmetic). A NaN from {@code 0·∞} (a ray in a face plane of a box)
 * makes that child a miss; the boxes are strictly wider than what they hold, so no hit is
 * lost.
 */
public final class VectorWalk {

    private static final VectorSpecies<Float> F4 = FloatVector.SPECIES_128;
    private static final VectorSpecies<Double> D4 = DoubleVector.SPECIES_256;
    private static final DoubleVector INFINITY = DoubleVector.broadcast(D4, Double.POSITIVE_INFINITY);

    private VectorWalk() {
    }

    /**
     * Whether this machine runs four-double vectors natively (the preferred species holds at
     * least 256 bits): otherwise the Vector API would emulate them, slower than the scalar walk.
     */
    static boolean nativeWidth() {
        return DoubleVector.SPECIES_PREFERRED.vectorBitSize() >= D4.vectorBitSize();
    }

    /**
     * Tests the four child boxes of node {@code node} of {@code tree} and pushes the children
     * entered on {@code stack} (with their entry distances in {@code entries}), sorted so that
     * the nearest is on top; returns the new top. {@code lanes} is scratch of four doubles.
     *
     * @param nx the near x face's offset, {@link WideBvh#nearX}; likewise {@code ny}, {@code nz}
     * @param cull the farthest entry still worth entering: the best hit so far times
     *     {@link BinaryBvh#CULL_SCALE}
     */
    public static int visit(WideBvh tree, int node, double ox, double oy, double oz, double ix, double iy, double iz,
            int nx, int ny, int nz, double cull, int[] stack, double[] entries, double[] lanes, int top) {
        float[] box = tree.boxes;
        int base = WideBvh.BOX_FLOATS * node;
        DoubleVector vox = DoubleVector.broadcast(D4, ox), voy = DoubleVector.broadcast(D4, oy);
        DoubleVector voz = DoubleVector.broadcast(D4, oz);
        DoubleVector vix = DoubleVector.broadcast(D4, ix), viy = DoubleVector.broadcast(D4, iy);
        DoubleVector viz = DoubleVector.broadcast(D4, iz);
        DoubleVector t0 = load(box, base + nx).sub(vox).mul(vix)
                .max(load(box, base + ny).sub(voy).mul(viy))
                .max(load(box, base + nz).sub(voz).mul(viz));
        DoubleVector t1 = load(box, base + WideBvh.farX(nx)).sub(vox).mul(vix)
                .min(load(box, base + WideBvh.farY(ny)).sub(voy).mul(viy))
                .min(load(box, base + WideBvh.farZ(nz)).sub(voz).mul(viz));
        VectorMask<Double> entered = t0.compare(VectorOperators.LE, t1.mul(WideBvh.EXIT_SCALE))
                .and(t0.compare(VectorOperators.LE, cull))
                .and(t1.compare(VectorOperators.GE, 0));
        if (!entered.anyTrue()) {
            return top;
        }
        // The entries of the children entered, +∞ for the others. (Not the mask's bits: on JDK 17
        // VectorMask.toLong is not compiled to one instruction, and boxing the mask cost half the walk.)
        INFINITY.blend(t0, entered).intoArray(lanes, 0);
        int[] kids = tree.children;
        int first = 4 * node, pushed = 0;
        for (int c = 0; c < WideBvh.WIDTH; c++) {
            double entry = lanes[c];
            if (entry != Double.POSITIVE_INFINITY) {
                stack[top] = kids[first + c];
                entries[top++] = entry;
                pushed++;
            }
        }
        if (pushed > 1) {
            WideBvh.sortPushed(stack, entries, top, pushed);
        }
        return top;
    }

    /** Four floats of a node's boxes, widened to doubles (exactly). */
    private static DoubleVector load(float[] box, int offset) {
        return (DoubleVector) FloatVector.fromArray(F4, box, offset).convertShape(VectorOperators.F2D, D4, 0);
    }
}
