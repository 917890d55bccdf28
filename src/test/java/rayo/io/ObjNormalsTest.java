package rayo.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static rayo.io.ObjReaderTest.single;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import rayo.io.MeshBuilder.MeshArrays;
import rayo.io.ObjReader.Normals;

/** Smooth (area-weighted) and flat normals for faces without vn, and the degenerate cases. */
class ObjNormalsTest {

    private static double[] normalOf(MeshArrays m, int vertex) {
        return Arrays.copyOfRange(m.normals(), 3 * vertex, 3 * vertex + 3);
    }

    private static double[] unit(double x, double y, double z) {
        double l = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / l, y / l, z / l};
    }

    @Test
    void smoothNormalsWeighTrianglesByArea() throws ObjFormatException {
        // Two triangles share the edge from (0,0,0) to (0,1,0): one in z = 0 (area 2, normal +Z),
        // one tilted up the other way (area 0.5·|(−1,0,1)×...|). The shared vertices get the sum of
        // the unnormalised cross products, so the large flat triangle dominates.
        String content = "v 0 0 0\nv 4 0 0\nv 0 1 0\nv -1 0 1\nf 1 2 3\nf 1 3 4\n";
        MeshArrays m = single(content, Normals.SMOOTH);
        // Cross products: (4,0,0)×(0,1,0) = (0,0,4); (0,1,0)×(−1,0,1) = (1,0,1).
        double[] shared = unit(1, 0, 5);
        assertArrayEquals(shared, normalOf(m, 0), 1e-15);
        assertArrayEquals(shared, normalOf(m, 2), 1e-15);
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(m, 1), 1e-15);
        assertArrayEquals(unit(1, 0, 1), normalOf(m, 3), 1e-15);
        // Not the average of unit normals, which would be unit(0.7071, 0, 1.7071).
        assertTrue(Math.abs(normalOf(m, 0)[0] - unit(Math.sqrt(0.5), 0, 1 + Math.sqrt(0.5))[0]) > 0.1);
    }

    @Test
    void polygonsContributeEachFanTriangle() throws ObjFormatException {
        // A quad folded along its diagonal 1-3: fan triangles (1,2,3) in z = 0 and (1,3,4) tilted.
        MeshArrays m = single("v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 2\nf 1 2 3 4\n", Normals.SMOOTH);
        // (2,0,0)×(2,2,0) = (0,0,4); (2,2,0)×(0,2,2) = (4,−4,4).
        assertArrayEquals(unit(4, -4, 8), normalOf(m, 0), 1e-15);
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(m, 1), 1e-15);
        assertArrayEquals(unit(4, -4, 8), normalOf(m, 2), 1e-15);
        assertArrayEquals(unit(1, -1, 1), normalOf(m, 3), 1e-15);
    }

    @Test
    void smoothingIsPerObject() throws ObjFormatException {
        // The same shared positions in two objects: each object smooths only over its own faces.
        String content = "v 0 0 0\nv 4 0 0\nv 0 1 0\nv -1 0 1\no a\nf 1 2 3\no b\nf 1 3 4\n";
        var objects = ObjReaderTest.arrays(content, Normals.SMOOTH);
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(objects.get(0), 0), 1e-15);
        assertArrayEquals(unit(1, 0, 1), normalOf(objects.get(1), 0), 1e-15);
    }

    @Test
    void flatWithoutAnyVnGivesAMeshWithoutNormals() throws Exception {
        String content = "v 0 0 0\nv 4 0 0\nv 0 1 0\nv -1 0 1\nf 1 2 3\nf 1 3 4\n";
        MeshArrays m = single(content, Normals.FLAT);
        assertNull(m.normals());
        assertEquals(4, m.positions().length / 3, "vertices stay shared");
        assertFalse(ObjReader.read(content.getBytes(StandardCharsets.UTF_8), "f.obj", Normals.FLAT).objects().get(0)
                .mesh().hasNormals());
    }

    @Test
    void flatWithMixedFacesDuplicatesTheVerticesOfFacesWithoutVn() throws ObjFormatException {
        String content = "v 0 0 0\nv 4 0 0\nv 0 1 0\nv -1 0 1\nvn 0 1 0\n"
                + "f 1//1 2//1 3//1\n"   // with normals: shared vertices 0, 1, 2
                + "f 1 3 4\n";           // without: three vertices of its own with its geometric normal
        MeshArrays flat = single(content, Normals.FLAT);
        assertArrayEquals(new int[] {0, 1, 2, 3, 4, 5}, flat.triangles());
        assertArrayEquals(new double[] {0, 0, 0, 4, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, -1, 0, 1}, flat.positions());
        for (int v = 0; v < 3; v++) {
            assertArrayEquals(new double[] {0, 1, 0}, normalOf(flat, v), 1e-15);
            assertArrayEquals(unit(1, 0, 1), normalOf(flat, v + 3), 1e-15);
        }
        // SMOOTH on the same file: the vn face keeps the file's normals, the other is smoothed over both.
        MeshArrays smooth = single(content, Normals.SMOOTH);
        assertArrayEquals(new int[] {0, 1, 2, 3, 4, 5}, smooth.triangles()); // different tuples (vn vs none)
        assertArrayEquals(new double[] {0, 1, 0}, normalOf(smooth, 0), 1e-15);
        assertArrayEquals(unit(1, 0, 5), normalOf(smooth, 3), 1e-15);
        assertArrayEquals(unit(1, 0, 5), normalOf(smooth, 4), 1e-15);
        assertArrayEquals(unit(1, 0, 1), normalOf(smooth, 5), 1e-15);
    }

    @Test
    void aVertexOnlyDegenerateTrianglesUseGetsPlusZAndNoNaN() throws Exception {
        String content = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 4 5\n";
        MeshArrays m = single(content, Normals.SMOOTH);
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(m, 3)); // only the collinear (2, 4, 5)
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(m, 4));
        for (double value : m.normals()) {
            assertTrue(Double.isFinite(value));
        }
        // The Mesh accepts it: no zero normal reaches its constructor.
        assertEquals(1, ObjReader.read(content.getBytes(StandardCharsets.UTF_8), "d.obj", Normals.SMOOTH).objects()
                .get(0).mesh().getDegenerateCount());
    }

    @Test
    void normalsThatCancelFallBackToTheLargestTriangle() throws ObjFormatException {
        // A sheet written twice with opposite windings: the sums vanish at every vertex.
        String content = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 3\nf 1 2 3\nf 1 3 2\nf 1 4 2\n";
        MeshArrays m = single(content, Normals.SMOOTH);
        // Vertex 2 (0,1,0): only the two sheet triangles, equal sizes: the first in file order, +Z.
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(m, 2), 1e-15);
        // Vertex 0: the sheet cancels, the triangle (1,4,2) remains: (0,0,3)×(1,0,0) = (0,3,0).
        assertArrayEquals(new double[] {0, 1, 0}, normalOf(m, 0), 1e-15);
        // Two triangles cancelling exactly, plus a third smaller one: that one is what is left.
        MeshArrays larger = single("v 0 0 0\nv 4 0 0\nv 0 4 0\nf 1 2 3\nf 1 3 2\n", Normals.SMOOTH);
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(larger, 0), 1e-15);
        MeshArrays reversed = single("v 0 0 0\nv 4 0 0\nv 0 4 0\nf 1 3 2\nf 1 2 3\n", Normals.SMOOTH);
        assertArrayEquals(new double[] {0, 0, -1}, normalOf(reversed, 0), 1e-15, "the first largest wins");
    }

    @Test
    void zeroAndTinyFileNormalsAreHandled() throws Exception {
        String content = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 1e-200 0 1e-200\n"
                + "f 1//1 2//2 3//2\n";
        MeshArrays m = single(content, Normals.SMOOTH);
        assertArrayEquals(new double[] {0, 0, 1}, normalOf(m, 0), 1e-15, "zero vn: the smooth normal");
        assertArrayEquals(unit(1, 0, 1), normalOf(m, 1), 1e-15, "tiny vn: normalised without underflow");
        assertTrue(ObjReader.read(content.getBytes(StandardCharsets.UTF_8), "z.obj", Normals.FLAT).objects().get(0)
                .mesh().hasNormals());
    }

    @Test
    void faceWithVnKeepsFileNormalsInBothModes() throws ObjFormatException {
        String content = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 3 4\nf 1//1 2//1 3//1\n";
        for (Normals mode : Normals.values()) {
            MeshArrays m = single(content, mode);
            for (int v = 0; v < 3; v++) {
                assertArrayEquals(new double[] {0, 0.6, 0.8}, normalOf(m, v), 1e-15, mode.toString());
            }
        }
    }
}
