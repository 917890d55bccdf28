package rayo.geometry;

import rayo.math.Vector3;

/**
 * The lecture's visibility function: {@code V(x, y) = 1} when {@code x} and {@code y} are
 * mutually visible, 0 when something lies between them.
 *
 * <p>It is answered with a shadow ray: the segment from {@code x} to {@code y} as the ray
 * {@code x + t·(y − x)}, and any hit with {@code t} strictly inside the segment blocks. The
 * segment is open and, in addition, shortened at both ends by
 * <pre>
 * δ = EPSILON · max(1, |x|∞, |y|∞)        (EPSILON = 1e-9)
 * </pre>
 * in world units. Without that, a point that lies on a surface (a hit point about to be
 * shaded) would be shadowed by that very surface: its coordinates are rounded, so the
 * surface may be found again at a tiny {@code t > 0}. The error of a computed hit point is
 * a few ulps of its coordinates, about {@code 1e-16·|x|}; δ is ten million times that, and
 * still invisible at any scene scale. A blocker thinner than δ at an end point is not seen;
 * a segment leaving a surface at a grazing angle below about {@code 1e-6} radians may still
 * shadow itself. Points closer than {@code 2δ} are visible.
 */
public final class Visibility {

    /** The relative shortening of the segment at each end; see the class comment. */
    public static final double EPSILON = 1e-9;

    private Visibility() {
    }

    /**
     * {@code V(x, y)}: whether nothing of {@code scene} (a primitive or a {@link Group})
     * blocks the open segment between {@code x} and {@code y}. Symmetric up to rounding.
     */
    public static boolean visible(Primitive scene, Vector3 x, Vector3 y) {
        Ray shadow = shadowRay(x, y);
        return shadow == null || !scene.intersects(shadow);
    }

    /**
     * The shadow ray of the segment {@code x → y}: origin {@code x + s·(y − x)}, direction
     * {@code y − x}, maximum distance {@code 1 − 2s}, with {@code s = δ/|y − x|}; null when the
     * points are closer than {@code 2δ}.
     */
    public static Ray shadowRay(Vector3 x, Vector3 y) {
        double scale = Math.max(1, Math.max(infinityNorm(x), infinityNorm(y)));
        double delta = EPSILON * scale;
        Vector3 d = y.subtract(x);
        double length = d.magnitude();
        if (!(length > 2 * delta)) {
            return null;
        }
        double s = delta / length;
        return new Ray(x.add(d.scale(s)), d, 1 - 2 * s);
    }

    private static double infinityNorm(Vector3 v) {
        return Math.max(Math.abs(v.x()), Math.max(Math.abs(v.y()), Math.abs(v.z())));
    }
}
