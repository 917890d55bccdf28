/**
 * rayo: a ray-tracing library for computer-graphics courses.
 *
 * <p>Packages follow the architecture of the course, bottom up: {@code rayo.math}
 * (vectors, matrices, quaternions, transforms) is the base every later part stands on.
 * The module needs nothing but {@code java.base} at run time.
 */
module rayo {
    exports rayo.math;
    exports rayo.geometry;
    exports rayo.io;
    exports rayo.scene;
}
