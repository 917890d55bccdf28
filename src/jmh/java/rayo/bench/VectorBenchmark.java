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

import rayo.math.Vector3;

/**
 * Vector3 operations: rayo's immutable record against javax.vecmath 1.5.2
 * ({@code scratch.cross(a, b)}, {@code scratch.normalize(a)}) and JOML 1.10.8
 * ({@code a.cross(b, dest)}, {@code a.normalize(dest)}) with reused destinations.
 *
 * <p>Vector results are consumed as {@code x + y + z} for every library, which lets escape
 * analysis scalar-replace rayo's result as it would at a real call site. These operations
 * take one to a few nanoseconds, the same order as JMH's per-invocation overhead, so the
 * ratios here are compressed towards 1.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Fork(1)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
public class VectorBenchmark {

    Vector3[] aRayo;
    Vector3[] bRayo;
    org.joml.Vector3d[] aJoml;
    org.joml.Vector3d[] bJoml;
    javax.vecmath.Vector3d[] aVm;
    javax.vecmath.Vector3d[] bVm;

    final org.joml.Vector3d jomlDest = new org.joml.Vector3d();
    final javax.vecmath.Vector3d vmDest = new javax.vecmath.Vector3d();

    int i;

    @Setup
    public void setup() {
        aRayo = BenchData.vectors(0x5EED_0101L, 1);
        bRayo = BenchData.vectors(0x5EED_0102L, 1);
        aJoml = BenchData.joml(aRayo);
        bJoml = BenchData.joml(bRayo);
        aVm = BenchData.vecmathVectors(aRayo);
        bVm = BenchData.vecmathVectors(bRayo);
        for (int k = 0; k < N; k++) {
            double d = aRayo[k].dotProduct(bRayo[k]);
            BenchData.check("joml dot", d, aJoml[k].dot(bJoml[k]));
            BenchData.check("vecmath dot", d, aVm[k].dot(bVm[k]));
            Vector3 c = aRayo[k].crossProduct(bRayo[k]);
            org.joml.Vector3d cj = aJoml[k].cross(bJoml[k], new org.joml.Vector3d());
            javax.vecmath.Vector3d cv = new javax.vecmath.Vector3d();
            cv.cross(aVm[k], bVm[k]);
            BenchData.check("joml cross", new double[] {c.x(), c.y(), c.z()}, new double[] {cj.x, cj.y, cj.z});
            BenchData.check("vecmath cross", new double[] {c.x(), c.y(), c.z()}, new double[] {cv.x, cv.y, cv.z});
            Vector3 n = aRayo[k].normalize();
            org.joml.Vector3d nj = aJoml[k].normalize(new org.joml.Vector3d());
            cv.normalize(aVm[k]);
            BenchData.check("joml normalize", new double[] {n.x(), n.y(), n.z()}, new double[] {nj.x, nj.y, nj.z});
            BenchData.check("vecmath normalize", new double[] {n.x(), n.y(), n.z()}, new double[] {cv.x, cv.y, cv.z});
        }
        i = 0;
    }

    private int next() {
        int k = i;
        i = (k + 1) & MASK;
        return k;
    }

    // ------------------------------------------------------------ floor

    /**
     * Not an operation: the harness, the index step and loading two inputs, for reading the
     * one-nanosecond operations below against their floor.
     */
    @Benchmark
    public double baseline_loadTwo() {
        int k = next();
        return aJoml[k].x + bJoml[k].y;
    }

    // ------------------------------------------------------------ dot

    @Benchmark
    public double dot_rayo() {
        int k = next();
        return aRayo[k].dotProduct(bRayo[k]);
    }

    @Benchmark
    public double dot_joml() {
        int k = next();
        return aJoml[k].dot(bJoml[k]);
    }

    @Benchmark
    public double dot_vecmath() {
        int k = next();
        return aVm[k].dot(bVm[k]);
    }

    // ------------------------------------------------------------ cross

    @Benchmark
    public double cross_rayo() {
        int k = next();
        Vector3 r = aRayo[k].crossProduct(bRayo[k]);
        return r.x() + r.y() + r.z();
    }

    @Benchmark
    public double cross_joml() {
        int k = next();
        org.joml.Vector3d r = aJoml[k].cross(bJoml[k], jomlDest);
        return r.x + r.y + r.z;
    }

    @Benchmark
    public double cross_vecmath() {
        int k = next();
        vmDest.cross(aVm[k], bVm[k]);
        return vmDest.x + vmDest.y + vmDest.z;
    }

    // ------------------------------------------------------------ normalize

    @Benchmark
    public double normalize_rayo() {
        Vector3 r = aRayo[next()].normalize();
        return r.x() + r.y() + r.z();
    }

    @Benchmark
    public double normalize_joml() {
        org.joml.Vector3d r = aJoml[next()].normalize(jomlDest);
        return r.x + r.y + r.z;
    }

    @Benchmark
    public double normalize_vecmath() {
        vmDest.normalize(aVm[next()]);
        return vmDest.x + vmDest.y + vmDest.z;
    }
}
