/**
 * Rays and primitives (Clase 2, "Intersecciones"): the lecture's {@link rayo.geometry.Ray},
 * {@link rayo.geometry.CollisionData} and {@link rayo.geometry.Primitive}, and the shapes
 * plane, sphere, disc, rectangle (finite plane), cylinder, triangle, box, AABB and mesh,
 * with hierarchies ({@link rayo.geometry.Group}) and the visibility function
 * ({@link rayo.geometry.Visibility}).
 *
 * <h2>Local space</h2>
 * Every primitive is defined at the origin, without rotation, and placed by its TRS
 * {@link rayo.math.Transform}. A world ray is moved into local space with the precomputed
 * inverse and is not renormalised there, so the ray parameter {@code t} of a hit is the same
 * in both spaces and the world point is simply {@code o + t·d}. Normals come back by the
 * inverse transpose, tangents by the matrix.
 *
 * <h2>Two forms of every query</h2>
 * {@link rayo.geometry.Primitive#checkCollision(Ray)} returns the full result: point,
 * normal, tangent, UV. {@link rayo.geometry.Primitive#hitDistance(Ray)} returns only the
 * nearest {@code t}; it reads the ray's components from plain fields, runs the kernel on
 * doubles and allocates nothing (per primitive, per triangle of a mesh or per child of a
 * group), which is the form for shadow rays and hot loops. Both give the same {@code t}.
 *
 * <h2>Conventions</h2>
 * A hit counts when {@code 0 < t ≤ t_max}; shapes are closed sets (a tangent ray hits);
 * normals are outward; a ray parallel to a flat shape never hits it; sizes must be positive
 * and finite. Every type is immutable and safe to share between threads.
 */
package rayo.geometry;
