package rayo.geometry.contract;

import rayo.math.Matrix4;
import rayo.math.Transform;

/**
 * An affine map {@code x ↦ A·x + b} as twelve doubles (the top three rows of a 4×4 matrix),
 * with its own inverse, so that the contract never relies on the code it checks: the inverse
 * is computed here by Gaussian elimination with partial pivoting, not taken from
 * {@link Transform#inverse()}, and products are multiplied here, not by
 * {@link Transform#compose}. Only {@link Transform#matrix()}, the definition of what a
 * transform means, is read from rayo. Package-private.
 */
final class Affine {

    /** Row-major {@code [a00 a01 a02 b0, a10 a11 a12 b1, a20 a21 a22 b2]}. */
    private final double[] m;

    private Affine(double[] m) {
        this.m = m;
    }

    /** The top three rows of {@code transform.matrix()}. */
    static Affine of(Transform transform) {
        Matrix4 matrix = transform.matrix();
        double[] m = new double[12];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 4; c++) {
                m[4 * r + c] = matrix.get(r, c);
            }
        }
        return new Affine(m);
    }

    /** {@code this ∘ other}: {@code other} acts first. */
    Affine times(Affine other) {
        double[] a = m, b = other.m, p = new double[12];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 4; c++) {
                double s = c == 3 ? a[4 * r + 3] : 0;
                for (int k = 0; k < 3; k++) {
                    s += a[4 * r + k] * b[4 * k + c];
                }
                p[4 * r + c] = s;
            }
        }
        return new Affine(p);
    }

    /**
     * The inverse map {@code y ↦ A⁻¹·(y − b)}: {@code A⁻¹} by Gauss–Jordan elimination of
     * {@code [A | I]} with partial pivoting (the largest remaining entry of each column is
     * swapped up before it is used), then the translation {@code −A⁻¹·b}.
     *
     * @throws IllegalArgumentException if {@code A} is singular (a zero pivot)
     */
    Affine inverse() {
        double[][] w = new double[3][6];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                w[r][c] = m[4 * r + c];
            }
            w[r][3 + r] = 1;
        }
        for (int col = 0; col < 3; col++) {
            int pivot = col;
            for (int r = col + 1; r < 3; r++) {
                if (Math.abs(w[r][col]) > Math.abs(w[pivot][col])) {
                    pivot = r;
                }
            }
            if (w[pivot][col] == 0) {
                throw new IllegalArgumentException("the transform's matrix is singular: " + this);
            }
            double[] swap = w[col];
            w[col] = w[pivot];
            w[pivot] = swap;
            double inv = 1 / w[col][col];
            for (int c = 0; c < 6; c++) {
                w[col][c] *= inv;
            }
            for (int r = 0; r < 3; r++) {
                if (r != col) {
                    double f = w[r][col];
                    for (int c = 0; c < 6; c++) {
                        w[r][c] -= f * w[col][c];
                    }
                }
            }
        }
        double[] p = new double[12];
        for (int r = 0; r < 3; r++) {
            double t = 0;
            for (int c = 0; c < 3; c++) {
                p[4 * r + c] = w[r][3 + c];
                t -= w[r][3 + c] * m[4 * c + 3];
            }
            p[4 * r + 3] = t;
        }
        return new Affine(p);
    }

    /** {@code A·p + b}. */
    double[] point(double x, double y, double z) {
        return new double[] {
            m[0] * x + m[1] * y + m[2] * z + m[3],
            m[4] * x + m[5] * y + m[6] * z + m[7],
            m[8] * x + m[9] * y + m[10] * z + m[11]};
    }

    /** {@code A·d}. */
    double[] direction(double x, double y, double z) {
        return new double[] {
            m[0] * x + m[1] * y + m[2] * z,
            m[4] * x + m[5] * y + m[6] * z,
            m[8] * x + m[9] * y + m[10] * z};
    }

    /**
     * {@code Aᵀ·n}. Called on the inverse map, this is {@code (A⁻¹)ᵀ·n}, which carries a
     * local normal to world space.
     */
    double[] transposeTimes(double x, double y, double z) {
        return new double[] {
            m[0] * x + m[4] * y + m[8] * z,
            m[1] * x + m[5] * y + m[9] * z,
            m[2] * x + m[6] * y + m[10] * z};
    }

    @Override
    public String toString() {
        StringBuilder s = new StringBuilder("[");
        for (int r = 0; r < 3; r++) {
            s.append(r == 0 ? "" : "; ");
            for (int c = 0; c < 4; c++) {
                s.append(c == 0 ? "" : " ").append(m[4 * r + c]);
            }
        }
        return s.append("]").toString();
    }
}
