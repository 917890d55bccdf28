package rayo.scene;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.ServiceLoader;
import rayo.geometry.AABB;
import rayo.geometry.Aggregate;
import rayo.geometry.CollisionData;
import rayo.geometry.Group;
import rayo.geometry.Mesh;
import rayo.geometry.Primitive;
import rayo.geometry.Ray;
import rayo.geometry.RayBatch;
import rayo.geometry.Visibility;
import rayo.image.Color;
import rayo.math.Vector3;

/**
 * A scene: objects, and optionally a camera and lights for the renderer. Answers the two
 * queries of the lecture: the closest hit of a ray ({@link #intersect(Ray)}) and the
 * visibility function {@code V(x, y)} ({@link #visible(Vector3, Vector3)}).
 *
 * <p>The queries run through a two-level bounding volume hierarchy: an {@link Aggregate}
 * over the objects' world boxes, and inside each {@link Mesh} a hierarchy over its
 * triangles in its local space, shared by the instances of that mesh. Planes stay out of
 * the tree and are tested on every ray.
 *
 * <p>Immutable once built, and safe to query from many threads at once.
 */
public final class Scene {

    private final SceneObject[] objects;
    private final Camera camera;
    private final List<PointLight> lights;
    private final Aggregate aggregate;
    private final boolean copiesCorners;

    private Scene(Builder builder) {
        this.objects = builder.objects.toArray(new SceneObject[0]);
        Scene source = builder.source;
        if (source != null && samePrimitives(source.objects, objects)) {
            // toBuilder() with the objects as they were: the source's hierarchies serve as they are.
            this.aggregate = source.aggregate.withCornersCopiedIntoLeaves(builder.copyCornersIntoLeaves);
        } else {
            List<Primitive> primitives = new ArrayList<>(objects.length);
            for (SceneObject object : objects) {
                primitives.add(object.primitive());
            }
            this.aggregate = new Aggregate(primitives, builder.copyCornersIntoLeaves);
        }
        this.copiesCorners = builder.copyCornersIntoLeaves;
        this.camera = builder.camera;
        this.lights = List.copyOf(builder.lights);
    }

    /** Whether both arrays hold the same primitives (the same instances) in the same order: what the aggregate depends on. */
    private static boolean samePrimitives(SceneObject[] a, SceneObject[] b) {
        if (a.length != b.length) {
            return false;
        }
        for (int i = 0; i < a.length; i++) {
            if (a[i].primitive() != b[i].primitive()) {
                return false;
            }
        }
        return true;
    }

    /**
     * The scene in {@code file}: a JSON scene file ({@code docs/scene-format.md}, read by
     * {@link rayo.io.SceneReader}), or a Wavefront OBJ file ({@link rayo.io.ObjReader}, smooth
     * normals where the file has none), in which each {@code o} or {@code g} becomes one
     * object, in file order, named after it, in {@link SceneObject#DEFAULT_COLOR}; an OBJ
     * scene has no camera and no lights. Files whose name ends in {@code .obj} (any case)
     * are read as OBJ, all others as JSON.
     *
     * @param file the scene file
     * @return the scene
     * @throws NullPointerException if {@code file} is null
     * @throws IOException if the file cannot be read, or is malformed; the message names the
     *     file and the line (OBJ) or JSON path (scene file) of the problem
     * @throws IllegalStateException for a JSON file, if jackson-databind is not readable (the
     *     message gives the {@code requires} line the program's {@code module-info.java}
     *     needs); OBJ files need nothing but the JDK
     */
    public static Scene load(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        SceneFileReader reader = FileReaders.READER.orElseThrow(() -> new IllegalStateException("no scene file reader: "
                + "the rayo.io service rayo.io.SceneFileFormats is missing (is the rayo jar whole?)"));
        return reader.read(file);
    }

    /**
     * The file reader, found once: {@code rayo.io}'s, through the service that keeps this
     * package from importing it (see {@link SceneFileReader}).
     */
    private static final class FileReaders {
        static final Optional<SceneFileReader> READER =
                ServiceLoader.load(SceneFileReader.class, Scene.class.getClassLoader()).findFirst();
    }

    /**
     * A builder for a scene made in code.
     *
     * @return an empty builder: no objects, no camera, no lights
     */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * Whether this scene was built with {@link Builder#copyCornersIntoLeaves}: its one tree then
     * holds its own copy of the corners of the meshes placed as they are (a scene with none,
     * only instances and other shapes, has nothing to copy).
     *
     * @return true when the builder asked for the corners in the leaves
     */
    public boolean copiesCornersIntoLeaves() {
        return copiesCorners;
    }

    /**
     * A builder pre-filled with this scene's objects (in order), camera, lights and
     * {@link Builder#copyCornersIntoLeaves} setting, to make a scene with more:
     * {@code Scene.load(file).toBuilder().add(myTorus).build()}. The scene itself does not
     * change; the objects are shared, not copied (they are immutable). A scene built from the
     * builder with the same objects (a new camera, new lights, another
     * {@link Builder#copyCornersIntoLeaves} setting) shares this scene's hierarchies instead of
     * building them again.
     *
     * @return a new builder holding everything this scene holds
     */
    public Builder toBuilder() {
        Builder builder = new Builder();
        builder.objects.addAll(List.of(objects));
        builder.lights.addAll(lights);
        builder.camera = camera;
        builder.copyCornersIntoLeaves = copiesCorners;
        builder.source = this;
        return builder;
    }

    /**
     * The closest hit of {@code ray} in the scene ({@code 0 < t ≤ t_max}), labelled with the
     * object's index ({@link CollisionData#getObjectIndex()}), or
     * {@link CollisionData#noCollision()}.
     *
     * @param ray the ray in world space; its maximum distance {@code t_max} bounds the hits
     *     that count
     * @return the nearest hit, its point, normals and UV in world space, with the index of the
     *     object hit; or {@link CollisionData#noCollision()}
     * @throws NullPointerException if {@code ray} is null
     */
    public CollisionData intersect(Ray ray) {
        return aggregate.intersect(Objects.requireNonNull(ray, "ray"));
    }

    /**
     * The {@code t} of the closest hit of {@code ray}: {@code intersect(ray).getT()}, without
     * building the result, allocation-free.
     *
     * @param ray the ray in world space; only hits with {@code 0 < t ≤ t_max} (its maximum
     *     distance) count
     * @return the nearest hit's {@code t}, in units of the ray's direction (world units for a
     *     unit direction), or {@link Double#POSITIVE_INFINITY} for a miss
     * @throws NullPointerException if {@code ray} is null
     */
    public double hitDistance(Ray ray) {
        return aggregate.hitDistance(Objects.requireNonNull(ray, "ray"));
    }

    /**
     * The closest hits of every ray of {@code batch}, written into it: the same answers as
     * {@link #intersect(Ray)} ray by ray, without allocating. Read them with
     * {@link RayBatch#getT(int)}, {@link RayBatch#getObjectIndex(int)} and the rest, or as a
     * {@link CollisionData} with {@link #collisionData(RayBatch, int)}.
     *
     * @param batch the rays, in world space, each bounded by its own maximum distance; their
     *     answers are written into it, overwriting any earlier ones
     * @throws NullPointerException if {@code batch} is null
     */
    public void intersect(RayBatch batch) {
        aggregate.intersect(Objects.requireNonNull(batch, "batch"));
    }

    /**
     * For every ray of {@code batch}, whether anything lies on it at {@code 0 < t ≤ t_max}
     * ({@link RayBatch#isHit(int)}): the any-hit query of {@link #intersects(Ray)}, ray by ray.
     * A blocked ray reads {@code t = 0} and object 0 (any hit does not say what blocks it).
     *
     * @param batch the rays, in world space, each bounded by its own maximum distance (for a
     *     shadow ray, the distance to the light); their answers are written into it
     * @throws NullPointerException if {@code batch} is null
     */
    public void intersects(RayBatch batch) {
        aggregate.intersects(Objects.requireNonNull(batch, "batch"));
    }

    /**
     * The full hit of ray {@code i} of {@code batch} after {@link #intersect(RayBatch)}, equal
     * to {@code intersect(batch.getRay(i))}; built from what the walk found, without a second walk
     * for a mesh.
     *
     * @param batch a batch this scene last answered with {@link #intersect(RayBatch)}
     * @param i the ray's index in the batch, {@code 0..batch.size() − 1}
     * @return the hit, with its object index, or {@link CollisionData#noCollision()}
     * @throws NullPointerException if {@code batch} is null
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     */
    public CollisionData collisionData(RayBatch batch, int i) {
        return aggregate.collisionData(Objects.requireNonNull(batch, "batch"), i);
    }

    /**
     * Whether anything lies on {@code ray} at {@code 0 < t ≤ t_max}: the any-hit (shadow)
     * query, which stops at the first object found hit instead of searching for the nearest.
     *
     * @param ray the ray in world space; its maximum distance {@code t_max} (for a shadow ray,
     *     the distance to the light) bounds the segment tested
     * @return true when some object is hit on the segment
     * @throws NullPointerException if {@code ray} is null
     */
    public boolean intersects(Ray ray) {
        return aggregate.intersects(Objects.requireNonNull(ray, "ray"));
    }

    /**
     * The lecture's visibility function {@code V(x, y)}: whether nothing of the scene blocks
     * the open segment between {@code x} and {@code y} (shortened at both ends as
     * {@link Visibility} explains).
     *
     * @param x one end of the segment, a world point
     * @param y the other end, a world point
     * @return true when nothing lies on the segment shortened by
     *     {@code δ = EPSILON·max(1, |x|∞, |y|∞)} at both ends (also when the points are closer
     *     than {@code 2δ}); V(x, y) = 1
     * @throws NullPointerException if {@code x} or {@code y} is null
     */
    public boolean visible(Vector3 x, Vector3 y) {
        Ray shadow = Visibility.shadowRay(x, y);
        return shadow == null || !intersects(shadow);
    }

    /**
     * {@code V(x, y)} from a hit {@code x} of this scene: whether nothing blocks the shadow ray
     * {@code x.spawnRayTo(y)}, which starts just outside the hit's error bound
     * ({@link CollisionData#getPointError()}), so the surface hit never shadows itself and no
     * epsilon is involved at that end; see {@link Visibility}.
     *
     * @param x a hit returned by {@link #intersect(Ray)}
     * @param y the other end, in world space (a light's position)
     * @return true when the segment is clear
     * @throws IllegalStateException if {@code x} is a miss or a local result
     * @throws IllegalArgumentException if {@code y} is the offset origin itself
     * @throws NullPointerException if {@code x} or {@code y} is null
     */
    public boolean visible(CollisionData x, Vector3 y) {
        return !intersects(x.spawnRayTo(Objects.requireNonNull(y, "y")));
    }

    /**
     * How much work the closest-hit query of {@code ray} does: bounding boxes tested plus
     * primitives (objects and triangles) tested. The renderer's heat map shows it per pixel.
     *
     * @param ray the ray in world space; its maximum distance bounds the walk as it bounds the
     *     hit
     * @return the work count: the scene hierarchy's boxes tested, plus for each object tested
     *     its own boxes and triangles (a mesh) or 1 (any other object); 0 for an empty scene
     * @throws NullPointerException if {@code ray} is null
     */
    public int traversalCost(Ray ray) {
        return aggregate.traversalCost(Objects.requireNonNull(ray, "ray"));
    }

    /**
     * How much work the any-hit query {@link #intersects} does on {@code ray}, counted as
     * {@link #traversalCost} counts it; the walk stops at the first hit it finds.
     *
     * @param ray the segment in world space; its maximum distance bounds it
     * @return the work count, 0 for an empty scene
     * @throws NullPointerException if {@code ray} is null
     */
    public int occlusionCost(Ray ray) {
        return aggregate.occlusionCost(Objects.requireNonNull(ray, "ray"));
    }

    /**
     * The number of objects.
     *
     * @return how many objects the scene has (a mesh or a group counts as one)
     */
    public int getObjectCount() {
        return objects.length;
    }

    /**
     * Object {@code index}, in the order the objects were added (file order for a loaded scene).
     *
     * @param index the object's index, as {@link CollisionData#getObjectIndex()} gives it
     * @return the object
     * @throws IndexOutOfBoundsException if there is no object {@code index}
     */
    public SceneObject getObject(int index) {
        if (index < 0 || index >= objects.length) {
            throw new IndexOutOfBoundsException("object " + index + " of 0.." + (objects.length - 1));
        }
        return objects[index];
    }

    /**
     * The objects, in order.
     *
     * @return an unmodifiable list of the objects
     */
    public List<SceneObject> getObjects() {
        return List.of(objects);
    }

    /**
     * The camera, if the scene has one.
     *
     * @return the camera, or empty (an OBJ scene, or a scene file or builder without one)
     */
    public Optional<Camera> getCamera() {
        return Optional.ofNullable(camera);
    }

    /**
     * The lights, in order (possibly none).
     *
     * @return an unmodifiable list of the lights
     */
    public List<PointLight> getLights() {
        return lights;
    }

    /**
     * The number of triangles in the scene's meshes (those inside groups too).
     *
     * @return the triangles of every mesh instance, each instance counted
     */
    public long getTriangleCount() {
        long count = 0;
        for (SceneObject object : objects) {
            count += triangles(object.primitive());
        }
        return count;
    }

    /** The triangles of a mesh, or of the meshes inside a group, however deep. */
    private static long triangles(Primitive primitive) {
        if (primitive instanceof Mesh mesh) {
            return mesh.getTriangleCount();
        }
        long count = 0;
        if (primitive instanceof Group group) {
            for (Primitive child : group.getChildren()) {
                count += triangles(child);
            }
        }
        return count;
    }

    /**
     * The world box around every bounded object (planes left out).
     *
     * @return the box, or null for a scene of planes only or of no objects
     */
    public AABB getBounds() {
        AABB bounds = null;
        for (SceneObject object : objects) {
            AABB b = object.primitive().getWorldBounds();
            if (b.isBounded()) {
                bounds = bounds == null ? b : bounds.union(b);
            }
        }
        return bounds;
    }

    @Override
    public String toString() {
        return "Scene[" + objects.length + " objects, " + getTriangleCount() + " triangles, " + lights.size()
                + " lights]";
    }

    /** Collects objects, camera and lights, then {@link #build()}s an immutable scene. */
    public static final class Builder {

        private final List<SceneObject> objects = new ArrayList<>();
        private final List<PointLight> lights = new ArrayList<>();
        private Camera camera;
        private boolean copyCornersIntoLeaves;
        /** The scene this builder was made from ({@link Scene#toBuilder}), whose hierarchies a build with the same primitives shares. */
        private Scene source;

        private Builder() {
        }

        /**
         * Adds {@code primitive} as the next object, named "object N", in the default colour.
         *
         * @param primitive the object's geometry
         * @return this builder
         */
        public Builder add(Primitive primitive) {
            return add(new SceneObject("object " + objects.size(), primitive, SceneObject.DEFAULT_COLOR));
        }

        /**
         * Adds {@code primitive} as the next object with the given name and colour.
         *
         * @param name the object's name
         * @param primitive its geometry
         * @param color its albedo, each channel in {@code [0, 1]}
         * @return this builder
         * @throws IllegalArgumentException if a channel of {@code color} is outside {@code [0, 1]}
         */
        public Builder add(String name, Primitive primitive, Color color) {
            return add(new SceneObject(name, primitive, color));
        }

        /**
         * Adds {@code object} as the next object.
         *
         * @param object the object
         * @return this builder
         */
        public Builder add(SceneObject object) {
            objects.add(Objects.requireNonNull(object, "object"));
            return this;
        }

        /**
         * Sets the camera, replacing any camera set before.
         *
         * @param camera the camera
         * @return this builder
         */
        public Builder camera(Camera camera) {
            this.camera = Objects.requireNonNull(camera, "camera");
            return this;
        }

        /**
         * Adds a light.
         *
         * @param light the light
         * @return this builder
         */
        public Builder light(PointLight light) {
            lights.add(Objects.requireNonNull(light, "light"));
            return this;
        }

        /**
         * Whether the scene's one tree over its meshes keeps its own copy of every triangle's
         * three corners, side by side in the order of its leaves (off by default). A leaf's
         * triangles are then one sequential read from the tree instead of a lookup of their
         * vertex indices and three reads of the mesh's vertices. That costs 72 bytes a triangle
         * (the lecture scene goes from 62.0 to 134.0 bytes a triangle, meshes included). On a
         * 2-core AMD EPYC it made camera rays 1.04–1.10×, incoherent rays 1.09× and shadow
         * segments 1.10–1.11× as fast (docs/benchmarks.md, stop 19), but since the tree keeps
         * each leaf's entries right after its node (stop 28) it saves no wait the default
         * layout still has, and measured 0.85–1.09×: not worth its memory today. The answers
         * are the same bit for bit:
         * the same corners go through the same triangle test. It applies to the meshes placed as
         * they are (every object of an OBJ file); instanced meshes keep their own compact trees.
         * For a file, {@code Scene.load(file).toBuilder().copyCornersIntoLeaves(true).build()}:
         * with the same objects the new scene shares the loaded one's trees and only copies the
         * corners and the nodes' entries (30 ms on the lecture scene's 465k triangles, where
         * building the trees again takes 463–618 ms: docs/benchmarks.md, stops 20 and 28; see
         * {@link Scene#toBuilder}).
         *
         * @param copy whether to copy the corners into the tree's leaves
         * @return this builder
         */
        public Builder copyCornersIntoLeaves(boolean copy) {
            this.copyCornersIntoLeaves = copy;
            return this;
        }

        /**
         * The scene of everything added so far; the builder may go on being used.
         *
         * @return a new immutable scene
         */
        public Scene build() {
            return new Scene(this);
        }
    }
}
