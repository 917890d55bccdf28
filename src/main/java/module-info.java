/**
 * rayo: a ray-tracing library for computer-graphics courses.
 *
 * <p>Packages follow the architecture of the course, bottom up: {@code rayo.math}
 * (vectors, matrices, quaternions, transforms) is the base every later part stands on.
 * The library packages need nothing but {@code java.base} at run time.
 *
 * <p>{@code rayo.render}, the command-line renderer, is not part of the library's API and is
 * not exported. It alone uses the optional modules below, read with {@code requires static}
 * so that a program using the library never needs them: {@code java.desktop} (ImageIO, to
 * write PNG files), {@code info.picocli} (options) and {@code me.tongfei.progressbar}. To run
 * the renderer from the module path, add them: {@code --add-modules
 * java.desktop,info.picocli,me.tongfei.progressbar}.
 */
module rayo {
    exports rayo.math;
    exports rayo.geometry;
    exports rayo.scene;

    requires static java.desktop;
    requires static info.picocli;
    requires static me.tongfei.progressbar;

    // picocli fills the command's annotated fields by reflection.
    opens rayo.render to info.picocli;
}
