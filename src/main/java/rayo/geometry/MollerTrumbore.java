package rayo.geometry;

/**
 * The ray–triangle test of Möller and Trumbore, "Fast, Minimum Storage Ray/Triangle
 * Intersection" (1997), on plain doubles; shared by {@link Triangle} and {@link Mesh}.
 * Package-private.
 *
 * <p>Solving {@code o + t·d = (1 − b₁ − b₂)p₀ + b₁p₁ + b₂p₂} by Cramer's rule with
 * {@code e₁ = p₁ − p₀}, {@code e₂ = p₂ − p₀}, {@code s = o − p₀}, {@code P = d × e₂},
 * {@code Q = s × e₁}:
 * <pre>
 * det = e₁·P,   b₁ = (s·P)/det,   b₂ = (d·Q)/det,   t = (e₂·Q)/det
 * </pre>
 * The hit counts when {@code b₁ ≥ 0}, {@code b₂ ≥ 0}, {@code b₁ + b₂ ≤ 1} and
 * {@code 0 < t ≤ t_max}: edges and vertices belong to the triangle. {@code det = 0} means the
 * ray is parallel to the triangle's plane, or the triangle is degenerate: no hit, and no
 * division. Both faces are hit (no culling).
 */
final class MollerTrumbore {

    private MollerTrumbore() {
    }

    /**
     * The {@code t} of the hit, or {@code +∞}; when {@code bary} is not null and the ray
     * hits, {@code bary[0] = b₁} and {@code bary[1] = b₂}.
     */
    static double intersect(double p0x, double p0y, double p0z, double p1x, double p1y, double p1z,
            double p2x, double p2y, double p2z, double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance, double[] bary) {
        double e1x = p1x - p0x, e1y = p1y - p0y, e1z = p1z - p0z;
        double e2x = p2x - p0x, e2y = p2y - p0y, e2z = p2z - p0z;
        double px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
        double det = e1x * px + e1y * py + e1z * pz;
        if (det == 0) {
            return Double.POSITIVE_INFINITY;
        }
        double inv = 1 / det;
        double sx = ox - p0x, sy = oy - p0y, sz = oz - p0z;
        double b1 = (sx * px + sy * py + sz * pz) * inv;
        if (!(b1 >= 0 && b1 <= 1)) {
            return Double.POSITIVE_INFINITY;
        }
        double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
        double b2 = (dx * qx + dy * qy + dz * qz) * inv;
        if (!(b2 >= 0 && b1 + b2 <= 1)) {
            return Double.POSITIVE_INFINITY;
        }
        double t = (e2x * qx + e2y * qy + e2z * qz) * inv;
        if (!(t > 0 && t <= maxDistance)) {
            return Double.POSITIVE_INFINITY;
        }
        if (bary != null) {
            bary[0] = b1;
            bary[1] = b2;
        }
        return t;
    }

    /**
     * Whether the triangle is degenerate: its edges are parallel up to rounding,
     * {@code |e₁ × e₂| ≤ 1e-12·|e₁|·|e₂|} (the sine of its angle at {@code p₀} below 1e-12),
     * which includes repeated vertices. Such a triangle has no normal and never hits.
     */
    static boolean isDegenerate(double p0x, double p0y, double p0z, double p1x, double p1y, double p1z,
            double p2x, double p2y, double p2z) {
        double e1x = p1x - p0x, e1y = p1y - p0y, e1z = p1z - p0z;
        double e2x = p2x - p0x, e2y = p2y - p0y, e2z = p2z - p0z;
        double cx = e1y * e2z - e1z * e2y, cy = e1z * e2x - e1x * e2z, cz = e1x * e2y - e1y * e2x;
        double cross2 = cx * cx + cy * cy + cz * cz;
        double e1 = e1x * e1x + e1y * e1y + e1z * e1z;
        double e2 = e2x * e2x + e2y * e2y + e2z * e2z;
        return !(cross2 > 1e-24 * e1 * e2);
    }
}
