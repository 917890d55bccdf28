package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rayo.geometry.Group;
import rayo.scene.Scene;

/** The examples of {@code docs/scene-format.md} are valid scene files and say what they show. */
class SceneFormatDocTest {

    private static final Path DOC = Path.of("docs", "scene-format.md");

    private static List<String> jsonBlocks() throws IOException {
        Matcher m = Pattern.compile("```json\\n(.*?)```", Pattern.DOTALL).matcher(Files.readString(DOC));
        List<String> blocks = new ArrayList<>();
        while (m.find()) {
            blocks.add(m.group(1));
        }
        return blocks;
    }

    @Test
    void theSmallExampleLoadsBesideTheBundledKnot(@TempDir Path dir) throws IOException {
        Files.createDirectories(dir.resolve("meshes"));
        Files.copy(Path.of("scenes", "meshes", "knot.obj"), dir.resolve("meshes/knot.obj"));
        Path file = Files.writeString(dir.resolve("example.json"), jsonBlocks().get(0));
        Scene scene = SceneReader.read(file);
        assertEquals(5, scene.getObjectCount());
        assertEquals(2, scene.getLights().size());
        Group table = assertInstanceOf(Group.class, scene.getObject(3).primitive());
        assertEquals(5, table.getChildren().size());
        // The ball rests on the table top (z = 0.9) and the camera sees every object.
        assertEquals(0.9, scene.getObject(1).primitive().getWorldBounds().getMin().z(), 1e-9);
        assertEquals(0.9, table.getWorldBounds().getMax().z(), 1e-9);
        for (var object : scene.getObjects()) {
            if (object.primitive().getWorldBounds().isBounded()) {
                BundledScenesTest.assertInView(scene.getCamera().orElseThrow(), object.primitive().getWorldBounds(),
                        object.name());
            }
        }
    }

    @Test
    void theFragmentsAreValidEntries(@TempDir Path dir) throws IOException {
        SceneFiles files = new SceneFiles(dir);
        Files.createDirectories(dir.resolve("meshes"));
        Files.copy(Path.of("scenes", "meshes", "knot.obj"), dir.resolve("meshes/knot.obj"));
        List<String> blocks = jsonBlocks();
        // The group example and the mesh example, each one entry.
        assertInstanceOf(Group.class, files.readOne(blocks.get(2)));
        assertInstanceOf(rayo.geometry.Mesh.class, files.readOne(blocks.get(3)));
        // The transform sketch, with its placeholders given values.
        String transform = blocks.get(1).replace("x, y, z", "1, 2, 3").replace("yaw, pitch, roll", "10, 20, 30")
                .replace("sx, sy, sz", "1, 2, 3");
        files.readOne("{\"type\": \"sphere\", \"radius\": 1, " + transform + "}");
    }
}
