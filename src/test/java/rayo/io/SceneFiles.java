package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import rayo.scene.Scene;

/** Writes scene and OBJ files into a test's temporary directory and reads them back. */
final class SceneFiles {

    private final Path directory;

    SceneFiles(Path directory) {
        this.directory = directory;
    }

    /** Writes {@code text} to {@code name} (sub-directories made as needed) and returns its path. */
    Path write(String name, String text) {
        try {
            Path file = directory.resolve(name);
            Files.createDirectories(file.getParent());
            Files.writeString(file, text, StandardCharsets.UTF_8);
            return file;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Writes {@code json} as {@code scene.json} and reads it. */
    Scene read(String json) throws IOException {
        return SceneReader.read(write("scene.json", json));
    }

    /** Reads {@code {"objects": [entry]}} and returns its one object's primitive. */
    rayo.geometry.Primitive readOne(String entry) throws IOException {
        Scene scene = read("{\"objects\": [" + entry + "]}");
        assertEquals(1, scene.getObjectCount(), "objects");
        return scene.getObject(0).primitive();
    }

    /**
     * Writes {@code json} as {@code scene.json}, reads it, and asserts that the reader fails
     * with exactly {@code "<path of scene.json>: " + expected}.
     */
    SceneFormatException fails(String json, String expected) {
        Path file = write("scene.json", json);
        SceneFormatException e = assertThrows(SceneFormatException.class, () -> SceneReader.read(file));
        assertEquals(file + ": " + expected, e.getMessage());
        return e;
    }

    /** A two-object OBJ file: a unit square "left" at x ∈ [0, 1] and a triangle "right" at x ∈ [2, 3]. */
    static final String TWO_OBJECTS_OBJ = """
            o left
            v 0 0 0
            v 1 0 0
            v 1 1 0
            v 0 1 0
            f 1 2 3 4
            o right
            v 2 0 0
            v 3 0 0
            v 2 1 0
            f 5 6 7
            """;

    /** A one-object OBJ file: a tetrahedron (4 triangles) named "tet". */
    static final String TETRAHEDRON_OBJ = """
            o tet
            v 0 0 0
            v 1 0 0
            v 0 1 0
            v 0 0 1
            f 1 3 2
            f 1 2 4
            f 1 4 3
            f 2 3 4
            """;
}
