package rayo.bench;

import static rayo.bench.BenchData.N;

import java.util.SplittableRandom;

import rayo.geometry.AABB;
import rayo.geometry.Primitive;
import rayo.geometry.Ray;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * Deterministic ray sets for the intersection benchmarks: for one primitive, N = 1024 world
 * rays of which exactly {@link #MAJORITY} hit (the "hit" set) or exactly {@link #MAJORITY}
 * miss (the "miss" set), the rest being the other kind, in a seeded random order.
 *
 * <p>Candidates are made in the primitive's local space and then carried to the world by
 * its transform {@code M}: the origin {@code M·o}, the direction {@code M·d} normalised (so
 * every set can also be given to JOML's {@code intersectRaySphere}, which wants a unit
 * direction). Each candidate starts on a sphere of radius {@code 4R} around the centre of
 * the local bounds ({@code R} the radius of the bounds' circumscribed sphere) and aims at a
 * point drawn uniformly in those bounds grown to twice their size, so misses are near
 * misses that pass by the shape, not rays that point away from it. A plane has no bounds:
 * its candidates start above it ({@code z > 0}, on the side of its normal {@code +Z}, where
 * JOML's one-sided plane test also sees them) and half of them are turned around, since a
 * ray from the front side can only miss an infinite plane by pointing away from it.
 *
 * <p>Each candidate is classified by the primitive's own {@link Primitive#hitDistance}, and
 * the set takes the first {@link #MAJORITY} of the wanted kind and the first
 * {@link #MINORITY} of the other. The benchmarks with a JOML peer check in {@code @Setup} that
 * JOML classifies every ray the same way and finds the same {@code t}, so the classification
 * is not rayo's word alone.
 */
final class RaySets {

    /** Rays of the set's own kind: 15/16 of the set (93.75 %). */
    static final int MAJORITY = N - N / 16;
    /** Rays of the other kind, mixed in so that the branches are not perfectly predictable. */
    static final int MINORITY = N - MAJORITY;

    private RaySets() {
    }

    /** A ray as six doubles, the form JOML's {@code Intersectiond} takes: one object per ray, like rayo's {@link Ray}. */
    static final class PlainRay {
        final double ox;
        final double oy;
        final double oz;
        final double dx;
        final double dy;
        final double dz;

        PlainRay(Ray r) {
            Vector3 o = r.getPosition();
            Vector3 d = r.getDirection();
            ox = o.x();
            oy = o.y();
            oz = o.z();
            dx = d.x();
            dy = d.y();
            dz = d.z();
        }
    }

    /**
     * The ray set for {@code world}, a primitive placed by {@code placement} (its own
     * transform, or for a transform-less {@link AABB} the identity): mostly hitting when
     * {@code hits}, mostly missing otherwise.
     *
     * @param local the local bounds the candidates aim at; null for an infinite plane
     */
    static Ray[] of(Primitive world, AABB local, Transform placement, boolean hits, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Ray[] out = new Ray[N];
        int wanted = 0;
        int other = 0;
        int wantedEnd = MAJORITY;
        for (int tries = 0; wanted < MAJORITY || other < MINORITY; tries++) {
            if (tries > 1_000_000) {
                throw new IllegalStateException("could not fill the ray set for " + world + ": " + wanted
                        + " of the wanted kind, " + other + " of the other");
            }
            Ray ray = toWorld(candidate(local, rnd), placement);
            boolean hit = world.hitDistance(ray) != Double.POSITIVE_INFINITY;
            if (hit == hits && wanted < MAJORITY) {
                out[wanted++] = ray;
            } else if (hit != hits && other < MINORITY) {
                out[wantedEnd + other++] = ray;
            }
        }
        shuffle(out, rnd);
        for (int k = 0; k < N; k++) { // one after the other in memory, as plain() allocates JOML's
            out[k] = new Ray(out[k].getPosition(), out[k].getDirection());
        }
        return out;
    }

    /** The same rays as JOML's plain doubles. */
    static PlainRay[] plain(Ray[] rays) {
        PlainRay[] out = new PlainRay[rays.length];
        for (int k = 0; k < rays.length; k++) {
            out[k] = new PlainRay(rays[k]);
        }
        return out;
    }

    /** How many rays of {@code rays} hit {@code p}. */
    static int countHits(Primitive p, Ray[] rays) {
        int n = 0;
        for (Ray r : rays) {
            if (p.hitDistance(r) != Double.POSITIVE_INFINITY) {
                n++;
            }
        }
        return n;
    }

    /** {origin, direction} of one local candidate ray. */
    private static Vector3[] candidate(AABB local, SplittableRandom rnd) {
        if (local == null) { // the plane z = 0, normal +Z
            Vector3 target = new Vector3(rnd.nextDouble(-2, 2), rnd.nextDouble(-2, 2), 0);
            Vector3 u = unit(rnd);
            Vector3 origin = new Vector3(4 * u.x(), 4 * u.y(), 0.05 + 4 * Math.abs(u.z()));
            Vector3 d = target.subtract(origin);
            return new Vector3[] {origin, rnd.nextBoolean() ? d : d.negate()};
        }
        Vector3 c = local.getCenter();
        Vector3 half = local.getSize().scale(0.5);
        double radius = half.magnitude();
        Vector3 target = new Vector3(c.x() + 2 * half.x() * rnd.nextDouble(-1, 1),
                c.y() + 2 * half.y() * rnd.nextDouble(-1, 1), c.z() + 2 * half.z() * rnd.nextDouble(-1, 1));
        Vector3 origin = c.add(unit(rnd).scale(4 * radius));
        return new Vector3[] {origin, target.subtract(origin)};
    }

    private static Ray toWorld(Vector3[] local, Transform placement) {
        Vector3 o = placement.transformPoint(local[0]);
        Vector3 d = placement.transformDirection(local[1]).normalize();
        return new Ray(o, d);
    }

    /** A uniform unit vector (normalised Gaussian). */
    private static Vector3 unit(SplittableRandom rnd) {
        while (true) {
            Vector3 v = new Vector3(gaussian(rnd), gaussian(rnd), gaussian(rnd));
            double m = v.magnitude();
            if (m > 1e-3) {
                return v.scale(1 / m);
            }
        }
    }

    private static double gaussian(SplittableRandom rnd) {
        double u = 1.0 - rnd.nextDouble();
        double v = rnd.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
    }

    private static void shuffle(Ray[] a, SplittableRandom rnd) {
        for (int k = a.length - 1; k > 0; k--) {
            int j = rnd.nextInt(k + 1);
            Ray t = a[k];
            a[k] = a[j];
            a[j] = t;
        }
    }
}
