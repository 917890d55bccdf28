package rayo.geometry;

import java.util.Objects;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * A shape defined in its own local space, at the origin and without rotation, and placed in
 * the world by its TRS {@link Transform}: the lecture's "transformar el rayo a espacio
 * local".
 *
 * <p>A subclass writes one method, {@link #localCheckCollision(Ray)}, against its canonical
 * shape. {@link #checkCollision(Ray)} does the rest:
 * <ol>
 *   <li>moves the world ray into local space with the precomputed inverse,
 *       {@code o' = M⁻¹·o}, {@code d' = M⁻¹·d}, <em>without renormalising</em> {@code d'},
 *       so that {@code o' + t·d'} is the local image of {@code o + t·d} and one {@code t}
 *       serves both spaces (the identity leaves the ray as it is, and a pure translation
 *       by {@code c}, as a sphere placed at a centre has, only subtracts: {@code o' = o − c},
 *       {@code d' = d});</li>
 *   <li>intersects there;</li>
 *   <li>brings the result back: the point from {@code t} on the world ray, the normal by
 *       the inverse transpose {@code (M⁻¹)ᵀ·n} (which keeps it perpendicular to the surface
 *       under non-uniform scale) and the tangent by {@code M}, both renormalised.</li>
 * </ol>
 *
 * <p>{@link #hitDistance(Ray)} is the allocation-free form of the same query for hot loops
 * and shadow rays: only the {@code t} of the nearest hit. rayo's primitives implement it by
 * overriding {@link #localHitDistance}; a subclass that does not gets a correct default
 * built on {@code localCheckCollision}.
 *
 * <p>Magnitudes are limited as {@link Limits} says. Within them a local ray is always usable:
 * when {@code M⁻¹} would overflow or underflow it (a ray from far away towards a shape scaled
 * by 1e-300, or a direction pushed to the ends of the range), the direction is rescaled by a
 * power of two and the origin moved along the ray up to the shape's bounds first, and
 * {@code t} is converted back. A hit whose {@code t} is not a finite double, or whose point
 * lies beyond {@code ±}{@link Limits#MAX_COORDINATE}, is a miss in every query.
 *
 * <p>Each primitive also reports its bounds: {@link #getLocalBounds()} in local space and
 * {@link #getWorldBounds()}, the axis-aligned box around the transformed local bounds.
 */
public abstract class Primitive {

    private final Transform transform;
    /** Whether the transform is the identity, so rays go to local space as they are. */
    private final boolean identity;
    /** Whether it is a pure translation, so rays go to local space by {@code o' = o − t}, {@code d' = d}. */
    private final boolean translation;
    // The world-to-local matrix M⁻¹, top three rows (the bottom row of an affine matrix is 0 0 0 1).
    private final double i00, i01, i02, i03, i10, i11, i12, i13, i20, i21, i22, i23;
    private AABB worldBounds;
    /** 0 until {@link #unbounded()} is first asked, then 1 for bounded, 2 for unbounded. */
    private byte boundedness;
    /**
     * The largest coordinate magnitude of a reported hit point, {@link Limits#MAX_COORDINATE}:
     * so that every hit point is a valid origin for a secondary ray.
     */
    private static final double POINT_RANGE = Limits.MAX_COORDINATE;

    /**
     * A primitive placed by {@code transform} (local to world). Its inverse {@code M⁻¹} is
     * taken here, once, and kept for moving every ray into local space.
     *
     * @param transform the TRS transform {@code M} that carries local points to world points
     * @throws NullPointerException if {@code transform} is null
     */
    protected Primitive(Transform transform) {
        this.transform = Objects.requireNonNull(transform, "transform");
        double[] inv = transform.inverse().toArray();
        i00 = inv[0]; i01 = inv[1]; i02 = inv[2]; i03 = inv[3];
        i10 = inv[4]; i11 = inv[5]; i12 = inv[6]; i13 = inv[7];
        i20 = inv[8]; i21 = inv[9]; i22 = inv[10]; i23 = inv[11];
        identity = transform.equals(Transform.identity());
        translation = !identity && i00 == 1 && i01 == 0 && i02 == 0 && i10 == 0 && i11 == 1 && i12 == 0
                && i20 == 0 && i21 == 0 && i22 == 1;
    }

    /** Whether this primitive's transform is the identity: local space is world space. */
    final boolean placedAsIs() {
        return identity;
    }

    /**
     * The transform from local to world space, as given to the constructor.
     *
     * @return the local-to-world transform {@code M}, never null
     */
    public final Transform getTransform() {
        return transform;
    }

    /**
     * The nearest hit of {@code worldRay} with this primitive, in world space, or
     * {@link CollisionData#noCollision()}. A hit counts when {@code 0 < t ≤ t_max}; a ray that
     * starts inside a closed shape hits it where it leaves.
     *
     * @param worldRay the ray {@code o + t·d} in world space; its maximum distance {@code t_max}
     *     bounds the hits that count, and {@code t} is measured in units of its direction
     * @return the hit at the smallest such {@code t}, its point, normal and tangent in world
     *     space, or {@link CollisionData#noCollision()} for a miss (also for a hit whose point
     *     lies beyond {@code ±}{@link Limits#MAX_COORDINATE})
     * @throws NullPointerException if {@code worldRay} is null
     */
    public CollisionData checkCollision(Ray worldRay) {
        Ray local = representableLocal(worldRay) ? toLocal(worldRay) : null;
        if (local == null) {
            return farCheckCollision(worldRay);
        }
        CollisionData hit = localCheckCollision(local);
        if (!hit.isHit() || !(hit.getT() <= worldRay.maxDistance) || !pointInRange(worldRay.ox, worldRay.oy,
                worldRay.oz, worldRay.dx, worldRay.dy, worldRay.dz, hit.getT())) {
            return CollisionData.noCollision();
        }
        return toWorld(hit, worldRay, local);
    }

    /**
     * A local hit brought to world space: its local point (or, for a hit without one, the
     * point {@code t} along {@code localRay}) carried by the transform with its error bound,
     * the normal by the inverse transpose. {@code localRay} may be null for a hit that knows
     * its local point (a mesh's, interpolated from its triangle).
     */
    final CollisionData toWorld(CollisionData localHit, Ray worldRay, Ray localRay) {
        return identity ? localHit.atPoint(worldRay) : localHit.toWorld(transform, worldRay, localRay);
    }

    /**
     * The nearest hit of a ray given in local space, against the canonical shape, as the
     * lecture writes it. The ray's direction is not unit length in general; {@code t} is in
     * its units. Return {@code new CollisionData(this, t, normal[, tangent, u, v])} with the
     * outward local normal, or {@link CollisionData#noCollision()}. Hits at {@code t ≤ 0} or
     * beyond {@link Ray#getMaxDistance()} must not be returned.
     *
     * @param localRay the ray {@code o' + t·d'} in this primitive's local space, its direction
     *     the world direction carried by {@code M⁻¹} (not renormalised) and its maximum
     *     distance that of the world ray, so one {@code t} serves both spaces
     * @return the nearest hit with {@code 0 < t ≤ t_max} with its outward local normal, or
     *     {@link CollisionData#noCollision()}
     */
    protected abstract CollisionData localCheckCollision(Ray localRay);

    /**
     * The {@code t} of the nearest hit of {@code worldRay}, or {@code +∞} for a miss: the same
     * answer as {@code checkCollision(worldRay).getT()}, without building the result.
     * Allocates nothing for rayo's primitives.
     *
     * @param worldRay the ray {@code o + t·d} in world space; only hits with
     *     {@code 0 < t ≤ t_max} (its maximum distance) count
     * @return the nearest hit's {@code t}, in units of the ray's direction, or
     *     {@link Double#POSITIVE_INFINITY} for a miss
     * @throws NullPointerException if {@code worldRay} is null
     */
    public double hitDistance(Ray worldRay) {
        return hitDistance(worldRay.ox, worldRay.oy, worldRay.oz, worldRay.dx, worldRay.dy, worldRay.dz,
                worldRay.maxDistance);
    }

    /**
     * {@link #hitDistance(Ray)} for the ray {@code o + t·d} given by its components in the
     * parent space, with maximum distance {@code maxDistance}: moves it into local space with
     * {@code M⁻¹} and calls {@link #localHitDistance}. Lets a {@link Group} pass a ray on to
     * its children without building a {@code Ray} object.
     */
    final double hitDistance(double ox, double oy, double oz, double dx, double dy, double dz, double maxDistance) {
        double t;
        if (identity) {
            t = localHitDistance(ox, oy, oz, dx, dy, dz, maxDistance);
        } else if (translation) {
            t = localHitDistance(ox + i03, oy + i13, oz + i23, dx, dy, dz, maxDistance);
        } else {
            double lox = pointX(ox, oy, oz), loy = pointY(ox, oy, oz), loz = pointZ(ox, oy, oz);
            double ldx = directionX(dx, dy, dz), ldy = directionY(dx, dy, dz), ldz = directionZ(dx, dy, dz);
            t = representable(lox, loy, loz, ldx, ldy, ldz) ? localHitDistance(lox, loy, loz, ldx, ldy, ldz, maxDistance)
                    : farHitDistance(ox, oy, oz, dx, dy, dz, maxDistance);
        }
        return t == Double.POSITIVE_INFINITY || pointInRange(ox, oy, oz, dx, dy, dz, t) ? t : Double.POSITIVE_INFINITY;
    }

    /**
     * Whether the point {@code o + t·d} lies within {@code ±}{@link Limits#MAX_COORDINATE}:
     * a hit beyond (only an unbounded shape, a plane met at a grazing angle, has one) is not
     * reported, since its point cannot be represented in every space it passes through.
     */
    private static boolean pointInRange(double ox, double oy, double oz, double dx, double dy, double dz, double t) {
        return Math.abs(ox + t * dx) <= POINT_RANGE && Math.abs(oy + t * dy) <= POINT_RANGE
                && Math.abs(oz + t * dz) <= POINT_RANGE;
    }

    /** Whether the local bounds are unbounded (a plane, or a group holding one); computed once. */
    private boolean unbounded() {
        byte known = boundedness;
        if (known == 0) {
            known = getWorldBounds().isBounded() ? (byte) 1 : (byte) 2;
            boundedness = known;
        }
        return known == 2;
    }

    /**
     * Whether something of this primitive lies on the ray at some {@code 0 < t ≤ t_max}: the
     * shadow-ray query. Same answer as {@code hitDistance(ray) < ∞}, but a bounded shape with
     * many parts stops at the first part it finds hit instead of searching for the nearest.
     *
     * @param worldRay the ray {@code o + t·d} in world space; its maximum distance {@code t_max}
     *     (for a shadow ray, the distance to the light) bounds the segment tested
     * @return true when some hit lies at {@code 0 < t ≤ t_max}
     * @throws NullPointerException if {@code worldRay} is null
     */
    public boolean intersects(Ray worldRay) {
        return intersects(worldRay.ox, worldRay.oy, worldRay.oz, worldRay.dx, worldRay.dy, worldRay.dz,
                worldRay.maxDistance);
    }

    /**
     * {@link #intersects(Ray)} for a ray given by its components in the parent space; see
     * {@link #hitDistance(double, double, double, double, double, double, double)}, whose
     * world-to-local dispatch this repeats on purpose: one shared method with an any-hit flag
     * measured 15 % slower through a {@link Group} (one more level to inline per child).
     */
    final boolean intersects(double ox, double oy, double oz, double dx, double dy, double dz, double maxDistance) {
        if (unbounded()) {
            // A plane's hit may lie beyond the range, which only the nearest hit's point tells.
            return hitDistance(ox, oy, oz, dx, dy, dz, maxDistance) != Double.POSITIVE_INFINITY;
        }
        if (identity) {
            return localIntersects(ox, oy, oz, dx, dy, dz, maxDistance);
        }
        if (translation) {
            return localIntersects(ox + i03, oy + i13, oz + i23, dx, dy, dz, maxDistance);
        }
        double lox = pointX(ox, oy, oz), loy = pointY(ox, oy, oz), loz = pointZ(ox, oy, oz);
        double ldx = directionX(dx, dy, dz), ldy = directionY(dx, dy, dz), ldz = directionZ(dx, dy, dz);
        if (!representable(lox, loy, loz, ldx, ldy, ldz)) {
            return farHitDistance(ox, oy, oz, dx, dy, dz, maxDistance) != Double.POSITIVE_INFINITY;
        }
        return localIntersects(lox, loy, loz, ldx, ldy, ldz, maxDistance);
    }

    /**
     * Whether a local ray is fit for the kernels: an origin within {@code Σ|o_i| ≤ 2^1020}
     * (so that {@code t·d}, from it to any point within the range, cannot overflow) and a
     * direction whose components neither overflowed nor underflowed
     * ({@code 2^−1000 ≤ Σ|d_i| ≤ 2^1000}). False only for a ray far beyond a small-scaled
     * shape, or for a direction whose length the transform pushed to the ends of the range.
     */
    private static boolean representable(double ox, double oy, double oz, double dx, double dy, double dz) {
        double md = Math.abs(dx) + Math.abs(dy) + Math.abs(dz);
        return Math.abs(ox) + Math.abs(oy) + Math.abs(oz) <= 0x1p1020 && md >= 0x1p-1000 && md <= 0x1p1000;
    }

    /**
     * The nearest hit for a ray whose local form is not {@link #representable}: the direction
     * is first scaled by a power of two {@code 2^−k} to a largest component in {@code [1, 2)}
     * (so {@code t} in its units is {@code t·2^k}), and the origin is moved along the ray to
     * just before these bounds, {@code o₂ = o + s·d} with {@code s} the slab entry less the
     * bounds' extent, so that it lies near the shape in local space as well. The local hit
     * {@code t₂} from {@code o₂} gives {@code t = (s + t₂)·2^−k}. A ray whose local form is
     * still not representable (an unbounded shape, or a transform near the ends of the
     * range) is a miss.
     *
     * @return {@code t}, or {@code +∞}
     */
    private double farHitDistance(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        double[] start = farStart(ox, oy, oz, dx, dy, dz, maxDistance);
        if (start == null) {
            return Double.POSITIVE_INFINITY;
        }
        // The nearest hit even for an any-hit query: only its t says whether it is representable.
        double t2 = localHitDistance(start[0], start[1], start[2], start[3], start[4], start[5], start[6]);
        if (t2 == Double.POSITIVE_INFINITY) {
            return t2;
        }
        double t = Math.scalb(start[7] + t2, -(int) start[8]);
        return t > 0 && t <= maxDistance ? t : Double.POSITIVE_INFINITY;
    }

    /**
     * The moved and rescaled local ray of {@link #farHitDistance}: local origin, local
     * direction, local maximum distance, the shift {@code s} and the exponent {@code k}; null
     * when the ray certainly misses or cannot be represented. Rare, so it may allocate.
     */
    private double[] farStart(double ox, double oy, double oz, double dx, double dy, double dz, double maxDistance) {
        int k = Shapes.exponent(Shapes.maxAbs(dx, dy, dz));
        dx = Math.scalb(dx, -k); dy = Math.scalb(dy, -k); dz = Math.scalb(dz, -k);
        double max = Math.scalb(maxDistance, k);
        double shift = 0;
        AABB b = getWorldBounds();
        if (b.isBounded()) {
            double ix = 1 / dx, iy = 1 / dy, iz = 1 / dz;
            double entry = Slabs.entry(b.minX, b.minY, b.minZ, b.maxX, b.maxY, b.maxZ, ox, oy, oz, ix, iy, iz);
            double exit = Slabs.exit(b.minX, b.minY, b.minZ, b.maxX, b.maxY, b.maxZ, ox, oy, oz, ix, iy, iz);
            if (!(entry <= exit) || exit < 0 || entry > max) {
                return null;
            }
            double extent = Math.max(b.maxX - b.minX, Math.max(b.maxY - b.minY, b.maxZ - b.minZ));
            shift = Math.max(0, entry - extent);
            ox += shift * dx; oy += shift * dy; oz += shift * dz;
        }
        double lox = pointX(ox, oy, oz), loy = pointY(ox, oy, oz), loz = pointZ(ox, oy, oz);
        double ldx = directionX(dx, dy, dz), ldy = directionY(dx, dy, dz), ldz = directionZ(dx, dy, dz);
        if (!representable(lox, loy, loz, ldx, ldy, ldz)) {
            return null;
        }
        return new double[] {lox, loy, loz, ldx, ldy, ldz, max - shift, shift, k};
    }

    /**
     * Whether the local ray {@code o + t·d} hits at some {@code 0 < t ≤ maxDistance}. This
     * default asks {@link #localHitDistance}; shapes with many parts ({@link Mesh},
     * {@link Group}) override it to stop at the first part hit.
     *
     * @param ox the local ray's origin, x
     * @param oy the local ray's origin, y
     * @param oz the local ray's origin, z
     * @param dx the local ray's direction, x (not unit length in general: {@code t} is in its units)
     * @param dy the local ray's direction, y
     * @param dz the local ray's direction, z
     * @param maxDistance the largest {@code t} that counts as a hit
     * @return true when the shape is hit at some {@code 0 < t ≤ maxDistance}
     */
    protected boolean localIntersects(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        return localHitDistance(ox, oy, oz, dx, dy, dz, maxDistance) != Double.POSITIVE_INFINITY;
    }

    /**
     * The lecture's visibility function {@code V(x, y)} against this primitive (or group):
     * whether nothing of it blocks the open segment between the world points {@code x} and
     * {@code y}. See {@link Visibility} for the epsilon that keeps a surface from shadowing
     * itself.
     *
     * @param x one end of the segment, a world point
     * @param y the other end, a world point
     * @return true when no part of this primitive lies on the segment shortened by
     *     {@code δ = EPSILON·max(1, |x|∞, |y|∞)} at both ends (also when the points are closer
     *     than {@code 2δ})
     * @throws NullPointerException if {@code x} or {@code y} is null
     */
    public boolean visible(Vector3 x, Vector3 y) {
        return Visibility.visible(this, x, y);
    }

    /**
     * {@code V(x, y)} from a world hit {@code x}: whether nothing of this primitive blocks
     * {@code x.spawnRayTo(y)}, the shadow ray offset by the hit's error bound; see
     * {@link Visibility#visible(Primitive, CollisionData, Vector3)}.
     *
     * @param x a world hit
     * @param y the other end, in world space
     * @return true when the segment is clear
     * @throws IllegalStateException if {@code x} is a miss or a local result
     */
    public boolean visible(CollisionData x, Vector3 y) {
        return Visibility.visible(this, x, y);
    }

    /**
     * The {@code t} of the nearest hit of the local ray {@code o + t·d} with
     * {@code 0 < t ≤ maxDistance}, or {@code +∞}. Overridden by rayo's primitives with an
     * allocation-free kernel; this default builds the ray and calls
     * {@link #localCheckCollision(Ray)}.
     *
     * @param ox the local ray's origin, x
     * @param oy the local ray's origin, y
     * @param oz the local ray's origin, z
     * @param dx the local ray's direction, x (not unit length in general: {@code t} is in its units)
     * @param dy the local ray's direction, y
     * @param dz the local ray's direction, z
     * @param maxDistance the largest {@code t} that counts as a hit
     * @return the nearest hit's {@code t}, or {@link Double#POSITIVE_INFINITY} for a miss
     */
    protected double localHitDistance(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        CollisionData hit = localCheckCollision(new Ray(ox, oy, oz, dx, dy, dz, maxDistance));
        return hit.isHit() && hit.getT() <= maxDistance ? hit.getT() : Double.POSITIVE_INFINITY;
    }

    /**
     * The bounds of the canonical shape in local space; unbounded for a plane.
     *
     * @return the local-space axis-aligned box that contains every point of the shape
     */
    public abstract AABB getLocalBounds();

    /**
     * The axis-aligned box around this primitive in world space: the local bounds carried
     * by the transform ({@link AABB#transform}); computed once.
     *
     * @return the world-space axis-aligned box around the transformed local bounds (unbounded
     *     when the local bounds are)
     */
    public final AABB getWorldBounds() {
        AABB bounds = worldBounds;
        if (bounds == null) {
            bounds = identity ? getLocalBounds() : getLocalBounds().transform(transform);
            worldBounds = bounds;
        }
        return bounds;
    }

    /** {@code worldRay} in local space: {@code M⁻¹·o}, {@code M⁻¹·d}, same maximum distance. */
    final Ray toLocal(Ray worldRay) {
        if (identity) {
            return worldRay;
        }
        double ox = worldRay.ox, oy = worldRay.oy, oz = worldRay.oz;
        double dx = worldRay.dx, dy = worldRay.dy, dz = worldRay.dz;
        if (translation) {
            return new Ray(ox + i03, oy + i13, oz + i23, dx, dy, dz, worldRay.maxDistance);
        }
        return new Ray(pointX(ox, oy, oz), pointY(ox, oy, oz), pointZ(ox, oy, oz),
                directionX(dx, dy, dz), directionY(dx, dy, dz), directionZ(dx, dy, dz), worldRay.maxDistance);
    }

    /** Whether {@link #toLocal} of {@code worldRay} is {@link #representable}; true without a general transform. */
    private boolean representableLocal(Ray w) {
        return identity || translation || representable(pointX(w.ox, w.oy, w.oz), pointY(w.ox, w.oy, w.oz),
                pointZ(w.ox, w.oy, w.oz), directionX(w.dx, w.dy, w.dz), directionY(w.dx, w.dy, w.dz),
                directionZ(w.dx, w.dy, w.dz));
    }

    /**
     * {@link #checkCollision} for a ray whose local form is not representable: the hit of
     * the moved, rescaled ray of {@link #farHitDistance} (whose point is then computed near
     * the shape), with its {@code t} measured on {@code worldRay} again.
     */
    private CollisionData farCheckCollision(Ray worldRay) {
        double[] start = farStart(worldRay.ox, worldRay.oy, worldRay.oz, worldRay.dx, worldRay.dy, worldRay.dz,
                worldRay.maxDistance);
        if (start == null) {
            return CollisionData.noCollision();
        }
        int k = (int) start[8];
        double shift = start[7];
        double dx = Math.scalb(worldRay.dx, -k), dy = Math.scalb(worldRay.dy, -k), dz = Math.scalb(worldRay.dz, -k);
        Ray moved = new Ray(worldRay.ox + shift * dx, worldRay.oy + shift * dy, worldRay.oz + shift * dz,
                dx, dy, dz, start[6]);
        Ray local = new Ray(start[0], start[1], start[2], start[3], start[4], start[5], start[6]);
        CollisionData hit = localCheckCollision(local);
        if (!hit.isHit()) {
            return hit;
        }
        double t = Math.scalb(shift + hit.getT(), -k);
        if (!(t > 0 && t <= worldRay.maxDistance && t < Double.POSITIVE_INFINITY)
                || !pointInRange(worldRay.ox, worldRay.oy, worldRay.oz, worldRay.dx, worldRay.dy, worldRay.dz, t)) {
            return CollisionData.noCollision();
        }
        CollisionData placed = toWorld(hit, moved, local);
        return placed.withT(t);
    }

    // The rows of M⁻¹ applied to a point (w = 1) and to a direction (w = 0); small enough to inline.
    private double pointX(double x, double y, double z) {
        return i00 * x + i01 * y + i02 * z + i03;
    }

    private double pointY(double x, double y, double z) {
        return i10 * x + i11 * y + i12 * z + i13;
    }

    private double pointZ(double x, double y, double z) {
        return i20 * x + i21 * y + i22 * z + i23;
    }

    private double directionX(double x, double y, double z) {
        return i00 * x + i01 * y + i02 * z;
    }

    private double directionY(double x, double y, double z) {
        return i10 * x + i11 * y + i12 * z;
    }

    private double directionZ(double x, double y, double z) {
        return i20 * x + i21 * y + i22 * z;
    }

    @Override
    public String toString() {
        return getClass().getSimpleName() + "[" + transform + "]";
    }
}
