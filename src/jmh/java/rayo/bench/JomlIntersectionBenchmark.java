package rayo.bench;

import static rayo.bench.BenchData.N;

import java.util.concurrent.TimeUnit;

import org.joml.Intersectiond;
import org.joml.Vector2d;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import rayo.bench.RaySets.PlainRay;
import rayo.geometry.AABB;
import rayo.geometry.Plane;
import rayo.geometry.Primitive;
import rayo.geometry.Ray;
import rayo.geometry.Sphere;
import rayo.geometry.Triangle;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * rayo's {@code hitDistance} against JOML 1.10.8's {@code Intersectiond} on the same rays:
 * sphere ({@code intersectRaySphere}), plane ({@code intersectRayPlane}), triangle
 * ({@code intersectRayTriangle}, epsilon 1e-12) and axis-aligned box
 * ({@code intersectRayAab}). Both answer "hit or not, and the near {@code t}"; each
 * library's result is consumed the same way ({@code t} summed over the hits).
 *
 * <p>Placements: {@code origin} is the shape as rayo defines it locally (sphere of radius 1
 * and plane {@code z = 0} at the origin, triangle and box at their local coordinates), rayo
 * at the identity transform; {@code translated} moves every shape by {@link Scenes#OFFSET}.
 * JOML takes the centre, plane point, vertices or corners as arguments. rayo places a sphere
 * and a plane with a {@link Transform#translation} (its canonical shapes sit at the
 * origin), so there it pays the world-to-local step; a triangle and a box are given by their
 * coordinates, so rayo's translated triangle and AABB are built at the moved coordinates,
 * as a rayo user would, with the identity transform.
 *
 * <p>Rays: the mostly-hitting and mostly-missing sets of {@link RaySets} (unit directions,
 * as JOML's sphere test requires), as rayo {@link Ray}s for rayo and as {@link PlainRay}s
 * (six doubles, one object per ray) for JOML. {@code @Setup} checks that both libraries agree
 * on every ray: hit or miss, and {@code t} to 1e-9.
 *
 * <p>What each does beyond the other: rayo's sphere solves the quadratic in the stable
 * form of Haines et al. for any direction length (a square root and one division per hit,
 * nothing more per miss than the discriminant), and returns the exit when the origin is
 * inside; JOML's assumes a unit direction and uses the textbook discriminant
 * {@code |L|² − (L·d)²}, which cancels for distant origins (a square root per hit, no
 * division), and returns both roots. rayo's plane is two-sided; JOML's is one-sided ({@code n·d < ε}), so the plane sets
 * start on the normal's side, where they agree. rayo's triangle and box checks
 * {@code 0 < t ≤ t_max}; JOML's triangle returns a negative {@code t} for a triangle behind
 * the origin (the consumer here tests {@code t ≥ 0}).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Fork(1)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
public class JomlIntersectionBenchmark {

    /** JOML's epsilon for the parallel tests of the plane and triangle. */
    static final double EPSILON = 1e-12;

    @Param({"origin", "translated"})
    String placement;

    @Param({"hit", "miss"})
    String rays;

    Sphere sphere;
    Plane plane;
    Triangle triangle;
    AABB aabb;

    Ray[] sphereRays;
    Ray[] planeRays;
    Ray[] triangleRays;
    Ray[] aabbRays;
    PlainRay[] sphereJoml;
    PlainRay[] planeJoml;
    PlainRay[] triangleJoml;
    PlainRay[] aabbJoml;

    // JOML's shapes as plain doubles: centre, plane point and normal, vertices, corners.
    double cx, cy, cz, radiusSquared;
    double px, py, pz, nx, ny, nz;
    double v0x, v0y, v0z, v1x, v1y, v1z, v2x, v2y, v2z;
    double minX, minY, minZ, maxX, maxY, maxZ;

    final Vector2d result = new Vector2d();

    @Setup
    public void setup() {
        boolean moved = placement.equals("translated");
        Vector3 c = moved ? Scenes.OFFSET : Vector3.ZERO;
        Transform t = moved ? Transform.translation(c) : Transform.identity();
        boolean hits = rays.equals("hit");

        sphere = new Sphere(1, t);
        cx = c.x(); cy = c.y(); cz = c.z();
        radiusSquared = 1;
        sphereRays = rays(sphere, t, hits, 0x5EED_0401L);

        plane = new Plane(Vector3.UNIT_Z, t);
        px = c.x(); py = c.y(); pz = c.z();
        nx = 0; ny = 0; nz = 1;
        planeRays = rays(plane, t, hits, 0x5EED_0402L);

        Vector3 p0 = Scenes.TRIANGLE_P0.add(c), p1 = Scenes.TRIANGLE_P1.add(c), p2 = Scenes.TRIANGLE_P2.add(c);
        triangle = new Triangle(p0, p1, p2);
        v0x = p0.x(); v0y = p0.y(); v0z = p0.z();
        v1x = p1.x(); v1y = p1.y(); v1z = p1.z();
        v2x = p2.x(); v2y = p2.y(); v2z = p2.z();
        triangleRays = rays(triangle, Transform.identity(), hits, 0x5EED_0403L);

        Vector3 lo = Scenes.BOX_SIZE.scale(-0.5).add(c), hi = Scenes.BOX_SIZE.scale(0.5).add(c);
        aabb = new AABB(lo, hi);
        minX = lo.x(); minY = lo.y(); minZ = lo.z();
        maxX = hi.x(); maxY = hi.y(); maxZ = hi.z();
        aabbRays = rays(aabb, Transform.identity(), hits, 0x5EED_0404L);

        sphereJoml = RaySets.plain(sphereRays);
        planeJoml = RaySets.plain(planeRays);
        triangleJoml = RaySets.plain(triangleRays);
        aabbJoml = RaySets.plain(aabbRays);
        for (int k = 0; k < N; k++) {
            agree("sphere", sphere.hitDistance(sphereRays[k]), joml(sphereJoml[k], 0));
            agree("plane", plane.hitDistance(planeRays[k]), joml(planeJoml[k], 1));
            agree("triangle", triangle.hitDistance(triangleRays[k]), joml(triangleJoml[k], 2));
            agree("aabb", aabb.hitDistance(aabbRays[k]), joml(aabbJoml[k], 3));
        }
    }

    private static Ray[] rays(Primitive p, Transform placement, boolean hits, long seed) {
        // Candidates around the shape's local bounds, carried to the world by its placement.
        return RaySets.of(p, Scenes.aimOf(p), placement, hits, seed);
    }

    /** JOML's near t for the ray, or +∞ for a miss, as the benchmark consumers read it. */
    private double joml(PlainRay r, int shape) {
        switch (shape) {
            case 0:
                return Intersectiond.intersectRaySphere(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, cx, cy, cz, radiusSquared,
                        result) ? result.x : Double.POSITIVE_INFINITY;
            case 1: {
                double t = Intersectiond.intersectRayPlane(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, px, py, pz, nx, ny, nz,
                        EPSILON);
                return t >= 0 ? t : Double.POSITIVE_INFINITY;
            }
            case 2: {
                double t = Intersectiond.intersectRayTriangle(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, v0x, v0y, v0z,
                        v1x, v1y, v1z, v2x, v2y, v2z, EPSILON);
                return t >= 0 ? t : Double.POSITIVE_INFINITY;
            }
            default:
                return Intersectiond.intersectRayAab(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, minX, minY, minZ, maxX, maxY,
                        maxZ, result) ? result.x : Double.POSITIVE_INFINITY;
        }
    }

    private static void agree(String what, double rayo, double joml) {
        boolean same = rayo == Double.POSITIVE_INFINITY ? joml == Double.POSITIVE_INFINITY
                : Math.abs(rayo - joml) <= 1e-9 * Math.max(1, rayo);
        if (!same) {
            throw new IllegalStateException(what + ": rayo t = " + rayo + ", JOML t = " + joml);
        }
    }

    // ------------------------------------------------------------ sphere

    @Benchmark
    @OperationsPerInvocation(N)
    public double sphere_rayo() {
        Sphere s = sphere;
        double sum = 0;
        for (Ray r : sphereRays) {
            double t = s.hitDistance(r);
            if (t != Double.POSITIVE_INFINITY) {
                sum += t;
            }
        }
        return sum;
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double sphere_joml() {
        Vector2d res = result;
        double x = cx, y = cy, z = cz, r2 = radiusSquared;
        double sum = 0;
        for (PlainRay r : sphereJoml) {
            if (Intersectiond.intersectRaySphere(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, x, y, z, r2, res)) {
                sum += res.x;
            }
        }
        return sum;
    }

    // ------------------------------------------------------------ plane

    @Benchmark
    @OperationsPerInvocation(N)
    public double plane_rayo() {
        Plane p = plane;
        double sum = 0;
        for (Ray r : planeRays) {
            double t = p.hitDistance(r);
            if (t != Double.POSITIVE_INFINITY) {
                sum += t;
            }
        }
        return sum;
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double plane_joml() {
        double x = px, y = py, z = pz, a = nx, b = ny, c = nz;
        double sum = 0;
        for (PlainRay r : planeJoml) {
            double t = Intersectiond.intersectRayPlane(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, x, y, z, a, b, c, EPSILON);
            if (t >= 0) {
                sum += t;
            }
        }
        return sum;
    }

    // ------------------------------------------------------------ triangle

    @Benchmark
    @OperationsPerInvocation(N)
    public double triangle_rayo() {
        Triangle tr = triangle;
        double sum = 0;
        for (Ray r : triangleRays) {
            double t = tr.hitDistance(r);
            if (t != Double.POSITIVE_INFINITY) {
                sum += t;
            }
        }
        return sum;
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double triangle_joml() {
        double ax = v0x, ay = v0y, az = v0z, bx = v1x, by = v1y, bz = v1z, qx = v2x, qy = v2y, qz = v2z;
        double sum = 0;
        for (PlainRay r : triangleJoml) {
            double t = Intersectiond.intersectRayTriangle(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, ax, ay, az, bx, by, bz,
                    qx, qy, qz, EPSILON);
            if (t >= 0) {
                sum += t;
            }
        }
        return sum;
    }

    // ------------------------------------------------------------ axis-aligned box

    @Benchmark
    @OperationsPerInvocation(N)
    public double aab_rayo() {
        AABB b = aabb;
        double sum = 0;
        for (Ray r : aabbRays) {
            double t = b.hitDistance(r);
            if (t != Double.POSITIVE_INFINITY) {
                sum += t;
            }
        }
        return sum;
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double aab_joml() {
        Vector2d res = result;
        double x0 = minX, y0 = minY, z0 = minZ, x1 = maxX, y1 = maxY, z1 = maxZ;
        double sum = 0;
        for (PlainRay r : aabbJoml) {
            if (Intersectiond.intersectRayAab(r.ox, r.oy, r.oz, r.dx, r.dy, r.dz, x0, y0, z0, x1, y1, z1, res)) {
                sum += res.x;
            }
        }
        return sum;
    }
}
