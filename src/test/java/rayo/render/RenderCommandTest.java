package rayo.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import rayo.image.Picture;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The command line: options, output, and a one-line message with a non-zero code for every failure. */
class RenderCommandTest {

    @TempDir
    Path dir;

    /** Stands in for the scene reader: any existing file is the sphere-over-plane scene. */
    private static final SceneLoader CODE_SCENE = file -> TestScenes.sphereOverPlane();

    private record Run(int code, String out, String err) {
    }

    private static Run run(SceneLoader loader, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Render.execute(loader, new PrintWriter(out), new PrintWriter(err), args);
        return new Run(code, out.toString(), err.toString());
    }

    private Path sceneFile() throws IOException {
        return Files.writeString(dir.resolve("ball.json"), "{}");
    }

    private static void assertOneLine(Run run) {
        assertEquals(1, run.err().strip().lines().count(), "one line: " + run.err());
        assertFalse(run.err().contains("\tat "), "no stack trace: " + run.err());
    }

    @Test
    void helpListsTheOptionsAndExitsZero() {
        Run run = run(CODE_SCENE, "--help");
        assertEquals(0, run.code());
        for (String option : new String[] {"--output", "--width", "--height", "--mode", "--threads", "--version"}) {
            assertTrue(run.out().contains(option), option + " in " + run.out());
        }
        assertTrue(run.out().contains("scenes/showcase.json"), "the default scene is shown");
    }

    @Test
    void versionNamesRayo() {
        Run run = run(CODE_SCENE, "--version");
        assertEquals(0, run.code());
        assertTrue(run.out().startsWith("rayo render "), run.out());
    }

    @Test
    void rendersThePngItWasAskedFor() throws IOException {
        Path out = dir.resolve("ball.png");
        Run run = run(CODE_SCENE, sceneFile().toString(), "-o", out.toString(), "--width", "40", "--height", "30",
                "--threads", "2");
        assertEquals(0, run.code(), run.err());
        BufferedImage image = ImageIO.read(out.toFile());
        assertEquals(40, image.getWidth());
        assertEquals(30, image.getHeight());
        Picture expected = new Renderer(RenderOptions.defaults().withSize(40, 30).withThreads(1))
                .render(TestScenes.sphereOverPlane()).picture();
        assertEquals(expected.getRgb(20, 15), image.getRGB(20, 15) & 0xFFFFFF);
        assertTrue(run.out().matches("(?s)rendered 40x30 in \\d+\\.\\d\\d s, .+ rays \\(.+ rays/s\\), 2 threads -> .*"),
                run.out());
        assertEquals("", run.err());
    }

    @Test
    void copyCornersGivesTheSamePicture() throws IOException {
        Path compact = dir.resolve("compact.png"), copied = dir.resolve("copied.png");
        String knot = "scenes/meshes/knot.obj";
        Run a = run(SceneLoader.standard(), knot, "-o", compact.toString(), "--width", "48", "--height", "36");
        Run b = run(SceneLoader.standard(), knot, "-o", copied.toString(), "--width", "48", "--height", "36",
                "--copy-corners");
        assertEquals(0, a.code(), a.err());
        assertEquals(0, b.code(), b.err());
        BufferedImage x = ImageIO.read(compact.toFile()), y = ImageIO.read(copied.toFile());
        java.util.Set<Integer> colours = new java.util.HashSet<>();
        for (int j = 0; j < 36; j++) {
            for (int i = 0; i < 48; i++) {
                assertEquals(x.getRGB(i, j), y.getRGB(i, j), "pixel " + i + ", " + j);
                colours.add(x.getRGB(i, j));
            }
        }
        assertTrue(colours.size() > 10, "the knot is in the picture: " + colours.size() + " colours");
    }

    @Test
    void costModePrintsTheMeanAndMaximum() throws IOException {
        Run run = run(CODE_SCENE, sceneFile().toString(), "-o", dir.resolve("c.png").toString(), "--width", "16",
                "--height", "12", "--mode", "COST");
        assertEquals(0, run.code(), run.err());
        assertTrue(run.out().contains("traversal cost per primary ray: mean "), run.out());
    }

    @Test
    void defaultOutputIsTheSceneNameInTheCurrentDirectory() {
        assertEquals(Path.of("showcase.png"), Render.defaultOutput(Path.of("scenes/showcase.json")));
        assertEquals(Path.of("mesh.png"), Render.defaultOutput(Path.of("/tmp/a.b/mesh.obj")));
        assertEquals(Path.of("noext.png"), Render.defaultOutput(Path.of("noext")));
    }

    @Test
    void missingSceneNamesTheFile() {
        Path missing = dir.resolve("nowhere.json");
        Run run = run(CODE_SCENE, missing.toString(), "-o", dir.resolve("x.png").toString());
        assertEquals(1, run.code());
        assertEquals("render: scene file not found: " + missing, run.err().strip());
        assertFalse(Files.exists(dir.resolve("x.png")));
    }

    @Test
    void badSceneGivesTheReadersMessage() throws IOException {
        Path file = sceneFile();
        SceneLoader broken = f -> {
            throw new IOException(f + ":3: 'radius' must be a positive number, not -1");
        };
        Run run = run(broken, file.toString(), "-o", dir.resolve("x.png").toString());
        assertEquals(1, run.code());
        assertEquals("render: " + file + ":3: 'radius' must be a positive number, not -1", run.err().strip());
        SceneLoader vague = f -> {
            throw new IllegalArgumentException("no objects");
        };
        Run second = run(vague, file.toString(), "-o", dir.resolve("x.png").toString());
        assertEquals("render: cannot read scene " + file + ": no objects", second.err().strip());
    }

    @Test
    void unexpectedFailureIsOneLineUnlessDebugging() throws IOException {
        SceneLoader bug = f -> {
            throw new IllegalStateException("boom");
        };
        Run run = run(bug, sceneFile().toString(), "-o", dir.resolve("x.png").toString());
        assertEquals(1, run.code());
        assertOneLine(run);
        assertTrue(run.err().contains("IllegalStateException: boom"), run.err());
        Run debug = run(bug, sceneFile().toString(), "-o", dir.resolve("x.png").toString(), "--debug");
        assertTrue(debug.err().contains("\tat "), "--debug shows the stack trace");
    }

    @Test
    void negativeWidthIsRefused() throws IOException {
        Run run = run(CODE_SCENE, sceneFile().toString(), "--width", "-3");
        assertEquals(2, run.code());
        assertOneLine(run);
        assertTrue(run.err().contains("--width must be at least 1, not -3"), run.err());
    }

    @Test
    void unknownModeListsTheModes() throws IOException {
        Run run = run(CODE_SCENE, sceneFile().toString(), "--mode", "xray");
        assertEquals(2, run.code());
        assertOneLine(run);
        assertTrue(run.err().contains("--mode"), run.err());
        assertTrue(run.err().contains("unknown mode 'xray': choose one of shaded, normals, depth, cost"), run.err());
    }

    @Test
    void otherBadOptionsAreOneLineWithCodeTwo() throws IOException {
        String scene = sceneFile().toString();
        String[][] cases = {
            {scene, "--frobnicate"},
            {scene, "--width", "many"},
            {scene, "--threads", "0"},
            {scene, "--exposure", "-1"},
            {scene, "--background", "blue"},
            {scene, "-o", dir.resolve("x.jpg").toString()},
            {scene, "extra.json"},
        };
        for (String[] args : cases) {
            Run run = run(CODE_SCENE, args);
            assertEquals(2, run.code(), String.join(" ", args) + ": " + run.err());
            assertOneLine(run);
        }
    }

    @Test
    void unwritableOutputIsRefusedBeforeRendering() throws IOException {
        String scene = sceneFile().toString();
        Path nowhere = dir.resolve("no/such/dir/out.png");
        Run run = run(file -> {
            throw new AssertionError("must not load the scene before checking the output");
        }, scene, "-o", nowhere.toString());
        assertEquals(1, run.code());
        assertOneLine(run);
        assertTrue(run.err().startsWith("render: cannot write " + nowhere + ": no such directory"), run.err());
        Path directory = Files.createDirectory(dir.resolve("taken.png"));
        Run second = run(CODE_SCENE, scene, "-o", directory.toString());
        assertEquals(1, second.code());
        assertEquals("render: cannot write " + directory + ": it is a directory", second.err().strip());
    }

    @Test
    void allowRootLetsASceneReadMeshesFromAnotherFolder() throws IOException {
        Path assets = Files.createDirectories(dir.resolve("assets"));
        Files.writeString(assets.resolve("tri.obj"), "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
        Path scenes = Files.createDirectories(dir.resolve("scenes"));
        Path scene = Files.writeString(scenes.resolve("tri.json"), "{\"camera\": {\"position\": [0, 0, 5], "
                + "\"lookAt\": [0, 0, 0], \"up\": [0, 1, 0]}, \"objects\": [{\"type\": \"mesh\", \"file\": "
                + "\"../assets/tri.obj\"}]}");
        String png = dir.resolve("tri.png").toString();
        Run refused = run(SceneLoader.standard(), scene.toString(), "-o", png, "--width", "8", "--height", "6");
        assertEquals(1, refused.code(), refused.err());
        assertOneLine(refused);
        assertTrue(refused.err().contains("$.objects[0].file: mesh file " + assets.resolve("tri.obj")
                + " is outside the scene file's folder " + scenes), refused.err());
        Run allowed = run(SceneLoader.standard(), scene.toString(), "-o", png, "--width", "8", "--height", "6",
                "--allow-root", assets.toString(), "--allow-root", dir.resolve("scenes").toString());
        assertEquals(0, allowed.code(), allowed.err());
        assertTrue(Files.size(Path.of(png)) > 0);
        Run missing = run(SceneLoader.standard(), scene.toString(), "-o", png, "--allow-root",
                dir.resolve("nothing").toString());
        assertEquals(2, missing.code());
        assertTrue(missing.err().startsWith("render: --allow-root must name a directory, not "), missing.err());
        Run help = run(CODE_SCENE, "--help");
        assertTrue(help.out().contains("--allow-root=DIR"), help.out());
    }
}
