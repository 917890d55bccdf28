package rayo.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

/**
 * Algebraic identities that hold for any correct implementation, checked on deterministic
 * random input: they need no reference library, only the definitions.
 */
class MatrixIdentitiesTest {

    private static final int SAMPLES = 20_000;

    /** The largest |entry| of {@code a − b}. */
    static double maxDifference(Matrix4 a, Matrix4 b) {
        double worst = 0;
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                worst = Math.max(worst, Math.abs(a.get(r, c) - b.get(r, c)));
            }
        }
        return worst;
    }

    /** The largest |entry|, a cheap matrix norm for scaling tolerances. */
    static double maxAbs(Matrix4 a) {
        return maxDifference(a, Matrix4.of(new double[16]));
    }

    @Test
    @DisplayName("A·A⁻¹ = A⁻¹·A = I for well-conditioned general matrices")
    void inverseTimesMatrixIsIdentity() {
        RandomInputs in = new RandomInputs(1);
        double worst = 0;
        for (int i = 0; i < SAMPLES; i++) {
            Matrix4 a = in.wellConditionedMatrix();
            Matrix4 inv = a.inverse();
            assertFalse(a.isAffine());
            // The residual of an inverse is about ε·‖A‖·‖A⁻¹‖; scale by both norms.
            double scale = maxAbs(a) * maxAbs(inv);
            worst = Math.max(worst, maxDifference(a.multiply(inv), Matrix4.identity()) / scale);
            worst = Math.max(worst, maxDifference(inv.multiply(a), Matrix4.identity()) / scale);
        }
        // A backward-stable method (LU with pivoting) leaves a scaled residual of a few ε; a
        // cofactor inverse is not backward stable and leaves more, up to about ε/ratio with
        // ratio = |det|/∏‖row‖₁ ≥ 1e-5 on its fast path. Observed worst here: about 3e-14.
        double tolerance = 1e-13;
        double w = worst;
        assertTrue(w <= tolerance, () -> "worst scaled residual " + w + " > " + tolerance);
    }

    @Test
    @DisplayName("the affine path and the general cofactor inverse agree")
    void affineInverseMatchesGeneralInverse() {
        RandomInputs in = new RandomInputs(2);
        double[] general = new double[16];
        double[] affine = new double[16];
        double worst = 0;
        for (int i = 0; i < SAMPLES; i++) {
            double[] m = in.trs().matrix().toArray();
            FlatMatrix4.invert(m, general);
            FlatMatrix4.invertAffine(m, affine);
            double scale = maxAbs(Matrix4.of(general));
            for (int k = 0; k < 16; k++) {
                worst = Math.max(worst, Math.abs(general[k] - affine[k]) / scale);
            }
        }
        double w = worst;
        assertTrue(w <= 1e-13, () -> "worst relative difference " + w);
    }

    @Test
    @DisplayName("Transform's analytic inverse S⁻¹·Rᵀ·T⁻¹ equals the general inverse of its matrix")
    void analyticTrsInverseEqualsGeneralInverse() {
        RandomInputs in = new RandomInputs(3);
        double worst = 0;
        for (int i = 0; i < SAMPLES; i++) {
            Transform t = in.trs();
            double[] general = FlatMatrix4.invert(t.matrix().toArray(), new double[16]);
            Matrix4 expected = Matrix4.of(general);
            worst = Math.max(worst, maxDifference(t.inverse(), expected) / maxAbs(expected));
            assertEquals(t.inverse().transpose(), t.inverseTranspose());
        }
        double w = worst;
        assertTrue(w <= 1e-13, () -> "worst relative difference " + w);
    }

    @Test
    @DisplayName("T·R·S acts right to left: scale, then rotate, then translate")
    void trsAppliesScaleThenRotationThenTranslation() {
        RandomInputs in = new RandomInputs(4);
        for (int i = 0; i < 1_000; i++) {
            Vector3 t = in.vector(10);
            Quaternion r = in.rotation();
            Vector3 s = in.scale();
            Vector3 p = in.vector(5);
            Vector3 expected = r.rotate(p.multiply(s)).add(t);
            Vector3 viaMatrices = Matrix4.translation(t).multiply(r.toMatrix()).multiply(Matrix4.scale(s))
                    .transformPoint(p);
            assertTrue(Transform.trs(t, r, s).transformPoint(p).approximatelyEquals(expected, 1e-12));
            assertTrue(viaMatrices.approximatelyEquals(expected, 1e-12));
        }
    }

    @Test
    @DisplayName("order matters: T·R ≠ R·T on a point")
    void translationAndRotationDoNotCommute() {
        Matrix4 t = Matrix4.translation(1, 0, 0);
        Matrix4 r = Matrix4.rotationZ(Math.PI / 2);
        Vector3 p = Vector3.ZERO;
        // Rotate first, then translate: the origin stays put, then moves to (1, 0, 0).
        Vector3 rotateThenTranslate = t.multiply(r).transformPoint(p);
        // Translate first, then rotate: (1, 0, 0) turns a quarter about Z to (0, 1, 0).
        Vector3 translateThenRotate = r.multiply(t).transformPoint(p);
        assertTrue(rotateThenTranslate.approximatelyEquals(new Vector3(1, 0, 0), 1e-15), rotateThenTranslate::toString);
        assertTrue(translateThenRotate.approximatelyEquals(new Vector3(0, 1, 0), 1e-15), translateThenRotate::toString);
    }

    @Test
    @DisplayName("(A·B)⁻¹ = B⁻¹·A⁻¹ and (A·B)ᵀ = Bᵀ·Aᵀ; det(A·B) = det A · det B")
    void productRules() {
        RandomInputs in = new RandomInputs(5);
        for (int i = 0; i < 2_000; i++) {
            Matrix4 a = in.wellConditionedMatrix();
            Matrix4 b = in.wellConditionedMatrix();
            Matrix4 ab = a.multiply(b);
            Matrix4 expectedInverse = b.inverse().multiply(a.inverse());
            // Inverting AB loses about κ(A)·κ(B) times ε; the max-entry norms stand in for κ.
            double kappa = maxAbs(a) * maxAbs(a.inverse()) * maxAbs(b) * maxAbs(b.inverse());
            double difference = maxDifference(ab.inverse(), expectedInverse) / maxAbs(expectedInverse);
            assertTrue(difference <= 1e-14 * kappa, () -> difference + " > 1e-14 * " + kappa);
            assertEquals(ab.transpose(), b.transpose().multiply(a.transpose()));
            // The cofactor expansion's rounding error is a small multiple of ε·perm|AB|.
            assertEquals(a.determinant() * b.determinant(), ab.determinant(),
                    1e-14 * VecmathDifferentialTest.permanent(ab.toArray()));
        }
    }

    @Test
    @DisplayName("normals stay perpendicular to the surface under non-uniform scale")
    void normalsUseTheInverseTranspose() {
        RandomInputs in = new RandomInputs(6);
        for (int i = 0; i < 10_000; i++) {
            Transform t = in.trs();
            Vector3 n = in.unitVector();
            // Any tangent of a surface with normal n is perpendicular to it.
            Vector3 tangent = n.crossProduct(in.unitVector());
            Vector3 worldTangent = t.transformDirection(tangent);
            Vector3 worldNormal = t.transformNormal(n);
            double cosine = worldTangent.dotProduct(worldNormal) / (worldTangent.magnitude() * worldNormal.magnitude());
            assertEquals(0, cosine, 1e-12);
            assertTrue(worldNormal.approximatelyEquals(t.matrix().transformNormal(n), 1e-10 * worldNormal.magnitude()));
        }
        // The lecture's case: squash a sphere, and transforming the normal like a direction goes wrong.
        Transform squash = Transform.scale(new Vector3(1, 0.25, 1));
        Vector3 n = new Vector3(1, 1, 0).normalize();
        Vector3 tangent = new Vector3(1, -1, 0);
        Vector3 naive = squash.transformDirection(n);
        assertTrue(Math.abs(squash.transformDirection(tangent).dotProduct(naive)) > 0.5);
        assertEquals(0, squash.transformDirection(tangent).dotProduct(squash.transformNormal(n)), 1e-15);
    }

    @Test
    @DisplayName("hierarchies: parent.compose(child) applies the child's transform first, inverse included")
    void composedTransformsKeepTheirInverse() {
        RandomInputs in = new RandomInputs(7);
        for (int i = 0; i < 5_000; i++) {
            Transform parent = in.trs();
            Transform child = in.trs();
            Transform world = parent.compose(child);
            Vector3 p = in.vector(3);
            Vector3 expected = parent.transformPoint(child.transformPoint(p));
            assertTrue(world.transformPoint(p).approximatelyEquals(expected, 1e-11 * (1 + expected.magnitude())));
            assertTrue(world.inverseTransformPoint(world.transformPoint(p)).approximatelyEquals(p, 1e-10));
            Matrix4 product = world.matrix().multiply(world.inverse());
            assertTrue(maxDifference(product, Matrix4.identity()) <= 1e-11, product::toString);
        }
    }

    @Test
    @DisplayName("Transform.invert swaps the matrix and its inverse")
    void invertedTransformUndoesTheTransform() {
        Transform t = new RandomInputs(8).trs();
        Transform inv = t.invert();
        assertSame(t.matrix(), inv.inverse());
        assertSame(t.inverse(), inv.matrix());
        Vector3 p = new Vector3(1, 2, 3);
        assertTrue(inv.transformPoint(t.transformPoint(p)).approximatelyEquals(p, 1e-12));
    }

    @Test
    @DisplayName("a projective matrix divides by w; directions ignore translation")
    void pointsDirectionsAndProjection() {
        Matrix4 t = Matrix4.translation(5, 6, 7);
        assertEquals(new Vector3(6, 8, 10), t.transformPoint(new Vector3(1, 2, 3)));
        assertEquals(new Vector3(1, 2, 3), t.transformDirection(new Vector3(1, 2, 3)));
        assertEquals(new Vector4(6, 8, 10, 1), t.transform(Vector4.point(1, 2, 3)));
        assertEquals(new Vector4(1, 2, 3, 0), t.transform(Vector4.direction(1, 2, 3)));
        // A perspective-style matrix copies z into w: (x, y, z) ↦ (x/z, y/z, 1).
        Matrix4 perspective = Matrix4.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0);
        assertFalse(perspective.isAffine());
        assertEquals(new Vector3(0.5, 1, 1), perspective.transformPoint(new Vector3(2, 4, 4)));
        assertEquals(perspective.transform(Vector4.point(2, 4, 4)).toCartesian(),
                perspective.transformPoint(new Vector3(2, 4, 4)));
    }

    @Test
    @DisplayName("rotation factories agree with Rodrigues' formula and with quaternions")
    void rotationFactoriesAgree() {
        RandomInputs in = new RandomInputs(9);
        for (int i = 0; i < 5_000; i++) {
            double angle = in.uniform(-2 * Math.PI, 2 * Math.PI);
            assertTrue(maxDifference(Matrix4.rotationX(angle), Matrix4.rotation(Vector3.UNIT_X, angle)) <= 1e-15);
            assertTrue(maxDifference(Matrix4.rotationY(angle), Matrix4.rotation(Vector3.UNIT_Y, angle)) <= 1e-15);
            assertTrue(maxDifference(Matrix4.rotationZ(angle), Matrix4.rotation(Vector3.UNIT_Z, angle)) <= 1e-15);
            Vector3 axis = in.unitVector();
            Matrix4 rodrigues = Matrix4.rotation(axis.scale(in.uniform(0.1, 10)), angle);
            assertTrue(maxDifference(rodrigues, Quaternion.fromAxisAngle(axis, angle).toMatrix()) <= 1e-15 * 8);
        }
        // The lecture's R_z: a quarter turn takes X to Y.
        assertTrue(Matrix4.rotationZ(Math.PI / 2).transformDirection(Vector3.UNIT_X)
                .approximatelyEquals(Vector3.UNIT_Y, 1e-16));
        assertTrue(Matrix4.rotationX(Math.PI / 2).transformDirection(Vector3.UNIT_Y)
                .approximatelyEquals(Vector3.UNIT_Z, 1e-16));
        assertTrue(Matrix4.rotationY(Math.PI / 2).transformDirection(Vector3.UNIT_Z)
                .approximatelyEquals(Vector3.UNIT_X, 1e-16));
    }

    @Test
    @DisplayName("a matrix is a value: sharing it cannot corrupt it")
    void matricesAreImmutable() {
        double[] entries = Matrix4.identity().toArray();
        Matrix4 m = Matrix4.of(entries);
        entries[0] = 42;
        assertEquals(1, m.get(0, 0));
        m.toArray()[0] = 42;
        assertEquals(1, m.get(0, 0));
        m.multiply(Matrix4.scale(3)).inverse();
        assertEquals(Matrix4.identity(), m);
        assertEquals(m.hashCode(), Matrix4.identity().hashCode());
    }

    @Test
    @DisplayName("FlatMatrix4 kernels may write into one of their inputs")
    void flatKernelsAllowAliasing() {
        RandomInputs in = new RandomInputs(10);
        Matrix4 a = in.wellConditionedMatrix();
        Matrix4 b = in.wellConditionedMatrix();
        double[] x = a.toArray();
        FlatMatrix4.multiply(x, b.toArray(), x);
        assertEquals(a.multiply(b), Matrix4.of(x));
        double[] y = a.toArray();
        FlatMatrix4.invert(y, y);
        assertEquals(Matrix4.of(FlatMatrix4.invert(a.toArray(), new double[16])), Matrix4.of(y));
        double[] z = a.toArray();
        FlatMatrix4.transpose(z, z);
        assertEquals(a.transpose(), Matrix4.of(z));
    }

    @Test
    @DisplayName("the affine product equals the general product on affine matrices")
    void affineMultiplyMatchesGeneralMultiply() {
        RandomInputs in = new RandomInputs(40);
        for (int i = 0; i < 10_000; i++) {
            double[] a = in.trs().matrix().toArray();
            double[] b = in.trs().matrix().toArray();
            double[] general = FlatMatrix4.multiply(a, b, new double[16]);
            double[] affine = FlatMatrix4.multiplyAffine(a, b, new double[16]);
            for (int k = 0; k < 16; k++) {
                // The same products in the same order, minus the terms that multiply zeros.
                assertEquals(general[k], affine[k], 1e-15 * (1 + Math.abs(general[k])));
            }
            assertEquals(Matrix4.of(general), Matrix4.of(a).multiply(Matrix4.of(b)));
        }
        double[] a = in.trs().matrix().toArray();
        FlatMatrix4.multiplyAffine(a, a, a);
        assertTrue(Matrix4.of(a).isAffine());
    }

    @Test
    @DisplayName("the TRS kernels give T·R·S and its analytic inverse S⁻¹·Rᵀ·T⁻¹")
    void trsKernels() {
        RandomInputs in = new RandomInputs(41);
        for (int i = 0; i < 10_000; i++) {
            Vector3 t = in.vector(10);
            Quaternion q = in.rotation();
            Vector3 s = in.scale();
            double[] m = FlatMatrix4.translationRotationScale(t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z(),
                    s.x(), s.y(), s.z(), new double[16]);
            Matrix4 expected = Matrix4.translation(t).multiply(q.toMatrix()).multiply(Matrix4.scale(s));
            assertTrue(Matrix4.of(m).approximatelyEquals(expected, 1e-13));
            double[] inv = FlatMatrix4.translationRotationScaleInverse(t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z(),
                    s.x(), s.y(), s.z(), new double[16]);
            Matrix4 expectedInverse = Matrix4.scale(1 / s.x(), 1 / s.y(), 1 / s.z()).multiply(q.toMatrix().transpose())
                    .multiply(Matrix4.translation(t.negate()));
            assertTrue(Matrix4.of(inv).approximatelyEquals(expectedInverse, 1e-12 * maxAbs(expectedInverse)));
        }
    }

    @Test
    @DisplayName("the flat point transform agrees with Matrix4.transformPoint and writes at its offset")
    void flatTransformPoint() {
        RandomInputs in = new RandomInputs(42);
        double[] out = new double[5];
        for (int i = 0; i < 1_000; i++) {
            Matrix4 m = in.trs().matrix();
            Vector3 p = in.vector(10);
            FlatMatrix4.transformPoint(m.toArray(), p.x(), p.y(), p.z(), out, 2);
            assertEquals(m.transformPoint(p), new Vector3(out[2], out[3], out[4]));
        }
    }
}
