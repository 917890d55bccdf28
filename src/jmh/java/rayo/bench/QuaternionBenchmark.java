package rayo.bench;

import static rayo.bench.BenchData.MASK;
import static rayo.bench.BenchData.N;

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

import rayo.math.Quaternion;
import rayo.math.Vector3;

/**
 * Quaternion product and rotation of a vector: rayo's immutable record against
 * javax.vecmath 1.5.2 ({@code Quat4d}) and JOML 1.10.8 ({@code Quaterniond}), with reused
 * destinations for the latter two. Inputs are random unit quaternions and vectors in
 * [-1, 1]³; results are consumed as the sum of their components for every library.
 *
 * <p>vecmath has no quaternion-rotates-vector method; both of its usual forms are measured:
 * the sandwich {@code q·(v, 0)·q⁻¹} with {@code mul} and {@code mulInverse}, and
 * {@code Matrix3d.set(q)} followed by {@code Matrix3d.transform}. The faster is the fair
 * vecmath figure. JOML's {@code transform} (not {@code transformUnit}) is used because
 * rayo's {@code rotate} also accepts non-unit quaternions.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Fork(1)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
public class QuaternionBenchmark {

    Quaternion[] aRayo;
    Quaternion[] bRayo;
    Vector3[] vRayo;
    org.joml.Quaterniond[] aJoml;
    org.joml.Quaterniond[] bJoml;
    org.joml.Vector3d[] vJoml;
    javax.vecmath.Quat4d[] aVm;
    javax.vecmath.Quat4d[] bVm;
    javax.vecmath.Vector3d[] vVm;

    final org.joml.Quaterniond jomlQuat = new org.joml.Quaterniond();
    final org.joml.Vector3d jomlVec = new org.joml.Vector3d();
    final javax.vecmath.Quat4d vmQuat = new javax.vecmath.Quat4d();
    final javax.vecmath.Matrix3d vmRot = new javax.vecmath.Matrix3d();
    final javax.vecmath.Vector3d vmVec = new javax.vecmath.Vector3d();

    int i;

    @Setup
    public void setup() {
        aRayo = BenchData.unitQuaternions(0x5EED_0201L);
        bRayo = BenchData.unitQuaternions(0x5EED_0202L);
        vRayo = BenchData.vectors(0x5EED_0203L, 1);
        aJoml = BenchData.joml(aRayo);
        bJoml = BenchData.joml(bRayo);
        vJoml = BenchData.joml(vRayo);
        aVm = BenchData.vecmath(aRayo);
        bVm = BenchData.vecmath(bRayo);
        vVm = BenchData.vecmathVectors(vRayo);
        for (int k = 0; k < N; k++) {
            Quaternion p = aRayo[k].multiply(bRayo[k]);
            double[] pe = {p.w(), p.x(), p.y(), p.z()};
            org.joml.Quaterniond pj = aJoml[k].mul(bJoml[k], new org.joml.Quaterniond());
            BenchData.check("joml mul", pe, new double[] {pj.w, pj.x, pj.y, pj.z});
            javax.vecmath.Quat4d pv = new javax.vecmath.Quat4d();
            pv.mul(aVm[k], bVm[k]);
            BenchData.check("vecmath mul", pe, new double[] {pv.w, pv.x, pv.y, pv.z});

            Vector3 r = aRayo[k].rotate(vRayo[k]);
            double[] re = {r.x(), r.y(), r.z()};
            org.joml.Vector3d rj = aJoml[k].transform(vJoml[k], new org.joml.Vector3d());
            BenchData.check("joml transform", re, new double[] {rj.x, rj.y, rj.z});
            rotateSandwich(aVm[k], vVm[k]);
            BenchData.check("vecmath sandwich", re, new double[] {vmVec.x, vmVec.y, vmVec.z});
            rotateMatrix(aVm[k], vVm[k]);
            BenchData.check("vecmath Matrix3d", re, new double[] {vmVec.x, vmVec.y, vmVec.z});
        }
        i = 0;
    }

    private int next() {
        int k = i;
        i = (k + 1) & MASK;
        return k;
    }

    /** v' = q·(v, 0)·q⁻¹ with vecmath's in-place products; result in vmVec. */
    private void rotateSandwich(javax.vecmath.Quat4d q, javax.vecmath.Vector3d v) {
        javax.vecmath.Quat4d t = vmQuat;
        t.x = v.x;
        t.y = v.y;
        t.z = v.z;
        t.w = 0;
        t.mul(q, t);
        t.mulInverse(q);
        vmVec.x = t.x;
        vmVec.y = t.y;
        vmVec.z = t.z;
    }

    /** v' = R(q)·v with vecmath's Matrix3d; result in vmVec. */
    private void rotateMatrix(javax.vecmath.Quat4d q, javax.vecmath.Vector3d v) {
        vmRot.set(q);
        vmRot.transform(v, vmVec);
    }

    // ------------------------------------------------------------ Hamilton product

    @Benchmark
    public double multiply_rayo() {
        int k = next();
        Quaternion r = aRayo[k].multiply(bRayo[k]);
        return (r.w() + r.x()) + (r.y() + r.z());
    }

    @Benchmark
    public double multiply_joml() {
        int k = next();
        org.joml.Quaterniond r = aJoml[k].mul(bJoml[k], jomlQuat);
        return (r.w + r.x) + (r.y + r.z);
    }

    @Benchmark
    public double multiply_vecmath() {
        int k = next();
        vmQuat.mul(aVm[k], bVm[k]);
        return (vmQuat.w + vmQuat.x) + (vmQuat.y + vmQuat.z);
    }

    // ------------------------------------------------------------ rotate a vector

    @Benchmark
    public double rotate_rayo() {
        int k = next();
        Vector3 r = aRayo[k].rotate(vRayo[k]);
        return r.x() + r.y() + r.z();
    }

    @Benchmark
    public double rotate_joml() {
        int k = next();
        org.joml.Vector3d r = aJoml[k].transform(vJoml[k], jomlVec);
        return r.x + r.y + r.z;
    }

    @Benchmark
    public double rotate_vecmathSandwich() {
        int k = next();
        rotateSandwich(aVm[k], vVm[k]);
        return vmVec.x + vmVec.y + vmVec.z;
    }

    @Benchmark
    public double rotate_vecmathMatrix3d() {
        int k = next();
        rotateMatrix(aVm[k], vVm[k]);
        return vmVec.x + vmVec.y + vmVec.z;
    }
}
