package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import rayo.math.EulerAngles;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * Local-space intersection through transforms: the inverse-transpose normal under
 * non-uniform scale, instances against shapes built in world space, and hierarchies.
 */
class TransformedPrimitiveTest {

    private static final Transform TRS = Transform.trs(new Vector3(3, -1, 2), EulerAngles.ofDegrees(40, -25, 70),
            new Vector3(0.5, 2, 3));
    private static final int RAYS = 5_000;

    /** Rays from a shell around {@code centre} aimed at points near it. */
    private static Ray[] raysAround(Vector3 centre, double radius, long seed) {
        Random random = new Random(seed);
        Ray[] rays = new Ray[RAYS];
        for (int i = 0; i < RAYS; i++) {
            Vector3 from = centre.add(randomUnit(random).scale(4 * radius));
            Vector3 to = centre.add(randomUnit(random).scale(radius * random.nextDouble()));
            rays[i] = new Ray(from, to.subtract(from).scale(0.1 + 3 * random.nextDouble()));
        }
        return rays;
    }

    private static Vector3 randomUnit(Random random) {
        double z = 2 * random.nextDouble() - 1;
        double phi = 2 * Math.PI * random.nextDouble();
        double s = Math.sqrt(1 - z * z);
        return new Vector3(s * Math.cos(phi), s * Math.sin(phi), z);
    }

    @Test
    void nonUniformScaleKeepsNormalsPerpendicularToTheSurface() {
        // An ellipsoid: the unit sphere scaled by (0.5, 2, 3), rotated, translated. Its world
        // equation is |M⁻¹(p − c)|² = 1, whose gradient M⁻ᵀM⁻¹(p − c) is the true normal.
        Sphere ellipsoid = new Sphere(1, TRS);
        Vector3 centre = TRS.transformPoint(Vector3.ZERO);
        int hits = 0;
        double worstNaive = 0;
        for (Ray ray : raysAround(centre, 3, 1)) {
            CollisionData hit = ellipsoid.checkCollision(ray);
            if (!hit.isHit()) {
                continue;
            }
            hits++;
            Vector3 local = TRS.inverseTransformPoint(hit.getPoint());
            assertEquals(1, local.magnitude(), 1e-12, "the point is on the ellipsoid");
            Vector3 gradient = TRS.inverse().transpose().transformDirection(local).normalize();
            assertEquals(1, hit.getNormal().dotProduct(gradient), 1e-12, () -> "normal " + hit);
            // Perpendicular to the surface: to the world image of every local tangent direction.
            Vector3 tangent = TRS.transformDirection(Vector3.UNIT_Z.crossProduct(local).add(new Vector3(1e-3, 0, 0))
                    .subtract(local.scale(local.dotProduct(Vector3.UNIT_Z.crossProduct(local).add(new Vector3(1e-3, 0, 0))))));
            assertEquals(0, hit.getNormal().dotProduct(tangent.normalize()), 1e-12);
            assertEquals(0, hit.getNormal().dotProduct(hit.getTangent()), 1e-12);
            // The lecture's warning: carrying the normal like a direction (by M) is wrong here.
            Vector3 naive = TRS.transformDirection(local).normalize();
            worstNaive = Math.max(worstNaive, Math.abs(naive.dotProduct(tangent.normalize())));
        }
        assertTrue(hits > RAYS / 4, "enough hits: " + hits);
        assertTrue(worstNaive > 0.1, "the naive normal should visibly fail: " + worstNaive);
    }

    @Test
    void aTransformedTriangleHitsLikeTheSameTriangleBuiltInWorldSpace() {
        Vector3 p0 = new Vector3(-1, -1, 0), p1 = new Vector3(2, -0.5, 0.5), p2 = new Vector3(0, 1.5, -0.3);
        Triangle instance = new Triangle(p0, p1, p2, TRS);
        Triangle world = new Triangle(TRS.transformPoint(p0), TRS.transformPoint(p1), TRS.transformPoint(p2));
        assertSameHits(instance, world, TRS.transformPoint(Vector3.ZERO), 4, 1e-9, 2);
    }

    @Test
    void aTransformedBoxHitsLikeItsTwelveTrianglesBuiltInWorldSpace() {
        Vector3 size = new Vector3(1, 2, 0.5);
        Box instance = new Box(size, TRS);
        assertSameHits(instance, worldMeshOfBox(size, TRS), TRS.transformPoint(Vector3.ZERO), 6, 1e-9, 3);
    }

    @Test
    void aTransformedRectangleHitsLikeItsTwoTrianglesBuiltInWorldSpace() {
        Rectangle instance = new Rectangle(2, 1, TRS);
        Vector3[] c = {new Vector3(-1, -0.5, 0), new Vector3(1, -0.5, 0), new Vector3(1, 0.5, 0), new Vector3(-1, 0.5, 0)};
        double[] positions = new double[12];
        for (int i = 0; i < 4; i++) {
            Vector3 w = TRS.transformPoint(c[i]);
            positions[3 * i] = w.x();
            positions[3 * i + 1] = w.y();
            positions[3 * i + 2] = w.z();
        }
        Mesh world = new Mesh(positions, new int[] {0, 1, 2, 0, 2, 3});
        assertSameHits(instance, world, TRS.transformPoint(Vector3.ZERO), 4, 1e-9, 4);
    }

    @Test
    void aRotatedTranslatedUniformlyScaledSphereIsTheSphereBuiltInPlace() {
        Transform rigid = Transform.trs(new Vector3(-2, 5, 1), Quaternion.fromAxisAngle(new Vector3(1, 1, 0), 0.7),
                new Vector3(2.5, 2.5, 2.5));
        Sphere instance = new Sphere(1.2, rigid);
        Sphere world = new Sphere(3, Transform.translation(new Vector3(-2, 5, 1)));
        assertSameHits(instance, world, new Vector3(-2, 5, 1), 4, 1e-9, 5);
    }

    @Test
    void aGroupComposesParentAndChildTransforms() {
        Transform parent = Transform.trs(new Vector3(0, 2, 0), EulerAngles.ofDegrees(30, 0, 0), new Vector3(2, 1, 1));
        Transform child = Transform.trs(new Vector3(1, 0, 0), EulerAngles.ofDegrees(0, 45, 0), new Vector3(1, 0.5, 1));
        Box inside = new Box(new Vector3(1, 1, 1), child);
        Group group = new Group(parent, inside);
        assertEquals(parent.compose(child), group.worldTransformOf(inside));
        Box flat = new Box(new Vector3(1, 1, 1), parent.compose(child));
        assertSameHits(group, flat, parent.transformPoint(new Vector3(1, 0, 0)), 3, 1e-9, 6);
        Vector3 centre = parent.transformPoint(new Vector3(1, 0, 0));
        CollisionData hit = group.checkCollision(new Ray(centre.add(new Vector3(0, 0, 10)), new Vector3(0, 0, -1)));
        assertTrue(hit.isHit());
        assertSame(inside, hit.getPrimitive(), "the leaf is reported, not the group");
    }

    @Test
    void aGroupReturnsTheClosestChild() {
        Sphere near = new Sphere(1, Transform.translation(new Vector3(0, 0, 3)));
        Sphere far = new Sphere(1, Transform.translation(new Vector3(0, 0, -3)));
        Group group = new Group(Transform.translation(new Vector3(0, 0, 1)), far, near);
        Ray down = new Ray(new Vector3(0, 0, 10), new Vector3(0, 0, -1));
        CollisionData hit = group.checkCollision(down);
        assertSame(near, hit.getPrimitive());
        assertEquals(5, hit.getT(), 1e-12);
        assertEquals(5, group.hitDistance(down), 1e-12);
        // Nested groups compose all the way down.
        Group outer = new Group(Transform.translation(new Vector3(0, 0, -1)), group);
        assertEquals(6, outer.checkCollision(down).getT(), 1e-12);
        assertSame(near, outer.checkCollision(down).getPrimitive());
        assertFalse(outer.checkCollision(down.withMaxDistance(5.5)).isHit());
    }

    @Test
    void worldBoundsHoldTheTransformedShape() {
        Primitive[] shapes = {new Sphere(1, TRS), new Box(new Vector3(1, 2, 3), TRS), new Cylinder(1, 2, true, TRS),
            new Disc(1, TRS), new Rectangle(1, 2, TRS), new Group(TRS, new Sphere(0.5))};
        for (Primitive p : shapes) {
            AABB bounds = p.getWorldBounds();
            for (Ray ray : raysAround(TRS.transformPoint(Vector3.ZERO), 6, 7)) {
                CollisionData hit = p.checkCollision(ray);
                if (hit.isHit()) {
                    assertTrue(bounds.contains(hit.getPoint()), () -> p + " bounds " + bounds + " miss " + hit);
                }
            }
        }
        assertFalse(new Plane(Vector3.UNIT_Z, TRS).getWorldBounds().isBounded());
    }

    /**
     * Both primitives give the same hit or miss, t, point and normal on rays around
     * {@code centre}; at most two rays in 5,000 may disagree on hit or miss, which random rays
     * only do by passing within rounding of an edge.
     */
    private static void assertSameHits(Primitive a, Primitive b, Vector3 centre, double radius, double tolerance,
            long seed) {
        int hits = 0;
        int disagreements = 0;
        for (Ray ray : raysAround(centre, radius, seed)) {
            CollisionData ha = a.checkCollision(ray);
            CollisionData hb = b.checkCollision(ray);
            double scale = ray.getDirection().magnitude();
            if (ha.isHit() != hb.isHit()) {
                disagreements++; // a ray through an edge or corner may fall either way by rounding
                continue;
            }
            if (!ha.isHit()) {
                continue;
            }
            hits++;
            assertEquals(ha.getT(), hb.getT(), tolerance * Math.max(1, ha.getT()), () -> "t on " + ray);
            assertTrue(ha.getPoint().approximatelyEquals(hb.getPoint(), tolerance * (1 + scale * ha.getT())),
                    () -> ha + " vs " + hb);
            assertEquals(1, ha.getGeometricNormal().dotProduct(hb.getGeometricNormal()), 1e-9, () -> ha + " vs " + hb);
        }
        assertTrue(hits > RAYS / 10, "enough hits to compare: " + hits);
        assertTrue(disagreements <= 2, "hit and miss disagree on " + disagreements + " rays");
    }

    /** The box {@code |p_i| ≤ s_i/2} as 12 outward triangles, carried to world space by {@code t}. */
    static Mesh worldMeshOfBox(Vector3 size, Transform t) {
        double[] positions = new double[24];
        for (int i = 0; i < 8; i++) {
            Vector3 corner = new Vector3(((i & 1) - 0.5) * size.x(), (((i >> 1) & 1) - 0.5) * size.y(),
                    (((i >> 2) & 1) - 0.5) * size.z());
            Vector3 w = t.transformPoint(corner);
            positions[3 * i] = w.x();
            positions[3 * i + 1] = w.y();
            positions[3 * i + 2] = w.z();
        }
        int[] faces = {
            0, 2, 3, 0, 3, 1,   // -z
            4, 5, 7, 4, 7, 6,   // +z
            0, 1, 5, 0, 5, 4,   // -y
            2, 6, 7, 2, 7, 3,   // +y
            0, 4, 6, 0, 6, 2,   // -x
            1, 3, 7, 1, 7, 5};  // +x
        return new Mesh(positions, faces);
    }
}
