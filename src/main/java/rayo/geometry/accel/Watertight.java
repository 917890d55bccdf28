package rayo.geometry.accel;

/**
 * The watertight ray–triangle test of Woop, Benthin and Wald, "Watertight Ray/Triangle
 * Intersection" (JCGT 2013), as pbrt-v4 writes it, on doubles. The triangle kernel of
 * {@link rayo.geometry.Triangle} and {@link rayo.geometry.Mesh}.
 *
 * <p><b>Why.</b> Möller–Trumbore's barycentric tests round differently on the two triangles
 * of an edge, so a ray aimed at a shared edge or vertex of a closed mesh can slip through
 * both. Here the ray is made the {@code +z} axis of a sheared frame, and each triangle is
 * tested by three 2-D edge functions of its sheared vertices. An edge's function depends only
 * on its two vertices, and is computed as {@code f(P, Q) = P_x·Q_y − P_y·Q_x}, so the
 * neighbour that shares the edge computes {@code f(Q, P)}, exactly {@code −f(P, Q)}: a ray is
 * inside one of the two triangles or on the edge, never outside both.
 *
 * <p><b>Per ray</b> ({@link #axisZ}): {@code k_z} is the axis of the largest {@code |d|},
 * {@code k_x = k_z + 1}, {@code k_y = k_x + 1} (mod 3), and the shear is
 * {@code S_x = −d_kx/d_kz}, {@code S_y = −d_ky/d_kz}, {@code S_z = 1/d_kz}.
 * <b>Per triangle</b>, for each vertex {@code p}: {@code p' = p − o} permuted to
 * {@code (k_x, k_y, k_z)}, then {@code x = p'_x + S_x·p'_z}, {@code y = p'_y + S_y·p'_z}.
 * <pre>
 * e₀ = f(p₁, p₂),   e₁ = f(p₂, p₀),   e₂ = f(p₀, p₁),   det = e₀ + e₁ + e₂
 * hit when e₀, e₁, e₂ are all ≥ 0 or all ≤ 0, det ≠ 0, and 0 &lt; t ≤ t_max, where
 * t = (e₀·S_z·p'₀z + e₁·S_z·p'₁z + e₂·S_z·p'₂z) / det,   bᵢ = eᵢ / det
 * </pre>
 * Edges and vertices belong to the triangle, both faces are hit, and a degenerate triangle
 * ({@code det = 0}) never is. {@code b₀ + b₁ + b₂ = 1} up to rounding.
 */
public final class Watertight {

    /** Where the edge functions' products stop being safe: beyond these, the rescaled path. */
    static final double SAFE_MIN = 0x1p-500, SAFE_MAX = 0x1p500;
    /** Sheared coordinates this small make products that may underflow. */
    private static final double SMALL = 0x1p-250;

    private Watertight() {
    }

    /** The axis of the largest {@code |d|}: the ray's {@code z} in the sheared frame. */
    public static int axisZ(double dx, double dy, double dz) {
        double ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
        return ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    }

    /**
     * {@link #intersect(double[], int, int, int, int, int, int, double, double, double, double, double, double,
     * double, double[])} for the ray {@code o + t·d} given plainly: the per-ray frame is set up
     * here (for one triangle; a mesh walk sets it up once per ray), as one copy of the kernel
     * for each {@code k_z}, so that the permuted axes are constants and their components are
     * picked without a branch each (misses 1.2× faster, hits 1.06–1.07×: docs/benchmarks.md, stop 16).
     */
    public static double intersect(double[] p, int a, int b, int c, double ox, double oy, double oz, double dx,
            double dy, double dz, double maxDistance, double[] bary) {
        switch (axisZ(dx, dy, dz)) {
            case 0: {
                double sz = 1 / dx;
                return intersect(p, a, b, c, 1, 2, 0, oy, oz, ox, -dy * sz, -dz * sz, sz, maxDistance, bary);
            }
            case 1: {
                double sz = 1 / dy;
                return intersect(p, a, b, c, 2, 0, 1, oz, ox, oy, -dz * sz, -dx * sz, sz, maxDistance, bary);
            }
            default: {
                double sz = 1 / dz;
                return intersect(p, a, b, c, 0, 1, 2, ox, oy, oz, -dx * sz, -dy * sz, sz, maxDistance, bary);
            }
        }
    }

    /** Component {@code k} of {@code (x, y, z)}. */
    public static double axis(int k, double x, double y, double z) {
        return k == 0 ? x : k == 1 ? y : z;
    }

    /**
     * The {@code t} of the hit of the triangle whose corners are {@code p[a..a+2]},
     * {@code p[b..b+2]}, {@code p[c..c+2]}, or {@code +∞}. The ray is given in its frame:
     * {@code kx, ky, kz} the permuted axes, {@code okx, oky, okz} the origin's coordinates
     * along them, {@code sx, sy, sz} the shear. When {@code bary} is not null and the ray hits,
     * it receives {@code b₁} and {@code b₂} (the weights of the corners at {@code b} and
     * {@code c}).
     */
    public static double intersect(double[] p, int a, int b, int c, int kx, int ky, int kz, double okx, double oky,
            double okz, double sx, double sy, double sz, double maxDistance, double[] bary) {
        double az = p[a + kz] - okz, bz = p[b + kz] - okz, cz = p[c + kz] - okz;
        double ax = p[a + kx] - okx + sx * az, ay = p[a + ky] - oky + sy * az;
        double bx = p[b + kx] - okx + sx * bz, by = p[b + ky] - oky + sy * bz;
        double cx = p[c + kx] - okx + sx * cz, cy = p[c + ky] - oky + sy * cz;
        double e0 = bx * cy - by * cx;
        double e1 = cx * ay - cy * ax;
        double e2 = ax * by - ay * bx;
        if (mixedSigns(e0, e1, e2)) {
            return Double.POSITIVE_INFINITY;
        }
        double det = e0 + e1 + e2;
        if (!(Math.abs(det) >= SAFE_MIN && Math.abs(det) <= SAFE_MAX)) {
            // Zero: parallel or degenerate, unless the products underflowed; infinite or NaN: they
            // overflowed. Both happen only for coordinates beyond 2^±250 of the ray's origin.
            return det == 0 && maxAbs(ax, ay, bx, by, cx, cy) >= SMALL ? Double.POSITIVE_INFINITY
                    : rescaled(ax, ay, az, bx, by, bz, cx, cy, cz, sz, maxDistance, bary);
        }
        double scaled = (e0 * az + e1 * bz + e2 * cz) * sz;
        // t = scaled/det must be positive: the signs tell without dividing. Its bound t ≤ t_max is
        // tested on t itself, so that a ray cut off exactly at a hit still has it (scaled ≤ t·det
        // could round the other way).
        if (det > 0 ? !(scaled > 0) : !(scaled < 0)) {
            return Double.POSITIVE_INFINITY;
        }
        double inv = 1 / det;
        double t = scaled * inv;
        if (!(t > 0 && t <= maxDistance)) {
            return Double.POSITIVE_INFINITY;
        }
        if (bary != null) {
            bary[0] = e1 * inv;
            bary[1] = e2 * inv;
        }
        return t;
    }

    /**
     * The test again with the sheared coordinates scaled by the power of two {@code 2^−m} that
     * brings their largest magnitude into {@code [1, 2)}: exact, so the edge functions keep
     * their signs (and a shared edge its exact negation), the barycentrics are unchanged and
     * {@code t} is scaled by {@code 2^−m}. For triangles far larger or smaller than their
     * distance from the ray's origin allows in plain doubles (issue 10, item 6).
     */
    private static double rescaled(double ax, double ay, double az, double bx, double by, double bz, double cx,
            double cy, double cz, double sz, double maxDistance, double[] bary) {
        double m = Math.max(maxAbs(ax, ay, bx, by, cx, cy), Math.max(Math.abs(az * sz), Math.max(Math.abs(bz * sz),
                Math.abs(cz * sz))));
        if (!(m > 0 && m < Double.POSITIVE_INFINITY)) {
            return Double.POSITIVE_INFINITY;
        }
        int k = -Math.getExponent(m);
        ax = Math.scalb(ax, k); ay = Math.scalb(ay, k); bx = Math.scalb(bx, k); by = Math.scalb(by, k);
        cx = Math.scalb(cx, k); cy = Math.scalb(cy, k);
        double zA = Math.scalb(az * sz, k), zB = Math.scalb(bz * sz, k), zC = Math.scalb(cz * sz, k);
        double e0 = bx * cy - by * cx, e1 = cx * ay - cy * ax, e2 = ax * by - ay * bx;
        if (mixedSigns(e0, e1, e2)) {
            return Double.POSITIVE_INFINITY;
        }
        double det = e0 + e1 + e2;
        if (det == 0) {
            return Double.POSITIVE_INFINITY;
        }
        double inv = 1 / det;
        double t = Math.scalb((e0 * zA + e1 * zB + e2 * zC) * inv, -k);
        if (!(t > 0 && t <= maxDistance && t < Double.POSITIVE_INFINITY)) {
            return Double.POSITIVE_INFINITY;
        }
        if (bary != null) {
            bary[0] = e1 * inv;
            bary[1] = e2 * inv;
        }
        return t;
    }

    /**
     * Whether the edge functions have strictly opposite signs, some {@code < 0} and some
     * {@code > 0}: the ray passes outside the triangle (a zero is on an edge, so inside).
     * Written with {@code |} and {@code &}, not {@code ||} and {@code &&}: one branch on the
     * outcome instead of up to six on the signs, which vary from one missed triangle to the next
     * (1.08–1.11× on camera rays, 1.1–1.2× on shadow segments: docs/benchmarks.md, stop 15).
     */
    private static boolean mixedSigns(double e0, double e1, double e2) {
        return (e0 < 0 | e1 < 0 | e2 < 0) & (e0 > 0 | e1 > 0 | e2 > 0);
    }

    private static double maxAbs(double a, double b, double c, double d, double e, double f) {
        return Math.max(Math.max(Math.max(Math.abs(a), Math.abs(b)), Math.max(Math.abs(c), Math.abs(d))),
                Math.max(Math.abs(e), Math.abs(f)));
    }
}
