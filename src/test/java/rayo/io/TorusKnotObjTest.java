package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import org.junit.jupiter.api.Test;
import rayo.geometry.Mesh;
import rayo.math.Vector3;

/** The bundled knot mesh is what its generator makes, and a closed, outward-wound tube. */
class TorusKnotObjTest {

    @Test
    void theCommittedFileIsTheGeneratorsOutput() throws IOException {
        String committed = Files.readString(TorusKnotObj.FILE, StandardCharsets.UTF_8);
        assertTrue(committed.equals(TorusKnotObj.generate()),
                "scenes/meshes/knot.obj differs from TorusKnotObj.generate(): run TorusKnotObj.main to regenerate it");
        assertTrue(Files.size(TorusKnotObj.FILE) < 300_000, "knot.obj should stay small");
    }

    @Test
    void theKnotIsOneClosedMeshWoundOutwards() throws IOException {
        ObjModel model = ObjReader.read(TorusKnotObj.FILE, ObjReader.Normals.FLAT);
        assertEquals(1, model.objects().size());
        Mesh mesh = model.objects().get(0).mesh();
        assertEquals(2 * TorusKnotObj.SEGMENTS * TorusKnotObj.SIDES, mesh.getTriangleCount());
        assertEquals(0, mesh.getDegenerateCount());
        // Divergence theorem: Σ p0·(p1 × p2)/6 is the enclosed volume, positive when every
        // triangle is counter-clockwise seen from outside; the tube's is its cross-section, a
        // regular polygon of SIDES sides, times the length of the core curve (Pappus).
        double volume = 0;
        for (int t = 0; t < mesh.getTriangleCount(); t++) {
            Vector3 p0 = mesh.getVertex(mesh.getTriangleVertex(t, 0));
            Vector3 p1 = mesh.getVertex(mesh.getTriangleVertex(t, 1));
            Vector3 p2 = mesh.getVertex(mesh.getTriangleVertex(t, 2));
            volume += p0.dotProduct(p1.crossProduct(p2)) / 6;
        }
        double length = 0;
        for (int i = 0; i < 10_000; i++) {
            double[] a = TorusKnotObj.curve(2 * Math.PI * i / 10_000), b = TorusKnotObj.curve(2 * Math.PI * (i + 1) / 10_000);
            length += Math.sqrt(Math.pow(a[0] - b[0], 2) + Math.pow(a[1] - b[1], 2) + Math.pow(a[2] - b[2], 2));
        }
        int n = TorusKnotObj.SIDES;
        double r = TorusKnotObj.TUBE_RADIUS;
        double expected = 0.5 * n * Math.sin(2 * Math.PI / n) * r * r * length;
        assertEquals(expected, volume, 0.01 * expected, "volume " + volume + " for a tube of " + expected);
    }
}
