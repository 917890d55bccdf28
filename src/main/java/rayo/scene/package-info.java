/**
 * Scenes: many objects, and the queries the lecture ends on — the closest hit of a ray and
 * the visibility function {@code V(x, y)} — answered through a two-level bounding volume
 * hierarchy. Also the camera and lights a renderer needs.
 */
package rayo.scene;
