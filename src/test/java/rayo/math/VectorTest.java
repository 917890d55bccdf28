package rayo.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

/** Vector3 and Vector4 against the lecture's definitions. */
class VectorTest {

    @Test
    @DisplayName("the lecture's formulas: magnitude, dot, cross, normalisation")
    void lectureFormulas() {
        Vector3 v = new Vector3(3, 4, 12);
        assertEquals(13, v.magnitude());
        assertEquals(169, v.magnitudeSquared());
        assertEquals(Math.sqrt(v.dotProduct(v)), v.magnitude());
        assertEquals(1, v.normalize().magnitude(), 1e-16);
        assertEquals(new Vector3(3 / 13.0, 4 / 13.0, 12 / 13.0).x(), v.normalize().x(), 1e-16);
        assertEquals(0, Vector3.UNIT_X.dotProduct(Vector3.UNIT_Y));
        assertEquals(Vector3.UNIT_Z, Vector3.UNIT_X.crossProduct(Vector3.UNIT_Y));
        assertEquals(Vector3.UNIT_X, Vector3.UNIT_Y.crossProduct(Vector3.UNIT_Z));
        assertEquals(Vector3.UNIT_Z.negate(), Vector3.UNIT_Y.crossProduct(Vector3.UNIT_X));
    }

    @Test
    @DisplayName("cross product: perpendicular to both, |v × u| = |v||u| sin θ")
    void crossProductGeometry() {
        RandomInputs in = new RandomInputs(21);
        for (int i = 0; i < 20_000; i++) {
            Vector3 v = in.vector(5);
            Vector3 u = in.vector(5);
            Vector3 c = v.crossProduct(u);
            double scale = v.magnitude() * u.magnitude();
            assertEquals(0, c.dotProduct(v) / (scale * v.magnitude()), 1e-14);
            assertEquals(0, c.dotProduct(u) / (scale * u.magnitude()), 1e-14);
            double cos = v.dotProduct(u) / scale;
            assertEquals(c.magnitudeSquared() / (scale * scale), 1 - cos * cos, 1e-13);
        }
    }

    @Test
    @DisplayName("magnitude and normalize survive components whose squares over- or underflow")
    void extremeMagnitudes() {
        assertEquals(5e200, new Vector3(3e200, 4e200, 0).magnitude(), 1e186);
        assertEquals(5e-200, new Vector3(3e-200, 0, 4e-200).magnitude(), 1e-214);
        assertEquals(Double.MIN_VALUE, new Vector3(Double.MIN_VALUE, 0, 0).magnitude());
        assertTrue(new Vector3(0, 3e-320, 4e-320).normalize().approximatelyEquals(new Vector3(0, 0.6, 0.8), 1e-3));
        assertTrue(new Vector3(Double.MAX_VALUE, Double.MAX_VALUE, 0).normalize()
                .approximatelyEquals(new Vector3(Math.sqrt(0.5), Math.sqrt(0.5), 0), 1e-15));
        assertEquals(1, new Vector4(1e300, 1e300, 1e300, 1e300).normalize().magnitude(), 1e-15);
    }

    @Test
    @DisplayName("lerp is exact at both ends; min/max are component-wise; get reads an axis")
    void lerpMinMaxGet() {
        Vector3 a = new Vector3(0.1, -7, 3);
        Vector3 b = new Vector3(2, 5, -1);
        assertEquals(a, a.lerp(b, 0));
        assertEquals(b, a.lerp(b, 1));
        assertEquals(new Vector3(1.05, -1, 1), a.lerp(b, 0.5));
        assertEquals(new Vector3(0.1, -7, -1), a.min(b));
        assertEquals(new Vector3(2, 5, 3), a.max(b));
        assertEquals(-7, a.get(1));
        assertEquals(Math.sqrt(1.9 * 1.9 + 144 + 16), a.distance(b), 1e-14);
        assertEquals(new Vector3(0.2, -35, -3), a.multiply(b));
    }

    @Test
    @DisplayName("Vector4: points have w = 1, directions w = 0; translation moves only points")
    void homogeneousCoordinates() {
        Vector4 p = Vector4.point(1, 2, 3);
        Vector4 q = Vector4.point(new Vector3(4, 6, 8));
        assertTrue(p.isPoint());
        assertTrue(q.subtract(p).isDirection());
        assertEquals(new Vector4(3, 4, 5, 0), q.subtract(p));
        assertEquals(new Vector3(2.5, 4, 5.5), p.add(q).toCartesian());
        assertEquals(new Vector3(1, 2, 3), p.xyz());
        assertEquals(Vector4.direction(Vector3.UNIT_X), Vector4.direction(1, 0, 0));
        assertEquals(30, new Vector4(1, 2, 3, 4).dotProduct(new Vector4(1, 2, 3, 4)));
        assertEquals(Math.sqrt(30), new Vector4(1, 2, 3, 4).magnitude(), 1e-15);
        assertEquals(p, p.lerp(q, 0));
        assertEquals(q, p.lerp(q, 1));
        assertEquals(new Vector4(1, 2, 3, 0), Vector4.direction(1, 5, 3).min(Vector4.point(2, 2, 4)));
        assertEquals(new Vector4(2, 5, 4, 1), Vector4.direction(1, 5, 3).max(Vector4.point(2, 2, 4)));
        assertEquals(p.negate().scale(-1), p);
        assertFalse(Vector4.direction(0, 0, 0).isPoint());
    }

    @Test
    @DisplayName("vectors are values: equal components, equal vectors")
    void valueSemantics() {
        Vector3 a = new Vector3(1, 2, 3);
        Vector3 b = a.add(Vector3.ZERO);
        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        a.scale(5);
        assertEquals(new Vector3(1, 2, 3), a);
        assertEquals("(1.0, 2.0, 3.0)", a.toString());
    }
}
