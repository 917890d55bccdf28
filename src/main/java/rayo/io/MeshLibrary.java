package rayo.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;

/**
 * The OBJ files of one scene file, each read once per normals mode: a file that several
 * entries name is parsed the first time and shared after, so its meshes become instances
 * ({@link rayo.geometry.Mesh#withTransform}) that share one copy of the triangles (and of
 * their acceleration structure). One library serves one {@link SceneReader#read} call.
 *
 * <p>A mesh path is resolved against the scene file's directory (an absolute path stays as
 * it is). Files are told apart by their real path, so {@code meshes/knot.obj} and
 * {@code ./meshes/../meshes/knot.obj} are the same file.
 */
final class MeshLibrary {

    private record Key(Path file, ObjReader.Normals mode) {
    }

    private final Path directory;
    private final Map<Key, ObjModel> models = new HashMap<>();

    /** A library for the scene file {@code sceneFile}, whose directory relative mesh paths start from. */
    MeshLibrary(Path sceneFile) {
        Path parent = sceneFile.toAbsolutePath().getParent();
        this.directory = parent == null ? Path.of("").toAbsolutePath() : parent;
    }

    /**
     * The model of the OBJ file named by the string {@code fileValue}, with {@code mode}
     * normals.
     *
     * @param hint a sentence added to the message when the file does not exist (how to make
     *     it), or null
     * @throws SceneFormatException at {@code fileValue}'s path if the file is missing (the
     *     message names the resolved path), unreadable or malformed (the message keeps the
     *     OBJ reader's {@code file:line: problem})
     */
    ObjModel load(JsonValue fileValue, ObjReader.Normals mode, String hint) throws SceneFormatException {
        String name = fileValue.string();
        if (name.isEmpty()) {
            throw fileValue.error("a mesh file name must not be empty");
        }
        Path resolved;
        try {
            resolved = directory.resolve(name).normalize();
        } catch (InvalidPathException e) {
            throw fileValue.error("not a valid file path: " + e.getMessage(), e);
        }
        if (!Files.isRegularFile(resolved)) {
            throw fileValue.error("mesh file not found: " + resolved + (hint == null ? "" : "; " + hint));
        }
        Key key;
        try {
            key = new Key(resolved.toRealPath(), mode);
        } catch (IOException e) {
            throw fileValue.error("cannot read mesh file " + resolved + ": " + e, e);
        }
        ObjModel model = models.get(key);
        if (model == null) {
            model = read(fileValue, resolved, mode);
            models.put(key, model);
        }
        return model;
    }

    private static ObjModel read(JsonValue fileValue, Path resolved, ObjReader.Normals mode)
            throws SceneFormatException {
        ObjModel model;
        try {
            model = ObjReader.read(resolved, mode);
        } catch (ObjFormatException e) {
            // The OBJ reader's message already reads "file:line: problem".
            throw fileValue.error(e.getMessage(), e);
        } catch (IOException | UncheckedIOException | IllegalArgumentException e) {
            throw fileValue.error("cannot read mesh file " + resolved + ": " + e.getMessage(), e);
        }
        if (model.objects().isEmpty()) {
            throw fileValue.error("mesh file " + resolved + " has no faces");
        }
        return model;
    }
}
