package rayo.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rayo.geometry.AABB;
import rayo.io.LectureScene.Form;
import rayo.io.LectureScene.Item;
import rayo.io.LectureScene.Kind;

/**
 * The lecture scene generator. The full 30 MB file is not written here (too slow for CI); its
 * plan is checked instead, and a reduced scene is written, compared byte for byte and read back.
 */
class LectureSceneTest {

    private static final int REDUCED = 60;

    @TempDir
    Path dir;

    private static byte[] generate(int objects) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        LectureScene.writeObj(out, objects, "scene.mtl");
        return out.toByteArray();
    }

    @Test
    void theFullPlanHasTheLecturesCounts() {
        List<Item> plan = LectureScene.plan(LectureScene.OBJECTS);
        assertEquals(1278, plan.size());
        assertEquals(465_084, plan.stream().mapToInt(Item::triangles).sum());
        Set<String> names = new HashSet<>();
        Set<Kind> kinds = new HashSet<>();
        Set<Form> forms = new HashSet<>();
        int relative = 0;
        for (Item item : plan) {
            assertTrue(names.add(item.name()), "unique name " + item.name());
            kinds.add(item.kind());
            forms.add(item.form());
            relative += item.relative() ? 1 : 0;
            assertTrue(Math.abs(item.x()) < 50 && Math.abs(item.y()) < 50, item::toString);
            assertTrue(item.height() <= 10, item::toString);
        }
        assertEquals(Set.of(Kind.values()), kinds);
        assertEquals(Set.of(Form.values()), forms);
        assertEquals(java.util.stream.IntStream.rangeClosed(1, 1277).filter(i -> i % 6 == 5).count(), relative);
    }

    @Test
    void theSameBytesComeOutEveryTime() throws IOException {
        byte[] first = generate(REDUCED);
        byte[] second = generate(REDUCED);
        assertArrayEquals(first, second);
        assertFalse(java.util.Arrays.equals(first, generate(REDUCED + 1)), "the object count matters");
        Path file = dir.resolve("sub/dir/scene.obj");
        LectureScene.Summary summary = LectureScene.write(file, REDUCED);
        assertArrayEquals(first, Files.readAllBytes(file), "the file is the same bytes");
        assertEquals(first.length, summary.bytes());
        assertTrue(Files.readString(dir.resolve("sub/dir/scene.mtl")).contains("newmtl stone"));
        assertFalse(Files.exists(dir.resolve("sub/dir/scene.obj.tmp")));
    }

    @Test
    void aReducedSceneReadsBackAsPlanned() throws IOException {
        Path file = dir.resolve("scene.obj");
        LectureScene.Summary summary = LectureScene.write(file, REDUCED);
        List<Item> plan = LectureScene.plan(REDUCED);
        ObjModel model = ObjReader.read(file);
        assertEquals(REDUCED, model.objects().size());
        assertEquals(summary.triangles(), model.getTriangleCount());
        for (int i = 0; i < REDUCED; i++) {
            Item item = plan.get(i);
            ObjObject object = model.objects().get(i);
            assertEquals(item.name(), object.name());
            assertEquals(item.material(), object.material());
            assertEquals(item.triangles(), object.mesh().getTriangleCount(), item.name());
            assertEquals(item.form() == Form.V_VT_VN || item.kind() == Kind.GROUND, object.mesh().hasUVs(), item.name());
            AABB box = object.mesh().getLocalBounds();
            // Standing on the ground: rocks sink 3% of their size into it, nothing floats.
            assertTrue(box.getMin().z() <= 1e-9 && box.getMin().z() >= -0.031 * item.size(), () -> item + " " + box);
            assertTrue(box.getMax().z() <= 10.5, () -> item + " " + box);
            assertEquals(0, object.mesh().getDegenerateCount(), item.name());
        }
    }

    @Test
    void facesAreWoundOutwardAgreeingWithTheWrittenNormals() throws IOException {
        byte[] content = generate(REDUCED);
        List<MeshBuilder.MeshArrays> objects = ObjReader.readArrays(content, "scene.obj", ObjReader.Normals.SMOOTH);
        List<Item> plan = LectureScene.plan(REDUCED);
        for (int o = 0; o < objects.size(); o++) {
            MeshBuilder.MeshArrays m = objects.get(o);
            double[] p = m.positions(), n = m.normals();
            int[] t = m.triangles();
            int disagreeing = 0;
            for (int i = 0; i < t.length; i += 3) {
                int a = 3 * t[i], b = 3 * t[i + 1], c = 3 * t[i + 2];
                double e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
                double e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
                double gx = e1y * e2z - e1z * e2y, gy = e1z * e2x - e1x * e2z, gz = e1x * e2y - e1y * e2x;
                double dot = gx * (n[a] + n[b] + n[c]) + gy * (n[a + 1] + n[b + 1] + n[c + 1])
                        + gz * (n[a + 2] + n[b + 2] + n[c + 2]);
                disagreeing += dot > 0 ? 0 : 1;
            }
            assertEquals(0, disagreeing, plan.get(o).name() + ": triangles facing against their normals");
        }
    }

    @Test
    void theFileHeaderNamesItsCountsAndMaterialLibrary() throws IOException {
        String text = new String(generate(REDUCED), StandardCharsets.US_ASCII);
        int total = LectureScene.plan(REDUCED).stream().mapToInt(Item::triangles).sum();
        assertTrue(text.startsWith("# rayo lecture scene: " + REDUCED + " objects, " + total + " triangles"), text
                .substring(0, 80));
        assertTrue(text.contains("\nmtllib scene.mtl\n"));
        assertTrue(text.contains("\nf -"), "relative indices are used");
        assertTrue(text.matches("(?s).*\nf \\d+/\\d+/\\d+ .*"), "v/vt/vn is used");
        assertTrue(text.matches("(?s).*\nf \\d+//\\d+ .*"), "v//vn is used");
        assertTrue(text.matches("(?s).*\nf \\d+ \\d+ \\d+\n.*"), "plain v is used");
    }

    @Test
    void ensureLeavesAnExistingFileAlone() throws IOException {
        Path file = dir.resolve("lecture.obj");
        Files.writeString(file, "existing");
        assertFalse(LectureScene.ensure(file));
        assertEquals("existing", Files.readString(file));
        assertThrows(IllegalArgumentException.class, () -> LectureScene.plan(0));
    }

    @Test
    void decimalsArePrintedRoundedWithoutTrailingZerosOrNegativeZero() throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ObjTextWriter out = new ObjTextWriter(bytes)) {
            for (double x : new double[] {0.5, 2, -0.00004, -0.00006, 1.23456, -12.3, 0.1 + 0.2, 1e-9, 123456.00001}) {
                out.decimal(x, 4).put(' ');
            }
            out.integer(-1234567890123L).put(' ').integer(0);
        }
        assertEquals("0.5 2 0 -0.0001 1.2346 -12.3 0.3 0 123456 -1234567890123 0",
                bytes.toString(StandardCharsets.US_ASCII));
    }
}
