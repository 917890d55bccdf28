package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;

/**
 * The contract on {@link Mesh}: a closed icosahedron (12 vertices, 20 triangles, wound
 * counter-clockwise seen from outside), so rays from inside leave through it and rays
 * through its edges and vertices test that no crack lets them slip between triangles.
 */
class MeshContractTest extends PrimitiveContract {

    /** The golden ratio: the icosahedron's vertices are the cyclic permutations of (0, ±1, ±φ). */
    private static final double PHI = (1 + Math.sqrt(5)) / 2;

    /** The vertices, scaled by 0.6 and moved off the origin a little. */
    static final double[] POSITIONS = icosahedron(0.6, 0.1, -0.05, 0.2);

    static final int[] TRIANGLES = outward(POSITIONS, new int[] {
        0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11,
        1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
        3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9,
        4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1});

    @Override
    protected Primitive create(Transform transform) {
        return new Mesh(POSITIONS, TRIANGLES, null, null, transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.mesh(POSITIONS, TRIANGLES);
    }

    private static double[] icosahedron(double scale, double cx, double cy, double cz) {
        double[][] v = {
            {-1, PHI, 0}, {1, PHI, 0}, {-1, -PHI, 0}, {1, -PHI, 0},
            {0, -1, PHI}, {0, 1, PHI}, {0, -1, -PHI}, {0, 1, -PHI},
            {PHI, 0, -1}, {PHI, 0, 1}, {-PHI, 0, -1}, {-PHI, 0, 1}};
        double[] p = new double[36];
        for (int i = 0; i < 12; i++) {
            p[3 * i] = cx + scale * v[i][0];
            p[3 * i + 1] = cy + scale * v[i][1];
            p[3 * i + 2] = cz + scale * v[i][2];
        }
        return p;
    }

    /**
     * The triangles, each checked to be wound outward ({@code (p₁−p₀)×(p₂−p₀)} pointing away
     * from the centre), so that the test data cannot silently hold an inward face.
     */
    private static int[] outward(double[] p, int[] triangles) {
        double cx = 0, cy = 0, cz = 0;
        for (int i = 0; i < p.length; i += 3) {
            cx += p[i] / 12;
            cy += p[i + 1] / 12;
            cz += p[i + 2] / 12;
        }
        for (int t = 0; t < triangles.length; t += 3) {
            int a = 3 * triangles[t], b = 3 * triangles[t + 1], c = 3 * triangles[t + 2];
            double e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
            double e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
            double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
            if (nx * (p[a] - cx) + ny * (p[a + 1] - cy) + nz * (p[a + 2] - cz) <= 0) {
                throw new IllegalStateException("icosahedron triangle " + t / 3 + " is wound inward");
            }
        }
        return triangles;
    }
}
