package rayo.geometry;

import java.util.Objects;
import rayo.math.Vector3;

/**
 * Many rays and their answers in one reusable object, for a renderer that traces a tile or a
 * row at a time: Embree's ray streams ({@code rtcIntersect1M}), in plain arrays. Fill it
 * with {@link #add}, hand it to {@code Scene.intersect(batch)} (closest hits) or
 * {@code Scene.intersects(batch)} (any hit), read the answers per ray, {@link #clear()} it
 * and fill it again ({@link #add(double, double, double, double, double, double, double)} takes
 * a ray's numbers, with no {@link Ray} made). Nothing is allocated after construction: the rays and answers live in
 * flat arrays ("structure of arrays"), and the inverse directions are computed as rays are
 * added.
 *
 * <p>The answers are exactly those of the single-ray queries: ray {@code i}'s
 * {@link #getT(int)} is {@code scene.hitDistance(getRay(i))}, its {@link #getObjectIndex(int)}
 * and {@link #getTriangleIndex(int)} those of {@code scene.intersect(getRay(i))}.
 * {@code Scene.collisionData(batch, i)} gives the full {@link CollisionData} of a hit.
 *
 * <p><b>Tiles are faster.</b> Every 64 rays of a batch (rays {@code 0..63}, {@code 64..127}, …)
 * that leave one eye, or one small region, as a narrow bundle in one octant, such as the
 * 8 × 8 pixels of a camera's tile, are walked through the scene's tree of meshes as one packet:
 * one box test a node for all of them, then each ray's own tests at the leaves (with
 * {@code --add-modules jdk.incubator.vector}; docs/benchmarks.md, stop 33: 1.3–1.5× single rays
 * on the lecture scene's camera rays). Other rays, the 64 pixels of one row among them, are
 * walked one by one. Either way the answers are the same.
 *
 * <p>Not thread-safe: one batch per thread, as one tile per thread.
 */
public final class RayBatch {

    final double[] ox, oy, oz, dx, dy, dz, ix, iy, iz, maxDistance;
    private final double[] t, b1, b2;
    private final int[] object, triangle;
    private int size;

    /**
     * An empty batch that holds up to {@code capacity} rays.
     *
     * @param capacity the most rays it holds
     * @throws IllegalArgumentException if {@code capacity} is not positive
     */
    public RayBatch(int capacity) {
        if (capacity <= 0) {
            throw new IllegalArgumentException("a ray batch holds at least one ray, not " + capacity);
        }
        ox = new double[capacity];
        oy = new double[capacity];
        oz = new double[capacity];
        dx = new double[capacity];
        dy = new double[capacity];
        dz = new double[capacity];
        ix = new double[capacity];
        iy = new double[capacity];
        iz = new double[capacity];
        maxDistance = new double[capacity];
        t = new double[capacity];
        b1 = new double[capacity];
        b2 = new double[capacity];
        object = new int[capacity];
        triangle = new int[capacity];
    }

    /**
     * The most rays this batch holds.
     *
     * @return its capacity
     */
    public int capacity() {
        return ox.length;
    }

    /**
     * The number of rays added since the last {@link #clear()}.
     *
     * @return the number of rays
     */
    public int size() {
        return size;
    }

    /** Empties the batch (its arrays are kept for the next rays). */
    public void clear() {
        size = 0;
    }

    /**
     * Adds {@code ray} as the next ray; its answers start as a miss.
     *
     * @param ray the ray, in world space; its origin, direction and maximum distance are
     *     copied (with the inverse direction {@code 1/d} the box tests use), not the object
     * @return its index in the batch, {@code size() − 1} after the call
     * @throws IllegalStateException if the batch is full
     * @throws NullPointerException if {@code ray} is null
     */
    public int add(Ray ray) {
        Objects.requireNonNull(ray, "ray");
        if (size == ox.length) {
            throw new IllegalStateException("the ray batch is full (" + ox.length + " rays); clear it first");
        }
        int i = size++;
        ox[i] = ray.ox;
        oy[i] = ray.oy;
        oz[i] = ray.oz;
        dx[i] = ray.dx;
        dy[i] = ray.dy;
        dz[i] = ray.dz;
        ix[i] = ray.invDx;
        iy[i] = ray.invDy;
        iz[i] = ray.invDz;
        maxDistance[i] = ray.maxDistance;
        setMiss(i);
        return i;
    }

    /**
     * Adds the ray {@code o + t·d}, {@code 0 < t ≤ t_max}, as the next ray, from its numbers: what
     * {@link #add(Ray)} does for {@code new Ray(o, d, t_max)}, with the same checks, and no
     * {@link Ray} made. A renderer that computes its rays' numbers fills a batch with them and
     * allocates nothing per ray; its answers start as a miss.
     *
     * @param ox the origin's x ({@code o}, within {@code ±}{@link Limits#MAX_COORDINATE})
     * @param oy the origin's y
     * @param oz the origin's z
     * @param dx the direction's x ({@code d}, kept as given: {@code t} counts lengths of it)
     * @param dy the direction's y
     * @param dz the direction's z
     * @param maxDistance {@code t_max}, the largest {@code t} at which a hit counts ({@code +∞}
     *     for none)
     * @return its index in the batch, {@code size() − 1} after the call
     * @throws IllegalArgumentException as {@link Ray#Ray(Vector3, Vector3, double)} does: if a
     *     number is not finite (but {@code t_max}, which may be {@code +∞}), the direction is zero
     *     or subnormal, the origin lies beyond {@code ±}{@link Limits#MAX_COORDINATE}, or
     *     {@code t_max} is negative or NaN
     * @throws IllegalStateException if the batch is full
     */
    public int add(double ox, double oy, double oz, double dx, double dy, double dz, double maxDistance) {
        Ray.check(ox, oy, oz, dx, dy, dz, maxDistance);
        if (size == this.ox.length) {
            throw new IllegalStateException("the ray batch is full (" + this.ox.length + " rays); clear it first");
        }
        int i = size++;
        this.ox[i] = ox;
        this.oy[i] = oy;
        this.oz[i] = oz;
        this.dx[i] = dx;
        this.dy[i] = dy;
        this.dz[i] = dz;
        ix[i] = 1 / dx;
        iy[i] = 1 / dy;
        iz[i] = 1 / dz;
        this.maxDistance[i] = maxDistance;
        setMiss(i);
        return i;
    }

    /**
     * Ray {@code i}, as it was added.
     *
     * @param i the ray's index in the batch, {@code 0..size() − 1}, as {@link #add} returned it
     * @return a new {@link Ray} equal to the one added
     * @throws IndexOutOfBoundsException if {@code i} is not the index of a ray added since the
     *     last {@link #clear()}
     */
    public Ray getRay(int i) {
        check(i);
        return new Ray(new Vector3(ox[i], oy[i], oz[i]), new Vector3(dx[i], dy[i], dz[i]), maxDistance[i]);
    }

    /**
     * Whether ray {@code i} hit something (closest hit) or is blocked (any hit).
     *
     * @param i the ray's index in the batch, {@code 0..size() − 1}, as {@link #add} returned it
     * @return whether it hit
     * @throws IndexOutOfBoundsException if {@code i} is not the index of a ray added since the
     *     last {@link #clear()}
     */
    public boolean isHit(int i) {
        check(i);
        return object[i] >= 0;
    }

    /**
     * The {@code t} of ray {@code i}'s closest hit, {@code +∞} for a miss (after an any-hit
     * query, 0 for a blocked ray).
     *
     * @param i the ray's index in the batch, {@code 0..size() − 1}, as {@link #add} returned it
     * @return its hit distance
     * @throws IndexOutOfBoundsException if {@code i} is not the index of a ray added since the
     *     last {@link #clear()}
     */
    public double getT(int i) {
        check(i);
        return t[i];
    }

    /**
     * The index of the object ray {@code i} hit, in the scene's order, or −1 (after an any-hit
     * query, 0 for a blocked ray: any hit does not say what blocks it).
     *
     * @param i the ray's index in the batch, {@code 0..size() − 1}, as {@link #add} returned it
     * @return the object's index
     * @throws IndexOutOfBoundsException if {@code i} is not the index of a ray added since the
     *     last {@link #clear()}
     */
    public int getObjectIndex(int i) {
        check(i);
        return object[i];
    }

    /**
     * The triangle ray {@code i} hit, within its mesh in file order, or −1 when it hit no
     * mesh (or missed).
     *
     * @param i the ray's index in the batch, {@code 0..size() − 1}, as {@link #add} returned it
     * @return the triangle's index
     * @throws IndexOutOfBoundsException if {@code i} is not the index of a ray added since the
     *     last {@link #clear()}
     */
    public int getTriangleIndex(int i) {
        check(i);
        return triangle[i];
    }

    /**
     * Barycentric {@code b₁} of ray {@code i}'s hit on a triangle (0 otherwise).
     *
     * @param i the ray's index in the batch, {@code 0..size() − 1}, as {@link #add} returned it
     * @return {@code b₁}
     * @throws IndexOutOfBoundsException if {@code i} is not the index of a ray added since the
     *     last {@link #clear()}
     */
    public double getB1(int i) {
        check(i);
        return b1[i];
    }

    /**
     * Barycentric {@code b₂} of ray {@code i}'s hit on a triangle (0 otherwise).
     *
     * @param i the ray's index in the batch, {@code 0..size() − 1}, as {@link #add} returned it
     * @return {@code b₂}
     * @throws IndexOutOfBoundsException if {@code i} is not the index of a ray added since the
     *     last {@link #clear()}
     */
    public double getB2(int i) {
        check(i);
        return b2[i];
    }

    void setMiss(int i) {
        t[i] = Double.POSITIVE_INFINITY;
        object[i] = -1;
        triangle[i] = -1;
        b1[i] = 0;
        b2[i] = 0;
    }

    void setHit(int i, double distance, int objectIndex, int triangleIndex, double bary1, double bary2) {
        t[i] = distance;
        object[i] = objectIndex;
        triangle[i] = triangleIndex;
        b1[i] = bary1;
        b2[i] = bary2;
    }

    void setOccluded(int i) {
        setHit(i, 0, 0, -1, 0, 0);
    }

    private void check(int i) {
        if (i < 0 || i >= size) {
            throw new IndexOutOfBoundsException("ray " + i + " of a batch of " + size);
        }
    }
}
