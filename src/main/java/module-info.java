/**
 * rayo: a ray-tracing library for computer-graphics courses.
 *
 * <p>Packages follow the architecture of the course, bottom up: {@code rayo.math}
 * (vectors, matrices, quaternions, transforms) is the base every later part stands on.
 * The core packages need nothing but {@code java.base} at run time. {@code rayo.io} reads
 * scene files with Jackson, a static requirement: a program that only uses the core
 * packages runs without it, and one that reads scene files puts jackson-databind on its
 * path (Maven does so, the dependency being compile scope).
 */
module rayo {
    requires static com.fasterxml.jackson.databind;

    exports rayo.math;
    exports rayo.geometry;
    exports rayo.io;
    exports rayo.scene;
}
