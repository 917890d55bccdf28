package rayo.geometry;

import rayo.math.Vector3;

/**
 * A ray {@code R(t) = o + t·d}, the lecture's {@code P = P₀ + t·V}: a position (the origin
 * {@code o}), a direction {@code d} and a maximum distance {@code t_max}.
 *
 * <p><b>The direction is not normalised.</b> {@code t} counts lengths of {@code d}: the point
 * at {@code t} is {@code o + t·d}, at a Euclidean distance {@code t·|d|} from the origin. For
 * a unit direction {@code t} is the distance itself. Keeping {@code d} as given is what lets a
 * primitive move the ray into its local space ({@code M⁻¹·o}, {@code M⁻¹·d}) without
 * renormalising, so that the same {@code t} names the same point in both spaces. A hit counts
 * when {@code 0 < t ≤ t_max}; {@code t_max} is measured in the same units as {@code t}.
 *
 * <p>The inverse direction {@code (1/d_x, 1/d_y, 1/d_z)} is precomputed for the slab tests
 * of boxes and bounds; a zero component gives a signed infinity there, which the slab test
 * relies on. Immutable; the components are also kept as plain fields so that the
 * intersection kernels read them without a pointer chase.
 */
public final class Ray {

    final double ox;
    final double oy;
    final double oz;
    final double dx;
    final double dy;
    final double dz;
    final double invDx;
    final double invDy;
    final double invDz;
    final double maxDistance;
    private final Vector3 position;
    private final Vector3 direction;

    /**
     * The ray from {@code position} along {@code direction} with no maximum distance
     * ({@code t_max = +∞}).
     *
     * @param position the origin {@code o}, within {@code ±}{@link Limits#MAX_COORDINATE}
     * @param direction the direction {@code d}, kept as given (not normalised)
     * @throws IllegalArgumentException if the direction is the zero vector
     * @throws IllegalArgumentException if the direction is subnormal or the position lies beyond
     *     {@code ±}{@link Limits#MAX_COORDINATE}, as for {@link #Ray(Vector3, Vector3, double)}
     */
    public Ray(Vector3 position, Vector3 direction) {
        this(position, direction, Double.POSITIVE_INFINITY);
    }

    /**
     * The ray from {@code position} along {@code direction}, whose hits count up to
     * {@code t = maxDistance}.
     *
     * @param position the origin {@code o}
     * @param direction the direction {@code d}, kept as given (not normalised): {@code t} counts
     *     lengths of it
     * @param maxDistance {@code t_max}, the largest {@code t} at which a hit counts, in lengths of
     *     {@code d}
     * @throws IllegalArgumentException if the direction is the zero vector or subnormal (no
     *     component reaches {@link Double#MIN_NORMAL} in magnitude), if a component of the
     *     position lies beyond {@code ±}{@link Limits#MAX_COORDINATE}, or if
     *     {@code maxDistance} is negative or NaN ({@code +∞} is allowed)
     * @throws NullPointerException if {@code position} or {@code direction} is null
     */
    public Ray(Vector3 position, Vector3 direction, double maxDistance) {
        check(position.x(), position.y(), position.z(), direction.x(), direction.y(), direction.z(), maxDistance);
        this.position = position;
        this.direction = direction;
        this.ox = position.x();
        this.oy = position.y();
        this.oz = position.z();
        this.dx = direction.x();
        this.dy = direction.y();
        this.dz = direction.z();
        this.invDx = 1 / dx;
        this.invDy = 1 / dy;
        this.invDz = 1 / dz;
        this.maxDistance = maxDistance;
    }

    /**
     * Checks the components of a ray, {@code o}, {@code d} and {@code t_max}, as
     * {@link #Ray(Vector3, Vector3, double)} needs them (and {@link RayBatch#add(double, double,
     * double, double, double, double, double)}, which takes them as numbers): finite, the
     * direction not zero nor subnormal, the origin within {@code ±}{@link Limits#MAX_COORDINATE},
     * {@code t_max ≥ 0} (or {@code +∞}).
     *
     * @throws IllegalArgumentException naming the problem and the numbers at fault
     */
    static void check(double ox, double oy, double oz, double dx, double dy, double dz, double maxDistance) {
        if (!Double.isFinite(ox) || !Double.isFinite(oy) || !Double.isFinite(oz) || !Double.isFinite(dx)
                || !Double.isFinite(dy) || !Double.isFinite(dz)) {
            throw new IllegalArgumentException("Ray position " + text(ox, oy, oz) + " and direction "
                    + text(dx, dy, dz) + " must be finite");
        }
        if (dx == 0 && dy == 0 && dz == 0) {
            throw new IllegalArgumentException("Ray direction must not be the zero vector (position " + text(ox, oy, oz)
                    + ")");
        }
        if (!(Shapes.maxAbs(dx, dy, dz) >= Double.MIN_NORMAL)) {
            throw new IllegalArgumentException("Ray direction " + text(dx, dy, dz) + " is subnormal: no component reaches "
                    + Double.MIN_NORMAL + " (Double.MIN_NORMAL) in magnitude, so it has lost its precision; scale it up");
        }
        if (!(Shapes.maxAbs(ox, oy, oz) <= Limits.MAX_COORDINATE)) {
            throw new IllegalArgumentException("Ray position " + text(ox, oy, oz) + " lies beyond ±"
                    + Limits.MAX_COORDINATE + " (Limits.MAX_COORDINATE)");
        }
        if (!(maxDistance >= 0)) {
            throw new IllegalArgumentException("Ray maximum distance must be >= 0 (or +Infinity), but is " + maxDistance);
        }
    }

    /** Three components as {@link Vector3#toString()} writes them. */
    private static String text(double x, double y, double z) {
        return "(" + x + ", " + y + ", " + z + ")";
    }

    /**
     * The ray for components already known to be valid: a local ray made by an invertible
     * transform of a valid world ray. Package-private; no checks.
     */
    Ray(double ox, double oy, double oz, double dx, double dy, double dz, double maxDistance) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.dx = dx;
        this.dy = dy;
        this.dz = dz;
        this.invDx = 1 / dx;
        this.invDy = 1 / dy;
        this.invDz = 1 / dz;
        this.maxDistance = maxDistance;
        this.position = new Vector3(ox, oy, oz);
        this.direction = new Vector3(dx, dy, dz);
    }

    /**
     * The segment from {@code from} to {@code to} as a ray: direction {@code to − from},
     * maximum distance 1, so {@code t ∈ (0, 1]} covers the segment and {@code t = 1} is
     * {@code to}.
     *
     * @param from the start of the segment, the ray's origin ({@code t = 0})
     * @param to the end of the segment ({@code t = 1})
     * @return the ray with direction {@code to − from} and maximum distance 1
     * @throws IllegalArgumentException if the two points are equal
     */
    public static Ray between(Vector3 from, Vector3 to) {
        if (from.equals(to)) {
            throw new IllegalArgumentException("Ray.between needs two different points, but both are " + from);
        }
        return new Ray(from, to.subtract(from), 1);
    }

    /**
     * The origin {@code o}.
     *
     * @return the origin
     */
    public Vector3 getPosition() {
        return position;
    }

    /**
     * The direction {@code d}, as given (not normalised).
     *
     * @return the direction
     */
    public Vector3 getDirection() {
        return direction;
    }

    /**
     * The largest {@code t} at which a hit still counts; {@code +∞} when unbounded.
     *
     * @return {@code t_max}, in lengths of the direction
     */
    public double getMaxDistance() {
        return maxDistance;
    }

    /**
     * One component of the inverse direction, {@code 1/d_axis} (axis 0, 1, 2 for x, y, z);
     * a zero component of {@code d} gives ±∞, with the sign of that zero.
     *
     * @param axis the axis index: 0 for X, 1 for Y, 2 for Z
     * @return {@code 1/d_axis}
     * @throws IndexOutOfBoundsException if {@code axis} is not 0, 1 or 2
     */
    public double getInverseDirection(int axis) {
        switch (axis) {
            case 0: return invDx;
            case 1: return invDy;
            case 2: return invDz;
            default: throw new IndexOutOfBoundsException("axis must be 0, 1 or 2, but is " + axis);
        }
    }

    /**
     * The same position and direction with another maximum distance.
     *
     * @param maxDistance the new largest {@code t} at which a hit counts ({@code +∞} allowed)
     * @return the ray {@code o + t·d} with that maximum distance
     * @throws IllegalArgumentException if {@code maxDistance} is negative or NaN
     */
    public Ray withMaxDistance(double maxDistance) {
        if (!(maxDistance >= 0)) {
            throw new IllegalArgumentException("Ray maximum distance must be >= 0 (or +Infinity), but is " + maxDistance);
        }
        // Not re-checked against the limits: this may be a local ray, which lies outside them.
        return new Ray(ox, oy, oz, dx, dy, dz, maxDistance);
    }

    /**
     * The point {@code o + t·d}.
     *
     * @param t the ray parameter, in lengths of the direction
     * @return the point on the ray's line at {@code t} (also for {@code t} outside {@code (0,
     *     t_max]})
     * @throws IllegalArgumentException if {@code t} is not finite or the point overflows
     */
    public Vector3 pointAt(double t) {
        return new Vector3(ox + t * dx, oy + t * dy, oz + t * dz);
    }

    @Override
    public String toString() {
        return "Ray[position=" + position + ", direction=" + direction + ", maxDistance=" + maxDistance + "]";
    }
}
