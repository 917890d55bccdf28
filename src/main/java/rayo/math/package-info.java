/**
 * The algebra of the course (Clase 2, "Álgebra"): vectors, 4×4 matrices, rotations and
 * transforms, and the scalar helpers of the shading chapter.
 *
 * <h2>Value semantics</h2>
 * {@link rayo.math.Vector3}, {@link rayo.math.Vector4}, {@link rayo.math.Quaternion},
 * {@link rayo.math.EulerAngles}, {@link rayo.math.Matrix4} and {@link rayo.math.Transform}
 * are immutable: every operation returns a new value, so a vector or matrix shared between
 * two owners can never be changed behind either's back. For vectors and quaternions used
 * right away, the JIT's escape analysis removes the allocation (the benchmarks in
 * {@code docs/benchmarks.md} measure 0 bytes per operation). A matrix result is a
 * {@code double[16]} that the JIT does not remove (the kernels are too large to inline), so
 * hot loops use {@link rayo.math.FlatMatrix4}: the same kernels on caller-owned
 * {@code double[16]} arrays, writing only the array named {@code dest}.
 *
 * <h2>Finite by construction</h2>
 * Every value type refuses NaN and infinite components when it is built, with an
 * {@link java.lang.IllegalArgumentException} that names the component. An operation whose
 * exact result cannot be represented (overflow, normalising the zero vector, inverting a
 * singular matrix) throws an {@link java.lang.ArithmeticException} that names the
 * operation. So no NaN or infinity ever appears in a result.
 *
 * <h2>Conventions</h2>
 * Right-handed coordinates, angles in radians, column vectors: a matrix acts on the vector
 * to its right, {@code M·v}, and {@code T·R·S·v} scales first and translates last. Matrices
 * are stored row-major: entry (row r, column c) lives at index {@code 4·r + c}.
 */
package rayo.math;
