package rayo.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import rayo.geometry.CollisionData;
import rayo.geometry.Ray;
import rayo.geometry.SameAnswers;
import rayo.geometry.Sphere;
import rayo.image.Color;
import rayo.math.Transform;
import rayo.math.Vector3;

/** {@link Scene#toBuilder()}: a loaded scene plus one object, without re-adding the rest. */
class SceneToBuilderTest {

    @Test
    void theBuilderHoldsEverythingAndTheSceneStaysAsItWas() throws IOException {
        Scene loaded = Scene.load(Path.of("scenes/showcase.json"));
        Sphere marker = new Sphere(0.25, Transform.translation(new Vector3(0, 0, 40)));
        Scene more = loaded.toBuilder().add("marker", marker, new Color(1, 0, 0)).light(new PointLight(
                new Vector3(0, 0, 50), 10)).build();

        assertEquals(loaded.getObjectCount() + 1, more.getObjectCount());
        for (int i = 0; i < loaded.getObjectCount(); i++) {
            assertSame(loaded.getObject(i), more.getObject(i), "object " + i + " kept, in order");
        }
        assertEquals("marker", more.getObject(loaded.getObjectCount()).name());
        assertSame(loaded.getCamera().orElseThrow(), more.getCamera().orElseThrow());
        assertEquals(loaded.getLights(), more.getLights().subList(0, loaded.getLights().size()));
        assertEquals(loaded.getLights().size() + 1, more.getLights().size());
        assertEquals(loaded.getTriangleCount(), more.getTriangleCount(), "a sphere has no triangles");

        // The new object is in the new scene's hierarchy and not in the old one.
        Ray down = new Ray(new Vector3(0, 0, 45), new Vector3(0, 0, -1));
        CollisionData hit = more.intersect(down);
        assertEquals(loaded.getObjectCount(), hit.getObjectIndex());
        assertEquals(4.75, hit.getT(), 1e-12);
        assertTrue(!loaded.intersect(down).isHit() || loaded.intersect(down).getT() > 5, "the old scene is unchanged");
        assertEquals(loaded.getObjectCount(), Scene.load(Path.of("scenes/showcase.json")).getObjectCount());
    }

    @Test
    void theCornersInTheLeavesAreOffByDefaultAndGoWithTheBuilder() {
        Scene.Builder builder = Scene.builder().add(rayo.geometry.TestMeshes.sphere(6, 12, 1));
        Scene compact = builder.build();
        Scene copied = builder.copyCornersIntoLeaves(true).build();
        assertFalse(compact.copiesCornersIntoLeaves(), "off by default");
        assertTrue(copied.copiesCornersIntoLeaves());
        assertTrue(copied.toBuilder().build().copiesCornersIntoLeaves(), "toBuilder keeps the setting");
        assertFalse(copied.toBuilder().copyCornersIntoLeaves(false).build().copiesCornersIntoLeaves());
        assertFalse(compact.toBuilder().build().copiesCornersIntoLeaves());
        Ray down = new Ray(new Vector3(0.1, 0.2, 5), new Vector3(0, 0, -1));
        assertEquals(compact.intersect(down).getT(), copied.intersect(down).getT());
        assertEquals(compact.intersect(down).getTriangleIndex(), copied.intersect(down).getTriangleIndex());
    }

    @Test
    void aLoadedSceneTakesTheCornersIntoItsLeavesWithTheSameAnswers() throws IOException {
        // A loaded scene (its meshes share one tree, a plane and spheres beside it) switched to
        // the corners in the leaves through toBuilder, which keeps its trees, against the same
        // objects built afresh with the setting.
        Scene loaded = Scene.load(Path.of("scenes/showcase.json"));
        Scene switched = loaded.toBuilder().copyCornersIntoLeaves(true).build();
        Scene.Builder fresh = Scene.builder().copyCornersIntoLeaves(true);
        for (int i = 0; i < loaded.getObjectCount(); i++) {
            fresh.add(loaded.getObject(i));
        }
        Scene built = fresh.build();
        assertTrue(switched.copiesCornersIntoLeaves());
        assertFalse(switched.toBuilder().copyCornersIntoLeaves(false).build().copiesCornersIntoLeaves());
        assertSame(loaded.getCamera().orElseThrow(), switched.getCamera().orElseThrow());
        java.util.SplittableRandom r = new java.util.SplittableRandom(11);
        Vector3 eye = loaded.getCamera().orElseThrow().getPosition();
        int hits = 0;
        for (int i = 0; i < 3000; i++) {
            Ray ray = new Ray(eye, new Vector3(r.nextDouble() - 0.5, r.nextDouble() - 0.5, r.nextDouble() - 0.5));
            CollisionData y = switched.intersect(ray);
            SameAnswers.assertSameHit(loaded.intersect(ray), y, "ray " + i);
            if (SameAnswers.assertSameHit(built.intersect(ray), y, "ray " + i)) {
                hits++;
            }
            assertEquals(built.intersects(ray), switched.intersects(ray), "ray " + i);
        }
        assertTrue(hits > 300, hits + " of 3000 rays hit: too few to compare");
    }

    @Test
    void aBuilderFromAnEmptySceneIsEmptyAndBuildersAreIndependent() {
        Scene empty = Scene.builder().build();
        Scene.Builder a = empty.toBuilder();
        Scene.Builder b = empty.toBuilder();
        a.add(new Sphere(1));
        assertEquals(1, a.build().getObjectCount());
        assertEquals(0, b.build().getObjectCount());
        assertEquals(0, empty.getObjectCount());
        assertTrue(empty.toBuilder().build().getCamera().isEmpty());
    }
}
