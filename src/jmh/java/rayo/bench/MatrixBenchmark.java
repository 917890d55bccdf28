package rayo.bench;

import static rayo.bench.BenchData.MASK;
import static rayo.bench.BenchData.N;
import static rayo.bench.BenchData.sum;

import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import rayo.math.FlatMatrix4;
import rayo.math.Matrix4;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * 4×4 matrix operations: rayo (immutable {@link Matrix4} and the allocation-free
 * {@link FlatMatrix4} kernels) against javax.vecmath 1.5.2 and JOML 1.10.8.
 *
 * <p>Names are {@code operation_library[Variant]}:
 * <ul>
 *   <li>{@code _rayo}: the immutable API at a real call site, result consumed (not escaping).
 *   <li>{@code _rayoEscape}: the immutable result returned, so it escapes into JMH's blackhole.
 *   <li>{@code _rayoFlat}: {@code FlatMatrix4} on caller-owned {@code double[16]}s, reused {@code dest}.
 *   <li>{@code _joml}: JOML with a reused {@code dest}.
 *   <li>{@code _vecmath}: vecmath's in-place API on a reused scratch object
 *       ({@code scratch.invert(a)}, {@code scratch.mul(a, b)}, {@code m.transform(p, out)}).
 * </ul>
 * Every matrix result is consumed the same way for every library: the sum of its 16 entries
 * ({@link BenchData#sum}). All 16 are needed: consuming only a few would let the JIT drop the
 * unused entries of a scalar-replaced immutable result but not of a library's heap {@code dest}.
 * Each invocation takes the next of N = 1024 pre-generated inputs (fixed seed, the same values
 * for every library), so nothing constant-folds.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Fork(1)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
public class MatrixBenchmark {

    // General (non-affine, random bottom row) matrices: inverse and multiply.
    double[][] genFlatA;
    double[][] genFlatB;
    Matrix4[] genRayoA;
    Matrix4[] genRayoB;
    org.joml.Matrix4d[] genJomlA;
    org.joml.Matrix4d[] genJomlB;
    javax.vecmath.Matrix4d[] genVmA;
    javax.vecmath.Matrix4d[] genVmB;

    // TRS (affine) matrices: affine inverse, affine multiply, point transform.
    double[][] trsFlatA;
    double[][] trsFlatB;
    Matrix4[] trsRayoA;
    Matrix4[] trsRayoB;
    org.joml.Matrix4d[] trsJomlA;
    org.joml.Matrix4d[] trsJomlB;
    javax.vecmath.Matrix4d[] trsVmA;
    javax.vecmath.Matrix4d[] trsVmB;

    // Points.
    Vector3[] pRayo;
    org.joml.Vector3d[] pJoml;
    javax.vecmath.Point3d[] pVm;

    // TRS components.
    Vector3[] tRayo;
    Quaternion[] qRayo;
    Vector3[] sRayo;
    org.joml.Vector3d[] tJoml;
    org.joml.Quaterniond[] qJoml;
    org.joml.Vector3d[] sJoml;

    // Reused destinations.
    final double[] flatDest = new double[16];
    final org.joml.Matrix4d jomlDest = new org.joml.Matrix4d();
    final org.joml.Matrix4d jomlDest2 = new org.joml.Matrix4d();
    final org.joml.Matrix4d jomlDest3 = new org.joml.Matrix4d();
    final javax.vecmath.Matrix4d vmDest = new javax.vecmath.Matrix4d();
    final org.joml.Vector3d jomlVec = new org.joml.Vector3d();
    final javax.vecmath.Point3d vmPoint = new javax.vecmath.Point3d();

    int i;

    @Setup
    public void setup() {
        double[][] genA = BenchData.generalMatrices(0x5EED_0001L);
        double[][] genB = BenchData.generalMatrices(0x5EED_0002L);
        double[][] trsA = BenchData.trsMatrices(0x5EED_0003L);
        double[][] trsB = BenchData.trsMatrices(0x5EED_0004L);
        genFlatA = BenchData.copy(genA);
        genFlatB = BenchData.copy(genB);
        genRayoA = BenchData.rayo(genA);
        genRayoB = BenchData.rayo(genB);
        genJomlA = BenchData.joml(genA);
        genJomlB = BenchData.joml(genB);
        genVmA = BenchData.vecmath(genA);
        genVmB = BenchData.vecmath(genB);
        trsFlatA = BenchData.copy(trsA);
        trsFlatB = BenchData.copy(trsB);
        trsRayoA = BenchData.rayo(trsA);
        trsRayoB = BenchData.rayo(trsB);
        trsJomlA = BenchData.joml(trsA);
        trsJomlB = BenchData.joml(trsB);
        trsVmA = BenchData.vecmath(trsA);
        trsVmB = BenchData.vecmath(trsB);

        pRayo = BenchData.vectors(0x5EED_0005L, 10);
        pJoml = BenchData.joml(pRayo);
        pVm = BenchData.vecmathPoints(pRayo);

        Object[] c = BenchData.trsComponents(0x5EED_0006L);
        tRayo = (Vector3[]) c[0];
        qRayo = (Quaternion[]) c[1];
        sRayo = (Vector3[]) c[2];
        tJoml = BenchData.joml(tRayo);
        qJoml = BenchData.joml(qRayo);
        sJoml = BenchData.joml(sRayo);

        verify();
        i = 0;
    }

    /**
     * Checks, before timing, that JOML takes the paths this benchmark claims (properties 0 →
     * invertGeneric / mul0 for the general matrices; PROPERTY_AFFINE for TRS) and that all
     * libraries agree on every input.
     */
    private void verify() {
        for (int k = 0; k < N; k++) {
            if (genJomlA[k].properties() != 0 || genJomlB[k].properties() != 0) {
                throw new IllegalStateException("JOML general matrix " + k + " has properties "
                        + genJomlA[k].properties() + "; invert() would not run invertGeneric");
            }
            if ((trsJomlA[k].properties() & org.joml.Matrix4dc.PROPERTY_AFFINE) == 0
                    || (trsJomlB[k].properties() & org.joml.Matrix4dc.PROPERTY_AFFINE) == 0) {
                throw new IllegalStateException("JOML TRS matrix " + k + " is not flagged affine");
            }
            if (genRayoA[k].isAffine() || !trsRayoA[k].isAffine()) {
                throw new IllegalStateException("rayo affine flags wrong at " + k);
            }
            double[] expected = genRayoA[k].inverse().toArray();
            BenchData.check("flat invert", expected, FlatMatrix4.invert(genFlatA[k], new double[16]));
            BenchData.check("joml invert", expected, BenchData.rowMajor(genJomlA[k].invert(new org.joml.Matrix4d())));
            javax.vecmath.Matrix4d vi = new javax.vecmath.Matrix4d();
            vi.invert(genVmA[k]);
            BenchData.check("vecmath invert", expected, BenchData.rowMajor(vi));

            expected = trsRayoA[k].inverse().toArray();
            BenchData.check("flat invertAffine", expected, FlatMatrix4.invertAffine(trsFlatA[k], new double[16]));
            BenchData.check("joml invertAffine", expected,
                    BenchData.rowMajor(trsJomlA[k].invertAffine(new org.joml.Matrix4d())));
            vi.invert(trsVmA[k]);
            BenchData.check("vecmath invert (TRS)", expected, BenchData.rowMajor(vi));

            expected = genRayoA[k].multiply(genRayoB[k]).toArray();
            BenchData.check("flat multiply", expected, FlatMatrix4.multiply(genFlatA[k], genFlatB[k], new double[16]));
            BenchData.check("joml mul", expected, BenchData.rowMajor(genJomlA[k].mul(genJomlB[k], new org.joml.Matrix4d())));
            vi.mul(genVmA[k], genVmB[k]);
            BenchData.check("vecmath mul", expected, BenchData.rowMajor(vi));

            expected = trsRayoA[k].multiply(trsRayoB[k]).toArray();
            BenchData.check("flat multiplyAffine", expected,
                    FlatMatrix4.multiplyAffine(trsFlatA[k], trsFlatB[k], new double[16]));
            BenchData.check("joml mulAffine", expected,
                    BenchData.rowMajor(trsJomlA[k].mul(trsJomlB[k], new org.joml.Matrix4d())));

            Vector3 p = trsRayoA[k].transformPoint(pRayo[k]);
            org.joml.Vector3d pj = trsJomlA[k].transformPosition(pJoml[k], new org.joml.Vector3d());
            javax.vecmath.Point3d pv = new javax.vecmath.Point3d();
            trsVmA[k].transform(pVm[k], pv);
            BenchData.check("joml transformPosition", new double[] {p.x(), p.y(), p.z()}, new double[] {pj.x, pj.y, pj.z});
            BenchData.check("vecmath transform", new double[] {p.x(), p.y(), p.z()}, new double[] {pv.x, pv.y, pv.z});
            double[] pf = FlatMatrix4.transformPoint(trsFlatA[k], pRayo[k].x(), pRayo[k].y(), pRayo[k].z(), new double[3], 0);
            BenchData.check("flat transformPoint", new double[] {p.x(), p.y(), p.z()}, pf);

            expected = Transform.trs(tRayo[k], qRayo[k], sRayo[k]).inverse().toArray();
            BenchData.check("flat translationRotationScaleInverse", expected,
                    FlatMatrix4.translationRotationScaleInverse(tRayo[k].x(), tRayo[k].y(), tRayo[k].z(),
                            qRayo[k].w(), qRayo[k].x(), qRayo[k].y(), qRayo[k].z(),
                            sRayo[k].x(), sRayo[k].y(), sRayo[k].z(), new double[16]));
            BenchData.check("joml translationRotateScaleInvert", expected, BenchData.rowMajor(
                    new org.joml.Matrix4d().translationRotateScaleInvert(tJoml[k], qJoml[k], sJoml[k])));
        }
    }

    private int next() {
        int k = i;
        i = (k + 1) & MASK;
        return k;
    }

    // ------------------------------------------------------------ general 4×4 inverse (non-affine)

    @Benchmark
    public double invertGeneral_rayo() {
        Matrix4 r = genRayoA[next()].inverse();
        return sum(r);
    }

    /** The immutable result escapes: the honest cost of allocating it. */
    @Benchmark
    public Matrix4 invertGeneral_rayoEscape() {
        return genRayoA[next()].inverse();
    }

    @Benchmark
    public double invertGeneral_rayoFlat() {
        return sum(FlatMatrix4.invert(genFlatA[next()], flatDest));
    }

    /** properties() == 0 (checked in setup), so JOML runs invertGeneric. */
    @Benchmark
    public double invertGeneral_joml() {
        return sum(genJomlA[next()].invert(jomlDest));
    }

    /** {@code scratch.invert(a)}: vecmath copies a into its own temporaries and runs LU. */
    @Benchmark
    public double invertGeneral_vecmath() {
        vmDest.invert(genVmA[next()]);
        return sum(vmDest);
    }

    // ------------------------------------------------------------ TRS / affine inverse

    /** Matrix4.inverse() dispatches to the affine inverse (bottom row 0 0 0 1). */
    @Benchmark
    public double invertAffine_rayo() {
        Matrix4 r = trsRayoA[next()].inverse();
        return sum(r);
    }

    @Benchmark
    public double invertAffine_rayoFlat() {
        return sum(FlatMatrix4.invertAffine(trsFlatA[next()], flatDest));
    }

    @Benchmark
    public double invertAffine_joml() {
        return sum(trsJomlA[next()].invertAffine(jomlDest));
    }

    /** vecmath has no affine path: this is its general LU inverse on a TRS matrix. */
    @Benchmark
    public double invertAffine_vecmath() {
        vmDest.invert(trsVmA[next()]);
        return sum(vmDest);
    }

    // ------------------------------------------------------------ TRS inverse from components

    /**
     * Transform.trs builds the matrix, its analytic inverse and the inverse transpose (three
     * Matrix4s and a Transform): more work than JOML's translationRotateScaleInvert, which
     * builds only the inverse. The inverse is consumed.
     */
    @Benchmark
    public double trsInverse_rayoTransform() {
        int k = next();
        return sum(Transform.trs(tRayo[k], qRayo[k], sRayo[k]).inverse());
    }

    /** rayo's analytic kernel S⁻¹·Rᵀ·T⁻¹ into a reused array: the same work as JOML's translationRotateScaleInvert. */
    @Benchmark
    public double trsInverse_rayoFlat() {
        int k = next();
        Vector3 t = tRayo[k];
        Quaternion q = qRayo[k];
        Vector3 s = sRayo[k];
        return sum(FlatMatrix4.translationRotationScaleInverse(t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z(),
                s.x(), s.y(), s.z(), flatDest));
    }

    /** JOML builds only the inverse of T·R·S. */
    @Benchmark
    public double trsInverse_jomlInverseOnly() {
        int k = next();
        return sum(jomlDest.translationRotateScaleInvert(tJoml[k], qJoml[k], sJoml[k]));
    }

    /** JOML doing what Transform.trs does: matrix, inverse, and inverse transpose. */
    @Benchmark
    public double trsInverse_jomlAllThree() {
        int k = next();
        jomlDest.translationRotateScale(tJoml[k], qJoml[k], sJoml[k]);
        jomlDest2.translationRotateScaleInvert(tJoml[k], qJoml[k], sJoml[k]);
        jomlDest2.transpose(jomlDest3);
        return sum(jomlDest2);
    }

    // ------------------------------------------------------------ multiply (general 4×4)

    @Benchmark
    public double multiply_rayo() {
        int k = next();
        Matrix4 r = genRayoA[k].multiply(genRayoB[k]);
        return sum(r);
    }

    @Benchmark
    public double multiply_rayoFlat() {
        int k = next();
        return sum(FlatMatrix4.multiply(genFlatA[k], genFlatB[k], flatDest));
    }

    /** properties() == 0 on both, so JOML runs mul0 (the full 64-product multiply). */
    @Benchmark
    public double multiply_joml() {
        int k = next();
        return sum(genJomlA[k].mul(genJomlB[k], jomlDest));
    }

    @Benchmark
    public double multiply_vecmath() {
        int k = next();
        vmDest.mul(genVmA[k], genVmB[k]);
        return sum(vmDest);
    }

    // ------------------------------------------------------------ multiply (TRS × TRS)

    /** rayo has no affine multiply: the full 4×4 product. */
    @Benchmark
    public double multiplyAffine_rayo() {
        int k = next();
        Matrix4 r = trsRayoA[k].multiply(trsRayoB[k]);
        return sum(r);
    }

    @Benchmark
    public double multiplyAffine_rayoFlat() {
        int k = next();
        return sum(FlatMatrix4.multiplyAffine(trsFlatA[k], trsFlatB[k], flatDest));
    }

    /** Both flagged PROPERTY_AFFINE, so JOML's mul dispatches to mulAffine (36 products). */
    @Benchmark
    public double multiplyAffine_joml() {
        int k = next();
        return sum(trsJomlA[k].mul(trsJomlB[k], jomlDest));
    }

    @Benchmark
    public double multiplyAffine_vecmath() {
        int k = next();
        vmDest.mul(trsVmA[k], trsVmB[k]);
        return sum(vmDest);
    }

    // ------------------------------------------------------------ transform a point (TRS matrix)

    @Benchmark
    public double transformPoint_rayo() {
        int k = next();
        Vector3 r = trsRayoA[k].transformPoint(pRayo[k]);
        return r.x() + r.y() + r.z();
    }

    /** The flat kernel: the matrix read straight from its array, the point from a Vector3. */
    @Benchmark
    public double transformPoint_rayoFlat() {
        int k = next();
        Vector3 p = pRayo[k];
        double[] r = FlatMatrix4.transformPoint(trsFlatA[k], p.x(), p.y(), p.z(), flatDest, 0);
        return r[0] + r[1] + r[2];
    }

    /** transformPosition: affine, w = 1, no division (the matrices are TRS). */
    @Benchmark
    public double transformPoint_joml() {
        int k = next();
        org.joml.Vector3d r = trsJomlA[k].transformPosition(pJoml[k], jomlVec);
        return r.x + r.y + r.z;
    }

    /** Matrix4d.transform(Point3d, Point3d): affine, no division. */
    @Benchmark
    public double transformPoint_vecmath() {
        int k = next();
        trsVmA[k].transform(pVm[k], vmPoint);
        return vmPoint.x + vmPoint.y + vmPoint.z;
    }
}
