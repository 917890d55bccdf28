/**
 * Reading geometry from files: the Wavefront OBJ reader {@link rayo.io.ObjReader}, which turns
 * each object of a file into a {@link rayo.geometry.Mesh}, and {@link rayo.io.LectureScene},
 * the deterministic generator of the lecture's 1278-object scene used by the benchmarks.
 *
 * <h2>Conventions</h2>
 * Files are read whole and parsed from bytes; nothing but the JDK is used. Every problem is an
 * exception naming the file and line ({@link rayo.io.ObjFormatException}), never a
 * half-loaded result. The reader keeps OBJ's coordinates as they are (no axis swap, no
 * scaling) and its triangles in file order.
 */
package rayo.io;
