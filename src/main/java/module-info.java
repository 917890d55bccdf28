/**
 * rayo: a ray-tracing library for computer-graphics courses.
 *
 * <p>Packages follow the architecture of the course, bottom up: {@code rayo.math}
 * (vectors, matrices, quaternions, transforms) is the base every later part stands on.
 * The core packages need nothing but {@code java.base} at run time. {@code rayo.io} reads
 * scene files with Jackson, a static requirement: a program that only uses the core
 * packages runs without it, and one that reads scene files puts jackson-databind on its
 * path (Maven does so, the dependency being compile scope).
 *
 * <p>{@code rayo.image} (linear images, colours, tone mapping, sRGB, PNG and PPM files)
 * needs only {@code java.base}: its PNG encoder is {@code java.util.zip}.
 *
 * <p>{@code rayo.render}, the command-line renderer, is not part of the library's API and is
 * not exported; its shading ({@code rayo.scene.Lambert}) and its images ({@code rayo.image})
 * are. It alone uses the optional modules {@code info.picocli} (options) and
 * {@code me.tongfei.progressbar}, read with {@code requires static} so that a program using
 * the library never needs them. To run the renderer from the module path, add them:
 * {@code --add-modules info.picocli,me.tongfei.progressbar}.
 *
 * <p>The BVH walks test four boxes at once with the Vector API when the JVM has the incubator
 * module {@code jdk.incubator.vector} ({@code --add-modules jdk.incubator.vector}, on the class
 * path as on the module path); without it they use the binary tree and scalar tests, with the
 * same answers. {@code rayo.geometry.Acceleration} tells which one a run uses.
 */
module rayo {
    requires static com.fasterxml.jackson.databind;
    requires static info.picocli;
    requires static me.tongfei.progressbar;
    // The wide walk's box tests and the packets of the batch query (rayo.geometry.accel.VectorWalk,
    // PacketWalk), used only when the JVM is started with --add-modules jdk.incubator.vector;
    // without it the scalar walk runs, one ray at a time.
    requires static jdk.incubator.vector;

    exports rayo.math;
    exports rayo.geometry;
    exports rayo.io;
    exports rayo.scene;
    exports rayo.image;
    exports rayo.shading;

    // Scene.load reads files through rayo.io without rayo.scene importing it (no package cycle).
    uses rayo.scene.SceneFileReader;
    provides rayo.scene.SceneFileReader with rayo.io.SceneFileFormats;

    // picocli fills the command's annotated fields by reflection.
    opens rayo.render to info.picocli;
}
