package rayo.geometry;

import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The sphere {@code x² + y² + z² − r² = 0} of radius {@code r} centred at the local origin.
 *
 * <p>Substituting the ray {@code o + t·d} gives the lecture's quadratic
 * {@code A·t² + B·t + C = 0} with {@code A = d·d}, {@code B = 2(o·d)},
 * {@code C = o·o − r²}. It is solved in the stable form of Haines et al. ("Precision
 * Improvements for Ray/Sphere Intersection", Ray Tracing Gems, 2019): the discriminant
 * {@code B² − 4AC} is computed as {@code 4A·(r² − |f|²)}, with {@code f = o − (o·d/A)·d} the
 * vector from the centre to the closest point of the line, which does not cancel
 * catastrophically when the ray starts far away; and the two roots as
 * {@code t₀ = C/q}, {@code t₁ = q/A} with {@code q = −(B/2 + sign(B)·√(A·(r² − |f|²)))}, which
 * avoids subtracting nearly equal numbers. A negative discriminant means no real root: the
 * line misses. A zero discriminant is a tangent (grazing) ray, which hits at its one point.
 * A ray that starts inside ({@code t₀ ≤ 0 < t₁}) hits where it leaves.
 *
 * <p>Normal: the point itself over the radius, {@code p/r}, outward. UV: spherical, with the
 * local Z axis as the pole: {@code u = φ/2π} with {@code φ = atan2(y, x) ∈ [0, 2π)},
 * {@code v = θ/π} with {@code θ = acos(z/r)} (v = 0 at +Z). Tangent: {@code ∂p/∂φ = (−y, x, 0)}
 * normalised (at the poles, where it vanishes, any unit vector perpendicular to the normal).
 */
public final class Sphere extends Primitive {

    private final double radius;
    private final double radiusSquared;

    /** A sphere of the given radius at the origin, without transform. */
    public Sphere(double radius) {
        this(radius, Transform.identity());
    }

    /**
     * A sphere of the given radius, placed by {@code transform}.
     *
     * @throws IllegalArgumentException if the radius is not positive and finite
     */
    public Sphere(double radius, Transform transform) {
        super(transform);
        this.radius = Shapes.requirePositive("Sphere radius", radius);
        this.radiusSquared = radius * radius;
    }

    /** The radius {@code r}. */
    public double getRadius() {
        return radius;
    }

    @Override
    protected double localHitDistance(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        double a = dx * dx + dy * dy + dz * dz;
        double halfB = ox * dx + oy * dy + oz * dz;
        double k = halfB / a;
        double fx = ox - k * dx, fy = oy - k * dy, fz = oz - k * dz;
        double delta = radiusSquared - (fx * fx + fy * fy + fz * fz);
        if (delta < 0) {
            return Double.POSITIVE_INFINITY;
        }
        double c = ox * ox + oy * oy + oz * oz - radiusSquared;
        double q = -(halfB + Math.copySign(Math.sqrt(a * delta), halfB));
        if (q == 0) {
            return Double.POSITIVE_INFINITY; // the origin is the tangent point itself: t = 0
        }
        double t0 = c / q;
        double t1 = q / a;
        double near = Math.min(t0, t1);
        double far = Math.max(t0, t1);
        double t = near > 0 ? near : far;
        return t > 0 && t <= maxDistance ? t : Double.POSITIVE_INFINITY;
    }

    @Override
    protected CollisionData localCheckCollision(Ray ray) {
        double t = localHitDistance(ray.ox, ray.oy, ray.oz, ray.dx, ray.dy, ray.dz, ray.maxDistance);
        if (t == Double.POSITIVE_INFINITY) {
            return CollisionData.noCollision();
        }
        double x = ray.ox + t * ray.dx, y = ray.oy + t * ray.dy, z = ray.oz + t * ray.dz;
        double phi = Math.atan2(y, x);
        if (phi < 0) {
            phi += 2 * Math.PI;
        }
        double len = Math.sqrt(x * x + y * y + z * z);
        double theta = Math.acos(Math.max(-1, Math.min(1, z / len)));
        return new CollisionData(this, t, new Vector3(x, y, z), new Vector3(-y, x, 0),
                phi / (2 * Math.PI), theta / Math.PI);
    }

    @Override
    public AABB getLocalBounds() {
        return new AABB(-radius, -radius, -radius, radius, radius, radius);
    }

    @Override
    public String toString() {
        return "Sphere[radius=" + radius + ", " + getTransform() + "]";
    }
}
