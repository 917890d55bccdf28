package rayo.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.SplittableRandom;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;
import rayo.geometry.CollisionData;
import rayo.geometry.Mesh;
import rayo.geometry.Plane;
import rayo.geometry.Sphere;
import rayo.io.ObjReader;
import rayo.math.Transform;
import rayo.geometry.Ray;
import rayo.geometry.RayBatch;
import rayo.math.Vector3;

/**
 * The batch query answers exactly what the single-ray queries answer, ray by ray: the same
 * {@code t}, object, triangle and barycentrics, the same any-hit verdict, and
 * {@code collisionData(batch, i)} equal to {@code intersect(ray)} in every field; and a
 * mesh hit's deferred {@link CollisionData} equals the one the mesh itself computes.
 */
class RayBatchTest {

    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {"scenes/showcase.json", "scenes/meshes.json"})
    void batchAnswersEqualSingleRayAnswers(String file) throws IOException {
        Scene scene = Scene.load(Path.of(file));
        Camera camera = scene.getCamera().orElseThrow();
        SplittableRandom random = new SplittableRandom(17);
        int width = 96, height = 72;
        RayBatch batch = new RayBatch(width);
        RayBatch shadows = new RayBatch(width);
        int hits = 0;
        for (int y = 0; y < height; y++) {
            batch.clear();
            for (int x = 0; x < width; x++) {
                double jx = random.nextDouble(), jy = random.nextDouble();
                assertEquals(x, batch.add(camera.ray(x + jx, y + jy, width, height)));
            }
            scene.intersect(batch);
            shadows.clear();
            for (int x = 0; x < width; x++) {
                Ray ray = batch.getRay(x);
                CollisionData single = scene.intersect(ray);
                assertEquals(single.isHit(), batch.isHit(x));
                assertEquals(scene.hitDistance(ray), batch.getT(x));
                CollisionData fromBatch = scene.collisionData(batch, x);
                if (!single.isHit()) {
                    assertFalse(fromBatch.isHit());
                    assertEquals(-1, batch.getObjectIndex(x));
                    continue;
                }
                hits++;
                assertEquals(single.getObjectIndex(), batch.getObjectIndex(x));
                assertSame(single, fromBatch);
                if (single.hasBarycentrics() && scene.getObject(single.getObjectIndex()).primitive() instanceof rayo.geometry.Mesh) {
                    assertEquals(single.getTriangleIndex(), batch.getTriangleIndex(x));
                    assertEquals(single.getB1(), batch.getB1(x));
                    assertEquals(single.getB2(), batch.getB2(x));
                }
                shadows.add(single.spawnRayTo(scene.getLights().get(0).getPosition()));
            }
            scene.intersects(shadows);
            for (int i = 0; i < shadows.size(); i++) {
                assertEquals(scene.intersects(shadows.getRay(i)), shadows.isHit(i), "any hit, shadow ray " + i);
            }
        }
        assertTrue(hits > width * height / 4, "the views must hit often enough to test something: " + hits);
    }

    /**
     * A scene whose meshes placed as they are go through the packet walk when a batch holds a
     * camera's tile (64 rays of one octant from one eye), with a plane before the tree and a
     * sphere and an instanced mesh after it: every answer equals the single ray's, closest and
     * any hit.
     */
    @Test
    void tilesThroughThePacketWalkAnswerAsSingleRaysDo() throws IOException {
        Mesh knot = ObjReader.read(Path.of("scenes", "meshes", "knot.obj")).objects().get(0).mesh();
        Scene scene = Scene.builder().add(new Plane(Vector3.UNIT_Z, Transform.translation(new Vector3(0, 0, -1.2))))
                .add(knot).add(new Sphere(0.6, Transform.translation(new Vector3(1.5, -1, 0.4))))
                .add(knot.withTransform(Transform.translation(new Vector3(-2.5, 1, 0.3)))).build();
        Camera camera = new Camera(new Vector3(0.7, -7, 3.5), new Vector3(0, 0, 0), Vector3.UNIT_Z, Math.toRadians(40));
        int width = 64, height = 48, hits = 0, triangles = 0;
        RayBatch batch = new RayBatch(64);
        for (int ty = 0; ty < height; ty += 8) {
            for (int tx = 0; tx < width; tx += 8) {
                batch.clear();
                for (int y = ty; y < ty + 8; y++) {
                    for (int x = tx; x < tx + 8; x++) {
                        batch.add(camera.ray(x + 0.5, y + 0.5, width, height));
                    }
                }
                scene.intersect(batch);
                for (int i = 0; i < batch.size(); i++) {
                    Ray ray = batch.getRay(i);
                    CollisionData single = scene.intersect(ray);
                    assertEquals(single.isHit(), batch.isHit(i), "tile " + tx + ", " + ty + ", ray " + i);
                    assertEquals(scene.hitDistance(ray), batch.getT(i));
                    if (single.isHit()) {
                        hits++;
                        assertEquals(single.getObjectIndex(), batch.getObjectIndex(i));
                        assertSame(single, scene.collisionData(batch, i));
                        if (single.hasBarycentrics()) {
                            triangles++;
                            assertEquals(single.getTriangleIndex(), batch.getTriangleIndex(i));
                            assertEquals(single.getB1(), batch.getB1(i));
                            assertEquals(single.getB2(), batch.getB2(i));
                        }
                    }
                }
                scene.intersects(batch);
                for (int i = 0; i < batch.size(); i++) {
                    assertEquals(scene.intersects(batch.getRay(i)), batch.isHit(i), "any hit, ray " + i);
                }
            }
        }
        assertTrue(hits > width * height / 2, "the view must hit often enough to test something: " + hits);
        assertTrue(triangles > width * height / 8, "and the meshes often enough: " + triangles);
    }

    @Test
    void aDeferredMeshHitEqualsTheMeshsOwnHit() throws IOException {
        Scene scene = Scene.load(Path.of("scenes/meshes.json"));
        Camera camera = scene.getCamera().orElseThrow();
        int compared = 0;
        for (int k = 0; k < 400; k++) {
            Ray ray = camera.ray(10 + k % 20 * 4.5, 10 + k / 20 * 3.3, 100, 75);
            CollisionData hit = scene.intersect(ray);
            if (!hit.isHit() || !(hit.getPrimitive() instanceof rayo.geometry.Mesh mesh)
                    || scene.getObject(hit.getObjectIndex()).primitive() != mesh) {
                continue; // (a mesh inside a group is placed by the group's transform too)
            }
            CollisionData own = mesh.checkCollision(ray.withMaxDistance(hit.getT()));
            assertTrue(own.isHit());
            assertEquals(own.getT(), hit.getT());
            assertEquals(own.getTriangleIndex(), hit.getTriangleIndex());
            assertSame(own.withObjectIndex(hit.getObjectIndex()), hit);
            compared++;
        }
        assertTrue(compared > 50, "mesh hits compared: " + compared);
    }

    @Test
    void badUseIsRefusedWithTheProblemNamed() {
        IllegalArgumentException capacity = assertThrows(IllegalArgumentException.class, () -> new RayBatch(0));
        assertTrue(capacity.getMessage().contains("at least one ray"), capacity.getMessage());
        RayBatch batch = new RayBatch(1);
        Ray ray = new Ray(Vector3.ZERO, Vector3.UNIT_X);
        batch.add(ray);
        IllegalStateException full = assertThrows(IllegalStateException.class, () -> batch.add(ray));
        assertTrue(full.getMessage().contains("full (1 rays)"), full.getMessage());
        IndexOutOfBoundsException index = assertThrows(IndexOutOfBoundsException.class, () -> batch.getT(1));
        assertTrue(index.getMessage().contains("ray 1 of a batch of 1"), index.getMessage());
        assertThrows(NullPointerException.class, () -> batch.add(null));
        assertFalse(batch.isHit(0), "a ray's answer starts as a miss");
        batch.clear();
        assertEquals(0, batch.size());
        assertThrows(IndexOutOfBoundsException.class, () -> batch.getT(0));
    }

    @Test
    void aRaysNumbersAddTheRayItself() throws IOException {
        Mesh knot = ObjReader.read(Path.of("scenes", "meshes", "knot.obj")).objects().get(0).mesh();
        Scene scene = Scene.builder().add(knot).add(new Sphere(0.8, Transform.translation(new Vector3(0, 0, 3))))
                .build();
        SplittableRandom random = new SplittableRandom(12);
        RayBatch fromRays = new RayBatch(64), fromNumbers = new RayBatch(64);
        for (int i = 0; i < 64; i++) {
            Vector3 o = new Vector3(random.nextDouble(-4, 4), random.nextDouble(-4, 4), random.nextDouble(5, 8));
            Vector3 d = new Vector3(random.nextDouble(-0.5, 0.5), random.nextDouble(-0.5, 0.5), -1).subtract(
                    new Vector3(o.x(), o.y(), 0).scale(0.15));
            double tMax = i % 5 == 0 ? random.nextDouble(1, 6) : Double.POSITIVE_INFINITY;
            Ray ray = new Ray(o, d, tMax);
            assertEquals(fromRays.add(ray), fromNumbers.add(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), tMax));
            assertEquals(ray.getPosition(), fromNumbers.getRay(i).getPosition());
            assertEquals(ray.getDirection(), fromNumbers.getRay(i).getDirection());
            assertEquals(tMax, fromNumbers.getRay(i).getMaxDistance());
        }
        scene.intersect(fromRays);
        scene.intersect(fromNumbers);
        int hits = 0;
        for (int i = 0; i < 64; i++) {
            assertEquals(fromRays.getT(i), fromNumbers.getT(i), "ray " + i);
            assertEquals(fromRays.getObjectIndex(i), fromNumbers.getObjectIndex(i), "ray " + i);
            assertEquals(fromRays.getTriangleIndex(i), fromNumbers.getTriangleIndex(i), "ray " + i);
            hits += fromNumbers.isHit(i) ? 1 : 0;
        }
        assertTrue(hits > 16 && hits < 64, "the rays must hit and miss: " + hits);
    }

    @Test
    void badNumbersAreRefusedAsTheRayWouldRefuseThem() {
        RayBatch batch = new RayBatch(1);
        double inf = Double.POSITIVE_INFINITY;
        String[][] cases = {
            {"must be finite", "0,0,0, 1,NaN,0, Infinity"},
            {"must be finite", "Infinity,0,0, 1,0,0, Infinity"},
            {"zero vector", "0,0,0, 0,0,0, Infinity"},
            {"is subnormal", "0,0,0, 1e-310,0,0, Infinity"},
            {"lies beyond", "0,0,1e305, 1,0,0, Infinity"},
            {"maximum distance must be >= 0", "0,0,0, 1,0,0, -1"},
            {"maximum distance must be >= 0", "0,0,0, 1,0,0, NaN"},
        };
        for (String[] c : cases) {
            double[] v = java.util.Arrays.stream(c[1].split(",")).map(String::trim).mapToDouble(Double::parseDouble)
                    .toArray();
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> batch.add(v[0], v[1], v[2], v[3], v[4], v[5], v[6]), c[1]);
            assertTrue(e.getMessage().contains(c[0]), c[1] + ": " + e.getMessage());
            assertEquals(0, batch.size(), "a refused ray is not added");
        }
        assertEquals(0, batch.add(0, 0, 0, 0, 0, -1, inf));
        IllegalStateException full = assertThrows(IllegalStateException.class, () -> batch.add(0, 0, 0, 1, 0, 0, inf));
        assertTrue(full.getMessage().contains("full (1 rays)"), full.getMessage());
    }

    @Test
    void aCamerasRaysAddedAsNumbersAreItsRaysBitForBit() {
        SplittableRandom random = new SplittableRandom(3);
        for (int k = 0; k < 50; k++) {
            Vector3 eye = new Vector3(random.nextDouble(-50, 50), random.nextDouble(-50, 50), random.nextDouble(-50, 50));
            Vector3 at = new Vector3(random.nextDouble(-5, 5), random.nextDouble(-5, 5), random.nextDouble(-5, 5));
            Camera camera = new Camera(eye, at, Vector3.UNIT_Z, random.nextDouble(0.1, 3));
            int width = 1 + random.nextInt(1000), height = 1 + random.nextInt(1000);
            RayBatch batch = new RayBatch(16);
            for (int i = 0; i < 16; i++) {
                double x = random.nextDouble(-1, width + 1), y = random.nextDouble(-1, height + 1);
                assertEquals(i, camera.addRay(batch, x, y, width, height));
                Ray expected = camera.ray(x, y, width, height), added = batch.getRay(i);
                assertEquals(expected.getPosition(), added.getPosition());
                // (assertEquals of doubles compares their bits: −0 is not 0 there.)
                assertEquals(expected.getDirection().x(), added.getDirection().x(), "pixel " + x + ", " + y);
                assertEquals(expected.getDirection().y(), added.getDirection().y(), "pixel " + x + ", " + y);
                assertEquals(expected.getDirection().z(), added.getDirection().z(), "pixel " + x + ", " + y);
                assertEquals(expected.getMaxDistance(), added.getMaxDistance());
            }
            assertThrows(IllegalStateException.class, () -> camera.addRay(batch, 0, 0, width, height));
            assertThrows(IllegalArgumentException.class, () -> camera.addRay(new RayBatch(1), 0, 0, 0, height));
        }
    }

    /** Every field a renderer reads, equal. */
    private static void assertSame(CollisionData expected, CollisionData actual) {
        assertEquals(expected.getT(), actual.getT());
        assertEquals(expected.getPrimitive(), actual.getPrimitive());
        assertEquals(expected.getPoint(), actual.getPoint());
        assertEquals(expected.getPointError(), actual.getPointError());
        assertEquals(expected.getNormal(), actual.getNormal());
        assertEquals(expected.getGeometricNormal(), actual.getGeometricNormal());
        assertEquals(expected.getFacingNormal(), actual.getFacingNormal());
        assertEquals(expected.getTangent(), actual.getTangent());
        assertEquals(expected.getU(), actual.getU());
        assertEquals(expected.getV(), actual.getV());
        assertEquals(expected.isFrontFace(), actual.isFrontFace());
        assertEquals(expected.getObjectIndex(), actual.getObjectIndex());
    }
}
