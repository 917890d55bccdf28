package rayo.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import rayo.geometry.AABB;
import rayo.geometry.Box;
import rayo.geometry.CollisionData;
import rayo.geometry.Cylinder;
import rayo.geometry.Disc;
import rayo.geometry.Group;
import rayo.geometry.Mesh;
import rayo.geometry.Plane;
import rayo.geometry.Primitive;
import rayo.geometry.Ray;
import rayo.geometry.Rectangle;
import rayo.geometry.Sphere;
import rayo.geometry.TestMeshes;
import rayo.geometry.Triangle;
import rayo.math.EulerAngles;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The scene's two-level hierarchy against brute force: on scenes of every primitive type,
 * instanced meshes, groups and planes, the closest hit equals the nearest over all objects
 * asked one by one, with the same object and triangle, and visibility equals "no object
 * blocks the segment".
 */
public class SceneBruteForceTest {

    /** For JUnit (public: rayo.io's tests call its checks). */
    public SceneBruteForceTest() {
    }

    private static final int RAYS = 3000;

    @Test
    void aSceneOfEveryPrimitiveEqualsBruteForce() {
        check(randomScene(150, true, 1), 11);
    }

    @Test
    void aSceneOfManyMeshInstancesEqualsBruteForce() {
        check(randomScene(400, false, 2), 12);
    }

    /**
     * Meshes placed as they are (identity transform, as every object of an OBJ file) go into
     * the aggregate's one tree over their triangles; here 150 of them (so leaf entries carry an
     * 8-bit part), one added twice, one of only degenerate triangles, beside instanced meshes,
     * spheres and a plane in the other tree. Ties between the copy and its original are
     * allowed by {@link #check}; everything else must name the same object and triangle. The
     * same with the triangles' corners copied into the one tree's leaves.
     */
    @ParameterizedTest(name = "corners copied into the leaves: {0}")
    @ValueSource(booleans = {false, true})
    void meshesPlacedAsTheyAreShareOneTreeAndEqualBruteForce(boolean copyCorners) {
        SplittableRandom r = new SplittableRandom(7);
        Mesh ball = TestMeshes.sphere(6, 12, 1);
        Mesh sheet = TestMeshes.grid(5, (i, j) -> 0.4 * Math.sin(2.0 * i) * Math.cos(3.0 * j / 5));
        Scene.Builder builder = Scene.builder().add(new Plane(Vector3.UNIT_Z, Transform.translation(new Vector3(0, 0, -21))))
                .copyCornersIntoLeaves(copyCorners);
        Mesh first = null;
        for (int i = 0; i < 150; i++) {
            Transform t = Transform.trs(new Vector3(40 * r.nextDouble() - 20, 40 * r.nextDouble() - 20,
                    40 * r.nextDouble() - 20), EulerAngles.ofDegrees(360 * r.nextDouble(), 0, 0),
                    new Vector3(0.5 + r.nextDouble(), 0.5 + r.nextDouble(), 0.5 + r.nextDouble()));
            Mesh asIs = baked(i % 2 == 0 ? ball : sheet, t);
            first = first == null ? asIs : first;
            builder.add(asIs);
            if (i % 10 == 0) {
                builder.add(ball.withTransform(t.compose(Transform.translation(new Vector3(2, 0, 0)))));
                builder.add(new Sphere(0.6, t.compose(Transform.translation(new Vector3(0, 2, 0)))));
            }
        }
        builder.add(first); // the same mesh again: ties with itself
        builder.add(new Mesh(new double[] {0, 0, 0, 1, 1, 1, 2, 2, 2}, new int[] {0, 1, 2}));
        check(builder.build(), 17); // (AggregateTest checks that these meshes do go in one tree)
    }

    /** {@code mesh} with {@code t} applied to its vertices: a mesh placed as it is, like an OBJ object. */
    private static Mesh baked(Mesh mesh, Transform t) {
        double[] p = new double[3 * mesh.getVertexCount()];
        for (int v = 0; v < mesh.getVertexCount(); v++) {
            Vector3 x = t.transformPoint(mesh.getVertex(v));
            p[3 * v] = x.x();
            p[3 * v + 1] = x.y();
            p[3 * v + 2] = x.z();
        }
        int[] tri = new int[3 * mesh.getTriangleCount()];
        for (int i = 0; i < mesh.getTriangleCount(); i++) {
            for (int c = 0; c < 3; c++) {
                tri[3 * i + c] = mesh.getTriangleVertex(i, c);
            }
        }
        return new Mesh(p, tri);
    }

    @Test
    void aSceneWithoutPlanesOrWithOnlyPlanesEqualsBruteForce() {
        check(randomScene(60, false, 3), 13);
        Scene planes = Scene.builder().add(new Plane(Vector3.UNIT_Z))
                .add(new Plane(new Vector3(1, 1, 0), Transform.translation(new Vector3(3, 0, 0)))).build();
        check(planes, 14);
    }

    /** A student's primitive that answers by asking a scene of its own: a query inside a query. */
    static final class SceneInside extends Primitive {
        private final Scene inner;

        SceneInside(Scene inner, Transform transform) {
            super(transform);
            this.inner = inner;
        }

        @Override
        protected CollisionData localCheckCollision(Ray localRay) {
            CollisionData hit = inner.intersect(localRay);
            return hit.isHit() ? new CollisionData(this, hit.getT(), hit.getNormal()) : CollisionData.noCollision();
        }

        @Override
        public AABB getLocalBounds() {
            return inner.getBounds();
        }
    }

    @Test
    @Timeout(60) // sharing the walk's stack with the inner query loops forever: fail, do not hang
    void aPrimitiveThatQueriesASceneInsideASceneQueryGetsTheRightAnswers() {
        Scene inner = randomScene(30, false, 5);
        Scene.Builder outer = Scene.builder();
        SplittableRandom r = new SplittableRandom(6);
        for (int i = 0; i < 40; i++) {
            outer.add(new SceneInside(inner, Transform.trs(new Vector3(200 * r.nextDouble(), 200 * r.nextDouble(), 0),
                    EulerAngles.ofDegrees(360 * r.nextDouble(), 0, 0), new Vector3(1, 1, 1))));
        }
        check(outer.build(), 15);
    }

    @Test
    void anEmptySceneIsValidAndNothingIsHit() {
        Scene empty = Scene.builder().build();
        Ray ray = new Ray(Vector3.ZERO, Vector3.UNIT_X);
        assertFalse(empty.intersect(ray).isHit());
        assertEquals(Double.POSITIVE_INFINITY, empty.hitDistance(ray));
        assertFalse(empty.intersects(ray));
        assertTrue(empty.visible(Vector3.ZERO, Vector3.UNIT_X));
        assertEquals(0, empty.traversalCost(ray));
        assertEquals(0, empty.occlusionCost(ray));
        assertEquals(0, empty.getObjectCount());
        assertEquals(null, empty.getBounds());
    }

    /**
     * The any-hit query's work: on a ray that misses everything, and on a segment that ends
     * before everything, the any-hit and closest-hit walks enter the same boxes (no hit stops
     * or culls either), so they cost the same; a blocked segment walks down to a triangle.
     * Both with the spheres' triangles in the scene's one tree (meshes placed as they are) and
     * as instances in the tree of objects.
     */
    @ParameterizedTest(name = "instances: {0}")
    @ValueSource(booleans = {false, true})
    void theOcclusionCostCountsTheAnyHitWalk(boolean instances) {
        Mesh sphere = TestMeshes.sphere(8, 16, 1);
        Scene.Builder builder = Scene.builder();
        for (int i = 0; i < 64; i++) {
            Vector3 at = new Vector3(3 * (i % 8), 3 * (i / 8), 0);
            builder.add(instances ? sphere.withTransform(Transform.translation(at)) : baked(sphere, Transform.translation(at)));
        }
        Scene scene = builder.build();
        Ray miss = new Ray(new Vector3(-5, 1.5, 0), new Vector3(1, 0, 0));
        assertFalse(scene.intersects(miss));
        assertTrue(scene.traversalCost(miss) > 8, "the miss enters the scene's boxes");
        assertEquals(scene.traversalCost(miss), scene.occlusionCost(miss), "a miss walks the same boxes");
        Ray shortSegment = new Ray(new Vector3(-5, 0.01, 0.02), new Vector3(1, 0, 0), 1);
        assertFalse(scene.intersects(shortSegment));
        assertEquals(scene.traversalCost(shortSegment), scene.occlusionCost(shortSegment));
        Ray row = new Ray(new Vector3(-5, 0.01, 0.02), new Vector3(1, 0, 0));
        assertTrue(scene.intersects(row));
        assertTrue(scene.occlusionCost(row) > scene.occlusionCost(shortSegment) + 1,
                "a blocked segment walks down to the triangle it hits");
        // 64 copies of one triangle: the closest hit tests them all (each could be the nearer),
        // the any hit stops at the first.
        int[] copies = new int[3 * 64];
        for (int k = 0; k < copies.length; k++) {
            copies[k] = k % 3;
        }
        Scene stack = Scene.builder().add(new Mesh(new double[] {0, -1, -1, 0, 2, -1, 0, -1, 2}, copies)).build();
        Ray through = new Ray(new Vector3(-5, 0.01, 0.02), new Vector3(1, 0, 0));
        assertTrue(stack.occlusionCost(through) + 32 < stack.traversalCost(through),
                "any hit " + stack.occlusionCost(through) + ", closest hit " + stack.traversalCost(through));
    }

    @Test
    void raysStartingInsideObjectsGetTheExitHit() {
        Scene scene = Scene.builder().add(new Sphere(2)).add(new Box(new Vector3(1, 1, 1),
                Transform.translation(new Vector3(10, 0, 0)))).build();
        CollisionData fromCentre = scene.intersect(new Ray(Vector3.ZERO, Vector3.UNIT_X));
        assertEquals(2, fromCentre.getT(), 1e-15);
        assertEquals(0, fromCentre.getObjectIndex());
        assertFalse(fromCentre.isFrontFace());
        CollisionData insideBox = scene.intersect(new Ray(new Vector3(10, 0, 0), Vector3.UNIT_X));
        assertEquals(0.5, insideBox.getT(), 1e-15);
        assertEquals(1, insideBox.getObjectIndex());
    }

    @Test
    void manyThreadsGetTheSameAnswersAsOne() throws Exception {
        Scene scene = randomScene(200, true, 4);
        List<Ray> rays = rays(scene, 2000, 44);
        double[] expected = rays.stream().mapToDouble(scene::hitDistance).toArray();
        ExecutorService pool = Executors.newFixedThreadPool(4);
        try {
            List<Future<double[]>> results = new ArrayList<>();
            for (int k = 0; k < 8; k++) {
                results.add(pool.submit(() -> rays.stream().mapToDouble(r -> scene.intersect(r).getT()).toArray()));
            }
            for (Future<double[]> f : results) {
                double[] got = f.get();
                for (int i = 0; i < got.length; i++) {
                    assertEquals(expected[i], got[i], "ray " + i);
                }
            }
        } finally {
            pool.shutdown();
        }
    }

    @Test
    void theBundledScenesEqualBruteForce() throws java.io.IOException {
        for (String name : new String[] {"showcase.json", "meshes.json"}) {
            Scene scene = Scene.load(java.nio.file.Path.of("scenes", name));
            check(scene, cameraAndRandomRays(scene, 1500, 21));
        }
    }

    /**
     * Rays for a bundled scene: a grid of its camera's primary rays (what a picture asks) and
     * as many random rays through its bounds.
     */
    public static List<Ray> cameraAndRandomRays(Scene scene, int count, long seed) {
        List<Ray> rays = new ArrayList<>(rays(scene, count / 2, seed));
        Camera camera = scene.getCamera().orElseThrow();
        int side = (int) Math.ceil(Math.sqrt(count / 2.0));
        for (int y = 0; y < side; y++) {
            for (int x = 0; x < side; x++) {
                rays.add(camera.ray((x + 0.5) * 800.0 / side, (y + 0.5) * 600.0 / side, 800, 600));
            }
        }
        return rays;
    }

    private static void check(Scene scene, long seed) {
        check(scene, rays(scene, RAYS, seed));
    }

    /**
     * Asserts that on every ray the scene's closest hit, distance, any-hit answer and
     * visibility equal those of asking every object one by one, with the same object (and
     * triangle) unless two objects tie.
     */
    public static void check(Scene scene, List<Ray> rays) {
        int hits = 0, blocked = 0;
        for (int k = 0; k < rays.size(); k++) {
            Ray ray = rays.get(k);
            double expected = Double.POSITIVE_INFINITY;
            int expectedObject = -1, ties = 0;
            boolean anyBlocks = false;
            for (int i = 0; i < scene.getObjectCount(); i++) {
                Primitive p = scene.getObject(i).primitive();
                double t = p.hitDistance(ray);
                anyBlocks |= p.intersects(ray);
                if (t < expected) {
                    expected = t;
                    expectedObject = i;
                    ties = 0;
                } else if (t == expected && t != Double.POSITIVE_INFINITY) {
                    ties++;
                }
            }
            CollisionData hit = scene.intersect(ray);
            if (hit.getT() != expected) {
                fail("ray " + k + " " + ray + ": scene t = " + hit.getT() + ", brute force t = " + expected
                        + " (object " + expectedObject + ")");
            }
            assertEquals(expected, scene.hitDistance(ray), "hitDistance agrees with intersect");
            assertEquals(anyBlocks, scene.intersects(ray), () -> "any-hit, " + ray);
            if (hit.isHit()) {
                hits++;
                if (ties == 0) {
                    assertEquals(expectedObject, hit.getObjectIndex(), () -> "object index, " + ray);
                    CollisionData direct = scene.getObject(expectedObject).primitive().checkCollision(ray);
                    assertEquals(direct.getPoint(), hit.getPoint());
                    assertEquals(direct.getNormal(), hit.getNormal());
                    if (direct.hasBarycentrics()) {
                        assertEquals(direct.getTriangleIndex(), hit.getTriangleIndex());
                    }
                }
            }
            if (anyBlocks) {
                blocked++;
            }
            Vector3 x = ray.getPosition(), y = ray.pointAt(Math.min(3, ray.getMaxDistance()));
            boolean segmentBlocked = false;
            for (int i = 0; i < scene.getObjectCount(); i++) {
                segmentBlocked |= !scene.getObject(i).primitive().visible(x, y);
            }
            assertEquals(!segmentBlocked, scene.visible(x, y), () -> "V(x, y) for " + x + ", " + y);
        }
        assertTrue(hits > rays.size() / 10, "enough hits to test something: " + hits);
        assertTrue(blocked >= hits);
    }

    private static List<Ray> rays(Scene scene, int count, long seed) {
        AABB b = scene.getBounds();
        Vector3 min = b == null ? new Vector3(-5, -5, -5) : b.getMin(), max = b == null ? new Vector3(5, 5, 5) : b.getMax();
        Vector3 size = max.subtract(min);
        SplittableRandom r = new SplittableRandom(seed);
        List<Ray> rays = new ArrayList<>();
        for (int k = 0; k < count; k++) {
            Vector3 from = point(r, min.subtract(size.scale(0.2)), size.scale(1.4));
            Vector3 to = point(r, min, size);
            Vector3 d = to.subtract(from);
            if (k % 7 == 0) {
                int axis = r.nextInt(3);
                d = axis == 0 ? Vector3.UNIT_X : axis == 1 ? Vector3.UNIT_Y : Vector3.UNIT_Z;
            }
            double max0 = k % 5 == 0 ? r.nextDouble() * size.magnitude() : Double.POSITIVE_INFINITY;
            rays.add(new Ray(from, d.scale(0.5 + r.nextDouble()), max0));
        }
        return rays;
    }

    private static Vector3 point(SplittableRandom r, Vector3 min, Vector3 size) {
        return new Vector3(min.x() + size.x() * r.nextDouble(), min.y() + size.y() * r.nextDouble(),
                min.z() + size.z() * r.nextDouble());
    }

    /** Objects of every type at random TRS placements in a 40-unit cube, meshes instanced. */
    static Scene randomScene(int objects, boolean planes, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        Mesh ball = TestMeshes.sphere(8, 16, 1);
        // A wavy 6 × 6 sheet: not flat, not closed.
        Mesh sheet = TestMeshes.grid(6, (i, j) -> 0.6 * Math.sin(3.0 * i / 6) * Math.cos(2.0 * j / 6));
        Scene.Builder builder = Scene.builder();
        if (planes) {
            builder.add(new Plane(Vector3.UNIT_Z, Transform.translation(new Vector3(0, 0, -21))));
        }
        for (int i = 0; i < objects; i++) {
            Transform t = Transform.trs(new Vector3(40 * r.nextDouble() - 20, 40 * r.nextDouble() - 20,
                    40 * r.nextDouble() - 20), EulerAngles.ofDegrees(360 * r.nextDouble(), 180 * r.nextDouble() - 90,
                    360 * r.nextDouble()), new Vector3(0.5 + r.nextDouble(), 0.5 + r.nextDouble(), 0.5 + 2 * r.nextDouble()));
            Primitive p = switch (r.nextInt(planes ? 10 : 3)) {
                case 0 -> ball.withTransform(t);
                case 1 -> sheet.withTransform(t);
                case 2 -> new Sphere(1 + r.nextDouble(), t);
                case 3 -> new Box(new Vector3(1, 2, 0.5), t);
                case 4 -> new Cylinder(0.7, 2, r.nextBoolean(), t);
                case 5 -> new Disc(1.2, t);
                case 6 -> new Rectangle(2, 1, t);
                case 7 -> new Triangle(new Vector3(0, 0, 0), new Vector3(2, 0, 0), new Vector3(0, 2, 1), t);
                case 8 -> new Group(t, new Sphere(0.5, Transform.translation(new Vector3(1, 0, 0))),
                        ball.withTransform(Transform.translation(new Vector3(-1, 0, 0))));
                default -> new AABB(t.transformPoint(Vector3.ZERO), t.transformPoint(Vector3.ZERO).add(new Vector3(1, 1, 1)));
            };
            builder.add(p);
        }
        return builder.build();
    }
}
