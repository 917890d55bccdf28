package rayo.bench;

import java.util.SplittableRandom;

import rayo.math.FlatMatrix4;
import rayo.math.Matrix4;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * Shared, deterministic inputs for the benchmarks, and the consumers that every library in a
 * group shares.
 *
 * <p>Every generator takes a seed, so each benchmark fork sees the same values; the
 * converters copy a rayo value into the other libraries' types bit for bit (JOML is
 * column-major, vecmath row-major; JOML's quaternion is (x, y, z, w), vecmath's too, rayo's
 * (w, x, y, z)), and {@link #check} lets each {@code @Setup} verify that the libraries
 * compute the same results on those inputs before anything is timed.
 */
final class BenchData {

    /** Inputs per library; a power of two so the index wraps with a mask. */
    static final int N = 1024;
    static final int MASK = N - 1;

    private BenchData() {
    }

    // ---------------------------------------------------------------- generators (row-major)

    /**
     * N general (non-affine) matrices: all 16 entries uniform in [-1, 1], the bottom row
     * included. Matrices with |det| < 1e-3 are redrawn, so every library inverts all of them
     * without an exception, and rayo's singularity test always passes its cheap first test
     * (|det| > 1e-12 · product of row 1-norms), i.e. the timed path is its fast path.
     */
    static double[][] generalMatrices(long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        double[][] out = new double[N][];
        for (int k = 0; k < N; k++) {
            double[] m = new double[16];
            do {
                for (int e = 0; e < 16; e++) {
                    m[e] = rnd.nextDouble(-1, 1);
                }
            } while (Math.abs(FlatMatrix4.determinant(m)) < 1e-3 || isAffine(m));
            out[k] = m;
        }
        return out;
    }

    /** N TRS transforms; see {@link #trsComponents}. */
    static double[][] trsMatrices(long seed) {
        Object[] c = trsComponents(seed);
        Vector3[] t = (Vector3[]) c[0];
        Quaternion[] q = (Quaternion[]) c[1];
        Vector3[] s = (Vector3[]) c[2];
        double[][] out = new double[N][];
        for (int k = 0; k < N; k++) {
            out[k] = Transform.trs(t[k], q[k], s[k]).matrix().toArray();
        }
        return out;
    }

    /**
     * N TRS components {translation[], rotation[], scale[]}: translation uniform in
     * [-10, 10]³, a random unit quaternion, non-uniform scale uniform in [0.5, 2]³.
     */
    static Object[] trsComponents(long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Vector3[] t = new Vector3[N];
        Quaternion[] q = new Quaternion[N];
        Vector3[] s = new Vector3[N];
        for (int k = 0; k < N; k++) {
            t[k] = new Vector3(rnd.nextDouble(-10, 10), rnd.nextDouble(-10, 10), rnd.nextDouble(-10, 10));
            q[k] = unitQuaternion(rnd);
            s[k] = new Vector3(rnd.nextDouble(0.5, 2), rnd.nextDouble(0.5, 2), rnd.nextDouble(0.5, 2));
        }
        return new Object[] {t, q, s};
    }

    /** N vectors uniform in [-r, r]³ (never the zero vector, so normalize is defined). */
    static Vector3[] vectors(long seed, double r) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Vector3[] out = new Vector3[N];
        for (int k = 0; k < N; k++) {
            Vector3 v;
            do {
                v = new Vector3(rnd.nextDouble(-r, r), rnd.nextDouble(-r, r), rnd.nextDouble(-r, r));
            } while (v.magnitude() < 1e-3 * r);
            out[k] = v;
        }
        return out;
    }

    /** N random unit quaternions (normalised 4-D Gaussians: uniform over rotations). */
    static Quaternion[] unitQuaternions(long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Quaternion[] out = new Quaternion[N];
        for (int k = 0; k < N; k++) {
            out[k] = unitQuaternion(rnd);
        }
        return out;
    }

    private static Quaternion unitQuaternion(SplittableRandom rnd) {
        double w;
        double x;
        double y;
        double z;
        double n2;
        do {
            w = gaussian(rnd);
            x = gaussian(rnd);
            y = gaussian(rnd);
            z = gaussian(rnd);
            n2 = w * w + x * x + y * y + z * z;
        } while (n2 < 1e-6);
        return new Quaternion(w, x, y, z).normalize();
    }

    /** Box–Muller; SplittableRandom has no nextGaussian on Java 17. */
    private static double gaussian(SplittableRandom rnd) {
        double u = 1.0 - rnd.nextDouble();
        double v = rnd.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
    }

    static boolean isAffine(double[] m) {
        return m[12] == 0 && m[13] == 0 && m[14] == 0 && m[15] == 1;
    }

    // ---------------------------------------------------------------- converters

    static Matrix4[] rayo(double[][] rowMajor) {
        Matrix4[] out = new Matrix4[rowMajor.length];
        for (int k = 0; k < out.length; k++) {
            out[k] = Matrix4.of(rowMajor[k]);
        }
        return out;
    }

    static double[][] copy(double[][] rowMajor) {
        double[][] out = new double[rowMajor.length][];
        for (int k = 0; k < out.length; k++) {
            out[k] = rowMajor[k].clone();
        }
        return out;
    }

    /**
     * JOML matrices through {@code set(double[])} (column-major), which runs JOML's
     * {@code determineProperties()}: 0 for a matrix with a random bottom row (so
     * {@code invert} takes {@code invertGeneric} and {@code mul} takes {@code mul0}),
     * {@code PROPERTY_AFFINE} for a TRS matrix.
     */
    static org.joml.Matrix4d[] joml(double[][] rowMajor) {
        org.joml.Matrix4d[] out = new org.joml.Matrix4d[rowMajor.length];
        for (int k = 0; k < out.length; k++) {
            double[] r = rowMajor[k];
            double[] colMajor = new double[16];
            for (int row = 0; row < 4; row++) {
                for (int col = 0; col < 4; col++) {
                    colMajor[4 * col + row] = r[4 * row + col];
                }
            }
            out[k] = new org.joml.Matrix4d().set(colMajor);
        }
        return out;
    }

    /** vecmath matrices; its {@code Matrix4d(double[])} constructor is row-major. */
    static javax.vecmath.Matrix4d[] vecmath(double[][] rowMajor) {
        javax.vecmath.Matrix4d[] out = new javax.vecmath.Matrix4d[rowMajor.length];
        for (int k = 0; k < out.length; k++) {
            out[k] = new javax.vecmath.Matrix4d(rowMajor[k]);
        }
        return out;
    }

    static org.joml.Vector3d[] joml(Vector3[] v) {
        org.joml.Vector3d[] out = new org.joml.Vector3d[v.length];
        for (int k = 0; k < out.length; k++) {
            out[k] = new org.joml.Vector3d(v[k].x(), v[k].y(), v[k].z());
        }
        return out;
    }

    static javax.vecmath.Vector3d[] vecmathVectors(Vector3[] v) {
        javax.vecmath.Vector3d[] out = new javax.vecmath.Vector3d[v.length];
        for (int k = 0; k < out.length; k++) {
            out[k] = new javax.vecmath.Vector3d(v[k].x(), v[k].y(), v[k].z());
        }
        return out;
    }

    static javax.vecmath.Point3d[] vecmathPoints(Vector3[] v) {
        javax.vecmath.Point3d[] out = new javax.vecmath.Point3d[v.length];
        for (int k = 0; k < out.length; k++) {
            out[k] = new javax.vecmath.Point3d(v[k].x(), v[k].y(), v[k].z());
        }
        return out;
    }

    static org.joml.Quaterniond[] joml(Quaternion[] q) {
        org.joml.Quaterniond[] out = new org.joml.Quaterniond[q.length];
        for (int k = 0; k < out.length; k++) {
            out[k] = new org.joml.Quaterniond(q[k].x(), q[k].y(), q[k].z(), q[k].w());
        }
        return out;
    }

    /**
     * vecmath quaternions with the fields set directly: the {@code Quat4d(x, y, z, w)}
     * constructor normalises, which could change the last bit.
     */
    static javax.vecmath.Quat4d[] vecmath(Quaternion[] q) {
        javax.vecmath.Quat4d[] out = new javax.vecmath.Quat4d[q.length];
        for (int k = 0; k < out.length; k++) {
            javax.vecmath.Quat4d v = new javax.vecmath.Quat4d();
            v.x = q[k].x();
            v.y = q[k].y();
            v.z = q[k].z();
            v.w = q[k].w();
            out[k] = v;
        }
        return out;
    }

    // ---------------------------------------------------------------- consumers (same tree for all)

    /** Sum of all 16 entries as a balanced tree (depth 4), so the sum adds little latency. */
    static double sum(double[] m) {
        return (((m[0] + m[1]) + (m[2] + m[3])) + ((m[4] + m[5]) + (m[6] + m[7])))
                + (((m[8] + m[9]) + (m[10] + m[11])) + ((m[12] + m[13]) + (m[14] + m[15])));
    }

    static double sum(Matrix4 m) {
        return (((m.get(0, 0) + m.get(0, 1)) + (m.get(0, 2) + m.get(0, 3)))
                + ((m.get(1, 0) + m.get(1, 1)) + (m.get(1, 2) + m.get(1, 3))))
                + (((m.get(2, 0) + m.get(2, 1)) + (m.get(2, 2) + m.get(2, 3)))
                + ((m.get(3, 0) + m.get(3, 1)) + (m.get(3, 2) + m.get(3, 3))));
    }

    static double sum(org.joml.Matrix4d m) {
        return (((m.m00() + m.m10()) + (m.m20() + m.m30())) + ((m.m01() + m.m11()) + (m.m21() + m.m31())))
                + (((m.m02() + m.m12()) + (m.m22() + m.m32())) + ((m.m03() + m.m13()) + (m.m23() + m.m33())));
    }

    static double sum(javax.vecmath.Matrix4d m) {
        return (((m.m00 + m.m01) + (m.m02 + m.m03)) + ((m.m10 + m.m11) + (m.m12 + m.m13)))
                + (((m.m20 + m.m21) + (m.m22 + m.m23)) + ((m.m30 + m.m31) + (m.m32 + m.m33)));
    }

    // ---------------------------------------------------------------- setup-time verification

    /** Entry (row, col) of each library's matrix type, for {@link #check}. */
    static double[] rowMajor(org.joml.Matrix4d m) {
        double[] colMajor = m.get(new double[16]);
        double[] r = new double[16];
        for (int row = 0; row < 4; row++) {
            for (int col = 0; col < 4; col++) {
                r[4 * row + col] = colMajor[4 * col + row];
            }
        }
        return r;
    }

    static double[] rowMajor(javax.vecmath.Matrix4d m) {
        double[] r = new double[16];
        for (int row = 0; row < 4; row++) {
            for (int col = 0; col < 4; col++) {
                r[4 * row + col] = m.getElement(row, col);
            }
        }
        return r;
    }

    /** Throws unless {@code actual} matches {@code expected} within a relative 1e-9. */
    static void check(String what, double[] expected, double[] actual) {
        for (int e = 0; e < expected.length; e++) {
            double tol = 1e-9 * Math.max(1, Math.abs(expected[e]));
            if (!(Math.abs(expected[e] - actual[e]) <= tol)) {
                throw new IllegalStateException(what + ": entry " + e + " is " + actual[e] + ", expected " + expected[e]);
            }
        }
    }

    static void check(String what, double expected, double actual) {
        check(what, new double[] {expected}, new double[] {actual});
    }
}
