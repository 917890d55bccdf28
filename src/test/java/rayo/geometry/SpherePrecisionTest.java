package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rayo.math.Vector3;

/**
 * The sphere's quadratic is solved without catastrophic cancellation: against the exact
 * root (the quadratic in {@link BigDecimal}, from the very doubles of the ray), rays from far
 * away keep their hit point to a few ulps of the distance travelled and are classified
 * correctly a thousandth of a radius from the silhouette, where the textbook discriminant
 * {@code (o·d)² − |d|²(|o|² − r²)} has lost every digit at 1e8; rays from just inside the
 * surface find their exit point to 1e-14 of the radius.
 */
class SpherePrecisionTest {

    private static final MathContext MC = new MathContext(60);

    /** The smallest positive root of |o + t·d|² = r², exactly, or +∞; the arithmetic in BigDecimal. */
    private static double exactT(Vector3 o, Vector3 d, double r) {
        BigDecimal ox = new BigDecimal(o.x()), oy = new BigDecimal(o.y()), oz = new BigDecimal(o.z());
        BigDecimal dx = new BigDecimal(d.x()), dy = new BigDecimal(d.y()), dz = new BigDecimal(d.z());
        BigDecimal a = dx.multiply(dx).add(dy.multiply(dy)).add(dz.multiply(dz));
        BigDecimal halfB = ox.multiply(dx).add(oy.multiply(dy)).add(oz.multiply(dz));
        BigDecimal c = ox.multiply(ox).add(oy.multiply(oy)).add(oz.multiply(oz))
                .subtract(new BigDecimal(r).multiply(new BigDecimal(r)));
        BigDecimal disc = halfB.multiply(halfB).subtract(a.multiply(c));
        if (disc.signum() < 0) {
            return Double.POSITIVE_INFINITY;
        }
        BigDecimal root = disc.sqrt(MC);
        double near = halfB.negate().subtract(root).divide(a, MC).doubleValue();
        double far = halfB.negate().add(root).divide(a, MC).doubleValue();
        return near > 0 ? near : far > 0 ? far : Double.POSITIVE_INFINITY;
    }

    private static Vector3 unit(SplittableRandom rnd) {
        Vector3 v;
        do {
            v = new Vector3(rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1));
        } while (v.magnitude() < 0.1 || v.magnitude() > 1);
        return v.normalize();
    }

    /** A unit vector perpendicular to {@code d}. */
    private static Vector3 perpendicular(Vector3 d, SplittableRandom rnd) {
        Vector3 p = unit(rnd).crossProduct(d);
        return p.normalize();
    }

    @Test
    void raysFromFarAwayKeepTheirHitPointAndTheirSilhouette() {
        SplittableRandom rnd = new SplittableRandom(0x5A11_0001L);
        Sphere sphere = new Sphere(1);
        for (double distance : new double[] {1e3, 1e5, 1e7, 1e8}) {
            for (int k = 0; k < 500; k++) {
                Vector3 d = unit(rnd).scale(rnd.nextDouble(0.5, 3)); // any length, as a local ray has
                boolean hits = k % 2 == 0;
                double b = hits ? rnd.nextDouble(0, 0.999) : rnd.nextDouble(1.001, 2); // impact parameter
                Vector3 o = perpendicular(d, rnd).scale(b).subtract(d.normalize().scale(distance));
                Ray ray = new Ray(o, d);
                double exact = exactT(o, d, 1);
                double t = sphere.hitDistance(ray);
                String what = "distance " + distance + ", impact " + b + ": " + ray;
                assertEquals(hits, exact != Double.POSITIVE_INFINITY, "the test's own geometry, " + what);
                assertEquals(hits, t != Double.POSITIVE_INFINITY, what);
                if (hits) {
                    // The hit point o + t·d within 4e-15 of the distance travelled (a few ulps).
                    assertEquals(exact, t, 4e-15 * exact, what);
                    assertEquals(t, sphere.checkCollision(ray).getT(), what);
                }
            }
        }
    }

    @Test
    void raysFromJustInsideTheSurfaceKeepTheirExitPoint() {
        SplittableRandom rnd = new SplittableRandom(0x5A11_0002L);
        double r = 2.5;
        Sphere sphere = new Sphere(r);
        for (int k = 0; k < 2000; k++) {
            // A billionth of the radius inside, as a secondary ray leaves a surface: inwards the exit
            // is a long chord, outwards it is just in front of the origin. Directions within 6° of
            // the tangent plane are left out: there the rounding of |o|² alone (in C = |o|² − r²)
            // moves the exit by more than 1e-14·r, whatever the formula.
            Vector3 p = unit(rnd).scale(r * (1 - 1e-9));
            Vector3 u = unit(rnd);
            if (Math.abs(u.dotProduct(p.normalize())) < 0.1) {
                continue;
            }
            Ray ray = new Ray(p, u.scale(rnd.nextDouble(0.5, 3)));
            double exact = exactT(p, ray.getDirection(), r);
            double t = sphere.hitDistance(ray);
            assertTrue(exact < Double.POSITIVE_INFINITY);
            // The exit point o + t·d within 1e-14·r of the exact one.
            assertEquals(exact, t, 1e-14 * r / ray.getDirection().magnitude(), ray::toString);
        }
    }
}
