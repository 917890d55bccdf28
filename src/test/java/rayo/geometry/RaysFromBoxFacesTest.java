package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rayo.geometry.accel.BinaryBvh;
import rayo.geometry.accel.WideBvh;
import rayo.math.Vector3;

/**
 * Rays that start on, or within rounding of, the faces of a mesh's tree boxes, where a slab
 * test meets {@code 0·∞ = NaN} (a zero direction component) or an origin a float step from a
 * face, and rays with a tiny non-zero direction component (an inverse of {@code 10¹³}). Each
 * ray's answer must be the brute-force one (every triangle tested with the same kernel), in
 * whichever walk runs: the scalar binary one, the 4-wide or the 8-wide vector one (the test
 * runs in each of the build's test executions). Stop 21's float box test
 * (docs/raybench/stop21/float-boxes-8-wide-conservative-experiment.patch) was checked with
 * these rays too.
 */
class RaysFromBoxFacesTest {

    private static final int RAYS = 6000;

    @Test
    void raysFromTheFacesOfTheTreesBoxesFindWhatBruteForceFinds() {
        check(MeshBvhTest.soup(400, 0.3, 5), 1);
        check(TestMeshes.sphere(16, 32, 1), 2);
        check(MeshBvhTest.offset(MeshBvhTest.soup(300, 0.2, 6), 1e6), 3);
    }

    private static void check(Mesh mesh, long seed) {
        float[] faces = faces(mesh);
        Triangle[] triangles = new Triangle[mesh.getTriangleCount()];
        for (int i = 0; i < triangles.length; i++) {
            if (!mesh.isDegenerate(i)) {
                triangles[i] = new Triangle(corner(mesh, i, 0), corner(mesh, i, 1), corner(mesh, i, 2));
            }
        }
        AABB b = mesh.getWorldBounds();
        SplittableRandom r = new SplittableRandom(seed);
        int hits = 0;
        for (int k = 0; k < RAYS; k++) {
            Ray ray = ray(r, b, faces, triangles);
            double expected = Double.POSITIVE_INFINITY;
            for (Triangle t : triangles) {
                if (t != null) {
                    expected = Math.min(expected, t.hitDistance(ray));
                }
            }
            assertEquals(expected, mesh.hitDistance(ray), () -> "closest hit of " + ray);
            assertEquals(expected != Double.POSITIVE_INFINITY, mesh.intersects(ray), () -> "any hit of " + ray);
            hits += expected != Double.POSITIVE_INFINITY ? 1 : 0;
        }
        assertTrue(hits > RAYS / 20, "the rays must hit often enough to test something: " + hits);
    }

    /** The finite box coordinates of the mesh's tree, wide or binary. */
    private static float[] faces(Mesh mesh) {
        if (mesh.tree() instanceof WideBvh wide) {
            // (Empty slots hold boxes no ray enters: not finite.)
            float[] finite = new float[6 * wide.width * wide.nodeCount()];
            int n = 0;
            for (int node = 0; node < wide.nodeCount(); node++) {
                for (int face = 0; face < 6; face++) {
                    for (int c = 0; c < wide.width; c++) {
                        float f = wide.box(node, face, c);
                        if (Float.isFinite(f)) {
                            finite[n++] = f;
                        }
                    }
                }
            }
            return java.util.Arrays.copyOf(finite, n);
        }
        return ((BinaryBvh) mesh.tree()).bounds;
    }

    /**
     * An origin whose coordinate on one axis is a box face, its neighbouring double or float, or
     * a hair beside it, the others random around the bounds; a direction that is random, has
     * a zero component along that axis (parallel to the face), or a tiny one; aimed at a point
     * of a random triangle.
     */
    private static Ray ray(SplittableRandom r, AABB b, float[] faces, Triangle[] triangles) {
        double[] o = {random(r, b.minX, b.maxX), random(r, b.minY, b.maxY), random(r, b.minZ, b.maxZ)};
        int axis = r.nextInt(3);
        double face = faces[r.nextInt(faces.length)];
        switch (r.nextInt(6)) {
            case 0 -> o[axis] = face;
            case 1 -> o[axis] = Math.nextUp(face);
            case 2 -> o[axis] = Math.nextDown(face);
            case 3 -> o[axis] = Math.nextUp((float) face);
            case 4 -> o[axis] = Math.nextDown((float) face);
            default -> o[axis] = face + (r.nextBoolean() ? 1 : -1) * Math.ulp((float) face) * r.nextDouble();
        }
        // Towards a random point of a random triangle, so that many rays hit.
        Triangle target = triangles[r.nextInt(triangles.length)];
        double[] d = {r.nextGaussian(), r.nextGaussian(), r.nextGaussian()};
        if (target != null) { // (else a random direction)
            double u = r.nextDouble(), v = r.nextDouble() * (1 - u);
            Vector3 p = target.getVertex(0).scale(1 - u - v).add(target.getVertex(1).scale(u)).add(target.getVertex(2).scale(v));
            d = new double[] {p.x() - o[0], p.y() - o[1], p.z() - o[2]};
        }
        int kind = r.nextInt(3);
        if (kind == 0) {
            d[axis] = 0; // parallel to the face: an infinite inverse on that axis
        } else if (kind == 1) {
            d[axis] = (r.nextBoolean() ? 1 : -1) * 1e-13; // nearly parallel: an inverse of 10^13
        }
        if (d[0] == 0 && d[1] == 0 && d[2] == 0) {
            d[(axis + 1) % 3] = 1;
        }
        return new Ray(new Vector3(o[0], o[1], o[2]), new Vector3(d[0], d[1], d[2]));
    }

    private static double random(SplittableRandom r, double lo, double hi) {
        double pad = 0.1 * (hi - lo) + 1e-3;
        return lo - pad + (hi - lo + 2 * pad) * r.nextDouble();
    }

    private static Vector3 corner(Mesh mesh, int triangle, int corner) {
        return mesh.getVertex(mesh.getTriangleVertex(triangle, corner));
    }
}
