package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rayo.scene.Scene;

/**
 * A scene file's meshes stay in its folder tree (or in roots its reader allows): escapes by
 * {@code ..}, by absolute paths and by symbolic links are refused naming the resolved path,
 * special files are refused as what they are, and no message quotes more than a short token
 * of another file.
 */
class MeshPathsTest {

    @TempDir
    Path dir;
    @TempDir
    Path elsewhere;
    Path scenes;
    SceneFiles files;

    /** The links the tests make point outside their folders on purpose: removed before JUnit cleans up. */
    @AfterEach
    void removeLinks() {
        SymbolicLinks.remove(dir, elsewhere);
    }

    @BeforeEach
    void setUp() throws IOException {
        scenes = dir.resolve("scenes");
        files = new SceneFiles(scenes);
        files.write("meshes/tet.obj", SceneFiles.TETRAHEDRON_OBJ);
        Files.writeString(elsewhere.resolve("outside.obj"), SceneFiles.TETRAHEDRON_OBJ);
    }

    private static String mesh(String path) {
        return "{\"objects\": [{\"type\": \"sphere\", \"radius\": 1}, {\"type\": \"mesh\", \"file\": \""
                + path.replace("\\", "\\\\") + "\"}]}";
    }

    private SceneFormatException refused(String path, SceneReader.Options options) {
        Path scene = files.write("scene.json", mesh(path));
        SceneFormatException e = assertTimeoutPreemptively(Duration.ofSeconds(5),
                () -> assertThrows(SceneFormatException.class, () -> SceneReader.read(scene, options)));
        assertEquals(scene, e.getFile());
        assertEquals("$.objects[1].file", e.getJsonPath().orElseThrow());
        assertTrue(e.getMessage().startsWith(scene + ": $.objects[1].file: "), e.getMessage());
        return e;
    }

    private SceneFormatException refused(String path) {
        return refused(path, SceneReader.options());
    }

    private String outside(Path resolved) {
        return "mesh file " + resolved + " is outside the scene file's folder " + scenes + ": a scene file may only "
                + "name meshes in its own folder tree, unless its reader allows another root "
                + "(SceneReader.Options.allowRoot, render --allow-root DIR)";
    }

    @Test
    void dotDotToEtcPasswdIsRefusedWithoutReadingIt() {
        String path = "../".repeat(scenes.getNameCount() + 2) + "etc/passwd";
        SceneFormatException e = refused(path);
        assertEquals(outside(Path.of("/etc/passwd")), e.getProblem());
        assertFalse(e.getMessage().contains("root:"), "nothing of the file");
    }

    @Test
    void procSelfEnvironAndOtherAbsolutePathsAreRefused() throws IOException {
        assertEquals(outside(Path.of("/proc/self/environ")), refused("/proc/self/environ").getProblem());
        Path absolute = elsewhere.resolve("outside.obj");
        assertEquals(outside(absolute), refused(absolute.toString()).getProblem());
        // Inside the tree, an absolute path is fine.
        Path inside = scenes.resolve("meshes/tet.obj").toAbsolutePath();
        files.write("scene.json", mesh(inside.toString()));
        assertEquals(2, assertReads(SceneReader.options()).getObjectCount());
    }

    @Test
    void aSymbolicLinkPointingOutsideIsRefusedWithItsTarget() throws IOException {
        Files.createSymbolicLink(scenes.resolve("meshes/link.obj"), elsewhere.resolve("outside.obj"));
        assertEquals(outside(elsewhere.resolve("outside.obj").toRealPath()), refused("meshes/link.obj").getProblem());
        Files.createSymbolicLink(scenes.resolve("up"), elsewhere);
        assertEquals(outside(elsewhere.resolve("outside.obj").toRealPath()), refused("up/outside.obj").getProblem());
        // link/.. is the link target's parent for the file system, not the scene's folder: refused too.
        Files.createDirectories(elsewhere.resolve("sub"));
        Files.createSymbolicLink(scenes.resolve("sub"), elsewhere.resolve("sub"));
        Files.writeString(scenes.resolve("outside.obj"), SceneFiles.TETRAHEDRON_OBJ);
        assertEquals(outside(elsewhere.resolve("outside.obj").toRealPath()), refused("sub/../outside.obj").getProblem());
    }

    @Test
    void anAllowedRootMakesThemWork() throws IOException {
        Files.createSymbolicLink(scenes.resolve("meshes/link.obj"), elsewhere.resolve("outside.obj"));
        SceneReader.Options options = SceneReader.options().allowRoot(elsewhere);
        assertEquals(java.util.List.of(elsewhere), options.allowedRoots());
        assertTrue(SceneReader.options().allowedRoots().isEmpty(), "options are immutable");
        for (String path : new String[] {"meshes/link.obj", elsewhere.resolve("outside.obj").toString(),
            scenes.relativize(elsewhere.resolve("outside.obj")).toString()}) {
            files.write("scene.json", mesh(path));
            Scene scene = assertReads(options);
            assertEquals(4, scene.getTriangleCount() - 0, path);
        }
        // A root that is not a directory is the caller's mistake, named.
        files.write("scene.json", mesh("meshes/tet.obj"));
        Path scene = scenes.resolve("scene.json");
        assertThrows(NoSuchFileException.class,
                () -> SceneReader.read(scene, SceneReader.options().allowRoot(dir.resolve("nothing"))));
        assertThrows(java.nio.file.NotDirectoryException.class,
                () -> SceneReader.read(scene, SceneReader.options().allowRoot(elsewhere.resolve("outside.obj"))));
    }

    @Test
    void specialFilesAreRefusedAsWhatTheyAre() throws IOException, InterruptedException {
        SceneReader.Options dev = SceneReader.options().allowRoot(Path.of("/dev"));
        assertEquals("mesh file /dev/zero is not a regular file (a device, a FIFO or a socket), so it is not read",
                refused("/dev/zero", dev).getProblem());
        Files.createDirectories(scenes.resolve("folder.obj"));
        assertEquals("mesh file " + scenes.resolve("folder.obj") + " is a directory, not a file",
                refused("folder.obj").getProblem());
        assertEquals(0, new ProcessBuilder("mkfifo", scenes.resolve("pipe.obj").toString()).start().waitFor());
        assertTrue(refused("pipe.obj").getProblem().startsWith("mesh file " + scenes.resolve("pipe.obj")
                + " is not a regular file"));
        Files.createSymbolicLink(scenes.resolve("a.obj"), scenes.resolve("b.obj"));
        Files.createSymbolicLink(scenes.resolve("b.obj"), scenes.resolve("a.obj"));
        String loop = refused("a.obj").getProblem();
        assertTrue(loop.startsWith("cannot resolve mesh file " + scenes.resolve("a.obj") + ": ")
                && loop.endsWith("(it is a symbolic link that does not lead to a file)"), loop);
        assertEquals("mesh file not found: " + scenes.resolve("none.obj"), refused("none.obj").getProblem());
    }

    @Test
    void aSceneFileThatIsNotARegularFileIsRefused() throws IOException {
        Path folder = Files.createDirectories(dir.resolve("folder.json"));
        SceneFormatException e = assertThrows(SceneFormatException.class, () -> SceneReader.read(folder));
        assertEquals(folder + ": the scene file is a directory, not a file", e.getMessage());
        Path zero = Files.createSymbolicLink(dir.resolve("zero.json"), Path.of("/dev/zero"));
        e = assertTimeoutPreemptively(Duration.ofSeconds(5),
                () -> assertThrows(SceneFormatException.class, () -> SceneReader.read(zero)));
        assertTrue(e.getProblem().startsWith("the scene file is not a regular file"), e.getMessage());
    }

    @Test
    void messagesQuoteAtMostAShortTokenOfAnyFile() throws IOException {
        // An OBJ inside the tree with a password file's content: the OBJ error quotes 20 characters.
        files.write("meshes/passwd.obj", "root:x:0:0:root:/root:/bin/bash\nuser:x:1000:1000:secret\n");
        String message = refused("meshes/passwd.obj").getMessage();
        assertTrue(message.contains("unknown statement 'root:x:0:0:root:/roo…'"), message);
        assertFalse(message.contains("/bin/bash") || message.contains("secret"), message);
        // A scene file that is not JSON: Jackson's message is cut short as well.
        Path scene = files.write("passwd.json", "rootxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx:x:0:0:root:/root:/bin/bash\n");
        message = assertThrows(SceneFormatException.class, () -> SceneReader.read(scene)).getMessage();
        assertFalse(message.contains("xxxxxxxxxxxxxxxxxxxxx") || message.contains("/bin/bash"), message);
        // A path the file system cannot take: the reason, without the path again.
        Path nul = files.write("nul.json", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"a\\u0000"
                + "b".repeat(100) + ".obj\"}]}");
        assertEquals("not a valid file path: Nul character not allowed",
                assertThrows(SceneFormatException.class, () -> SceneReader.read(nul)).getProblem());
        // A long string value or key of the scene file itself is cut short too.
        String longValue = "a".repeat(200);
        message = files.fails("{\"objects\": [{\"type\": \"" + longValue + "\"}]}", "$.objects[0].type: unknown type \""
                + "a".repeat(20) + "…\"; the types are plane, sphere, disc, rectangle, cylinder, triangle, box, aabb, "
                + "mesh, group (register your own with SceneReader.withType)").getMessage();
        assertFalse(message.contains("a".repeat(21)), message);
    }

    private Scene assertReads(SceneReader.Options options) throws IOException {
        return SceneReader.read(scenes.resolve("scene.json"), options);
    }
}
