package rayo.math;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.function.Supplier;
import javax.vecmath.AxisAngle4d;
import javax.vecmath.Matrix4d;
import javax.vecmath.Point3d;
import javax.vecmath.Quat4d;
import javax.vecmath.Vector3d;
import javax.vecmath.Vector4d;
import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestReporter;

/**
 * Differential tests of {@code rayo.math} against {@code javax.vecmath} 1.5.2, the
 * reference implementation of the course.
 *
 * <h2>What is checked</h2>
 * For every operation below, {@value #N} random inputs drawn from a fixed seed (so a failure
 * reproduces exactly) are fed to rayo and to vecmath, and the two results are compared with
 * a tolerance derived from a rounding-error analysis of the operation. The worst observed
 * error, and the input that produced it, is published with {@link TestReporter} and put in
 * the assertion message, so a failure explains itself.
 *
 * <h2>Why vecmath is the reference</h2>
 * The lecture's exercises and their model solutions are written against vecmath: rayo must
 * compute the same formulas (the same conventions for row/column order, the Hamilton
 * product, the sign of rotations, the shortest-path slerp, ...). A differential test finds
 * exactly the bugs a student would notice first: a transposed index, a wrong sign, a
 * convention mismatch (vecmath's {@code Quat4d} is (x, y, z, w), rayo's {@link Quaternion}
 * is (w, x, y, z)). It does not assume vecmath is exact: each tolerance budgets for the
 * rounding error of <em>both</em> implementations, and where vecmath itself is less
 * accurate (its slerp falls back to lerp for close quaternions) the tolerance says so.
 *
 * <h2>How errors are measured</h2>
 * {@code u = 2⁻⁵³} is the unit roundoff and {@code γ(n) = n·u/(1 − n·u)} the usual bound on
 * the relative error of n chained roundings (Higham, <i>Accuracy and Stability of Numerical
 * Algorithms</i>, §3.1). A dot product {@code Σ aᵢbᵢ} of n terms, in any order, is exact to
 * {@code γ(n)·Σ|aᵢbᵢ|}: it is the <em>absolute</em> sum, not the result, that scales the error
 * (the result may cancel to zero). So most comparisons here are component-wise:
 * {@code |rayo − vecmath| ≤ tol · scale}, with {@code scale} the absolute sum of the terms of
 * that component and {@code tol} twice the single-implementation bound. For sums, products,
 * dot products and the determinant these are the rigorous textbook bounds, with no fudge
 * factor; for the square roots, the quaternion-to-matrix conversion and slerp they are
 * worst-case budgets counted rounding by rounding in each test's Javadoc. All are well below
 * 1e-14 (the libraries often evaluate the same expression in the same order and agree bit for
 * bit, but the test does not rely on that). The inverse is compared norm-wise, relative to
 * the condition number; see {@link #inverse}.
 *
 * <h2>Inputs</h2>
 * Components are uniform in [−1, 1]; for the operations whose relative error is
 * scale-invariant a share of the inputs is scaled by {@code 10^k}, k uniform in −3..3.
 * Rotations use random unit axes and angles in [−2π, 2π]; unit quaternions are uniform on
 * the 3-sphere. Each test has its own seed, so adding samples to one leaves the others'
 * inputs unchanged.
 */
@DisplayName("rayo.math against javax.vecmath 1.5.2 (differential)")
class VecmathDifferentialTest {

    /** Random inputs per operation. */
    static final int N = 100_000;

    /** The unit roundoff of IEEE double, 2⁻⁵³. */
    static final double U = 0x1p-53;

    /** Higham's {@code γ(n) = n·u/(1 − n·u)}: the relative error bound of n chained roundings. */
    static double gamma(int n) {
        return n * U / (1 - n * U);
    }

    // ---------------------------------------------------------------- Matrix4d

    /**
     * {@code Matrix4d.mul} against {@link Matrix4#multiply}. Each entry {@code c_ij} is a dot
     * product of 4 terms, exact to {@code γ(4)·(|A||B|)_ij} in either library, so the two agree
     * within {@code 2γ(4) ≈ 8.9e-16} of {@code (|A||B|)_ij}, component-wise.
     */
    @Test
    @DisplayName("Matrix4d.mul vs Matrix4.multiply: |Δc_ij| ≤ 2γ(4)·(|A||B|)_ij")
    void multiply(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x6d756c);
        double tol = 2 * gamma(4);
        Worst worst = new Worst("Matrix4d.mul (|Δc_ij| / (|A||B|)_ij)");
        for (int n = 0; n < N; n++) {
            double[] a = randomMatrix(rnd);
            double[] b = randomMatrix(rnd);
            double[] r = Matrix4.of(a).multiply(Matrix4.of(b)).toArray();
            Matrix4d v = new Matrix4d(a);
            v.mul(new Matrix4d(b));
            double[] vr = rowMajor(v);
            double err = 0;
            for (int i = 0; i < 4; i++) {
                for (int j = 0; j < 4; j++) {
                    double scale = 0;
                    for (int k = 0; k < 4; k++) {
                        scale += Math.abs(a[4 * i + k] * b[4 * k + j]);
                    }
                    err = Math.max(err, relative(r[4 * i + j], vr[4 * i + j], scale));
                }
            }
            worst.add(err, tol, () -> "A = " + Arrays.toString(a) + ", B = " + Arrays.toString(b));
        }
        worst.check(reporter);
    }

    /**
     * {@code Matrix4d.invert} (LU with partial pivoting) against {@link Matrix4#inverse}, which
     * takes {@link FlatMatrix4#invertAffine} for an affine matrix and the general cofactor
     * inverse {@link FlatMatrix4#invert} otherwise, and against {@link FlatMatrix4#invert} called
     * directly on every matrix (so the general kernel sees affine matrices too). Neither
     * library is exact: the forward error of a computed inverse is bounded by a small
     * multiple of {@code u·κ(A)}, with {@code κ(A) = ‖A‖·‖A⁻¹‖} the condition number, and no
     * algorithm does better in general. The comparison is therefore norm-wise in the ∞-norm
     * (max row sum) and relative to κ:
     * <pre>
     * ‖X_rayo − X_vecmath‖∞ / ‖X_vecmath‖∞ ≤ 1e-14 · κ∞(A)      (κ∞ from vecmath's inverse)
     * </pre>
     * 1e-14 is about 90u: Gaussian elimination's bound is of order {@code n²·u·κ} for n = 4
     * (the growth factor of a 4×4 is small), and on these inputs the cofactor formula's error
     * is of the same order (observed here: the difference stays below 2u·κ). For well-conditioned matrices
     * (κ ≤ 100: rotations, moderate scales, the graphics case) that is the 1e-12 the issue asks
     * for.
     *
     * <p>Inputs: general matrices (entries in [−1, 1], a share scaled by 10^k), random affine
     * ones and rotation·scale·translation ones. Inputs with κ∞ > 1e10 are skipped: there
     * neither result has more than a few correct digits, so the comparison would test nothing.
     * The mix includes matrices with <em>several</em> small singular values,
     * {@code Q·diag(1, δ, δ, δ)·Qᵀ} with δ down to 1e-5: a cofactor inverse built on plain
     * 2×2 determinants loses accuracy like {@code u·κ²} on those (1e-9 instead of 1e-13 at
     * κ∞ ≈ 1.6e4); rayo sends them to its equilibrated path, whose Newton refinement must
     * keep them within the same {@code u·κ} tolerance as every other matrix.
     *
     * <p>rayo refuses a matrix as singular to working precision only when the condition
     * number of its equilibrated form exceeds 1e12 (see {@link FlatMatrix4#invert}); every
     * compared input has κ∞ ≤ 1e10, so the test asserts that none of them is refused, the
     * nearly-rank-one matrices above included (a determinant-based test refuses those: their
     * determinant scales like δ³ while κ scales like 1/δ).
     */
    @Test
    @DisplayName("Matrix4d.invert vs Matrix4.inverse and FlatMatrix4.invert: ‖ΔX‖∞/‖X‖∞ ≤ 1e-14·κ∞(A)")
    void inverse(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x696e76);
        Worst general = new Worst("Matrix4.inverse, general matrices (‖ΔX‖∞/‖X‖∞, tolerance 1e-14·κ∞)");
        Worst affine = new Worst("Matrix4.inverse, affine matrices (‖ΔX‖∞/‖X‖∞, tolerance 1e-14·κ∞)");
        Worst flat = new Worst("FlatMatrix4.invert, all matrices (‖ΔX‖∞/‖X‖∞, tolerance 1e-14·κ∞)");
        double largestKappa = 0;
        double worstWellConditioned = 0; // ‖ΔX‖∞/‖X‖∞ over κ∞ ≤ 100, for the report
        int skipped = 0;
        int refused = 0;
        double smallestRefusedKappa = Double.POSITIVE_INFINITY;
        // Draw until N matrices have been compared (a few are skipped), with a cap against a bad mix.
        for (int drawn = 0; general.count + affine.count < N && drawn < 2 * N; drawn++) {
            int kind = rnd.nextInt(10);
            double[] a = kind < 3 ? randomMatrix(rnd) : kind < 4 ? clusteredSingularValues(rnd)
                    : kind < 8 ? randomAffine(rnd) : randomTrs(rnd);
            Matrix4d v = new Matrix4d(a);
            try {
                v.invert();
            } catch (javax.vecmath.SingularMatrixException e) {
                skipped++;
                continue;
            }
            double[] x = rowMajor(v);
            double kappa = normInf(a) * normInf(x);
            if (!(kappa <= 1e10)) {
                skipped++;
                continue;
            }
            largestKappa = Math.max(largestKappa, kappa);
            Matrix4 m = Matrix4.of(a);
            Supplier<String> input = () -> "A = " + Arrays.toString(a) + ", κ∞ = " + kappa;
            try {
                double[] r = m.inverse().toArray();
                double err = normInf(difference(r, x)) / normInf(x);
                (m.isAffine() ? affine : general).add(err, 1e-14 * kappa, input);
                if (kappa <= 100) {
                    worstWellConditioned = Math.max(worstWellConditioned, err);
                }
                double[] f = FlatMatrix4.invert(a, new double[16]);
                flat.add(normInf(difference(f, x)) / normInf(x), 1e-14 * kappa, input);
            } catch (SingularMatrixException e) {
                refused++;
                smallestRefusedKappa = Math.min(smallestRefusedKappa, kappa);
                fail("rayo refused an invertible matrix with κ∞ = " + kappa + " <= 1e10: " + Arrays.toString(a)
                        + " (" + e + ")");
            }
        }
        reporter.publishEntry("inverse.skipped", skipped + " (κ∞ > 1e10 or singular for vecmath)");
        reporter.publishEntry("inverse.refusedByRayo", refused + " (smallest κ∞ " + smallestRefusedKappa + ")");
        reporter.publishEntry("inverse.largestComparedKappa", String.valueOf(largestKappa));
        reporter.publishEntry("inverse.worstErrorForKappaUpTo100", String.valueOf(worstWellConditioned));
        // The mix must exercise both of rayo's kernels, on most of the samples.
        assertTrue(affine.count > N / 3 && general.count > N / 5,
                () -> "only " + affine.count + " affine and " + general.count + " general matrices compared");
        assertTrue(general.count + affine.count == N && flat.count == N,
                () -> "only " + (general.count + affine.count) + " matrices compared");
        general.check(reporter);
        affine.check(reporter);
        flat.check(reporter);
    }

    /** {@code Matrix4d.transpose} against {@link Matrix4#transpose}: a permutation, so exact. */
    @Test
    @DisplayName("Matrix4d.transpose vs Matrix4.transpose: bit for bit")
    void transpose(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x747270);
        Worst worst = new Worst("Matrix4d.transpose (max |Δ|, must be 0)");
        for (int n = 0; n < N; n++) {
            double[] a = randomMatrix(rnd);
            double[] r = Matrix4.of(a).transpose().toArray();
            Matrix4d v = new Matrix4d(a);
            v.transpose();
            double[] vr = rowMajor(v);
            double err = 0;
            for (int i = 0; i < 16; i++) {
                err = Math.max(err, Math.abs(r[i] - vr[i]));
            }
            worst.add(err, 0, () -> "A = " + Arrays.toString(a));
        }
        worst.check(reporter);
    }

    /**
     * {@code Matrix4d.determinant} (expansion along the first row into 3×3 minors, each a sum
     * of six triple products) against {@link Matrix4#determinant} (Laplace expansion into 2×2
     * minors). The determinant may cancel to any size, so the error is measured against the
     * permanent {@code perm|A|}, the absolute sum of the 24 signed products of the expansion:
     * rayo's evaluation chains at most 10 roundings per product (γ(10)), vecmath's 11, so
     * {@code |Δdet| ≤ (γ(10) + γ(11))·perm|A| ≈ 2.3e-15·perm|A|}. (rayo: 2 roundings in each
     * 2×2 minor, twice, 1 for their product, 5 additions; vecmath: 2 in a triple product,
     * 5 additions, 1 product with the first-row entry, 3 additions.)
     */
    @Test
    @DisplayName("Matrix4d.determinant vs Matrix4.determinant: |Δdet| ≤ (γ(10)+γ(11))·perm|A|")
    void determinant(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x646574);
        double tol = gamma(10) + gamma(11);
        Worst worst = new Worst("Matrix4d.determinant (|Δdet| / perm|A|)");
        for (int n = 0; n < N; n++) {
            double[] a = rnd.nextInt(2) == 0 ? randomMatrix(rnd) : randomAffine(rnd);
            double r = Matrix4.of(a).determinant();
            double v = new Matrix4d(a).determinant();
            worst.add(relative(r, v, permanent(a)), tol, () -> "A = " + Arrays.toString(a));
        }
        worst.check(reporter);
    }

    /**
     * {@code Matrix4d.transform(Point3d)} against {@link Matrix4#transformPoint} on affine
     * matrices. vecmath's point transform is affine only: it ignores the bottom row and never
     * divides by w, whereas rayo divides by w for a projective matrix (see
     * {@link #transformPointProjective}); on affine matrices both compute {@code A·p + t}.
     * Each component is a sum of 4 terms (the last one {@code t_i}, added last, so the first
     * product goes through 4 roundings): {@code |Δ| ≤ 2γ(4)·(Σ_j|a_ij p_j| + |t_i|)}.
     */
    @Test
    @DisplayName("Matrix4d.transform(Point3d) vs Matrix4.transformPoint, affine: |Δ| ≤ 2γ(4)·(|A||p|+|t|)")
    void transformPointAffine(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x707431);
        double tol = 2 * gamma(4);
        Worst worst = new Worst("Matrix4d.transform(Point3d) (|Δ| / (|A||p|+|t|))");
        for (int n = 0; n < N; n++) {
            double[] a = rnd.nextInt(4) == 0 ? randomTrs(rnd) : randomAffine(rnd);
            double[] p = randomVector(rnd, 3);
            Vector3 r = Matrix4.of(a).transformPoint(new Vector3(p[0], p[1], p[2]));
            Point3d v = new Point3d(p[0], p[1], p[2]);
            new Matrix4d(a).transform(v);
            double[] rr = {r.x(), r.y(), r.z()};
            double[] vv = {v.x, v.y, v.z};
            double err = 0;
            for (int i = 0; i < 3; i++) {
                double scale = Math.abs(a[4 * i + 3]);
                for (int j = 0; j < 3; j++) {
                    scale += Math.abs(a[4 * i + j] * p[j]);
                }
                err = Math.max(err, relative(rr[i], vv[i], scale));
            }
            worst.add(err, tol, () -> "A = " + Arrays.toString(a) + ", p = " + Arrays.toString(p));
        }
        worst.check(reporter);
    }

    /**
     * {@link Matrix4#transformPoint} on general (projective) matrices against vecmath's full
     * homogeneous product {@code Matrix4d.transform(Vector4d(p, 1))} followed by the
     * division by w (vecmath's {@code transform(Point3d)} would not divide). With
     * {@code n_i = Σ_j m_ij p_j + m_i3} and {@code w = Σ_j m_3j p_j + m_33}, each computed to
     * {@code γ(4)} of its absolute sum {@code s_i}, {@code s_w}, and one rounding for the
     * division, each library's {@code r_i = n_i / w} is within
     * {@code (γ(4)·(s_i + |r_i|·s_w))/|w| + u·|r_i|} (first order), so
     * <pre>
     * |Δr_i| ≤ 2·(γ(4)·(s_i + |r_i|·s_w)/|w| + u·|r_i|)
     * </pre>
     * The factor {@code 1/|w|} is the genuine ill-conditioning of points near the plane w = 0.
     */
    @Test
    @DisplayName("Matrix4.transformPoint, projective, vs Matrix4d.transform(Vector4d) / w")
    void transformPointProjective(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x707432);
        Worst worst = new Worst("projective transformPoint (|Δr_i| / its first-order bound; tolerance 1)");
        for (int n = 0; n < N; n++) {
            double[] a = randomMatrix(rnd);
            double[] p = randomVector(rnd, 3);
            Vector3 r = Matrix4.of(a).transformPoint(new Vector3(p[0], p[1], p[2]));
            Vector4d h = new Vector4d(p[0], p[1], p[2], 1);
            new Matrix4d(a).transform(h);
            double[] rr = {r.x(), r.y(), r.z()};
            double[] vv = {h.x / h.w, h.y / h.w, h.z / h.w};
            double sw = Math.abs(a[15]);
            for (int j = 0; j < 3; j++) {
                sw += Math.abs(a[12 + j] * p[j]);
            }
            double ratio = 0;
            for (int i = 0; i < 3; i++) {
                double si = Math.abs(a[4 * i + 3]);
                for (int j = 0; j < 3; j++) {
                    si += Math.abs(a[4 * i + j] * p[j]);
                }
                double bound = 2 * (gamma(4) * (si + Math.abs(vv[i]) * sw) / Math.abs(h.w) + U * Math.abs(vv[i]));
                ratio = Math.max(ratio, relative(rr[i], vv[i], bound));
            }
            worst.add(ratio, 1, () -> "A = " + Arrays.toString(a) + ", p = " + Arrays.toString(p));
        }
        worst.check(reporter);
    }

    /**
     * {@code Matrix4d.transform(Vector3d)} against {@link Matrix4#transformDirection}: the
     * upper-left 3×3 block only, translation and bottom row ignored by both. Three terms per
     * component: {@code |Δ| ≤ 2γ(3)·Σ_j|a_ij d_j|}. General matrices, so a bottom row or
     * translation leaking into the result would show.
     */
    @Test
    @DisplayName("Matrix4d.transform(Vector3d) vs Matrix4.transformDirection: |Δ| ≤ 2γ(3)·|A||d|")
    void transformDirection(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x646972);
        double tol = 2 * gamma(3);
        Worst worst = new Worst("Matrix4d.transform(Vector3d) (|Δ| / |A||d|)");
        for (int n = 0; n < N; n++) {
            double[] a = randomMatrix(rnd);
            double[] d = randomVector(rnd, 3);
            Vector3 r = Matrix4.of(a).transformDirection(new Vector3(d[0], d[1], d[2]));
            Vector3d v = new Vector3d(d[0], d[1], d[2]);
            new Matrix4d(a).transform(v);
            double[] rr = {r.x(), r.y(), r.z()};
            double[] vv = {v.x, v.y, v.z};
            double err = 0;
            for (int i = 0; i < 3; i++) {
                double scale = 0;
                for (int j = 0; j < 3; j++) {
                    scale += Math.abs(a[4 * i + j] * d[j]);
                }
                err = Math.max(err, relative(rr[i], vv[i], scale));
            }
            worst.add(err, tol, () -> "A = " + Arrays.toString(a) + ", d = " + Arrays.toString(d));
        }
        worst.check(reporter);
    }

    /**
     * {@code Matrix4d.transform(Vector4d)} against {@link Matrix4#transform(Vector4)}: the full
     * homogeneous product, no division. Four terms per component:
     * {@code |Δ| ≤ 2γ(4)·Σ_j|m_ij v_j|}.
     */
    @Test
    @DisplayName("Matrix4d.transform(Vector4d) vs Matrix4.transform(Vector4): |Δ| ≤ 2γ(4)·|M||v|")
    void transformVector4(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x763478);
        double tol = 2 * gamma(4);
        Worst worst = new Worst("Matrix4d.transform(Vector4d) (|Δ| / |M||v|)");
        for (int n = 0; n < N; n++) {
            double[] a = randomMatrix(rnd);
            double[] h = randomVector(rnd, 4);
            Vector4 r = Matrix4.of(a).transform(new Vector4(h[0], h[1], h[2], h[3]));
            Vector4d v = new Vector4d(h[0], h[1], h[2], h[3]);
            new Matrix4d(a).transform(v);
            double[] rr = {r.x(), r.y(), r.z(), r.w()};
            double[] vv = {v.x, v.y, v.z, v.w};
            double err = 0;
            for (int i = 0; i < 4; i++) {
                double scale = 0;
                for (int j = 0; j < 4; j++) {
                    scale += Math.abs(a[4 * i + j] * h[j]);
                }
                err = Math.max(err, relative(rr[i], vv[i], scale));
            }
            worst.add(err, tol, () -> "M = " + Arrays.toString(a) + ", v = " + Arrays.toString(h));
        }
        worst.check(reporter);
    }

    // ---------------------------------------------------------------- Vector3d

    /** {@code Vector3d.dot} against {@link Vector3#dotProduct}: {@code |Δ| ≤ 2γ(3)·Σ|aᵢbᵢ|}. */
    @Test
    @DisplayName("Vector3d.dot vs Vector3.dotProduct: |Δ| ≤ 2γ(3)·Σ|aᵢbᵢ|")
    void dot(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x646f74);
        double tol = 2 * gamma(3);
        Worst worst = new Worst("Vector3d.dot (|Δ| / Σ|aᵢbᵢ|)");
        for (int n = 0; n < N; n++) {
            double[] a = randomVector(rnd, 3);
            double[] b = randomVector(rnd, 3);
            double r = new Vector3(a[0], a[1], a[2]).dotProduct(new Vector3(b[0], b[1], b[2]));
            double v = new Vector3d(a).dot(new Vector3d(b));
            double scale = Math.abs(a[0] * b[0]) + Math.abs(a[1] * b[1]) + Math.abs(a[2] * b[2]);
            worst.add(relative(r, v, scale), tol, () -> "a = " + Arrays.toString(a) + ", b = " + Arrays.toString(b));
        }
        worst.check(reporter);
    }

    /**
     * {@code Vector3d.cross} against {@link Vector3#crossProduct}. Each component is a 2×2
     * determinant {@code a_j b_k − a_k b_j}: {@code |Δ| ≤ 2γ(2)·(|a_j b_k| + |a_k b_j|)}. The
     * component-wise scale matters: the result may cancel (nearly parallel inputs).
     */
    @Test
    @DisplayName("Vector3d.cross vs Vector3.crossProduct: |Δ| ≤ 2γ(2)·(|a_j b_k|+|a_k b_j|)")
    void cross(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x63726f);
        double tol = 2 * gamma(2);
        Worst worst = new Worst("Vector3d.cross (|Δ| / (|a_j b_k|+|a_k b_j|))");
        for (int n = 0; n < N; n++) {
            double[] a = randomVector(rnd, 3);
            double[] b = randomVector(rnd, 3);
            if (rnd.nextInt(10) == 0) {
                // Nearly parallel: b = s·a + tiny, where the cross product cancels.
                double s = rnd.nextDouble(-2, 2);
                for (int i = 0; i < 3; i++) {
                    b[i] = s * a[i] + 1e-9 * rnd.nextDouble(-1, 1);
                }
            }
            Vector3 r = new Vector3(a[0], a[1], a[2]).crossProduct(new Vector3(b[0], b[1], b[2]));
            Vector3d v = new Vector3d();
            v.cross(new Vector3d(a), new Vector3d(b));
            double[] rr = {r.x(), r.y(), r.z()};
            double[] vv = {v.x, v.y, v.z};
            double err = 0;
            for (int i = 0; i < 3; i++) {
                int j = (i + 1) % 3;
                int k = (i + 2) % 3;
                err = Math.max(err, relative(rr[i], vv[i], Math.abs(a[j] * b[k]) + Math.abs(a[k] * b[j])));
            }
            worst.add(err, tol, () -> "a = " + Arrays.toString(a) + ", b = " + Arrays.toString(b));
        }
        worst.check(reporter);
    }

    /**
     * {@code Vector3d.normalize} against {@link Vector3#normalize}. Both compute
     * {@code v · (1/√(v·v))}: the squared length (positive terms) is exact to γ(3) relative, the
     * square root halves that and adds u, the reciprocal and the product add u each, so each
     * component is within {@code (0.5·γ(3) + 3u)·|v̂ᵢ|} per library and the two agree within
     * {@code 2·(0.5γ(3) + 3u) = 9u ≈ 1.0e-15} absolute (the result has unit length, so absolute
     * is relative). Scale-invariant, so magnitudes 10^k are mixed in.
     */
    @Test
    @DisplayName("Vector3d.normalize vs Vector3.normalize: |Δ| ≤ 2(0.5γ(3)+3u)")
    void normalize(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x6e6f72);
        double tol = 2 * (0.5 * gamma(3) + 3 * U);
        Worst worst = new Worst("Vector3d.normalize (max |Δ|, unit result)");
        for (int n = 0; n < N; n++) {
            double[] a = randomVector(rnd, 3);
            Vector3 r = new Vector3(a[0], a[1], a[2]).normalize();
            Vector3d v = new Vector3d(a);
            v.normalize();
            double err = Math.max(Math.abs(r.x() - v.x), Math.max(Math.abs(r.y() - v.y), Math.abs(r.z() - v.z)));
            worst.add(err, tol, () -> "v = " + Arrays.toString(a));
        }
        worst.check(reporter);
    }

    /**
     * {@code Vector3d.length} against {@link Vector3#magnitude}: {@code √(v·v)}, the square
     * root halving the γ(3) of the sum and adding u, so
     * {@code |Δ| ≤ 2·(0.5γ(3) + u)·|v| ≈ 5.6e-16·|v|}.
     */
    @Test
    @DisplayName("Vector3d.length vs Vector3.magnitude: |Δ| ≤ 2(0.5γ(3)+u)·|v|")
    void length(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x6c656e);
        double tol = 2 * (0.5 * gamma(3) + U);
        Worst worst = new Worst("Vector3d.length (|Δ| / |v|)");
        for (int n = 0; n < N; n++) {
            double[] a = randomVector(rnd, 3);
            double r = new Vector3(a[0], a[1], a[2]).magnitude();
            double v = new Vector3d(a).length();
            worst.add(relative(r, v, v), tol, () -> "v = " + Arrays.toString(a));
        }
        worst.check(reporter);
    }

    /**
     * {@link Vector3#magnitude} and {@link Vector3#normalize} at magnitudes where vecmath
     * itself fails ({@code v·v} overflows above about 1e154 and underflows below about 1e-154,
     * giving ∞, 0 or NaN), against vecmath on the unscaled vector. Scaling by {@code 2^k} is
     * exact, so vecmath's {@code 2^k·|v|} and {@code v̂} are the reference with their usual
     * error; rayo takes its rescaling path there, {@code a = v/s} with s the largest component,
     * which adds one rounding per component: each {@code aᵢ²} then carries 3 roundings and
     * their sum is exact to γ(5). rayo's {@code s·√(a·a)} is within {@code 0.5γ(5) + 2u} and
     * vecmath's {@code √(v·v)} within {@code 0.5γ(3) + u}, relative; rayo's normalised
     * components within {@code 0.5γ(5) + 4u} (the division, the square root, the reciprocal, the
     * product) and vecmath's within {@code 0.5γ(3) + 3u} (see {@link #normalize}), absolute.
     */
    @Test
    @DisplayName("Vector3 length/normalize at extreme magnitudes vs vecmath on the exactly rescaled input")
    void lengthAndNormalizeExtremeMagnitudes(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x657874);
        double tolLength = (0.5 * gamma(5) + 2 * U) + (0.5 * gamma(3) + U);
        double tolUnit = (0.5 * gamma(5) + 4 * U) + (0.5 * gamma(3) + 3 * U);
        Worst worstLength = new Worst("extreme Vector3.magnitude (|Δ| / |v|)");
        Worst worstUnit = new Worst("extreme Vector3.normalize (max |Δ|)");
        for (int n = 0; n < N; n++) {
            double[] a = new double[3];
            for (int i = 0; i < 3; i++) {
                // |aᵢ| ≥ 2⁻¹⁰, so 2^k·aᵢ stays normal (no subnormal rounding) for |k| ≤ 1000.
                a[i] = (rnd.nextBoolean() ? 1 : -1) * rnd.nextDouble(0x1p-10, 1);
            }
            int k = (rnd.nextBoolean() ? 1 : -1) * rnd.nextInt(520, 1001);
            double s = Math.scalb(1.0, k);
            Vector3 big = new Vector3(a[0] * s, a[1] * s, a[2] * s);
            double refLength = new Vector3d(a).length() * s;
            Vector3d refUnit = new Vector3d(a);
            refUnit.normalize();
            worstLength.add(relative(big.magnitude(), refLength, refLength), tolLength,
                    () -> "v = " + Arrays.toString(a) + "·2^" + k);
            Vector3 u = big.normalize();
            double err = Math.max(Math.abs(u.x() - refUnit.x),
                    Math.max(Math.abs(u.y() - refUnit.y), Math.abs(u.z() - refUnit.z)));
            worstUnit.add(err, tolUnit, () -> "v = " + Arrays.toString(a) + "·2^" + k);
        }
        worstLength.check(reporter);
        worstUnit.check(reporter);
    }

    // ---------------------------------------------------------------- Quat4d

    /**
     * {@code Quat4d.mul} against {@link Quaternion#multiply} (Hamilton product, same order
     * {@code this·q} in both). Each component is a signed sum of 4 products {@code a_p b_q}:
     * {@code |Δ| ≤ 2γ(4)·Σ|a_p b_q|}, component-wise. General (non-unit) quaternions with mixed
     * magnitudes: note that vecmath's {@code Quat4d(x, y, z, w)} constructor <em>normalises</em>
     * its arguments, so the test sets the fields directly.
     */
    @Test
    @DisplayName("Quat4d.mul vs Quaternion.multiply: |Δ| ≤ 2γ(4)·Σ|a_p b_q|")
    void quaternionMultiply(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x716d75);
        double tol = 2 * gamma(4);
        Worst worst = new Worst("Quat4d.mul (|Δ| / Σ|a_p b_q|)");
        for (int n = 0; n < N; n++) {
            double[] a = randomVector(rnd, 4); // (w, x, y, z)
            double[] b = randomVector(rnd, 4);
            Quaternion r = quaternion(a).multiply(quaternion(b));
            Quat4d v = quat4d(a);
            v.mul(quat4d(b));
            double[] scale = {
                Math.abs(a[0] * b[0]) + Math.abs(a[1] * b[1]) + Math.abs(a[2] * b[2]) + Math.abs(a[3] * b[3]),
                Math.abs(a[0] * b[1]) + Math.abs(a[1] * b[0]) + Math.abs(a[2] * b[3]) + Math.abs(a[3] * b[2]),
                Math.abs(a[0] * b[2]) + Math.abs(a[2] * b[0]) + Math.abs(a[1] * b[3]) + Math.abs(a[3] * b[1]),
                Math.abs(a[0] * b[3]) + Math.abs(a[3] * b[0]) + Math.abs(a[1] * b[2]) + Math.abs(a[2] * b[1]),
            };
            double err = Math.max(Math.max(relative(r.w(), v.w, scale[0]), relative(r.x(), v.x, scale[1])),
                    Math.max(relative(r.y(), v.y, scale[2]), relative(r.z(), v.z, scale[3])));
            worst.add(err, tol, () -> "a = " + Arrays.toString(a) + ", b = " + Arrays.toString(b) + " (w,x,y,z)");
        }
        worst.check(reporter);
    }

    /**
     * {@code Quat4d.inverse} against {@link Quaternion#inverse}: {@code q* / |q|²}. The squared
     * norm is exact to γ(4), the reciprocal and the product add u each, so each component is
     * within {@code (γ(4) + 2u)·|qᵢ|/|q|²} per library, relative to the component:
     * {@code |Δ| ≤ 2(γ(4) + 2u)·|qᵢ|/|q|²}. Non-unit quaternions with mixed magnitudes.
     */
    @Test
    @DisplayName("Quat4d.inverse vs Quaternion.inverse: |Δ| ≤ 2(γ(4)+2u)·|qᵢ|/|q|²")
    void quaternionInverse(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x71696e);
        double tol = 2 * (gamma(4) + 2 * U);
        Worst worst = new Worst("Quat4d.inverse (|Δ| / (|qᵢ|/|q|²))");
        for (int n = 0; n < N; n++) {
            double[] a = randomVector(rnd, 4);
            Quaternion r = quaternion(a).inverse();
            Quat4d v = quat4d(a);
            v.inverse();
            double n2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3];
            double err = Math.max(
                    Math.max(relative(r.w(), v.w, Math.abs(a[0]) / n2), relative(r.x(), v.x, Math.abs(a[1]) / n2)),
                    Math.max(relative(r.y(), v.y, Math.abs(a[2]) / n2), relative(r.z(), v.z, Math.abs(a[3]) / n2)));
            worst.add(err, tol, () -> "q = " + Arrays.toString(a) + " (w,x,y,z)");
        }
        worst.check(reporter);
    }

    /**
     * {@code Quat4d.set(AxisAngle4d)} against {@link Quaternion#fromAxisAngle}:
     * {@code (cos(θ/2), û·sin(θ/2))}. Both normalise the axis as {@code a·(1/|a|)}
     * ({@code 0.5γ(3) + 3u} per component, see {@link #normalize}), multiply by the sine (u), and
     * call the same {@code Math.sin}/{@code Math.cos} on the same, exactly halved, angle: its
     * error (up to an ulp) is identical in both and cancels. So the components, all at most 1,
     * agree within {@code 2·(0.5γ(3) + 4u) = 11u ≈ 1.2e-15} absolute. Axes are random unit vectors times 10^k (vecmath
     * returns the zero quaternion for an axis shorter than 1e-12; rayo normalises any non-zero
     * axis), angles uniform in [−2π, 2π].
     */
    @Test
    @DisplayName("Quat4d.set(AxisAngle4d) vs Quaternion.fromAxisAngle: |Δ| ≤ 2(0.5γ(3)+4u)")
    void axisAngleToQuaternion(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x617861);
        double tol = 2 * (0.5 * gamma(3) + 4 * U);
        Worst worst = new Worst("Quat4d.set(AxisAngle4d) (max |Δ|)");
        for (int n = 0; n < N; n++) {
            double[] axis = randomUnitVector(rnd, 3);
            double s = magnitudeScale(rnd);
            for (int i = 0; i < 3; i++) {
                axis[i] *= s;
            }
            double angle = rnd.nextDouble(-2 * Math.PI, 2 * Math.PI);
            Quaternion r = Quaternion.fromAxisAngle(new Vector3(axis[0], axis[1], axis[2]), angle);
            Quat4d v = new Quat4d();
            v.set(new AxisAngle4d(axis[0], axis[1], axis[2], angle));
            worst.add(maxAbsDiff(r, v), tol, () -> "axis = " + Arrays.toString(axis) + ", angle = " + angle);
        }
        worst.check(reporter);
    }

    /**
     * {@code Matrix4d.set(Quat4d)} against {@link Quaternion#toMatrix} on unit quaternions
     * (uniform on the 3-sphere, normalised in double: each stored component is within 5u of
     * the exact unit vector, so {@code |q|² = 1 + δ} with {@code |δ| ≤ 10u}). Both are compared
     * with the exact rotation of the stored q, entries at most 1 in magnitude, absolute errors:
     * <ul>
     * <li>vecmath evaluates {@code 1 − 2y² − 2z²}, {@code 2(xy − wz)}, ...: at most 4u of
     *     rounding, plus the error of its unit-norm assumption, {@code 2(y² + z²)·|δ| ≤ 20u} on
     *     the diagonal;
     * <li>rayo scales by {@code k = 2/|q|²}, which makes it exact for any norm: k carries
     *     {@code γ(4) + u}, each {@code y·y·k} two more roundings, their sum one, so the diagonal
     *     {@code 1 − (yy + zz)} is within {@code 2·γ(8) + u ≈ 17u}.
     * </ul>
     * Hence {@code |Δ| ≤ 24u + 17u = 41u ≈ 4.6e-15}. The translation column and the bottom row
     * must be exactly (0, 0, 0) and (0, 0, 0, 1).
     */
    @Test
    @DisplayName("Matrix4d.set(Quat4d) vs Quaternion.toMatrix: |Δ| ≤ 41u")
    void quaternionToMatrix(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x71746d);
        double tol = 41 * U;
        Worst worst = new Worst("Matrix4d.set(Quat4d) (max |Δ|)");
        for (int n = 0; n < N; n++) {
            double[] q = randomUnitVector(rnd, 4); // (w, x, y, z)
            double[] r = quaternion(q).toMatrix().toArray();
            Matrix4d v = new Matrix4d();
            v.set(quat4d(q));
            double[] vr = rowMajor(v);
            double err = 0;
            for (int i = 0; i < 16; i++) {
                boolean block = i < 12 && i % 4 != 3;
                err = Math.max(err, block ? Math.abs(r[i] - vr[i]) : r[i] == vr[i] ? 0 : Double.POSITIVE_INFINITY);
            }
            worst.add(err, tol, () -> "q = " + Arrays.toString(q) + " (w,x,y,z)");
        }
        worst.check(reporter);
    }

    /**
     * {@link Quaternion#toMatrix} of a non-unit {@code c·q} against vecmath's
     * {@code Matrix4d.set(Quat4d)} of the unit {@code q} (vecmath's own formula assumes unit
     * length, rayo documents that any non-zero multiple gives the same rotation), c = 10^k
     * with k uniform in [−3, 3]. The rounding of {@code c·qᵢ} (u per component) adds 2u to each
     * square and product and to the norm: rayo's diagonal is then within {@code 2·γ(12) + u ≈ 25u}
     * instead of 17u, so with vecmath's 24u (see {@link #quaternionToMatrix}),
     * {@code |Δ| ≤ 49u ≈ 5.4e-15}.
     */
    @Test
    @DisplayName("Quaternion.toMatrix of c·q vs Matrix4d.set(q): rayo is scale-invariant, |Δ| ≤ 49u")
    void scaledQuaternionToMatrix(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x73746d);
        double tol = 49 * U;
        Worst worst = new Worst("Quaternion.toMatrix(c·q) vs Matrix4d.set(q) (max |Δ|)");
        for (int n = 0; n < N; n++) {
            double[] q = randomUnitVector(rnd, 4);
            double c = Math.pow(10, rnd.nextDouble(-3, 3));
            double[] r = new Quaternion(c * q[0], c * q[1], c * q[2], c * q[3]).toMatrix().toArray();
            Matrix4d v = new Matrix4d();
            v.set(quat4d(q));
            double[] vr = rowMajor(v);
            double err = 0;
            for (int i = 0; i < 16; i++) {
                err = Math.max(err, Math.abs(r[i] - vr[i]));
            }
            worst.add(err, tol, () -> "q = " + Arrays.toString(q) + " (w,x,y,z), c = " + c);
        }
        worst.check(reporter);
    }

    /**
     * {@code Quat4d.interpolate(q1, t)} against {@link Quaternion#slerp}, compared as rotations
     * (up to the sign of the whole quaternion), on unit quaternions.
     *
     * <p>What vecmath 1.5.2 does, read from the byte code and checked here: it does
     * <em>not</em> normalise its inputs; it computes {@code d = this·q1} and, when
     * {@code d < 0}, negates {@code q1} <em>in place</em>, and d with it (the caller's object is
     * changed: the test hands it a copy, and asserts that the copy was negated); when
     * {@code 1 − d > 1e-12} (its constant {@code EPS} is 1.0E-12 in this jar, not 1e-6) it uses
     * {@code Ω = acos(d)} and the weights {@code sin((1−t)Ω)/sin Ω}, {@code sin(tΩ)/sin Ω};
     * otherwise, for {@code Ω ≲ 1.4e-6}, it lerps with weights {@code 1 − t} and {@code t}.
     *
     * <p>Error budget, acos branch. Each result is {@code k_a·a + k_b·b}. The weights carry about
     * 8u relative in either library (rayo: normalising the inputs, atan2, two sinc, a division;
     * vecmath: sin of Ω, two more sines, two divisions), the two-term sum γ(2), and
     * {@code |k_a| + |k_b| ≤ √2} for t in [0, 1], ≤ 2 for the extrapolated t used here: about 20u
     * per library, 40u (4.4e-15) for the difference. vecmath's acos is ill-conditioned as
     * d → 1 (the error of Ω is about u/Ω), but the interpolant's sensitivity to Ω with a and b
     * fixed is {@code t(1−t²)Ω²/3}, so that contributes only about u·Ω. The lerp branch is a
     * different function: {@code |(1−t)a + tb|² = 1 − 2t(1−t)(1 − d)}, so it leaves the unit
     * sphere by {@code t(1−t)·(1 − d)} (its direction error is O(Ω³), negligible), and there the
     * tolerance adds {@code |t(1−t)|·(1 − |d|)}: at most 2.5e-13 for t in [0, 1], 7.5e-13 at
     * t = −0.5 or 1.5.
     *
     * <p>Inputs: a uniform on the 3-sphere; b either uniform too (any angle, half of the pairs
     * with a·b < 0), or at the small angle φ = 10^−e from a on the 3-sphere (e uniform in
     * [0, 9], so both of vecmath's branches are exercised), possibly negated. t is uniform in [0, 1], with
     * the end points 0 and 1 and some extrapolation in [−0.5, 1.5]. Pairs with
     * {@code |a·b| < 1e-9} are skipped: there the shortest arc flips between two different
     * rotations, and a rounding difference in the sign of a·b is not an error.
     */
    @Test
    @DisplayName("Quat4d.interpolate vs Quaternion.slerp, as rotations: |Δ| ≤ 40u (+ vecmath's lerp error)")
    void slerp(TestReporter reporter) {
        SplittableRandom rnd = new SplittableRandom(0x736c72);
        Worst slerped = new Worst("Quat4d.interpolate, acos branch (max |Δ| up to sign, tolerance 40u)");
        Worst lerped = new Worst("Quat4d.interpolate, lerp branch (max |Δ| up to sign, tolerance 40u + |t(1−t)|(1−|a·b|))");
        int negated = 0;
        // Draw until N pairs have been compared (pairs with |a·b| < 1e-9 are skipped).
        for (int drawn = 0; slerped.count + lerped.count < N && drawn < 2 * N; drawn++) {
            double[] a = randomUnitVector(rnd, 4); // (w, x, y, z)
            double[] b;
            if (rnd.nextBoolean()) {
                b = randomUnitVector(rnd, 4);
            } else {
                // b at the angle φ = 10^−e from a on the 3-sphere: b = cos φ·a + sin φ·e, e ⊥ a, possibly negated.
                double phi = Math.pow(10, -rnd.nextDouble(0, 9));
                double[] e = randomUnitVector(rnd, 4);
                double ea = e[0] * a[0] + e[1] * a[1] + e[2] * a[2] + e[3] * a[3];
                double en = 0;
                for (int i = 0; i < 4; i++) {
                    e[i] -= ea * a[i];
                    en += e[i] * e[i];
                }
                double sign = rnd.nextBoolean() ? 1 : -1;
                double c = sign * Math.cos(phi);
                double sn = sign * Math.sin(phi) / Math.sqrt(en);
                b = new double[] {c * a[0] + sn * e[0], c * a[1] + sn * e[1], c * a[2] + sn * e[2], c * a[3] + sn * e[3]};
            }
            int tk = rnd.nextInt(20);
            double t = tk == 0 ? 0 : tk == 1 ? 1 : tk < 4 ? rnd.nextDouble(-0.5, 1.5) : rnd.nextDouble();
            Quat4d va = quat4d(a);
            Quat4d vb = quat4d(b);
            // vecmath's own dot, in its own order, to know which branch it takes.
            double d = va.x * vb.x + va.y * vb.y + va.z * vb.z + va.w * vb.w;
            if (Math.abs(d) < 1e-9) {
                continue;
            }
            va.interpolate(vb, t);
            if (d < 0) {
                negated++;
                // vecmath negates its argument in place when a·b < 0.
                assertTrue(vb.w == -b[0] && vb.x == -b[1] && vb.y == -b[2] && vb.z == -b[3],
                        "expected vecmath to negate its argument in place");
            }
            Quaternion r = quaternion(a).slerp(quaternion(b), t);
            double err = Math.min(maxAbsDiff(r, va), maxAbsDiff(r.negate(), va));
            double[] bb = b;
            Supplier<String> input = () -> "a = " + Arrays.toString(a) + ", b = " + Arrays.toString(bb)
                    + " (w,x,y,z), t = " + t;
            double ad = Math.abs(d);
            if (1.0 - ad > 1e-12) {
                slerped.add(err, 40 * U, input);
            } else {
                lerped.add(err, 40 * U + Math.abs(t * (1 - t)) * (1 - ad), input);
            }
        }
        int negatedCount = negated;
        reporter.publishEntry("slerp.vecmathNegatedArgument", String.valueOf(negatedCount));
        assertTrue(slerped.count + lerped.count == N, () -> "only " + (slerped.count + lerped.count) + " pairs compared");
        assertTrue(lerped.count > N / 50, () -> "vecmath's lerp branch was hit only " + lerped.count + " times");
        assertTrue(negatedCount > N / 5, () -> "a·b < 0 occurred only " + negatedCount + " times");
        slerped.check(reporter);
        lerped.check(reporter);
    }

    // ---------------------------------------------------------------- helpers

    /** Tracks the sample with the largest error/tolerance ratio, and the largest error. */
    private static final class Worst {
        final String what;
        int count;
        double maxError;
        double worstRatio = -1;
        double worstRatioError;
        double worstRatioTolerance;
        String worstInput = "none";

        Worst(String what) {
            this.what = what;
        }

        void add(double error, double tolerance, Supplier<String> input) {
            count++;
            if (Double.isNaN(worstRatio)) {
                return; // keep the first NaN: it is the failure to report
            }
            // error/tolerance, with 0/0 = 0 and x/0 = ∞ for x > 0 (a tolerance of 0 demands equality).
            double ratio = error == 0 ? 0 : error / tolerance;
            if (!(error <= maxError)) {
                maxError = error;
            }
            if (!(ratio <= worstRatio)) {
                worstRatio = ratio;
                worstRatioError = error;
                worstRatioTolerance = tolerance;
                worstInput = input.get();
            }
        }

        /** Publishes the worst case and fails, with the worst input, if it exceeds its tolerance. */
        void check(TestReporter reporter) {
            String summary = what + ": " + count + " samples, worst error " + maxError
                    + "; worst error/tolerance " + worstRatio + " (error " + worstRatioError + ", tolerance "
                    + worstRatioTolerance + ") at " + worstInput;
            reporter.publishEntry(what, summary);
            assertTrue(count > 0, what + ": no samples compared");
            assertTrue(worstRatio <= 1, () -> "tolerance exceeded: " + summary);
        }
    }

    /** {@code |r − v| / scale}, with {@code 0/0 = 0}: a zero scale means both must be exact. */
    static double relative(double r, double v, double scale) {
        double diff = Math.abs(r - v);
        if (diff == 0) {
            return 0;
        }
        return scale == 0 ? Double.POSITIVE_INFINITY : diff / scale;
    }

    /** 10^k with k uniform in −3..3 for 30% of the draws, else 1. */
    static double magnitudeScale(SplittableRandom rnd) {
        return rnd.nextInt(10) < 7 ? 1 : Math.pow(10, rnd.nextInt(-3, 4));
    }

    /** n components uniform in [−1, 1], the whole vector scaled by {@link #magnitudeScale}. */
    static double[] randomVector(SplittableRandom rnd, int n) {
        double s = magnitudeScale(rnd);
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = s * rnd.nextDouble(-1, 1);
        }
        return v;
    }

    /** Uniform on the unit sphere in R^n: a normalised standard Gaussian vector. */
    static double[] randomUnitVector(SplittableRandom rnd, int n) {
        while (true) {
            double[] v = new double[n];
            double n2 = 0;
            for (int i = 0; i < n; i++) {
                v[i] = gaussian(rnd);
                n2 += v[i] * v[i];
            }
            if (n2 > 1e-6) {
                double inv = 1 / Math.sqrt(n2);
                for (int i = 0; i < n; i++) {
                    v[i] *= inv;
                }
                return v;
            }
        }
    }

    static double gaussian(SplittableRandom rnd) {
        // Box–Muller; SplittableRandom has no nextGaussian on Java 17.
        return Math.sqrt(-2 * Math.log(1 - rnd.nextDouble())) * Math.cos(2 * Math.PI * rnd.nextDouble());
    }

    /** A general 4×4 matrix, row-major: entries in [−1, 1], scaled by {@link #magnitudeScale}. */
    static double[] randomMatrix(SplittableRandom rnd) {
        return randomVector(rnd, 16);
    }

    /**
     * {@code Q·diag(1, δ, δ, δ)·Qᵀ} with Q a random rotation of 4-space (from a random
     * orthonormal basis) and δ = 10^-k, k uniform in [1, 5]: three equal small singular
     * values, the case that separates an ε·κ inverse from an ε·κ² one.
     */
    static double[] clusteredSingularValues(SplittableRandom rnd) {
        double[][] q = new double[4][];
        for (int i = 0; i < 4; i++) {
            double[] v = randomVector(rnd, 4);
            for (int j = 0; j < i; j++) {
                double d = 0;
                for (int k = 0; k < 4; k++) {
                    d += v[k] * q[j][k];
                }
                for (int k = 0; k < 4; k++) {
                    v[k] -= d * q[j][k];
                }
            }
            double n = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
            for (int k = 0; k < 4; k++) {
                v[k] /= n;
            }
            q[i] = v;
        }
        double delta = Math.pow(10, -rnd.nextDouble(1, 5));
        double[] m = new double[16];
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                double sum = 0;
                for (int k = 0; k < 4; k++) {
                    sum += q[k][r] * (k == 0 ? 1 : delta) * q[k][c];
                }
                m[4 * r + c] = sum;
            }
        }
        return m;
    }

    /** An affine matrix: random 3×3 block and translation, independently scaled; bottom row 0 0 0 1. */
    static double[] randomAffine(SplittableRandom rnd) {
        double s = magnitudeScale(rnd);
        double st = magnitudeScale(rnd);
        double[] m = new double[16];
        for (int i = 0; i < 12; i++) {
            m[i] = (i % 4 == 3 ? st : s) * rnd.nextDouble(-1, 1);
        }
        m[15] = 1;
        return m;
    }

    /**
     * A graphics transform T·R·S: a rotation (built by vecmath from a random unit quaternion),
     * scales in [0.1, 10] per axis and a translation up to 10^3.
     */
    static double[] randomTrs(SplittableRandom rnd) {
        Matrix4d rot = new Matrix4d();
        rot.set(quat4d(randomUnitVector(rnd, 4)));
        double[] m = rowMajor(rot);
        for (int c = 0; c < 3; c++) {
            double s = Math.pow(10, rnd.nextDouble(-1, 1));
            for (int r = 0; r < 3; r++) {
                m[4 * r + c] *= s;
            }
        }
        double t = Math.pow(10, rnd.nextDouble(-3, 3));
        for (int r = 0; r < 3; r++) {
            m[4 * r + 3] = t * rnd.nextDouble(-1, 1);
        }
        return m;
    }

    /** The 24-term permanent of |A|: the absolute sum of the signed products of det A. */
    static double permanent(double[] a) {
        double sum = 0;
        for (int i0 = 0; i0 < 4; i0++) {
            for (int i1 = 0; i1 < 4; i1++) {
                for (int i2 = 0; i2 < 4; i2++) {
                    if (i0 == i1 || i0 == i2 || i1 == i2) {
                        continue;
                    }
                    int i3 = 6 - i0 - i1 - i2; // the remaining column
                    sum += Math.abs(a[i0] * a[4 + i1] * a[8 + i2] * a[12 + i3]);
                }
            }
        }
        return sum;
    }

    /** {@code a − b}, entry by entry. */
    static double[] difference(double[] a, double[] b) {
        double[] d = new double[a.length];
        for (int i = 0; i < a.length; i++) {
            d[i] = a[i] - b[i];
        }
        return d;
    }

    /** The ∞-norm (largest row sum of absolute values) of a row-major 4×4 matrix. */
    static double normInf(double[] m) {
        double norm = 0;
        for (int r = 0; r < 4; r++) {
            norm = Math.max(norm, Math.abs(m[4 * r]) + Math.abs(m[4 * r + 1]) + Math.abs(m[4 * r + 2])
                    + Math.abs(m[4 * r + 3]));
        }
        return norm;
    }

    /** The entries of a vecmath matrix, row-major (the layout of {@code new Matrix4d(double[])}). */
    static double[] rowMajor(Matrix4d m) {
        return new double[] {
            m.m00, m.m01, m.m02, m.m03,
            m.m10, m.m11, m.m12, m.m13,
            m.m20, m.m21, m.m22, m.m23,
            m.m30, m.m31, m.m32, m.m33,
        };
    }

    /** rayo's quaternion from (w, x, y, z). */
    static Quaternion quaternion(double[] q) {
        return new Quaternion(q[0], q[1], q[2], q[3]);
    }

    /**
     * vecmath's quaternion from (w, x, y, z), fields set directly: the constructor
     * {@code Quat4d(x, y, z, w)} would normalise.
     */
    static Quat4d quat4d(double[] q) {
        Quat4d v = new Quat4d();
        v.w = q[0];
        v.x = q[1];
        v.y = q[2];
        v.z = q[3];
        return v;
    }

    static double maxAbsDiff(Quaternion r, Quat4d v) {
        return Math.max(Math.max(Math.abs(r.w() - v.w), Math.abs(r.x() - v.x)),
                Math.max(Math.abs(r.y() - v.y), Math.abs(r.z() - v.z)));
    }
}
