package rayo.geometry;

import rayo.geometry.accel.VectorSupport;

/**
 * Which walk the bounding volume hierarchies of this run use, decided once at start-up:
 * <ul>
 * <li><b>wide BVH, Vector API box tests</b>, when the JVM was started with
 *     {@code --add-modules jdk.incubator.vector} (Java 17 or later, class path or module
 *     path) on a CPU with 256-bit vectors: each node holds its children's boxes as float
 *     arrays side by side, and one visit tests them all as one vector operation. 8 children,
 *     tested as eight floats in 256 bits, with AVX2 or AVX-512 (the boxes widened a few
 *     millionths of the scene's size so that the float test misses nothing; a mesh far from
 *     the origin of its coordinates, for its size, gets 4 children tested as doubles), or, asked
 *     for, as eight doubles in 512 bits (AVX-512). {@code -Drayo.vector.width=4} or {@code 8} and
 *     {@code -Drayo.vector.floatBoxes=true} or {@code false} choose;</li>
 * <li><b>binary BVH, scalar slab tests</b> otherwise: nothing but {@code java.base}.</li>
 * </ul>
 * Both walks give the same answers, bit for bit (box tests that never miss a box the ray
 * meets, and the same watertight triangle kernel); only their speed differs. {@code -Drayo.vector=false}
 * forces the scalar walk.
 */
public final class Acceleration {

    private Acceleration() {
    }

    /**
     * Whether this run's walks use the Vector API.
     *
     * @return true when meshes and aggregates build wide trees (4 or 8 children) walked with vector box tests
     */
    public static boolean usesVectorApi() {
        return VectorSupport.ENABLED;
    }

    /**
     * The walk in use and, when it is the scalar one, why (for example the missing
     * {@code --add-modules jdk.incubator.vector}).
     *
     * @return a one-line description, for a program's start-up banner
     */
    public static String describe() {
        return VectorSupport.REASON;
    }
}
