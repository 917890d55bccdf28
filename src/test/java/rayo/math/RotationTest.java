package rayo.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

/** Quaternions, Euler angles and gimbal lock: each rotation form against the others. */
class RotationTest {

    @Test
    @DisplayName("a quaternion rotates like its matrix, and p' = q p q⁻¹")
    void quaternionRotatesLikeItsMatrix() {
        RandomInputs in = new RandomInputs(11);
        for (int i = 0; i < 20_000; i++) {
            // Non-unit quaternions too: rotate and toMatrix use the direction only.
            Quaternion q = in.rotation();
            Quaternion scaled = new Quaternion(q.w() * 3, q.x() * 3, q.y() * 3, q.z() * 3);
            Vector3 v = in.vector(10);
            Vector3 byMatrix = q.toMatrix().transformPoint(v);
            Quaternion p = new Quaternion(0, v.x(), v.y(), v.z());
            Quaternion sandwich = q.multiply(p).multiply(q.inverse());
            double tolerance = 1e-14 * 10;
            assertTrue(q.rotate(v).approximatelyEquals(byMatrix, tolerance));
            assertTrue(scaled.rotate(v).approximatelyEquals(byMatrix, tolerance));
            // Both are normalised first; two normalisations differ by an ulp or two per component.
            assertTrue(scaled.toMatrix().approximatelyEquals(q.toMatrix(), 4e-15));
            assertTrue(new Vector3(sandwich.x(), sandwich.y(), sandwich.z()).approximatelyEquals(byMatrix, tolerance));
            assertEquals(0, sandwich.w(), tolerance);
        }
    }

    @Test
    @DisplayName("matrix → quaternion → matrix is the identity on rotations, with w ≥ 0")
    void quaternionFromMatrixRoundTrips() {
        RandomInputs in = new RandomInputs(12);
        for (int i = 0; i < 20_000; i++) {
            Quaternion q = in.rotation();
            Quaternion back = Quaternion.fromMatrix(q.toMatrix());
            assertTrue(back.w() >= 0);
            Quaternion sameSign = q.w() < 0 ? q.negate() : q;
            assertTrue(back.approximatelyEquals(sameSign, 1e-14), () -> back + " vs " + sameSign);
        }
        // Half turns (w = 0) take each of Shepperd's branches.
        for (Vector3 axis : new Vector3[] {Vector3.UNIT_X, Vector3.UNIT_Y, Vector3.UNIT_Z, new Vector3(1, 1, 1)}) {
            Quaternion half = Quaternion.fromAxisAngle(axis, Math.PI);
            assertTrue(Quaternion.fromMatrix(half.toMatrix()).toMatrix().approximatelyEquals(half.toMatrix(), 1e-15));
        }
    }

    @Test
    @DisplayName("the Hamilton product composes rotations right to left; q·q⁻¹ = 1")
    void hamiltonProductComposesRotations() {
        RandomInputs in = new RandomInputs(13);
        for (int i = 0; i < 10_000; i++) {
            Quaternion a = in.rotation();
            Quaternion b = in.rotation();
            Vector3 v = in.vector(1);
            assertTrue(a.multiply(b).rotate(v).approximatelyEquals(a.rotate(b.rotate(v)), 1e-14));
            assertTrue(a.multiply(b).toMatrix().approximatelyEquals(a.toMatrix().multiply(b.toMatrix()), 1e-14));
            Quaternion c = new Quaternion(in.uniform(-2, 2), in.uniform(-2, 2), in.uniform(-2, 2), in.uniform(-2, 2));
            assertTrue(c.multiply(c.inverse()).approximatelyEquals(Quaternion.identity(), 1e-14));
            assertTrue(a.inverse().approximatelyEquals(a.conjugate(), 1e-15));
        }
        // i·j = k, j·i = −k: the product does not commute.
        Quaternion i = new Quaternion(0, 1, 0, 0);
        Quaternion j = new Quaternion(0, 0, 1, 0);
        assertEquals(new Quaternion(0, 0, 0, 1), i.multiply(j));
        assertEquals(new Quaternion(0, 0, 0, -1), j.multiply(i));
    }

    @Test
    @DisplayName("slerp hits both ends and moves at constant angular speed along the shortest arc")
    void slerpEndsAndConstantSpeed() {
        RandomInputs in = new RandomInputs(14);
        for (int n = 0; n < 2_000; n++) {
            Quaternion a = in.rotation();
            Quaternion b = in.rotation();
            // Exact ends: the weights are exactly (1, 0) at t = 0 and (0, 1) at t = 1.
            assertEquals(a.normalize(), a.slerp(b, 0));
            Quaternion bSameHemisphere = a.dotProduct(b) < 0 ? b.negate() : b;
            assertEquals(bSameHemisphere.normalize(), a.slerp(b, 1));
            // The rotation from a to b: its angle is at most π (shortest path).
            double total = a.inverse().multiply(bSameHemisphere).angle();
            assertTrue(total <= Math.PI + 1e-12);
            int steps = 8;
            Quaternion previous = a;
            for (int k = 1; k <= steps; k++) {
                Quaternion current = a.slerp(b, (double) k / steps);
                assertEquals(1, current.norm(), 1e-15);
                double stepAngle = previous.inverse().multiply(current).angle();
                assertEquals(total / steps, stepAngle, 1e-12, "step " + k);
                previous = current;
            }
        }
    }

    @Test
    @DisplayName("slerp is stable for nearly equal and for identical rotations")
    void slerpNearlyEqual() {
        Quaternion a = Quaternion.fromAxisAngle(new Vector3(1, 2, 3), 0.4);
        for (double delta : new double[] {0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3}) {
            Quaternion b = a.multiply(Quaternion.fromAxisAngle(new Vector3(-2, 1, 0), delta));
            for (double t = 0; t <= 1; t += 0.125) {
                Quaternion s = a.slerp(b, t);
                assertEquals(1, s.norm(), 1e-15);
                assertEquals(t * delta, a.inverse().multiply(s).angle(), 1e-15 + 1e-9 * delta, "delta " + delta);
            }
        }
        assertTrue(a.slerp(a, 0.5).approximatelyEquals(a, 1e-16));
    }

    @Test
    @DisplayName("Euler angles: matrix = Rz(ψ)·Ry(θ)·Rx(φ), quaternion = qz·qy·qx, and extraction round-trips")
    void eulerAnglesMatchTheirDefinition() {
        RandomInputs in = new RandomInputs(15);
        for (int i = 0; i < 20_000; i++) {
            EulerAngles e = new EulerAngles(in.uniform(-Math.PI, Math.PI), in.uniform(-Math.PI / 2, Math.PI / 2),
                    in.uniform(-Math.PI, Math.PI));
            Matrix4 expected = Matrix4.rotationZ(e.yaw()).multiply(Matrix4.rotationY(e.pitch()))
                    .multiply(Matrix4.rotationX(e.roll()));
            assertTrue(e.toMatrix().approximatelyEquals(expected, 1e-15));
            assertTrue(e.toQuaternion().toMatrix().approximatelyEquals(expected, 2e-15));
            assertEquals(e.toQuaternion(), Quaternion.fromEuler(e));
            EulerAngles back = EulerAngles.fromMatrix(e.toMatrix());
            assertTrue(back.toMatrix().approximatelyEquals(e.toMatrix(), 1e-14));
            if (Math.cos(e.pitch()) > 1e-6) {
                assertEquals(e.yaw(), back.yaw(), 1e-9);
                assertEquals(e.pitch(), back.pitch(), 1e-9);
                assertEquals(e.roll(), back.roll(), 1e-9);
            }
        }
    }

    @Test
    @DisplayName("extraction next to the lock still rebuilds the matrix it came from")
    void extractionNearTheLock() {
        for (double offset : new double[] {1e-6, 1e-9, 1e-11, 1e-13, 1e-15, 0}) {
            for (double sign : new double[] {1, -1}) {
                EulerAngles e = new EulerAngles(0.7, sign * (Math.PI / 2 - offset), -2.1);
                EulerAngles back = EulerAngles.fromMatrix(e.toMatrix());
                assertTrue(back.toMatrix().approximatelyEquals(e.toMatrix(), 1e-12),
                        () -> "offset " + offset + ": " + back + " vs " + e);
            }
        }
    }

    @Test
    @DisplayName("gimbal lock: at pitch 90° two different yaw/roll pairs give the same matrix")
    void gimbalLockLosesADegreeOfFreedom() {
        // At θ = +90° only ψ − φ matters: (30°, 10°) and (50°, 30°) both have ψ − φ = 20°.
        EulerAngles a = EulerAngles.ofDegrees(30, 90, 10);
        EulerAngles b = EulerAngles.ofDegrees(50, 90, 30);
        assertNotEquals(a, b);
        assertTrue(a.toMatrix().approximatelyEquals(b.toMatrix(), 1e-15));
        assertTrue(a.isGimbalLocked());
        // Turning roll and yaw by the same amount moves nothing: the lost degree of freedom.
        Vector3 p = new Vector3(0.3, -0.5, 0.8);
        assertTrue(a.toMatrix().transformPoint(p).approximatelyEquals(b.toMatrix().transformPoint(p), 1e-15));
        // Away from the lock the same change of angles does move the point.
        EulerAngles c = EulerAngles.ofDegrees(30, 45, 10);
        EulerAngles d = EulerAngles.ofDegrees(50, 45, 30);
        assertFalse(c.isGimbalLocked());
        assertFalse(c.toMatrix().transformPoint(p).approximatelyEquals(d.toMatrix().transformPoint(p), 1e-3));
        // Extraction at the lock returns the documented representative: roll 0, pitch exactly 90°,
        // and the whole rotation about the vertical in yaw (ψ − φ = 20°).
        for (EulerAngles locked : new EulerAngles[] {a, b}) {
            EulerAngles back = EulerAngles.fromMatrix(locked.toMatrix());
            assertEquals(0, back.roll());
            assertEquals(Math.PI / 2, back.pitch());
            assertEquals(Math.toRadians(20), back.yaw(), 1e-15);
            assertTrue(back.isGimbalLocked());
        }
        // At θ = −90° it is ψ + φ that survives.
        EulerAngles e = EulerAngles.ofDegrees(30, -90, 10);
        EulerAngles f = EulerAngles.ofDegrees(15, -90, 25);
        assertTrue(e.toMatrix().approximatelyEquals(f.toMatrix(), 1e-15));
        EulerAngles back = EulerAngles.fromMatrix(e.toMatrix());
        assertEquals(-Math.PI / 2, back.pitch());
        assertEquals(Math.toRadians(40), back.yaw(), 1e-15);
        // A quaternion interpolating through the locked orientation has no such problem.
        Quaternion qa = a.toQuaternion();
        Quaternion qc = c.toQuaternion();
        assertEquals(1, qa.slerp(qc, 0.5).norm(), 1e-15);
    }
}
