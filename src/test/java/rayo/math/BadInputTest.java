package rayo.math;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

/**
 * Bad input gets a clear exception that names the problem, never a NaN or an infinity in a
 * result. Each test checks the exception type and that the message says what went wrong.
 */
class BadInputTest {

    private static void assertRefused(Class<? extends Throwable> type, String messagePart, Executable call) {
        Throwable thrown = assertThrows(type, call);
        assertTrue(thrown.getMessage().contains(messagePart),
                () -> "message \"" + thrown.getMessage() + "\" should mention \"" + messagePart + "\"");
    }

    @Test
    @DisplayName("NaN and infinite components are refused, naming the component")
    void nonFiniteComponents() {
        assertRefused(IllegalArgumentException.class, "y = NaN", () -> new Vector3(0, Double.NaN, 1));
        assertRefused(IllegalArgumentException.class, "x = Infinity", () -> new Vector3(Double.POSITIVE_INFINITY, 0, 0));
        assertRefused(IllegalArgumentException.class, "w = -Infinity", () -> new Vector4(0, 0, 0, Double.NEGATIVE_INFINITY));
        assertRefused(IllegalArgumentException.class, "z = NaN", () -> new Quaternion(1, 0, 0, Double.NaN));
        assertRefused(IllegalArgumentException.class, "pitch = NaN", () -> new EulerAngles(0, Double.NaN, 0));
        assertRefused(IllegalArgumentException.class, "entry (2, 3)",
                () -> Matrix4.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, Double.NaN, 0, 0, 0, 1));
        assertRefused(IllegalArgumentException.class, "16 entries", () -> Matrix4.of(1, 2, 3));
        assertRefused(IllegalArgumentException.class, "rotation angle", () -> Matrix4.rotationX(Double.NaN));
        assertRefused(IllegalArgumentException.class, "rotation angle",
                () -> Quaternion.fromAxisAngle(Vector3.UNIT_X, Double.POSITIVE_INFINITY));
        assertRefused(IllegalArgumentException.class, "lerp parameter", () -> Vector3.ZERO.lerp(Vector3.UNIT_X, Double.NaN));
        assertRefused(IllegalArgumentException.class, "slerp parameter",
                () -> Quaternion.identity().slerp(Quaternion.identity(), Double.NaN));
    }

    @Test
    @DisplayName("overflow is an ArithmeticException naming the operation, not an infinity")
    void overflow() {
        Vector3 big = new Vector3(1e300, 1e300, 1e300);
        assertRefused(ArithmeticException.class, "scale", () -> big.scale(1e10));
        assertRefused(ArithmeticException.class, "add", () -> new Vector3(Double.MAX_VALUE, 0, 0).add(new Vector3(Double.MAX_VALUE, 0, 0)));
        assertRefused(ArithmeticException.class, "dotProduct", () -> big.dotProduct(big));
        assertRefused(ArithmeticException.class, "crossProduct", () -> big.crossProduct(new Vector3(-1e300, 1e300, 0)));
        assertRefused(ArithmeticException.class, "multiply", () -> Matrix4.scale(1e200).multiply(Matrix4.scale(1e200)));
        assertRefused(ArithmeticException.class, "transformPoint", () -> Matrix4.scale(1e200).transformPoint(big));
        assertRefused(ArithmeticException.class, "multiply",
                () -> new Quaternion(1e200, 1e200, 0, 0).multiply(new Quaternion(1e200, 0, 0, 0)));
    }

    @Test
    @DisplayName("normalizing a zero vector or quaternion has no answer")
    void zeroHasNoDirection() {
        assertRefused(ArithmeticException.class, "zero vector", Vector3.ZERO::normalize);
        assertRefused(ArithmeticException.class, "zero vector", () -> new Vector4(0, 0, 0, 0).normalize());
        assertRefused(ArithmeticException.class, "zero quaternion", () -> new Quaternion(0, 0, 0, 0).normalize());
        assertRefused(ArithmeticException.class, "zero quaternion", () -> new Quaternion(0, 0, 0, 0).inverse());
        assertRefused(ArithmeticException.class, "zero quaternion", () -> new Quaternion(0, 0, 0, 0).rotate(Vector3.UNIT_X));
        assertRefused(ArithmeticException.class, "w = 0", () -> Vector4.direction(1, 2, 3).toCartesian());
        // A tiny vector is not a zero vector: it normalises like any other.
        assertTrue(new Vector3(1e-310, 0, 0).normalize().approximatelyEquals(Vector3.UNIT_X, 0));
    }

    @Test
    @DisplayName("a rotation about the zero axis is refused")
    void zeroAxis() {
        assertRefused(IllegalArgumentException.class, "zero vector", () -> Quaternion.fromAxisAngle(Vector3.ZERO, 1));
        assertRefused(IllegalArgumentException.class, "zero vector", () -> Matrix4.rotation(Vector3.ZERO, 1));
    }

    @Test
    @DisplayName("an exactly singular matrix cannot be inverted")
    void exactlySingular() {
        assertRefused(SingularMatrixException.class, "singular", () -> Matrix4.of(new double[16]).inverse());
        assertRefused(SingularMatrixException.class, "singular", () -> Matrix4.scale(1, 0, 1).inverse());
        assertRefused(SingularMatrixException.class, "singular", () -> Matrix4.of(
                1, 2, 3, 4,
                2, 4, 6, 8,
                0, 1, 0, 0,
                0, 0, 1, 1).inverse());
        assertRefused(SingularMatrixException.class, "singular", () -> Matrix4.scale(1, 1, 0).transformNormal(Vector3.UNIT_X));
        assertRefused(IllegalArgumentException.class, "zero component",
                () -> Transform.scale(new Vector3(1, 0, 1)));
    }

    @Test
    @DisplayName("singular up to rounding is singular: a row that is a combination of the others")
    void singularUpToRounding() {
        RandomInputs in = new RandomInputs(30);
        int vecmathBlewUp = 0;
        for (int i = 0; i < 1_000; i++) {
            // Row 3 = α·row 0 + β·row 1 + γ·row 2, rounded: singular but for the rounding.
            double[] a = new double[16];
            for (int k = 0; k < 12; k++) {
                a[k] = in.uniform(-1, 1);
            }
            double alpha = in.uniform(-1, 1);
            double beta = in.uniform(-1, 1);
            double gamma = in.uniform(-1, 1);
            for (int c = 0; c < 4; c++) {
                a[12 + c] = alpha * a[c] + beta * a[4 + c] + gamma * a[8 + c];
            }
            double[] dest = new double[16];
            assertRefused(SingularMatrixException.class, "singular", () -> FlatMatrix4.invert(a, dest));
            assertArrayEquals(new double[16], dest, "dest must be untouched on failure");
            assertRefused(SingularMatrixException.class, "singular", () -> Matrix4.of(a).inverse());
            // The course's reference returns an "inverse" for most of these, with huge entries.
            javax.vecmath.Matrix4d reference = new javax.vecmath.Matrix4d(a);
            try {
                reference.invert();
                double largest = 0;
                for (int r = 0; r < 4; r++) {
                    for (int c = 0; c < 4; c++) {
                        largest = Math.max(largest, Math.abs(reference.getElement(r, c)));
                    }
                }
                if (largest > 1e12) {
                    vecmathBlewUp++;
                }
            } catch (javax.vecmath.SingularMatrixException refusedToo) {
                // vecmath refuses only exact zeros of its LU pivots.
            }
        }
        assertTrue(vecmathBlewUp > 500, "vecmath should return 1e12+ entries for most: " + vecmathBlewUp);
    }

    @Test
    @DisplayName("singular up to rounding is singular: a product with a rank-3 factor")
    void rankThreeProduct() {
        RandomInputs in = new RandomInputs(31);
        int refused = 0;
        for (int i = 0; i < 1_000; i++) {
            Matrix4 flatten = in.trs().matrix().multiply(Matrix4.scale(1, 1, 0)).multiply(in.trs().matrix());
            // A general, non-affine product: a projective factor makes the bottom row non-trivial.
            Matrix4 projective = Matrix4.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, -0.2, 0.3, 1);
            Matrix4 product = projective.multiply(flatten);
            try {
                product.inverse();
            } catch (SingularMatrixException expected) {
                refused++;
            }
        }
        assertEquals(1_000, refused, "every rank-3 product must be refused");
    }

    @Test
    @DisplayName("well-conditioned matrices with large translations or small scales are not refused")
    void notSingularJustScaled() {
        // det = 1e-18 and row norms near 1e6: a Hadamard (row-norm) test would refuse this.
        Matrix4 tinyScaleFarAway = Matrix4.translation(1e6, -2e6, 3e6).multiply(Matrix4.scale(1e-6));
        Matrix4 inverse = tinyScaleFarAway.inverse();
        assertTrue(tinyScaleFarAway.multiply(inverse).approximatelyEquals(Matrix4.identity(), 1e-9));
        double[] general = FlatMatrix4.invert(tinyScaleFarAway.toArray(), new double[16]);
        assertTrue(Matrix4.of(general).approximatelyEquals(inverse, 1e-3));
        // Very different scales per axis are fine too.
        Matrix4 anisotropic = Matrix4.scale(1e-8, 1, 1e8);
        assertEquals(Matrix4.scale(1e8, 1, 1e-8), anisotropic.inverse());
    }

    @Test
    @DisplayName("a non-finite matrix asked to invert through the flat kernels is refused")
    void nonFiniteFlatMatrix() {
        double[] m = Matrix4.identity().toArray();
        m[5] = Double.NaN;
        assertRefused(SingularMatrixException.class, "entry (1, 1) is NaN", () -> FlatMatrix4.invert(m, new double[16]));
        assertRefused(SingularMatrixException.class, "entry (1, 1) is NaN", () -> FlatMatrix4.invertAffine(m, new double[16]));
        double[] t = Matrix4.identity().toArray();
        t[3] = Double.POSITIVE_INFINITY;
        assertRefused(SingularMatrixException.class, "entry (0, 3) is Infinity", () -> FlatMatrix4.invertAffine(t, new double[16]));
        assertRefused(SingularMatrixException.class, "entry (0, 3) is Infinity", () -> FlatMatrix4.invert(t, new double[16]));
        assertRefused(IllegalArgumentException.class, "16 entries", () -> FlatMatrix4.invert(new double[9], new double[16]));
        assertRefused(IllegalArgumentException.class, "bottom row",
                () -> FlatMatrix4.invertAffine(Matrix4.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0).toArray(),
                        new double[16]));
    }

    @Test
    @DisplayName("an inverse that would overflow is refused")
    void inverseOverflow() {
        // Well conditioned (|det| equals its permanent), but 1 / 1e-309 is beyond Double.MAX_VALUE.
        Matrix4 subnormalScale = Matrix4.scale(1e-309, 1, 1);
        assertRefused(SingularMatrixException.class, "overflows", subnormalScale::inverse);
        double[] general = subnormalScale.toArray();
        general[12] = 1e-300;
        assertRefused(SingularMatrixException.class, "overflows", () -> FlatMatrix4.invert(general, new double[16]));
    }

    @Test
    @DisplayName("a matrix that is not a rotation cannot become a quaternion or Euler angles")
    void notARotation() {
        assertRefused(IllegalArgumentException.class, "not a rotation", () -> Quaternion.fromMatrix(Matrix4.scale(2)));
        assertRefused(IllegalArgumentException.class, "reflection", () -> Quaternion.fromMatrix(Matrix4.scale(-1, 1, 1)));
        assertRefused(IllegalArgumentException.class, "not a rotation", () -> EulerAngles.fromMatrix(Matrix4.of(
                1, 0.5, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)));
        // Translation is ignored: a rigid motion still has a rotation.
        assertEquals(Quaternion.identity(), Quaternion.fromMatrix(Matrix4.translation(1, 2, 3)));
    }

    @Test
    @DisplayName("indices out of range are refused")
    void indices() {
        assertRefused(IndexOutOfBoundsException.class, "0 to 3", () -> Matrix4.identity().get(4, 0));
        assertRefused(IndexOutOfBoundsException.class, "0, 1 or 2", () -> Vector3.ZERO.get(3));
        assertRefused(IllegalArgumentException.class, "affine",
                () -> Transform.of(Matrix4.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0)));
    }

    @Test
    @DisplayName("the flat TRS and affine kernels refuse what they cannot compute")
    void flatKernelBadInput() {
        double[] dest = new double[16];
        assertRefused(IllegalArgumentException.class, "bottom rows",
                () -> FlatMatrix4.multiplyAffine(Matrix4.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0).toArray(),
                        Matrix4.identity().toArray(), dest));
        assertRefused(IllegalArgumentException.class, "zero component",
                () -> FlatMatrix4.translationRotationScaleInverse(0, 0, 0, 1, 0, 0, 0, 1, 0, 1, dest));
        assertRefused(IllegalArgumentException.class, "unit quaternion",
                () -> FlatMatrix4.translationRotationScale(0, 0, 0, 0, 0, 0, 0, 1, 1, 1, dest));
        assertRefused(IllegalArgumentException.class, "unit quaternion",
                () -> FlatMatrix4.translationRotationScaleInverse(0, 0, 0, 2, 0, 0, 0, 1, 1, 1, dest));
        assertRefused(IllegalArgumentException.class, "finite",
                () -> FlatMatrix4.translationRotationScale(Double.NaN, 0, 0, 1, 0, 0, 0, 1, 1, 1, dest));
        assertRefused(ArithmeticException.class, "too close to zero",
                () -> FlatMatrix4.translationRotationScaleInverse(0, 0, 0, 1, 0, 0, 0, 1e-310, 1, 1, dest));
        assertRefused(ArithmeticException.class, "not finite",
                () -> FlatMatrix4.transformPoint(Matrix4.scale(1e300).toArray(), 1e300, 0, 0, dest, 0));
        assertArrayEquals(new double[16], dest, "dest must be untouched on failure");
    }
}
