package rayo.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rayo.geometry.CollisionData;
import rayo.geometry.Mesh;
import rayo.geometry.Ray;
import rayo.math.Vector3;

/** {@link Scene#load}: OBJ files become one object per {@code o}/{@code g}; hits name object and triangle in file order. */
class SceneLoadTest {

    @TempDir
    Path dir;

    private static final String TWO_OBJECTS = """
            # two quads side by side at z = 0 and a triangle at z = 1
            v 0 0 0
            v 1 0 0
            v 1 1 0
            v 0 1 0
            v 2 0 0
            v 3 0 0
            v 3 1 0
            v 2 1 0
            v 2 0 1
            v 3 0 1
            v 2 1 1
            o left
            f 1 2 3 4
            o right
            f 5 6 7 8
            f 9 10 11
            """;

    @Test
    void anObjFileIsOneObjectPerOAndHitsNameObjectAndTriangle() throws IOException {
        Path obj = dir.resolve("two.OBJ");
        Files.writeString(obj, TWO_OBJECTS);
        Scene scene = Scene.load(obj);
        assertEquals(2, scene.getObjectCount());
        assertEquals("left", scene.getObject(0).name());
        assertEquals("right", scene.getObject(1).name());
        assertEquals(3, ((Mesh) scene.getObject(1).primitive()).getTriangleCount());
        assertTrue(scene.getCamera().isEmpty());
        assertTrue(scene.getLights().isEmpty());

        CollisionData quad = scene.intersect(new Ray(new Vector3(0.2, 0.6, 5), new Vector3(0, 0, -1)));
        assertEquals(0, quad.getObjectIndex());
        assertEquals(1, quad.getTriangleIndex(), "the second triangle of the fan (1, 3, 4)");
        CollisionData top = scene.intersect(new Ray(new Vector3(2.2, 0.2, 5), new Vector3(0, 0, -1)));
        assertEquals(1, top.getObjectIndex());
        assertEquals(2, top.getTriangleIndex(), "the triangle at z = 1, third face of 'right'");
        assertEquals(4, top.getT(), 1e-15);
        CollisionData below = scene.intersect(new Ray(new Vector3(2.2, 0.2, 0.5), new Vector3(0, 0, -1)));
        assertEquals(1, below.getObjectIndex());
        assertEquals(0, below.getTriangleIndex());
    }

    @Test
    void theTriangleCountIncludesMeshesInsideGroupsAndEveryInstance() {
        Mesh quad = new Mesh(new double[] {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, new int[] {0, 1, 2, 0, 2, 3});
        Scene scene = Scene.builder()
                .add(quad)
                .add(new rayo.geometry.Group(rayo.math.Transform.identity(), quad.withTransform(
                        rayo.math.Transform.translation(new Vector3(2, 0, 0))), new rayo.geometry.Sphere(1)))
                .build();
        assertEquals(4, scene.getTriangleCount());
    }

    @Test
    void aJsonFileIsReadAsASceneFile() throws IOException {
        Path json = dir.resolve("one.json");
        Files.writeString(json, "{\"objects\": [{\"type\": \"sphere\", \"radius\": 2}]}");
        Scene scene = Scene.load(json);
        assertEquals(1, scene.getObjectCount());
        assertEquals(3, scene.intersect(new Ray(new Vector3(0, 0, 5), new Vector3(0, 0, -1))).getT(), 1e-15);
    }

    @Test
    void aMissingOrMalformedFileIsAnErrorNamingIt() throws IOException {
        IOException missing = assertThrows(IOException.class, () -> Scene.load(dir.resolve("nothing.obj")));
        assertTrue(missing instanceof NoSuchFileException || missing.getMessage().contains("nothing.obj"), missing::toString);
        Path bad = dir.resolve("bad.obj");
        Files.writeString(bad, "v 0 0 0\nv 1 0 0\nv 0 1 x\nf 1 2 3\n");
        IOException malformed = assertThrows(IOException.class, () -> Scene.load(bad));
        assertTrue(malformed.getMessage().contains("bad.obj") && malformed.getMessage().contains("3"), malformed::getMessage);
    }

    @Test
    void theBundledScenesLoadAndAnswerQueries() throws IOException {
        for (String name : new String[] {"showcase.json", "meshes.json"}) {
            Scene scene = Scene.load(Path.of("scenes", name));
            Camera camera = scene.getCamera().orElseThrow();
            CollisionData centre = scene.intersect(camera.ray(320, 240, 640, 480));
            assertTrue(centre.isHit(), name + ": the camera looks at something");
            assertTrue(centre.getObjectIndex() < scene.getObjectCount());
        }
    }
}
