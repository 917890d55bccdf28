package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import rayo.math.EulerAngles;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The edge cases the issue names, one test each: parallel rays, rays that start inside,
 * grazing rays, hits beyond the maximum distance or behind the origin.
 */
class IntersectionSemanticsTest {

    private static final Transform PLACED = Transform.trs(new Vector3(1, -2, 3), EulerAngles.ofDegrees(20, 35, -50),
            new Vector3(2, 0.5, 1.5));

    private static void assertMiss(Primitive p, Ray ray) {
        assertFalse(p.checkCollision(ray).isHit(), () -> p + " should miss " + ray);
        assertEquals(Double.POSITIVE_INFINITY, p.hitDistance(ray), () -> p + " hitDistance " + ray);
        assertFalse(p.intersects(ray));
    }

    private static CollisionData assertHit(Primitive p, Ray ray, double t) {
        CollisionData hit = p.checkCollision(ray);
        assertTrue(hit.isHit(), () -> p + " should hit " + ray);
        assertEquals(t, hit.getT(), 1e-12 * Math.max(1, t), () -> p + " " + ray);
        assertEquals(hit.getT(), p.hitDistance(ray));
        return hit;
    }

    @Test
    void raysParallelToFlatShapesNeverCollide() {
        for (Primitive p : List.of(new Plane(Vector3.UNIT_Z), new Disc(1), new Rectangle(2, 1))) {
            assertMiss(p, new Ray(new Vector3(-5, 0, 1), Vector3.UNIT_X));   // above, parallel
            assertMiss(p, new Ray(new Vector3(-5, 0, 0), Vector3.UNIT_X));   // in the plane itself
            assertMiss(p, new Ray(new Vector3(0.1, 0.2, 0), new Vector3(1, 1, 0)));
        }
        // The same through a transform: the local direction is parallel too.
        for (Primitive p : List.of(new Plane(Vector3.UNIT_Z, PLACED), new Disc(1, PLACED), new Rectangle(2, 1, PLACED))) {
            Vector3 inPlane = PLACED.transformDirection(new Vector3(1, 0.5, 0));
            assertMiss(p, new Ray(PLACED.transformPoint(new Vector3(-3, 0, 0.2)), inPlane));
            assertMiss(p, new Ray(PLACED.transformPoint(new Vector3(-3, 0, 0)), inPlane));
        }
    }

    @Test
    void aPlaneIsHitFromEitherSide() {
        Plane floor = new Plane(Vector3.UNIT_Y);
        CollisionData above = assertHit(floor, new Ray(new Vector3(0, 2, 0), new Vector3(0, -1, 0)), 2);
        CollisionData below = assertHit(floor, new Ray(new Vector3(0, -2, 0), new Vector3(0, 1, 0)), 2);
        assertEquals(Vector3.UNIT_Y, above.getNormal());
        assertEquals(Vector3.UNIT_Y, below.getNormal());
        assertTrue(above.isFrontFace());
        assertFalse(below.isFrontFace());
    }

    @Test
    void raysStartingInsideClosedShapesGetTheExitHit() {
        Ray up = new Ray(new Vector3(0.1, 0.2, 0.3), Vector3.UNIT_Z);
        CollisionData sphere = assertHit(new Sphere(2), up, Math.sqrt(4 - 0.01 - 0.04) - 0.3);
        CollisionData cylinder = assertHit(new Cylinder(1, 4), up, 2 - 0.3);
        CollisionData box = assertHit(new Box(new Vector3(1, 1, 1)), up, 0.5 - 0.3);
        CollisionData aabb = assertHit(new AABB(new Vector3(-1, -1, -1), new Vector3(1, 1, 1)), up, 1 - 0.3);
        for (CollisionData exit : List.of(sphere, cylinder, box, aabb)) {
            assertTrue(exit.getNormal().z() > 0, () -> "outward normal at the exit: " + exit);
            assertFalse(exit.isFrontFace(), exit::toString);
            assertTrue(exit.getFacingNormal().dotProduct(Vector3.UNIT_Z) < 0, exit::toString);
        }
        assertEquals(Vector3.UNIT_Z, cylinder.getNormal()); // the cap
        // Sideways out of the cylinder: the tube wall.
        CollisionData wall = assertHit(new Cylinder(1, 4), new Ray(Vector3.ZERO, Vector3.UNIT_X), 1);
        assertEquals(Vector3.UNIT_X, wall.getNormal());
        // Along the axis of an open tube: out of the open end, nothing is hit.
        assertMiss(new Cylinder(1, 4, false, Transform.identity()), up);
    }

    @Test
    void insideAPlacedSphereTheExitIsFoundThroughTheTransform() {
        Sphere placed = new Sphere(1, PLACED);
        Vector3 centre = PLACED.transformPoint(Vector3.ZERO);
        CollisionData exit = placed.checkCollision(new Ray(centre, new Vector3(0.3, -1, 0.2)));
        assertTrue(exit.isHit());
        Vector3 local = PLACED.inverseTransformPoint(exit.getPoint());
        assertEquals(1, local.magnitude(), 1e-12);
        assertFalse(exit.isFrontFace());
    }

    @Test
    void grazingRaysTouchAtTheirOnePoint() {
        // Tangent to the unit sphere at (0, 1, 0): the discriminant is exactly zero.
        CollisionData sphere = assertHit(new Sphere(1), new Ray(new Vector3(-5, 1, 0), Vector3.UNIT_X), 5);
        assertEquals(Vector3.UNIT_Y, sphere.getNormal());
        assertMiss(new Sphere(1), new Ray(new Vector3(-5, 1 + 1e-9, 0), Vector3.UNIT_X));
        // Tangent to the tube at (1, 0, z).
        CollisionData tube = assertHit(new Cylinder(1, 2), new Ray(new Vector3(1, -5, 0.5), Vector3.UNIT_Y), 5);
        assertEquals(Vector3.UNIT_X, tube.getNormal());
        assertMiss(new Cylinder(1, 2), new Ray(new Vector3(1 + 1e-9, -5, 0.5), Vector3.UNIT_Y));
        // Along a face of the box: faces belong to the box (closed), so the ray enters at the edge.
        Box box = new Box(new Vector3(2, 2, 2));
        CollisionData face = assertHit(box, new Ray(new Vector3(-5, 1, 0), Vector3.UNIT_X), 4);
        assertEquals(new Vector3(-1, 1, 0), face.getPoint());
        assertMiss(box, new Ray(new Vector3(-5, 1 + 1e-9, 0), Vector3.UNIT_X));
        // Through an edge or a vertex of a triangle: edges belong to the triangle.
        Triangle tri = new Triangle(new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0));
        CollisionData edge = assertHit(tri, new Ray(new Vector3(0.5, 0.5, 1), new Vector3(0, 0, -1)), 1);
        assertEquals(1, edge.getB1() + edge.getB2(), 1e-15);
        assertHit(tri, new Ray(new Vector3(1, 0, 1), new Vector3(0, 0, -1)), 1);
        assertMiss(tri, new Ray(new Vector3(0.5, 0.5 + 1e-9, 1), new Vector3(0, 0, -1)));
        // The rim of a disc and the border of a rectangle belong to them.
        assertHit(new Disc(1), new Ray(new Vector3(1, 0, 1), new Vector3(0, 0, -1)), 1);
        assertHit(new Rectangle(2, 1), new Ray(new Vector3(1, 0.5, 1), new Vector3(0, 0, -1)), 1);
        assertMiss(new Rectangle(2, 1), new Ray(new Vector3(1 + 1e-9, 0, 1), new Vector3(0, 0, -1)));
    }

    @Test
    void hitsBeyondTheMaximumDistanceAreRejected() {
        List<Primitive> shapes = List.of(new Plane(Vector3.UNIT_Z), new Sphere(1), new Disc(1), new Rectangle(1, 1),
                new Cylinder(1, 1), new Box(new Vector3(1, 1, 1)),
                new Triangle(new Vector3(-1, -1, 0), new Vector3(1, -1, 0), new Vector3(0, 1, 0)),
                new AABB(new Vector3(-1, -1, -1), new Vector3(1, 1, 1)),
                new Mesh(new double[] {-1, -1, 0, 1, -1, 0, 0, 1, 0}, new int[] {0, 1, 2}),
                new Group(new Sphere(1)));
        for (Primitive p : shapes) {
            Ray down = new Ray(new Vector3(0, 0, 10), new Vector3(0, 0, -2));
            double t = p.hitDistance(down);
            assertTrue(t > 4 && t < 6, () -> p + " " + t);
            assertMiss(p, down.withMaxDistance(Math.nextDown(t)));
            assertHit(p, down.withMaxDistance(t), t); // the maximum itself still counts
            assertMiss(p, down.withMaxDistance(0));
        }
    }

    @Test
    void hitsBehindTheOriginAreRejected() {
        List<Primitive> shapes = List.of(new Plane(Vector3.UNIT_Z), new Sphere(1), new Disc(1), new Rectangle(1, 1),
                new Cylinder(1, 1), new Box(new Vector3(1, 1, 1)),
                new Triangle(new Vector3(-1, -1, 0), new Vector3(1, -1, 0), new Vector3(0, 1, 0)),
                new AABB(new Vector3(-1, -1, -1), new Vector3(1, 1, 1)),
                new Mesh(new double[] {-1, -1, 0, 1, -1, 0, 0, 1, 0}, new int[] {0, 1, 2}),
                new Group(new Sphere(1)), new Sphere(1, PLACED), new Box(new Vector3(1, 2, 3), PLACED));
        for (Primitive p : shapes) {
            Vector3 centre = p.getTransform().transformPoint(Vector3.ZERO);
            Ray away = new Ray(centre.add(new Vector3(0, 0, 20)), Vector3.UNIT_Z);
            assertMiss(p, away);
        }
    }

    @Test
    void aRayStartingOnTheSurfaceAndLeavingDoesNotHitItAtZero() {
        // t = 0 is not a hit: a ray leaving the surface of a sphere outwards misses it.
        assertMiss(new Sphere(1), new Ray(Vector3.UNIT_X, Vector3.UNIT_X));
        assertMiss(new Plane(Vector3.UNIT_Z), new Ray(Vector3.ZERO, Vector3.UNIT_Z));
        // ... and one going inwards hits the far side.
        assertHit(new Sphere(1), new Ray(Vector3.UNIT_X, new Vector3(-1, 0, 0)), 2);
    }

    @Test
    void planeUvAndTangentSpanThePlane() {
        Plane tilted = new Plane(new Vector3(1, 2, 2));
        CollisionData hit = tilted.checkCollision(new Ray(new Vector3(3, 1, 4), new Vector3(-1, -1, -1)));
        assertTrue(hit.isHit());
        Vector3 p = hit.getPoint();
        assertEquals(0, p.dotProduct(tilted.getNormal()), 1e-14);
        assertEquals(0, hit.getTangent().dotProduct(hit.getNormal()), 1e-15);
        // u is the coordinate along the tangent.
        assertEquals(p.dotProduct(hit.getTangent()), hit.getU(), 1e-14);
    }

    @Test
    void sphereUvFollowsLongitudeAndLatitude() {
        Sphere s = new Sphere(2);
        CollisionData equator = s.checkCollision(new Ray(new Vector3(0, 5, 0), new Vector3(0, -1, 0)));
        assertEquals(0.25, equator.getU(), 1e-15);  // φ = 90°
        assertEquals(0.5, equator.getV(), 1e-15);   // θ = 90°
        assertEquals(new Vector3(-1, 0, 0), equator.getTangent()); // ∂p/∂φ
        CollisionData pole = s.checkCollision(new Ray(new Vector3(0, 0, 5), new Vector3(0, 0, -1)));
        assertEquals(0, pole.getV(), 1e-15);
        assertEquals(0, pole.getTangent().dotProduct(pole.getNormal()), 1e-15);
        assertEquals(1, pole.getTangent().magnitude(), 1e-15);
    }

    @Test
    void boxFacesHaveTheirOwnNormalAndUv() {
        Box box = new Box(new Vector3(2, 4, 6));
        CollisionData top = box.checkCollision(new Ray(new Vector3(0.5, 1, 10), new Vector3(0, 0, -1)));
        assertEquals(Vector3.UNIT_Z, top.getNormal());
        assertEquals(0.5 / 2 + 0.5, top.getU(), 1e-15);   // x across the face: u = x/s_x + 1/2
        assertEquals(1.0 / 4 + 0.5, top.getV(), 1e-15);   // y: v = y/s_y + 1/2
        CollisionData side = box.checkCollision(new Ray(new Vector3(0, -10, 0), Vector3.UNIT_Y));
        assertEquals(new Vector3(0, -1, 0), side.getNormal());
    }

    @Test
    void cylinderUvWrapsAroundTheAxis() {
        Cylinder c = new Cylinder(1, 2);
        CollisionData hit = c.checkCollision(new Ray(new Vector3(-5, 0, 0.5), Vector3.UNIT_X));
        assertEquals(new Vector3(-1, 0, 0), hit.getNormal());
        assertEquals(0.5, hit.getU(), 1e-15);         // φ = 180°
        assertEquals(0.75, hit.getV(), 1e-15);        // (z + h/2)/h
        assertEquals(new Vector3(0, -1, 0), hit.getTangent());
    }
}
