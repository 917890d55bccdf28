package rayo.geometry.contract;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rayo.geometry.Disc;
import rayo.geometry.Ray;
import rayo.geometry.Sphere;
import rayo.math.Matrix4;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/** The contract's own machinery: the independent inverse, and which rays it declines to judge. */
class ContractCheckTest {

    private static final ContractCheck SPHERE = ContractCheck.of("Sphere", t -> new Sphere(1, t), ReferenceShapes.sphere(1));

    private static Ray ray(double ox, double oy, double oz, double dx, double dy, double dz, double max) {
        return new Ray(new Vector3(ox, oy, oz), new Vector3(dx, dy, dz), max);
    }

    @Test
    void theInverseIsGaussianEliminationAndAgreesWithRayos() {
        SplittableRandom random = new SplittableRandom(3);
        for (int i = 0; i < 1000; i++) {
            Transform t = Transform.trs(new Vector3(r(random, 5), r(random, 5), r(random, 5)),
                    new Quaternion(r(random, 1), r(random, 1), r(random, 1), r(random, 1) + 1.5),
                    new Vector3(s(random), s(random), s(random)));
            Transform composed = t.compose(Transform.trs(Vector3.UNIT_X,
                    Quaternion.fromAxisAngle(Vector3.UNIT_Y, r(random, 3)), new Vector3(s(random), s(random), s(random))));
            for (Transform x : List.of(t, composed)) {
                Affine inverse = Affine.of(x).inverse();
                Matrix4 expected = x.inverse();
                double[] p = inverse.point(0.3, -0.7, 1.1);
                Vector3 v = expected.transformPoint(new Vector3(0.3, -0.7, 1.1));
                double[] q = {v.x(), v.y(), v.z()};
                for (int k = 0; k < 3; k++) {
                    assertEquals(q[k], p[k], 1e-12 * (1 + Math.abs(q[k])), () -> x.toString());
                }
            }
        }
    }

    @Test
    void raysThatRoundingCouldFlipAreNotJudged() {
        ContractReport report = SPHERE.run(Placement.IDENTITY, List.of(
                ray(-3, 1, 0, 1, 0, 0, Double.POSITIVE_INFINITY),  // tangent at (0, 1, 0)
                ray(1, 0, 0, -1, 0.2, 0, Double.POSITIVE_INFINITY), // starts on the surface
                ray(-3, 0, 0, 2, 0, 0, 1),                         // hits exactly at maxDistance
                ray(-3, 0, 0, 2, 0, 0, Double.POSITIVE_INFINITY),   // a clear hit, judged
                ray(-3, 1.5, 0, 1, 0, 0, Double.POSITIVE_INFINITY))); // a clear miss, judged
        assertTrue(report.isClean(), report::summary);
        assertEquals(1, report.hits(), report::summary);
        assertEquals(1, report.misses(), report::summary);
        assertEquals(3, report.ambiguous(), report::summary);
        Map<String, Integer> reasons = report.ambiguousReasons();
        assertEquals(1, reasons.get("origin on the surface"), reasons::toString);
        assertEquals(1, reasons.get("at maxDistance"), reasons::toString);
        // The tangent ray: the march slows as it nears the tangent point, so it is declined either way.
        assertEquals(1, reasons.getOrDefault("grazing", 0) + reasons.getOrDefault("too many steps", 0), reasons::toString);
    }

    @Test
    void hitsOnARimAreNotJudged() {
        ContractReport report = ContractCheck.of("Disc", t -> new Disc(1.25, t), ReferenceShapes.disc(1.25))
                .run(Placement.IDENTITY, List.of(ray(1.25, 0, 1, 0, 0, -3, Double.POSITIVE_INFINITY),
                        ray(0.5, 0.3, 1, 0, 0, -3, Double.POSITIVE_INFINITY)));
        assertTrue(report.isClean(), report::summary);
        assertEquals(Map.of("at an edge", 1), report.ambiguousReasons());
        assertEquals(1, report.hits());
    }

    @Test
    void aReplayedRayGivesTheSameVerdict() {
        ContractReport report = SPHERE.run(Placement.TRS, List.of(ray(-0.5, 0.25, 2.8, 2.3, 1.9, -0.4, 0.5)));
        assertTrue(report.isClean(), report::summary);
        assertEquals(1, report.hits() + report.misses());
    }

    @Test
    void badArgumentsAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> SPHERE.withRays(0));
        assertThrows(IllegalArgumentException.class, () -> ReferenceShapes.sphere(-1));
        assertThrows(IllegalArgumentException.class, () -> ReferenceShapes.triangle(new double[] {0, 0, 0},
                new double[] {1, 1, 1}, new double[] {2, 2, 2}));
    }

    private static double r(SplittableRandom random, double range) {
        return range * (2 * random.nextDouble() - 1);
    }

    private static double s(SplittableRandom random) {
        double m = Math.pow(10, r(random, 1));
        return random.nextBoolean() ? m : -m;
    }
}
