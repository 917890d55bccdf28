package rayo.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rayo.geometry.CollisionData;
import rayo.geometry.Mesh;
import rayo.geometry.Ray;
import rayo.io.MeshBuilder.MeshArrays;
import rayo.math.Vector3;

/** What the OBJ reader accepts, checked on the mesh arrays it builds and through the public API. */
class ObjReaderTest {

    @TempDir
    Path dir;

    /** The unit right triangle in z = 0 and a second one, for index forms. */
    private static final String VERTICES = "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 2 2 1\n"
            + "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
            + "vn 0 0 2\nvn 0 0 1\nvn 1 0 1\nvn 0 0 1\n";

    private Path file(String name, String content) throws IOException {
        Path file = dir.resolve(name);
        Files.writeString(file, content, StandardCharsets.UTF_8);
        return file;
    }

    static List<MeshArrays> arrays(String content, ObjReader.Normals mode) throws ObjFormatException {
        return ObjReader.readArrays(content.getBytes(StandardCharsets.UTF_8), "test.obj", mode);
    }

    static MeshArrays single(String content, ObjReader.Normals mode) throws ObjFormatException {
        List<MeshArrays> all = arrays(content, mode);
        assertEquals(1, all.size(), "objects");
        return all.get(0);
    }

    private static final double S = Math.sqrt(0.5);

    @Test
    void everyIndexFormGivesTheSameTriangleWithWhatItNames() throws IOException {
        double[] positions = {0, 0, 0, 2, 0, 0, 0, 2, 0};

        MeshArrays v = single(VERTICES + "f 1 2 3\n", ObjReader.Normals.SMOOTH);
        assertArrayEquals(positions, v.positions());
        assertArrayEquals(new int[] {0, 1, 2}, v.triangles());
        assertArrayEquals(new double[] {0, 0, 1, 0, 0, 1, 0, 0, 1}, v.normals()); // computed: e1 × e2 = +Z
        assertNull(v.uvs());

        MeshArrays vt = single(VERTICES + "f 1/2 2/3 3/4\n", ObjReader.Normals.SMOOTH);
        assertArrayEquals(positions, vt.positions());
        assertArrayEquals(new double[] {1, 0, 0, 1, 1, 1}, vt.uvs());

        MeshArrays vn = single(VERTICES + "f 1//1 2//3 3//2\n", ObjReader.Normals.SMOOTH);
        assertArrayEquals(positions, vn.positions());
        assertArrayEquals(new double[] {0, 0, 1, S, 0, S, 0, 0, 1}, vn.normals(), 1e-15); // normalised
        assertNull(vn.uvs());

        MeshArrays all = single(VERTICES + "f 1/1/1 2/2/3 3/3/2\n", ObjReader.Normals.SMOOTH);
        assertArrayEquals(positions, all.positions());
        assertArrayEquals(new double[] {0, 0, 1, 0, 0, 1}, all.uvs());
        assertArrayEquals(new double[] {0, 0, 1, S, 0, S, 0, 0, 1}, all.normals(), 1e-15);
    }

    @Test
    void negativeIndicesCountBackFromTheLastElementDefinedSoFar() throws IOException {
        MeshArrays absolute = single(VERTICES + "f 2/3/2 4/4/3 3/1/1\n", ObjReader.Normals.SMOOTH);
        MeshArrays relative = single(VERTICES + "f -3/-2/-3 -1/-1/-2 -2/-4/-4\n", ObjReader.Normals.SMOOTH);
        assertArrayEquals(absolute.positions(), relative.positions());
        assertArrayEquals(absolute.triangles(), relative.triangles());
        assertArrayEquals(absolute.normals(), relative.normals());
        assertArrayEquals(absolute.uvs(), relative.uvs());
        // "Defined so far": -1 means the latest v above the face, not the last of the file.
        MeshArrays interleaved = single("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\n", ObjReader.Normals.FLAT);
        assertArrayEquals(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, interleaved.positions());
    }

    @Test
    void polygonsAreFannedFromTheirFirstVertexInOrder() throws IOException {
        String pentagon = "v 0 0 0\nv 2 0 0\nv 3 2 0\nv 1 3 0\nv -1 2 0\nf 1 2 3 4 5\nf 1 2 3\n";
        MeshArrays m = single(pentagon, ObjReader.Normals.FLAT);
        assertArrayEquals(new int[] {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 1, 2}, m.triangles());
        ObjModel model = ObjReader.read(file("pentagon.obj", pentagon));
        assertEquals(4, model.getTriangleCount());
        Mesh mesh = model.objects().get(0).mesh();
        assertEquals(3, mesh.getTriangleVertex(2, 1));
        assertEquals(4, mesh.getTriangleVertex(2, 2));
    }

    @Test
    void eachObjectGetsOnlyItsOwnVerticesInOrderOfFirstUse() throws IOException {
        String content = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 5 5 5\nv 2 0 0\n"
                + "o first\nf 4 2 3\n"
                + "o second\nf 6 4 2\nf 2 4 1\n";
        List<MeshArrays> objects = arrays(content, ObjReader.Normals.FLAT);
        assertEquals(2, objects.size());
        assertArrayEquals(new double[] {1, 1, 0, 1, 0, 0, 0, 1, 0}, objects.get(0).positions());
        assertArrayEquals(new int[] {0, 1, 2}, objects.get(0).triangles());
        assertArrayEquals(new double[] {2, 0, 0, 1, 1, 0, 1, 0, 0, 0, 0, 0}, objects.get(1).positions());
        assertArrayEquals(new int[] {0, 1, 2, 2, 1, 3}, objects.get(1).triangles());
        ObjModel model = ObjReader.read(file("two.obj", content));
        assertEquals(3, model.objects().get(0).mesh().getVertexCount()); // v 5 5 5 is in neither
        assertEquals(4, model.objects().get(1).mesh().getVertexCount());
        assertEquals(new Vector3(2, 0, 0), model.objects().get(1).mesh().getVertex(0));
    }

    @Test
    void distinctTuplesOfOnePositionBecomeDistinctVertices() throws IOException {
        // Position 1 with three texture coordinates (a UV seam): three vertices; a repeated tuple is shared.
        StringBuilder content = new StringBuilder("v 0 0 0\nv 1 0 0\nv 0 1 0\n");
        int copies = 300; // enough tuples of one position to make the hash table probe and collide
        for (int i = 0; i < copies; i++) {
            content.append("vt ").append(i).append(" 0\n");
        }
        for (int i = 1; i <= copies; i++) {
            content.append("f 1/").append(i).append(" 2/1 3/1\n");
        }
        content.append("f 1/7 2/1 3/1\n");
        MeshArrays m = single(content.toString(), ObjReader.Normals.FLAT);
        assertEquals(copies + 2, m.positions().length / 3);
        for (int i = 0; i < copies; i++) {
            int corner = m.triangles()[3 * i];
            assertEquals(i, m.uvs()[2 * corner], "u of the first corner of face " + (i + 1));
        }
        assertEquals(m.triangles()[3 * 6], m.triangles()[3 * copies], "the repeated tuple 1/7 is one vertex");
        assertEquals(1, m.triangles()[1]);
        assertEquals(1, m.triangles()[3 * 5 + 1], "2/1 is shared by every face");
    }

    @Test
    void objectsSplitAtEveryOAndGAndAreNamed() throws IOException {
        String content = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                + "f 1 2 3\n"                     // before any o/g: named after the file
                + "o Cube\ng Cube_body\nf 1 2 3\n" // g before any face renames the pending object
                + "o empty\n"                     // no faces: dropped
                + "g left arm\nf 1 2 3\nf 3 2 1\n"  // several group names, joined
                + "o\nf 1 2 3\n"                  // no name: the file's
                + "g last\n";                     // trailing, empty: dropped
        ObjModel model = ObjReader.read(file("robot.obj", content));
        List<String> names = model.objects().stream().map(ObjObject::name).toList();
        assertEquals(List.of("robot", "Cube_body", "left arm", "robot"), names);
        assertEquals(List.of(1, 1, 2, 1), model.objects().stream().map(o -> o.mesh().getTriangleCount()).toList());
        assertEquals(5, model.getTriangleCount());
        assertEquals(dir.resolve("robot.obj"), model.file());
    }

    @Test
    void theFirstMaterialOfEachObjectIsRecordedAndCarriesOver() throws IOException {
        String content = "mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                + "o plain\nf 1 2 3\n"
                + "o red\nusemtl red\nf 1 2 3\nusemtl blue\nf 1 2 3\n"
                + "o inherits\nf 1 2 3\n"                 // usemtl is a state: still blue
                + "o late\nusemtl green paint\nf 1 2 3\n";
        ObjModel model = ObjReader.read(file("m.obj", content));
        assertNull(model.objects().get(0).material());
        assertEquals("red", model.objects().get(1).material());
        assertEquals("blue", model.objects().get(2).material());
        assertEquals("green paint", model.objects().get(3).material());
        // A face without a material, then one with: the object's material is the first one used.
        ObjModel later = ObjReader.read(file("n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl gold\nf 1 2 3\n"));
        assertEquals("gold", later.objects().get(0).material());
    }

    @Test
    void layoutVariationsReadLikeThePlainFile() throws IOException {
        String plain = "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 2 2 1\nvt 0.5 1\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\n";
        MeshArrays expected = single(plain, ObjReader.Normals.SMOOTH);
        String[] variants = {
            plain.replace("\n", "\r\n"),
            plain.substring(0, plain.length() - 1),                            // no final newline
            "\uFEFF" + plain,                                                  // UTF-8 byte order mark
            "# a comment\n\n   \n\t\n" + plain.replace("\n", "   \t\n") + "# end",
            plain.replace("v ", "\t v\t  ").replace("f ", "  f\t").replace(" 0\n", " 0  # trailing comment\n"),
            plain.replace("f 1/1/1 2/1/1", "f 1/1/1 \\\n  2/1/1").replace("v 2 2", "v 2\\\r\n 2"), // continuations
            plain.replace("\n", "\r\n").replaceAll("\r\n$", ""),             // CRLF, no final newline
            "s 1\no thing\nmtllib a.mtl\ng part\nusemtl m\n" + plain + "s off\nl 1 2\np 1\nvp 0.5\n"
                + "cstype bspline\ndeg 3\ncurv 0 1 1 2 \\\n 3 4\nparm u 0 0 1 1\nend\n",
        };
        for (String variant : variants) {
            MeshArrays actual = single(variant, ObjReader.Normals.SMOOTH);
            String shown = variant.replace("\r", "\\r").replace("\n", "\\n");
            assertArrayEquals(expected.positions(), actual.positions(), shown);
            assertArrayEquals(expected.triangles(), actual.triangles(), shown);
            assertArrayEquals(expected.normals(), actual.normals(), shown);
            assertArrayEquals(expected.uvs(), actual.uvs(), shown);
        }
    }

    @Test
    void optionalValuesAreAcceptedAndDropped() throws IOException {
        String content = "v 0 0 0 1\nv 1 0 0 0.9 0.1 0.2\nv 0 1 0 1 0.5 0.5 0.5\nvt 0.25\nvt 0.5 0.75 1\n"
                + "f 1/1 2/2 3/1\n";
        MeshArrays m = single(content, ObjReader.Normals.FLAT);
        assertArrayEquals(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, m.positions());
        assertArrayEquals(new double[] {0.25, 0, 0.5, 0.75, 0.25, 0}, m.uvs()); // missing v is 0, w dropped
        assertNull(m.normals()); // FLAT and no vn: the mesh shades with e1 × e2
    }

    @Test
    void numbersInEveryWrittenFormAreRead() throws IOException {
        MeshArrays m = single("v +1.5 -.25 3.\nv 1e-5 -2E+2 0.000\nv 1234567890123456789012 7 -0\nf 1 2 3\n",
                ObjReader.Normals.FLAT);
        assertArrayEquals(new double[] {1.5, -0.25, 3, 1e-5, -200, 0, 1.234567890123456789012e21, 7, -0.0},
                m.positions());
    }

    @Test
    void anObjectMixingUvAndNoUvFacesGivesZeroUvsToTheRest() throws IOException {
        MeshArrays m = single("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0.5 0.5\nf 1/1 2/1 3/1\nf 2 4 3\n",
                ObjReader.Normals.FLAT);
        // (2, vt 1) and (2, no vt) are different tuples: six vertices, the last three with UV (0, 0).
        assertArrayEquals(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, m.positions());
        assertArrayEquals(new int[] {0, 1, 2, 3, 4, 5}, m.triangles());
        assertArrayEquals(new double[] {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0, 0, 0, 0, 0, 0}, m.uvs());
    }

    @Test
    void degenerateTrianglesAreKeptInFileOrderAndFlagged() throws IOException {
        ObjModel model = ObjReader.read(file("d.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\nf 1 1 4\n"));
        Mesh mesh = model.objects().get(0).mesh();
        assertEquals(3, mesh.getTriangleCount());
        assertTrue(mesh.isDegenerate(0));
        assertFalse(mesh.isDegenerate(1));
        assertTrue(mesh.isDegenerate(2));
        assertEquals(2, mesh.getDegenerateCount());
    }

    @Test
    void theMeshShadesWithTheFileNormalsAndUvs() throws IOException {
        ObjModel model = ObjReader.read(file("shade.obj", VERTICES + "f 1/1/1 2/2/3 3/3/2\n"));
        Mesh mesh = model.objects().get(0).mesh();
        assertTrue(mesh.hasNormals());
        assertTrue(mesh.hasUVs());
        // Aimed at vertex 2, (2, 0, 0): every triangle there interpolates to that vertex's normal and UV.
        CollisionData hit = mesh.checkCollision(new Ray(new Vector3(2, 0, 5), new Vector3(0, 0, -1)));
        assertTrue(hit.isHit());
        assertTrue(new Vector3(S, 0, S).approximatelyEquals(hit.getNormal(), 1e-12), hit::toString);
        assertEquals(1, hit.getU(), 1e-12);
        assertEquals(0, hit.getV(), 1e-12);
        CollisionData middle = mesh.checkCollision(new Ray(new Vector3(0.5, 0.5, 5), new Vector3(0, 0, -1)));
        assertEquals(0, middle.getTriangleIndex());
        assertEquals(5, middle.getT(), 1e-12);
    }

    @Test
    void everyEntryPointReadsTheSameModel() throws IOException {
        String content = VERTICES + "o a\nf 1 2 3\n";
        byte[] bytes = content.getBytes(StandardCharsets.UTF_8);
        Path path = file("same.obj", content);
        ObjModel fromPath = ObjReader.read(path);
        ObjModel fromPathFlat = ObjReader.read(path, ObjReader.Normals.FLAT);
        ObjModel fromBytes = ObjReader.read(bytes, "same.obj", ObjReader.Normals.SMOOTH);
        ObjModel fromStream = ObjReader.read(new ByteArrayInputStream(bytes), "same.obj", ObjReader.Normals.SMOOTH);
        assertTrue(fromPath.objects().get(0).mesh().hasNormals(), "SMOOTH is the default");
        assertFalse(fromPathFlat.objects().get(0).mesh().hasNormals());
        for (ObjModel model : List.of(fromBytes, fromStream)) {
            assertEquals(Path.of("same.obj"), model.file());
            assertEquals("a", model.objects().get(0).name());
            assertEquals(fromPath.objects().get(0).mesh().getVertex(1), model.objects().get(0).mesh().getVertex(1));
            assertTrue(model.objects().get(0).mesh().hasNormals());
        }
        assertThrows(UnsupportedOperationException.class, () -> fromPath.objects().add(fromPath.objects().get(0)));
    }
}
