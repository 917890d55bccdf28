package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import rayo.math.EulerAngles;
import rayo.math.Transform;
import rayo.math.Vector3;

/** The lecture's V(x, y) on primitives and groups, and the self-shadowing epsilon. */
class VisibilityTest {

    private final Group scene = new Group(
            new Sphere(1),
            new Box(new Vector3(1, 1, 1), Transform.translation(new Vector3(4, 0, 0))),
            new Plane(Vector3.UNIT_Y, Transform.translation(new Vector3(0, -2, 0))));

    @Test
    void somethingBetweenBlocks() {
        assertFalse(scene.visible(new Vector3(-3, 0, 0), new Vector3(3, 0, 0)));   // through the sphere
        assertFalse(Visibility.visible(scene, new Vector3(4, 0, -3), new Vector3(4, 0, 3))); // the box
        assertFalse(scene.visible(new Vector3(0, -5, 0), new Vector3(0, 5, 5)));   // the plane
    }

    @Test
    void nothingBetweenIsVisibleAndTheEndsDoNotBlock() {
        assertTrue(scene.visible(new Vector3(-3, 2, 0), new Vector3(3, 2, 0)));
        // The segment ends short of the sphere: the open segment does not reach it.
        assertTrue(scene.visible(new Vector3(0, 5, 0), new Vector3(0, 1.5, 0)));
        // Blockers behind either end do not count.
        assertTrue(new Sphere(1).visible(new Vector3(0, 0, 3), new Vector3(0, 0, 6)));
    }

    @Test
    void aPointOnASurfaceDoesNotShadowItself() {
        Sphere sphere = new Sphere(1, Transform.trs(new Vector3(1e3, -2e3, 5e2), EulerAngles.ofDegrees(10, 20, 30),
                new Vector3(3, 1, 2)));
        Vector3 centre = sphere.getTransform().transformPoint(Vector3.ZERO);
        Random random = new Random(3);
        int lit = 0;
        for (int i = 0; i < 10_000; i++) {
            Vector3 eye = centre.add(new Vector3(random.nextGaussian(), random.nextGaussian(), random.nextGaussian())
                    .normalize().scale(20));
            CollisionData hit = sphere.checkCollision(new Ray(eye, centre.subtract(eye)));
            if (!hit.isHit()) {
                continue;
            }
            // A light on the same side as the eye sees the hit point: the surface must not shadow it.
            Vector3 light = hit.getPoint().add(hit.getFacingNormal().scale(10));
            assertTrue(sphere.visible(hit.getPoint(), light), () -> "self-shadowed at " + hit);
            assertTrue(sphere.visible(light, hit.getPoint()), "V is symmetric");
            // A light straight through the sphere is blocked.
            Vector3 opposite = hit.getPoint().add(hit.getFacingNormal().scale(-20));
            assertFalse(sphere.visible(hit.getPoint(), opposite), () -> "should be blocked at " + hit);
            lit++;
        }
        assertTrue(lit > 1000, "enough hits tested: " + lit);
    }

    @Test
    void coincidentPointsAreVisible() {
        assertNull(Visibility.shadowRay(Vector3.UNIT_X, Vector3.UNIT_X));
        assertTrue(scene.visible(Vector3.UNIT_X, Vector3.UNIT_X.add(new Vector3(1e-10, 0, 0))));
    }
}
