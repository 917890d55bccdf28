package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import rayo.math.Vector3;

/** Barycentrics, interpolated normals and UVs, and the mesh's triangle index. */
class TriangleAndMeshTest {

    private static final Vector3 P0 = new Vector3(0, 0, 0);
    private static final Vector3 P1 = new Vector3(2, 0, 0);
    private static final Vector3 P2 = new Vector3(0, 2, 0);
    private static final Ray AT_HALF_QUARTER = new Ray(new Vector3(1, 0.5, 3), new Vector3(0, 0, -1));

    @Test
    void barycentricsLocateTheHit() {
        CollisionData hit = new Triangle(P0, P1, P2).checkCollision(AT_HALF_QUARTER);
        assertEquals(0.5, hit.getB1(), 1e-15);
        assertEquals(0.25, hit.getB2(), 1e-15);
        assertEquals(3, hit.getT(), 1e-15);
        assertEquals(Vector3.UNIT_Z, hit.getNormal()); // (p1 − p0) × (p2 − p0), counter-clockwise
        assertEquals(0, hit.getTriangleIndex());
        // Without UVs, (u, v) = (b1, b2); the tangent is the first edge.
        assertEquals(0.5, hit.getU(), 1e-15);
        assertEquals(0.25, hit.getV(), 1e-15);
        assertEquals(Vector3.UNIT_X, hit.getTangent());
    }

    @Test
    void vertexNormalsAreInterpolatedAndTheGeometricNormalKept() {
        Vector3 n0 = new Vector3(0, 0, 1), n1 = new Vector3(1, 0, 1), n2 = new Vector3(0, 1, 1);
        CollisionData hit = new Triangle(P0, P1, P2).withNormals(n0, n1, n2).checkCollision(AT_HALF_QUARTER);
        Vector3 expected = n0.scale(0.25).add(n1.normalize().scale(0.5)).add(n2.normalize().scale(0.25)).normalize();
        assertTrue(expected.approximatelyEquals(hit.getNormal(), 1e-15), hit::toString);
        assertEquals(Vector3.UNIT_Z, hit.getGeometricNormal());
        assertEquals(0, hit.getTangent().dotProduct(hit.getNormal()), 1e-15);
    }

    @Test
    void uvsAreInterpolatedAndTheTangentFollowsU() {
        // u runs along +Y on this triangle: (u, v) = (y/2, x/2).
        Triangle t = new Triangle(P0, P1, P2).withUVs(0, 0, 0, 1, 1, 0);
        CollisionData hit = t.checkCollision(AT_HALF_QUARTER);
        assertEquals(0.25, hit.getU(), 1e-15);
        assertEquals(0.5, hit.getV(), 1e-15);
        assertTrue(Vector3.UNIT_Y.approximatelyEquals(hit.getTangent(), 1e-15), hit::toString);
    }

    @Test
    void aMeshReportsWhichTriangleWasHitAndTheNearestWins() {
        double[] positions = {
            -1, -1, 0, 1, -1, 0, 0, 1, 0,     // triangle 0 at z = 0
            -1, -1, 1, 1, -1, 1, 0, 1, 1,     // triangle 1 at z = 1 (nearer from above)
            -1, -1, -1, 1, -1, -1, 0, 1, -1};  // triangle 2 at z = -1
        double[] normals = new double[27];
        for (int i = 0; i < 9; i++) {
            normals[3 * i + 2] = 1;
        }
        double[] uvs = new double[18];
        for (int i = 0; i < 9; i++) {
            uvs[2 * i] = positions[3 * i];
            uvs[2 * i + 1] = positions[3 * i + 1];
        }
        Mesh mesh = new Mesh(positions, new int[] {0, 1, 2, 3, 4, 5, 6, 7, 8}, normals, uvs, rayo.math.Transform.identity());
        Ray down = new Ray(new Vector3(0.1, 0.2, 5), new Vector3(0, 0, -1));
        CollisionData hit = mesh.checkCollision(down);
        assertEquals(1, hit.getTriangleIndex());
        assertEquals(4, hit.getT(), 1e-15);
        assertEquals(0.1, hit.getU(), 1e-15); // UVs were set to (x, y)
        assertEquals(0.2, hit.getV(), 1e-15);
        assertEquals(Vector3.UNIT_X, hit.getTangent());
        assertEquals(2, mesh.checkCollision(new Ray(new Vector3(0.1, 0.2, -5), Vector3.UNIT_Z)).getTriangleIndex());
        assertEquals(1, mesh.checkCollision(down.withMaxDistance(4.5)).getTriangleIndex());
        assertEquals(1, mesh.checkCollision(down.withMaxDistance(5.5)).getTriangleIndex(), "nearest, not first");
        assertFalse(mesh.checkCollision(down.withMaxDistance(3.5)).isHit());
        assertEquals(4, mesh.hitDistance(down), 1e-15);
        assertEquals(new AABB(new Vector3(-1, -1, -1), new Vector3(1, 1, 1)), mesh.getLocalBounds());
    }

    @Test
    void aMeshTriangleHitsLikeTheSameTriangle() {
        Mesh mesh = new Mesh(new double[] {0, 0, 0, 2, 0, 0, 0, 2, 0}, new int[] {0, 1, 2});
        CollisionData m = mesh.checkCollision(AT_HALF_QUARTER);
        CollisionData t = new Triangle(P0, P1, P2).checkCollision(AT_HALF_QUARTER);
        assertEquals(t.getT(), m.getT());
        assertEquals(t.getPoint(), m.getPoint());
        assertEquals(t.getNormal(), m.getNormal());
        assertEquals(t.getB1(), m.getB1());
        assertEquals(t.getB2(), m.getB2());
    }
}
