package rayo.geometry.accel;

/**
 * The start-up check that picks the walk: the wide tree (4 or 8 children) with Vector API box tests
 * ({@link VectorWalk}) when the JVM has the incubator module {@code jdk.incubator.vector} in
 * its boot layer (started with {@code --add-modules jdk.incubator.vector}) and the machine
 * runs four-double vectors natively; otherwise the binary tree with scalar slab tests, which
 * needs nothing but {@code java.base}. Decided once, when this class is first used, so every
 * mesh and aggregate of one run builds the same kind of tree.
 *
 * <p>The system property {@code -Drayo.vector=false} turns the vector walk off even when the
 * module is there (to compare the two walks in one set-up).
 */
public final class VectorSupport {

    /** The incubator module the vector walk needs. */
    public static final String MODULE = "jdk.incubator.vector";

    /** Whether the walks of this run use the wide tree and {@link VectorWalk}. */
    public static final boolean ENABLED = decide();

    /**
     * The children per node of the wide trees: 8, eight boxes in one vector operation, as
     * floats in 256 bits ({@link #FLOAT_BOXES}, where a mesh far from the origin of its
     * coordinates, for its size, gets a 4-wide tree instead: {@link FloatBoxes#treeTaken}) or,
     * asked for, as doubles in 512 bits (AVX-512); {@code -Drayo.vector.width=4} or {@code 8}
     * chooses. 0 when the vector walk is off.
     */
    public static final int WIDTH = width();

    /**
     * Whether the 8-wide walk tests a node's boxes as eight floats in one 256-bit operation
     * ({@link VectorWalk#walk8Float}: AVX2 or AVX-512) rather than as eight doubles in one 512-bit operation
     * ({@link VectorWalk#walk8}: AVX-512); {@code -Drayo.vector.floatBoxes=true} or {@code false}
     * chooses. By default floats, on every machine: AVX2 since stop 23, and AVX-512 since stop 29,
     * where on an AMD Zen 5 the float walk ran 1.15–1.40× the double one in one JVM, on JDK 17
     * and 25 (docs/benchmarks.md; the double walk was never timed against it on an Intel
     * AVX-512 machine). False when the vector walk is off or 4 wide.
     */
    public static final boolean FLOAT_BOXES = floatBoxes();

    /** Why the vector walk is on or off, in a sentence (for the renderer's banner and the README). */
    public static final String REASON = reason();

    private VectorSupport() {
    }

    private static boolean decide() {
        if ("false".equalsIgnoreCase(System.getProperty("rayo.vector")) || !moduleLoaded()) {
            return false;
        }
        try {
            return VectorWalk.nativeWidth();
        } catch (LinkageError e) { // a layer where rayo cannot read the module after all
            return false;
        }
    }

    private static int width() {
        if (!ENABLED) {
            return 0;
        }
        String asked = System.getProperty("rayo.vector.width");
        if (asked != null) {
            if (!asked.equals("4") && !asked.equals("8")) {
                throw new IllegalArgumentException("-Drayo.vector.width must be 4 or 8, not " + asked);
            }
            return Integer.parseInt(asked);
        }
        return 8; // (eight floats in one operation, FLOAT_BOXES; eight doubles with AVX-512 if asked for)
    }

    private static boolean floatBoxes() {
        if (WIDTH != 8) {
            return false;
        }
        String asked = System.getProperty("rayo.vector.floatBoxes");
        if (asked != null) {
            if (!asked.equals("true") && !asked.equals("false")) {
                throw new IllegalArgumentException("-Drayo.vector.floatBoxes must be true or false, not " + asked);
            }
            return Boolean.parseBoolean(asked);
        }
        return true; // (stop 29: faster than the double test with AVX-512 too)
    }

    private static boolean moduleLoaded() {
        return ModuleLayer.boot().findModule(MODULE).isPresent();
    }

    private static String reason() {
        if (ENABLED) {
            return WIDTH + "-wide BVH with Vector API box tests" + (FLOAT_BOXES ? " in floats" : "") + " (" + MODULE + ")";
        }
        if ("false".equalsIgnoreCase(System.getProperty("rayo.vector"))) {
            return "binary BVH with scalar box tests (-Drayo.vector=false)";
        }
        if (!moduleLoaded()) {
            return "binary BVH with scalar box tests (start the JVM with --add-modules " + MODULE
                    + " for the vector walk)";
        }
        return "binary BVH with scalar box tests (this CPU has no 256-bit vectors)";
    }
}
