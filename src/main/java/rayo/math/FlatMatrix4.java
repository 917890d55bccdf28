package rayo.math;

/**
 * The allocation-free core of {@link Matrix4}: 4×4 matrix kernels on caller-owned
 * {@code double[16]} arrays, for hot loops that keep many matrices in flat arrays.
 *
 * <p>Layout: row-major, entry (row r, column c) at index {@code 4·r + c}, the same layout
 * as {@link Matrix4#toArray()}. Every kernel is written out in full (no loops, no jagged
 * arrays: the lecture's advice for fixed-size operations). Each method reads all of its
 * inputs before it writes {@code dest}, so {@code dest} may be one of the inputs; nothing
 * but {@code dest} is changed, and {@code dest} is left untouched when a method throws.
 */
public final class FlatMatrix4 {

    /**
     * The relative singularity tolerance of {@link #invert} and {@link #invertAffine}: a
     * matrix is refused as singular to working precision when
     * {@code |det A| ≤ 1e-12 · perm|A|}. See {@link #invert} for why the permanent.
     */
    public static final double SINGULARITY_TOLERANCE = 1e-12;

    private FlatMatrix4() {
    }

    /** Writes the identity matrix into {@code dest}. */
    public static double[] identity(double[] dest) {
        checkLength(dest, "dest");
        dest[0] = 1; dest[1] = 0; dest[2] = 0; dest[3] = 0;
        dest[4] = 0; dest[5] = 1; dest[6] = 0; dest[7] = 0;
        dest[8] = 0; dest[9] = 0; dest[10] = 1; dest[11] = 0;
        dest[12] = 0; dest[13] = 0; dest[14] = 0; dest[15] = 1;
        return dest;
    }

    /**
     * The product {@code dest = a · b}: {@code c_ij = Σ_k a_ik b_kj}, each entry the dot
     * product of a row of {@code a} with a column of {@code b}. 64 multiplications, unrolled.
     *
     * @return {@code dest}
     */
    public static double[] multiply(double[] a, double[] b, double[] dest) {
        checkLength(a, "a");
        checkLength(b, "b");
        checkLength(dest, "dest");
        // Read all 32 inputs before writing, so dest may be a or b.
        double a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
        double a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
        double a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
        double a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
        double b00 = b[0], b01 = b[1], b02 = b[2], b03 = b[3];
        double b10 = b[4], b11 = b[5], b12 = b[6], b13 = b[7];
        double b20 = b[8], b21 = b[9], b22 = b[10], b23 = b[11];
        double b30 = b[12], b31 = b[13], b32 = b[14], b33 = b[15];
        double c00 = a00 * b00 + a01 * b10 + a02 * b20 + a03 * b30;
        double c01 = a00 * b01 + a01 * b11 + a02 * b21 + a03 * b31;
        double c02 = a00 * b02 + a01 * b12 + a02 * b22 + a03 * b32;
        double c03 = a00 * b03 + a01 * b13 + a02 * b23 + a03 * b33;
        double c10 = a10 * b00 + a11 * b10 + a12 * b20 + a13 * b30;
        double c11 = a10 * b01 + a11 * b11 + a12 * b21 + a13 * b31;
        double c12 = a10 * b02 + a11 * b12 + a12 * b22 + a13 * b32;
        double c13 = a10 * b03 + a11 * b13 + a12 * b23 + a13 * b33;
        double c20 = a20 * b00 + a21 * b10 + a22 * b20 + a23 * b30;
        double c21 = a20 * b01 + a21 * b11 + a22 * b21 + a23 * b31;
        double c22 = a20 * b02 + a21 * b12 + a22 * b22 + a23 * b32;
        double c23 = a20 * b03 + a21 * b13 + a22 * b23 + a23 * b33;
        double c30 = a30 * b00 + a31 * b10 + a32 * b20 + a33 * b30;
        double c31 = a30 * b01 + a31 * b11 + a32 * b21 + a33 * b31;
        double c32 = a30 * b02 + a31 * b12 + a32 * b22 + a33 * b32;
        double c33 = a30 * b03 + a31 * b13 + a32 * b23 + a33 * b33;
        dest[0] = c00;
        dest[1] = c01;
        dest[2] = c02;
        dest[3] = c03;
        dest[4] = c10;
        dest[5] = c11;
        dest[6] = c12;
        dest[7] = c13;
        dest[8] = c20;
        dest[9] = c21;
        dest[10] = c22;
        dest[11] = c23;
        dest[12] = c30;
        dest[13] = c31;
        dest[14] = c32;
        dest[15] = c33;
        return dest;
    }

    /**
     * The transpose {@code dest = mᵀ}, {@code b_ij = a_ji}.
     *
     * @return {@code dest}
     */
    public static double[] transpose(double[] m, double[] dest) {
        checkLength(m, "m");
        checkLength(dest, "dest");
        double m01 = m[1], m02 = m[2], m03 = m[3], m12 = m[6], m13 = m[7], m23 = m[11];
        dest[0] = m[0]; dest[5] = m[5]; dest[10] = m[10]; dest[15] = m[15];
        dest[1] = m[4]; dest[4] = m01;
        dest[2] = m[8]; dest[8] = m02;
        dest[3] = m[12]; dest[12] = m03;
        dest[6] = m[9]; dest[9] = m12;
        dest[7] = m[13]; dest[13] = m13;
        dest[11] = m[14]; dest[14] = m23;
        return dest;
    }

    /**
     * The determinant, by Laplace expansion along the first two rows: six 2×2
     * sub-determinants {@code s_i} of rows 0–1 times their complementary 2×2
     * sub-determinants {@code c_i} of rows 2–3,
     * {@code det = s0·c5 − s1·c4 + s2·c3 + s3·c2 − s4·c1 + s5·c0}.
     */
    public static double determinant(double[] m) {
        checkLength(m, "m");
        double a00 = m[0], a01 = m[1], a02 = m[2], a03 = m[3];
        double a10 = m[4], a11 = m[5], a12 = m[6], a13 = m[7];
        double a20 = m[8], a21 = m[9], a22 = m[10], a23 = m[11];
        double a30 = m[12], a31 = m[13], a32 = m[14], a33 = m[15];
        double s0 = a00 * a11 - a10 * a01;
        double s1 = a00 * a12 - a10 * a02;
        double s2 = a00 * a13 - a10 * a03;
        double s3 = a01 * a12 - a11 * a02;
        double s4 = a01 * a13 - a11 * a03;
        double s5 = a02 * a13 - a12 * a03;
        double c5 = a22 * a33 - a32 * a23;
        double c4 = a21 * a33 - a31 * a23;
        double c3 = a21 * a32 - a31 * a22;
        double c2 = a20 * a33 - a30 * a23;
        double c1 = a20 * a32 - a30 * a22;
        double c0 = a20 * a31 - a30 * a21;
        return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
    }

    /**
     * The general inverse {@code dest = m⁻¹}, written out by cofactors: {@code m⁻¹ = adj(m) /
     * det(m)}, where every entry of the adjugate is a 3×3 minor expanded over the same twelve
     * 2×2 sub-determinants that give the determinant (see {@link #determinant}). No loops and
     * no branches but the singularity test.
     *
     * <h4>Singular up to rounding</h4>
     * A plain {@code det == 0} test lets through matrices that are singular but for
     * rounding, such as one whose last row is the sum of two others, and their "inverse"
     * has entries near 1e16. The test here is relative: rounding errors in the expansion
     * above are bounded by a small multiple of ε times {@code perm|A|}, the same expansion
     * with every entry and every term taken positive (the permanent of {@code |A|}), so
     * the matrix is refused when {@code |det A| ≤ SINGULARITY_TOLERANCE · perm|A|}, that is
     * when the determinant is within four orders of magnitude of its own rounding error.
     * Unlike the product of row norms (Hadamard's bound) the permanent ignores entries that
     * multiply zeros, so a large translation does not make a well-conditioned affine matrix
     * look singular. Most matrices are accepted on a cheap sufficient test first (the
     * product of the rows' 1-norms, which bounds the permanent from above); the permanent
     * is computed only when that test is inconclusive. A matrix whose determinant
     * underflows to zero is reported singular.
     *
     * @return {@code dest}
     * @throws SingularMatrixException if {@code m} is singular to working precision, has a
     *     NaN or infinite entry, or its inverse overflows; {@code dest} is then unchanged
     */
    public static double[] invert(double[] m, double[] dest) {
        checkLength(m, "m");
        checkLength(dest, "dest");
        double a00 = m[0], a01 = m[1], a02 = m[2], a03 = m[3];
        double a10 = m[4], a11 = m[5], a12 = m[6], a13 = m[7];
        double a20 = m[8], a21 = m[9], a22 = m[10], a23 = m[11];
        double a30 = m[12], a31 = m[13], a32 = m[14], a33 = m[15];
        double s0 = a00 * a11 - a10 * a01;
        double s1 = a00 * a12 - a10 * a02;
        double s2 = a00 * a13 - a10 * a03;
        double s3 = a01 * a12 - a11 * a02;
        double s4 = a01 * a13 - a11 * a03;
        double s5 = a02 * a13 - a12 * a03;
        double c5 = a22 * a33 - a32 * a23;
        double c4 = a21 * a33 - a31 * a23;
        double c3 = a21 * a32 - a31 * a22;
        double c2 = a20 * a33 - a30 * a23;
        double c1 = a20 * a32 - a30 * a22;
        double c0 = a20 * a31 - a30 * a21;
        double det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
        // Cheap sufficient test: perm|A| <= product of the rows' 1-norms. NaN fails it.
        double bound = (Math.abs(a00) + Math.abs(a01) + Math.abs(a02) + Math.abs(a03))
                * (Math.abs(a10) + Math.abs(a11) + Math.abs(a12) + Math.abs(a13))
                * (Math.abs(a20) + Math.abs(a21) + Math.abs(a22) + Math.abs(a23))
                * (Math.abs(a30) + Math.abs(a31) + Math.abs(a32) + Math.abs(a33));
        if (!(Math.abs(det) > SINGULARITY_TOLERANCE * bound)) {
            checkInvertible(m, det);
        }
        double inv = 1.0 / det;
        double b00 = (a11 * c5 - a12 * c4 + a13 * c3) * inv;
        double b01 = (-a01 * c5 + a02 * c4 - a03 * c3) * inv;
        double b02 = (a31 * s5 - a32 * s4 + a33 * s3) * inv;
        double b03 = (-a21 * s5 + a22 * s4 - a23 * s3) * inv;
        double b10 = (-a10 * c5 + a12 * c2 - a13 * c1) * inv;
        double b11 = (a00 * c5 - a02 * c2 + a03 * c1) * inv;
        double b12 = (-a30 * s5 + a32 * s2 - a33 * s1) * inv;
        double b13 = (a20 * s5 - a22 * s2 + a23 * s1) * inv;
        double b20 = (a10 * c4 - a11 * c2 + a13 * c0) * inv;
        double b21 = (-a00 * c4 + a01 * c2 - a03 * c0) * inv;
        double b22 = (a30 * s4 - a31 * s2 + a33 * s0) * inv;
        double b23 = (-a20 * s4 + a21 * s2 - a23 * s0) * inv;
        double b30 = (-a10 * c3 + a11 * c1 - a12 * c0) * inv;
        double b31 = (a00 * c3 - a01 * c1 + a02 * c0) * inv;
        double b32 = (-a30 * s3 + a31 * s1 - a32 * s0) * inv;
        double b33 = (a20 * s3 - a21 * s1 + a22 * s0) * inv;
        // A product with zero is NaN only for an infinite entry: one test for overflow.
        if (!(b00 * 0 + b01 * 0 + b02 * 0 + b03 * 0 + b10 * 0 + b11 * 0 + b12 * 0 + b13 * 0
                + b20 * 0 + b21 * 0 + b22 * 0 + b23 * 0 + b30 * 0 + b31 * 0 + b32 * 0 + b33 * 0 == 0)) {
            throw notFinite(m, 16, "invert", det);
        }
        dest[0] = b00; dest[1] = b01; dest[2] = b02; dest[3] = b03;
        dest[4] = b10; dest[5] = b11; dest[6] = b12; dest[7] = b13;
        dest[8] = b20; dest[9] = b21; dest[10] = b22; dest[11] = b23;
        dest[12] = b30; dest[13] = b31; dest[14] = b32; dest[15] = b33;
        return dest;
    }

    /**
     * The inverse of an affine matrix (bottom row 0 0 0 1), {@code dest = m⁻¹}. Writing
     * {@code m = [A t; 0 1]} with {@code A} its upper-left 3×3 block,
     * {@code m⁻¹ = [A⁻¹  −A⁻¹·t; 0 1]}, and {@code A⁻¹ = adj(A) / det(A)} by 2×2 cofactors:
     * about a third of the work of {@link #invert}. The singularity test is the 3×3 form of
     * the one described there, {@code |det A| ≤ SINGULARITY_TOLERANCE · perm|A|}.
     *
     * @return {@code dest}
     * @throws IllegalArgumentException if the bottom row of {@code m} is not (0, 0, 0, 1)
     * @throws SingularMatrixException if {@code A} is singular to working precision, has a
     *     NaN or infinite entry, or the inverse overflows; {@code dest} is then unchanged
     */
    public static double[] invertAffine(double[] m, double[] dest) {
        checkLength(m, "m");
        checkLength(dest, "dest");
        if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1) {
            throw new IllegalArgumentException("FlatMatrix4.invertAffine: the bottom row must be (0, 0, 0, 1), but is ("
                    + m[12] + ", " + m[13] + ", " + m[14] + ", " + m[15] + ")");
        }
        double a00 = m[0], a01 = m[1], a02 = m[2], t0 = m[3];
        double a10 = m[4], a11 = m[5], a12 = m[6], t1 = m[7];
        double a20 = m[8], a21 = m[9], a22 = m[10], t2 = m[11];
        // Cofactors of the first column, shared by the determinant and the inverse.
        double k00 = a11 * a22 - a12 * a21;
        double k10 = a12 * a20 - a10 * a22;
        double k20 = a10 * a21 - a11 * a20;
        double det = a00 * k00 + a01 * k10 + a02 * k20;
        // perm|A| <= product of the rows' 1-norms; the exact permanent only when needed.
        double bound = (Math.abs(a00) + Math.abs(a01) + Math.abs(a02))
                * (Math.abs(a10) + Math.abs(a11) + Math.abs(a12))
                * (Math.abs(a20) + Math.abs(a21) + Math.abs(a22));
        if (!(Math.abs(det) > SINGULARITY_TOLERANCE * bound)) {
            checkInvertibleAffine(m, det, t0, t1, t2);
        }
        double inv = 1.0 / det;
        double b00 = k00 * inv;
        double b01 = (a02 * a21 - a01 * a22) * inv;
        double b02 = (a01 * a12 - a02 * a11) * inv;
        double b10 = k10 * inv;
        double b11 = (a00 * a22 - a02 * a20) * inv;
        double b12 = (a02 * a10 - a00 * a12) * inv;
        double b20 = k20 * inv;
        double b21 = (a01 * a20 - a00 * a21) * inv;
        double b22 = (a00 * a11 - a01 * a10) * inv;
        double u0 = -(b00 * t0 + b01 * t1 + b02 * t2);
        double u1 = -(b10 * t0 + b11 * t1 + b12 * t2);
        double u2 = -(b20 * t0 + b21 * t1 + b22 * t2);
        if (!(b00 * 0 + b01 * 0 + b02 * 0 + b10 * 0 + b11 * 0 + b12 * 0 + b20 * 0 + b21 * 0 + b22 * 0
                + u0 * 0 + u1 * 0 + u2 * 0 == 0)) {
            throw notFinite(m, 12, "invertAffine", det);
        }
        dest[0] = b00; dest[1] = b01; dest[2] = b02; dest[3] = u0;
        dest[4] = b10; dest[5] = b11; dest[6] = b12; dest[7] = u1;
        dest[8] = b20; dest[9] = b21; dest[10] = b22; dest[11] = u2;
        dest[12] = 0; dest[13] = 0; dest[14] = 0; dest[15] = 1;
        return dest;
    }

    /**
     * The permanent of {@code |m|}: the Laplace expansion of {@link #determinant} with every
     * entry replaced by its absolute value and every sign by +. It bounds the rounding
     * error of that expansion, which makes it the scale for the singularity test.
     */
    static double absolutePermanent(double[] m) {
        double a00 = Math.abs(m[0]), a01 = Math.abs(m[1]), a02 = Math.abs(m[2]), a03 = Math.abs(m[3]);
        double a10 = Math.abs(m[4]), a11 = Math.abs(m[5]), a12 = Math.abs(m[6]), a13 = Math.abs(m[7]);
        double a20 = Math.abs(m[8]), a21 = Math.abs(m[9]), a22 = Math.abs(m[10]), a23 = Math.abs(m[11]);
        double a30 = Math.abs(m[12]), a31 = Math.abs(m[13]), a32 = Math.abs(m[14]), a33 = Math.abs(m[15]);
        return (a00 * a11 + a10 * a01) * (a22 * a33 + a32 * a23)
                + (a00 * a12 + a10 * a02) * (a21 * a33 + a31 * a23)
                + (a00 * a13 + a10 * a03) * (a21 * a32 + a31 * a22)
                + (a01 * a12 + a11 * a02) * (a20 * a33 + a30 * a23)
                + (a01 * a13 + a11 * a03) * (a20 * a32 + a30 * a22)
                + (a02 * a13 + a12 * a03) * (a20 * a31 + a30 * a21);
    }

    /** The permanent of the absolute upper-left 3×3 block of {@code m}. */
    static double absolutePermanent3(double[] m) {
        double a00 = Math.abs(m[0]), a01 = Math.abs(m[1]), a02 = Math.abs(m[2]);
        double a10 = Math.abs(m[4]), a11 = Math.abs(m[5]), a12 = Math.abs(m[6]);
        double a20 = Math.abs(m[8]), a21 = Math.abs(m[9]), a22 = Math.abs(m[10]);
        return a00 * (a11 * a22 + a12 * a21) + a01 * (a10 * a22 + a12 * a20) + a02 * (a10 * a21 + a11 * a20);
    }

    /** The slow path of {@link #invert}: decides with the exact permanent, or explains the refusal. */
    private static void checkInvertible(double[] m, double det) {
        for (int i = 0; i < 16; i++) {
            if (!Checks.finite(m[i])) {
                throw new SingularMatrixException("FlatMatrix4.invert: entry (" + i / 4 + ", " + i % 4
                        + ") is " + m[i] + "; only a finite matrix can be inverted");
            }
        }
        double perm = absolutePermanent(m);
        if (!(Math.abs(det) > SINGULARITY_TOLERANCE * perm)) {
            throw new SingularMatrixException("FlatMatrix4.invert: the matrix is singular to working precision (|det| = "
                    + Math.abs(det) + " <= " + SINGULARITY_TOLERANCE + " * perm|A| = " + perm + ")");
        }
    }

    private static void checkInvertibleAffine(double[] m, double det, double t0, double t1, double t2) {
        for (int i = 0; i < 12; i++) {
            if (!Checks.finite(m[i])) {
                throw new SingularMatrixException("FlatMatrix4.invertAffine: entry (" + i / 4 + ", " + i % 4
                        + ") is " + m[i] + "; only a finite matrix can be inverted");
            }
        }
        double perm = absolutePermanent3(m);
        if (!(Math.abs(det) > SINGULARITY_TOLERANCE * perm)) {
            throw new SingularMatrixException("FlatMatrix4.invertAffine: the 3x3 block is singular to working precision"
                    + " (|det| = " + Math.abs(det) + " <= " + SINGULARITY_TOLERANCE + " * perm|A| = " + perm + ")");
        }
    }

    /** Explains a non-finite inverse: a NaN or infinite input entry, or else overflow. */
    private static SingularMatrixException notFinite(double[] m, int entries, String operation, double det) {
        for (int i = 0; i < entries; i++) {
            if (!Checks.finite(m[i])) {
                return new SingularMatrixException("FlatMatrix4." + operation + ": entry (" + i / 4 + ", " + i % 4
                        + ") is " + m[i] + "; only a finite matrix can be inverted");
            }
        }
        return new SingularMatrixException("FlatMatrix4." + operation + ": the inverse overflows (det = " + det + ")");
    }

    static void checkLength(double[] array, String name) {
        if (array.length != 16) {
            throw new IllegalArgumentException("FlatMatrix4: " + name + " must have 16 entries, but has " + array.length);
        }
    }
}
