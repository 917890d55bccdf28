package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import rayo.math.Vector3;

/** The ray's contract: what it refuses, what {@code t} measures, the precomputed inverse. */
class RayTest {

    @Test
    void directionIsKeptAsGivenAndTCountsItsLength() {
        Ray ray = new Ray(new Vector3(1, 2, 3), new Vector3(0, 0, 2));
        assertEquals(new Vector3(0, 0, 2), ray.getDirection());
        assertEquals(new Vector3(1, 2, 7), ray.pointAt(2)); // 2 lengths of d = 4 units
        assertEquals(Double.POSITIVE_INFINITY, ray.getMaxDistance());
    }

    @Test
    void inverseDirectionIsPrecomputedWithSignedInfinities() {
        Ray ray = new Ray(Vector3.ZERO, new Vector3(2, -0.0, 0.0));
        assertEquals(0.5, ray.getInverseDirection(0));
        assertEquals(Double.NEGATIVE_INFINITY, ray.getInverseDirection(1));
        assertEquals(Double.POSITIVE_INFINITY, ray.getInverseDirection(2));
        assertThrows(IndexOutOfBoundsException.class, () -> ray.getInverseDirection(3));
    }

    @Test
    void zeroDirectionIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Ray(Vector3.ZERO, new Vector3(0, -0.0, 0)));
        assertTrue(e.getMessage().contains("zero vector"), e.getMessage());
    }

    @Test
    void nonFiniteDirectionCannotEvenBeBuilt() {
        assertThrows(IllegalArgumentException.class, () -> new Vector3(Double.NaN, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new Vector3(0, Double.POSITIVE_INFINITY, 1));
    }

    @Test
    void negativeOrNaNMaximumDistanceIsRefused() {
        for (double bad : new double[] {-1, -Double.MIN_VALUE, Double.NaN, Double.NEGATIVE_INFINITY}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new Ray(Vector3.ZERO, Vector3.UNIT_X, bad));
            assertTrue(e.getMessage().contains("maximum distance"), e.getMessage());
        }
        assertEquals(0, new Ray(Vector3.ZERO, Vector3.UNIT_X, 0).getMaxDistance());
    }

    @Test
    void nullArgumentsAreRefused() {
        assertThrows(NullPointerException.class, () -> new Ray(null, Vector3.UNIT_X));
        assertThrows(NullPointerException.class, () -> new Ray(Vector3.ZERO, null));
    }

    @Test
    void betweenCoversTheSegmentWithTFromZeroToOne() {
        Ray segment = Ray.between(new Vector3(1, 1, 1), new Vector3(3, 1, 1));
        assertEquals(1, segment.getMaxDistance());
        assertEquals(new Vector3(3, 1, 1), segment.pointAt(1));
        assertThrows(IllegalArgumentException.class, () -> Ray.between(Vector3.UNIT_X, Vector3.UNIT_X));
    }

    @Test
    void pointAtRefusesNonFiniteResults() {
        Ray ray = new Ray(Vector3.ZERO, Vector3.UNIT_X);
        assertThrows(IllegalArgumentException.class, () -> ray.pointAt(Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> ray.pointAt(Double.NaN));
    }
}
