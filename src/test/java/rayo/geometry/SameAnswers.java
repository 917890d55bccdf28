package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** The check the tests of two builds of one scene share: the same answer to the same ray. */
public final class SameAnswers {

    private SameAnswers() {
    }

    /**
     * Asserts that {@code actual} is {@code expected}'s answer bit for bit: the same {@code t},
     * hit or miss, and for a hit the same object, point and normal, and the same triangle when
     * a triangle was hit.
     *
     * @return whether it is a hit
     */
    public static boolean assertSameHit(CollisionData expected, CollisionData actual, String where) {
        assertEquals(expected.getT(), actual.getT(), where);
        assertEquals(expected.isHit(), actual.isHit(), where);
        if (!expected.isHit()) {
            return false;
        }
        assertEquals(expected.getObjectIndex(), actual.getObjectIndex(), where);
        assertEquals(expected.hasBarycentrics(), actual.hasBarycentrics(), where);
        if (expected.hasBarycentrics()) {
            assertEquals(expected.getTriangleIndex(), actual.getTriangleIndex(), where);
        }
        assertEquals(expected.getPoint(), actual.getPoint(), where);
        assertEquals(expected.getNormal(), actual.getNormal(), where);
        return true;
    }
}
