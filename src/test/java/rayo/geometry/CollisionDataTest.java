package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import rayo.math.Vector3;

/** The result type: the miss, the lecture's constructor, the frame it completes, the order. */
class CollisionDataTest {

    private final Sphere sphere = new Sphere(1);

    @Test
    void noCollisionIsAMissAtInfinityWithNoData() {
        CollisionData miss = CollisionData.noCollision();
        assertFalse(miss.isHit());
        assertEquals(Double.POSITIVE_INFINITY, miss.getT());
        IllegalStateException e = assertThrows(IllegalStateException.class, miss::getPoint);
        assertTrue(e.getMessage().contains("isHit"), e.getMessage());
        assertThrows(IllegalStateException.class, miss::getNormal);
        assertThrows(IllegalStateException.class, miss::getPrimitive);
    }

    @Test
    void lectureConstructorNormalisesTheNormalAndChoosesAPerpendicularTangent() {
        CollisionData local = new CollisionData(sphere, 2, new Vector3(0, 3, 4));
        assertTrue(local.isHit());
        assertTrue(new Vector3(0, 0.6, 0.8).approximatelyEquals(local.getNormal(), 1e-15), local::toString);
        assertEquals(1, local.getTangent().magnitude(), 1e-15);
        assertEquals(0, local.getTangent().dotProduct(local.getNormal()), 1e-15);
        IllegalStateException e = assertThrows(IllegalStateException.class, local::getPoint);
        assertTrue(e.getMessage().contains("checkCollision"), e.getMessage());
    }

    @Test
    void givenTangentIsMadePerpendicular() {
        CollisionData local = new CollisionData(sphere, 1, Vector3.UNIT_Z, new Vector3(2, 0, 1), 0.25, 0.5);
        assertEquals(Vector3.UNIT_X, local.getTangent());
        assertEquals(0.25, local.getU());
        assertEquals(0.5, local.getV());
    }

    @Test
    void badValuesAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> new CollisionData(sphere, 0, Vector3.UNIT_Z));
        assertThrows(IllegalArgumentException.class, () -> new CollisionData(sphere, -1, Vector3.UNIT_Z));
        assertThrows(IllegalArgumentException.class, () -> new CollisionData(sphere, Double.NaN, Vector3.UNIT_Z));
        assertThrows(IllegalArgumentException.class,
                () -> new CollisionData(sphere, Double.POSITIVE_INFINITY, Vector3.UNIT_Z));
        assertThrows(ArithmeticException.class, () -> new CollisionData(sphere, 1, Vector3.ZERO));
        assertThrows(IllegalArgumentException.class,
                () -> new CollisionData(sphere, 1, Vector3.UNIT_Z, null, Double.NaN, 0));
    }

    @Test
    void barycentricsExistOnlyForTriangles() {
        CollisionData hit = sphere.checkCollision(new Ray(new Vector3(0, 0, 5), new Vector3(0, 0, -1)));
        assertFalse(hit.hasBarycentrics());
        IllegalStateException e = assertThrows(IllegalStateException.class, hit::getB1);
        assertTrue(e.getMessage().contains("Sphere"), e.getMessage());
    }

    @Test
    void resultsAreOrderedByTWithTheMissLast() {
        Ray ray = new Ray(new Vector3(0, 0, 10), new Vector3(0, 0, -1));
        List<CollisionData> hits = new ArrayList<>(List.of(
                CollisionData.noCollision(),
                new Sphere(1).checkCollision(ray),
                new Sphere(3).checkCollision(ray),
                new Sphere(2).checkCollision(ray)));
        Collections.sort(hits);
        assertEquals(7, hits.get(0).getT(), 1e-15);
        assertEquals(8, hits.get(1).getT(), 1e-15);
        assertEquals(9, hits.get(2).getT(), 1e-15);
        assertFalse(hits.get(3).isHit());
    }

    @Test
    void facingNormalTurnsTowardsTheRay() {
        Ray fromInside = new Ray(Vector3.ZERO, new Vector3(1, 0, 0));
        CollisionData exit = sphere.checkCollision(fromInside);
        assertEquals(Vector3.UNIT_X, exit.getNormal());
        assertFalse(exit.isFrontFace());
        assertEquals(new Vector3(-1, 0, 0), exit.getFacingNormal());
        CollisionData entry = sphere.checkCollision(new Ray(new Vector3(-5, 0, 0), new Vector3(1, 0, 0)));
        assertTrue(entry.isFrontFace());
        assertEquals(entry.getNormal(), entry.getFacingNormal());
        assertTrue(entry.toString().contains("Sphere"), entry.toString());
    }
}
