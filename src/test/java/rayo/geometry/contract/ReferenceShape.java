package rayo.geometry.contract;

import java.util.List;

/**
 * An independent description of a primitive's canonical shape in its local space, which the
 * {@link PrimitiveContract} checks a {@link rayo.geometry.Primitive} against. It never calls
 * an intersection kernel: it knows only the <em>distance</em> from a point to the surface,
 * the outward normal of the surface, and where the surface lies. {@link ReferenceShapes}
 * has one for every rayo primitive; for a shape of your own (a torus, a cone), extend this
 * class.
 *
 * <p>The contract finds the reference hit of a ray by sphere tracing {@link #distance}:
 * from a point at distance {@code d} from the surface, the ball of radius {@code d} holds no
 * surface, so the ray may advance by {@code d} and can never step over a surface. That is
 * only sound if {@code distance} is never larger than the true Euclidean distance, and the
 * point-on-surface check is only meaningful if it is not much smaller; so it must be the
 * exact distance (Inigo Quilez's exact distance functions are the model).
 */
public abstract class ReferenceShape {

    private final String name;
    private final double[] min;
    private final double[] max;
    private final double scale;

    /**
     * A shape called {@code name} whose surface lies in the box {@code [min, max]} of local
     * space (which may be flat on an axis, like a disc's). For an unbounded surface (a plane)
     * give a box where rays should be aimed and override {@link #clip}.
     *
     * @throws IllegalArgumentException if the box is not finite, {@code min > max} on an
     *     axis, or the box is a single point
     */
    protected ReferenceShape(String name, double[] min, double[] max) {
        this.name = name;
        this.min = min.clone();
        this.max = max.clone();
        double d2 = 0;
        for (int i = 0; i < 3; i++) {
            if (!(Double.isFinite(min[i]) && Double.isFinite(max[i]) && min[i] <= max[i])) {
                throw new IllegalArgumentException("a reference shape's box must be finite with min <= max, but is "
                        + java.util.Arrays.toString(min) + " .. " + java.util.Arrays.toString(max));
            }
            d2 += (max[i] - min[i]) * (max[i] - min[i]);
        }
        if (!(d2 > 0)) {
            throw new IllegalArgumentException("a reference shape's box must not be a single point");
        }
        this.scale = Math.sqrt(d2);
    }

    /** A short description, such as {@code sphere(r = 1.0)}. */
    public final String name() {
        return name;
    }

    /** The lower corner of the box that holds the surface (or, unbounded, where rays are aimed). */
    public final double[] min() {
        return min.clone();
    }

    /** The upper corner of that box. */
    public final double[] max() {
        return max.clone();
    }

    /**
     * The size of the shape, the diagonal of its box: every tolerance of the contract that is
     * a length in local space is a multiple of it.
     */
    public final double scale() {
        return scale;
    }

    /**
     * The Euclidean distance from the local point {@code (x, y, z)} to the surface: zero on
     * it, positive on either side (unsigned: inside a solid it is the distance to its
     * boundary). It must be exact; see the class comment.
     */
    public abstract double distance(double x, double y, double z);

    /**
     * Adds to {@code out} the outward unit normal of every piece of the surface that passes
     * within {@code radius} of the local point {@code (x, y, z)}: one normal on a smooth
     * surface, two or three near a box's edge or corner. "Outward" is rayo's convention for
     * {@link rayo.geometry.CollisionData#getNormal()}: out of a closed solid, along the defining
     * normal of a flat shape (local +Z for a disc or rectangle, {@code (p₁−p₀)×(p₂−p₀)} for a
     * triangle, radially outward on an open tube even seen from inside).
     */
    public abstract void normals(double x, double y, double z, double radius, List<double[]> out);

    /**
     * The distance from a point on the surface to the nearest place where a ray's hit or
     * miss may flip by rounding: a boundary curve (a disc's rim, a triangle's edges) or a
     * crease (a box's edges, a cylinder's rims, a mesh's edges). Rays that hit within the
     * contract's band of one are not judged. {@code +∞} (the default) for a smooth closed
     * surface such as a sphere.
     */
    public double edgeDistance(double x, double y, double z) {
        return Double.POSITIVE_INFINITY;
    }

    /**
     * The interval {@code [t₀, t₁]} of the line {@code o + t·d} (any sign of {@code t}) outside
     * which it cannot come within {@code pad} of the surface, or null if it never does. The
     * default clips the line to the box {@code [min − pad, max + pad]}; an unbounded shape
     * overrides it (a plane returns the slab {@code |p·n| ≤ pad}, possibly infinite).
     */
    public double[] clip(double ox, double oy, double oz, double dx, double dy, double dz, double pad) {
        double t0 = Double.NEGATIVE_INFINITY, t1 = Double.POSITIVE_INFINITY;
        double[] o = {ox, oy, oz}, d = {dx, dy, dz};
        for (int i = 0; i < 3; i++) {
            double lo = min[i] - pad, hi = max[i] + pad;
            if (d[i] == 0) {
                if (o[i] < lo || o[i] > hi) {
                    return null;
                }
                continue;
            }
            double a = (lo - o[i]) / d[i], b = (hi - o[i]) / d[i];
            t0 = Math.max(t0, Math.min(a, b));
            t1 = Math.min(t1, Math.max(a, b));
        }
        return t0 <= t1 ? new double[] {t0, t1} : null;
    }

    @Override
    public String toString() {
        return name;
    }
}
