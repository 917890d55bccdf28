package rayo.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import jdk.incubator.vector.DoubleVector;
import jdk.incubator.vector.FloatVector;
import jdk.incubator.vector.VectorMask;
import jdk.incubator.vector.VectorOperators;
import jdk.incubator.vector.VectorSpecies;
import rayo.geometry.accel.WideBvh;
import rayo.geometry.Mesh;
import rayo.geometry.Ray;
import rayo.geometry.accel.Watertight;
import rayo.io.ObjObject;
import rayo.io.ObjReader;
import rayo.math.Vector3;

/**
 * The experiment behind the "Vector API box tests" and "one tree" rows of docs/benchmarks.md
 * (issue 9): the lecture OBJ walked four ways on the same rays — the scene as rayo builds it
 * (two levels: 1278 mesh trees under a tree of objects), its 465k triangles as one tree with
 * rayo's binary walk and scalar slab tests ({@link Mesh#hitDistance}), the same triangles in a
 * 4-wide tree with scalar box tests, and the 4-wide tree with its four box tests as one Vector
 * API operation (4 doubles, AVX2) —
 * checking that all three give the same {@code t} on every ray, then timing each by thread
 * CPU time. A prototype in the benchmarks only; needs {@code --add-modules jdk.incubator.vector}.
 *
 * <pre>
 * java --add-modules jdk.incubator.vector -cp target/benchmarks.jar rayo.bench.SimdWalkCheck OBJ RAYS...
 * </pre>
 */
public final class SimdWalkCheck {

    private static final VectorSpecies<Float> F4 = FloatVector.SPECIES_128;
    private static final VectorSpecies<Double> D4 = DoubleVector.SPECIES_256;

    private final double[] p;
    private final int[] tri;
    private final WideBvh tree;
    private final int[] stack = new int[512];
    private final double[] entries = new double[512];
    private final double[] lanes = new double[4];

    private SimdWalkCheck(double[] p, int[] tri, WideBvh tree) {
        this.p = p;
        this.tri = tri;
        this.tree = tree;
    }

    /** Runs the check and the timing; see the class comment. */
    public static void main(String[] args) throws Exception {
        double[] positions = new double[0];
        int[] triangles = new int[0];
        int vertices = 0, count = 0;
        for (ObjObject object : ObjReader.read(Path.of(args[0])).objects()) {
            Mesh m = object.mesh();
            positions = Arrays.copyOf(positions, 3 * (vertices + m.getVertexCount()));
            for (int v = 0; v < m.getVertexCount(); v++) {
                Vector3 x = m.getVertex(v);
                positions[3 * (vertices + v)] = x.x();
                positions[3 * (vertices + v) + 1] = x.y();
                positions[3 * (vertices + v) + 2] = x.z();
            }
            triangles = Arrays.copyOf(triangles, 3 * (count + m.getTriangleCount()));
            for (int t = 0; t < m.getTriangleCount(); t++) {
                for (int c = 0; c < 3; c++) {
                    triangles[3 * (count + t) + c] = vertices + m.getTriangleVertex(t, c);
                }
            }
            vertices += m.getVertexCount();
            count += m.getTriangleCount();
        }
        Mesh binary = new Mesh(positions, triangles);
        int[] ids = new int[count - binary.getDegenerateCount()];
        double[] boxes = new double[6 * count];
        for (int t = 0, k = 0; t < count; t++) {
            if (binary.isDegenerate(t)) {
                continue;
            }
            ids[k++] = t;
            for (int a = 0; a < 3; a++) {
                double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
                for (int c = 0; c < 3; c++) {
                    double x = positions[3 * triangles[3 * t + c] + a];
                    lo = Math.min(lo, x);
                    hi = Math.max(hi, x);
                }
                boxes[6 * t + a] = lo;
                boxes[6 * t + 3 + a] = hi;
            }
        }
        SimdWalkCheck wide = new SimdWalkCheck(positions, triangles, WideBvh.build(boxes, ids));
        rayo.scene.Scene scene = rayo.scene.Scene.load(Path.of(args[0])); // two levels: 1278 meshes and a tree over them
        System.out.printf(Locale.ROOT, "%d triangles as one tree (java %s)%n", count, System.getProperty("java.version"));
        ThreadMXBean bean = ManagementFactory.getThreadMXBean();
        for (int f = 1; f < args.length; f++) {
            Ray[] rays = RayBench.readRays(Path.of(args[f]));
            int differ = 0;
            for (Ray r : rays) {
                double a = binary.hitDistance(r), b = wide.walk(r, false), c = wide.walk(r, true);
                if (a != b || a != c) {
                    differ++;
                }
            }
            System.out.printf(Locale.ROOT, "%s: %d rays, %d differ%n", Path.of(args[f]).getFileName(), rays.length, differ);
            for (int round = 0; round < 2; round++) {
                for (String way : new String[] {"two-level scene", "binary scalar", "wide scalar", "wide Vector API"}) {
                    double[] seconds = new double[5];
                    for (int pass = -3; pass < 5; pass++) {
                        long start = bean.getCurrentThreadCpuTime();
                        double sum = 0;
                        for (Ray r : rays) {
                            sum += way.startsWith("two") ? scene.hitDistance(r) : way.startsWith("binary") ? binary.hitDistance(r)
                                    : wide.walk(r, way.endsWith("API"));
                        }
                        if (sum == 42) {
                            System.out.print("");
                        }
                        if (pass >= 0) {
                            seconds[pass] = (bean.getCurrentThreadCpuTime() - start) / 1e9;
                        }
                    }
                    Arrays.sort(seconds);
                    System.out.printf(Locale.ROOT, "  %-16s %6.2f M rays/s (CPU time, median of 5)%n", way,
                            rays.length / seconds[2] / 1e6);
                }
            }
        }
    }

    /** The closest hit's t through the 4-wide tree, its box tests scalar or as one vector operation. */
    double walk(Ray ray, boolean simd) {
        Vector3 o = ray.getPosition(), d = ray.getDirection();
        double ox = o.x(), oy = o.y(), oz = o.z(), dx = d.x(), dy = d.y(), dz = d.z();
        double ix = 1 / dx, iy = 1 / dy, iz = 1 / dz;
        int nx = WideBvh.nearX(ix), ny = WideBvh.nearY(iy), nz = WideBvh.nearZ(iz);
        int fx = WideBvh.farX(nx), fy = WideBvh.farY(ny), fz = WideBvh.farZ(nz);
        int kz = Watertight.axisZ(dx, dy, dz), kx = kz == 2 ? 0 : kz + 1, ky = kx == 2 ? 0 : kx + 1;
        double sz = 1 / Watertight.axis(kz, dx, dy, dz);
        double sx = -Watertight.axis(kx, dx, dy, dz) * sz, sy = -Watertight.axis(ky, dx, dy, dz) * sz;
        double okx = Watertight.axis(kx, ox, oy, oz), oky = Watertight.axis(ky, ox, oy, oz);
        double okz = Watertight.axis(kz, ox, oy, oz);
        DoubleVector vox = DoubleVector.broadcast(D4, ox), voy = DoubleVector.broadcast(D4, oy);
        DoubleVector voz = DoubleVector.broadcast(D4, oz), vix = DoubleVector.broadcast(D4, ix);
        DoubleVector viy = DoubleVector.broadcast(D4, iy), viz = DoubleVector.broadcast(D4, iz);
        float[] box = tree.boxes;
        int[] kids = tree.children;
        int[] order = tree.order;
        double best = ray.getMaxDistance();
        int top = 0, node = 0;
        boolean found = false;
        walk:
        while (true) {
            int base = WideBvh.BOX_FLOATS * node, pushed = 0;
            double cull = best * WideBvh.CULL_SCALE;
            if (simd) {
                DoubleVector t0 = load(box, base + nx).sub(vox).mul(vix)
                        .max(load(box, base + ny).sub(voy).mul(viy)).max(load(box, base + nz).sub(voz).mul(viz));
                DoubleVector t1 = load(box, base + fx).sub(vox).mul(vix)
                        .min(load(box, base + fy).sub(voy).mul(viy)).min(load(box, base + fz).sub(voz).mul(viz));
                VectorMask<Double> hit = t0.compare(VectorOperators.LE, t1.mul(WideBvh.EXIT_SCALE))
                        .and(t0.compare(VectorOperators.LE, cull)).and(t1.compare(VectorOperators.GE, 0));
                long bits = hit.toLong();
                if (bits != 0) {
                    t0.intoArray(lanes, 0);
                    for (int c = 0; c < 4; c++) {
                        if ((bits >> c & 1) != 0) {
                            stack[top] = kids[4 * node + c];
                            entries[top++] = lanes[c];
                            pushed++;
                        }
                    }
                }
            } else {
                for (int c = 0; c < 4; c++) {
                    int child = kids[4 * node + c];
                    if (child == WideBvh.EMPTY) {
                        break;
                    }
                    int b = base + c;
                    double t0 = (box[b + nx] - ox) * ix, t1 = (box[b + fx] - ox) * ix;
                    double y0 = (box[b + ny] - oy) * iy, y1 = (box[b + fy] - oy) * iy;
                    double z0 = (box[b + nz] - oz) * iz, z1 = (box[b + fz] - oz) * iz;
                    t0 = y0 > t0 ? y0 : t0;
                    t0 = z0 > t0 ? z0 : t0;
                    t1 = y1 < t1 ? y1 : t1;
                    t1 = z1 < t1 ? z1 : t1;
                    if (t0 <= t1 * WideBvh.EXIT_SCALE && t0 <= cull && t1 >= 0) {
                        stack[top] = child;
                        entries[top++] = t0;
                        pushed++;
                    }
                }
            }
            if (pushed > 1) {
                WideBvh.sortPushed(stack, entries, top, pushed);
            }
            while (true) {
                if (top == 0) {
                    break walk;
                }
                top--;
                if (entries[top] > best * WideBvh.CULL_SCALE) {
                    continue;
                }
                int child = stack[top];
                if (child >= 0) {
                    node = child;
                    continue walk;
                }
                for (int k = WideBvh.leafFirst(child), end = k + WideBvh.leafCount(child); k < end; k++) {
                    int i = 3 * order[k];
                    double t = Watertight.intersect(p, 3 * tri[i], 3 * tri[i + 1], 3 * tri[i + 2], kx, ky, kz,
                            okx, oky, okz, sx, sy, sz, best, null);
                    if (t != Double.POSITIVE_INFINITY) {
                        best = t;
                        found = true;
                    }
                }
            }
        }
        return found ? best : Double.POSITIVE_INFINITY;
    }

    /** Four floats of a node's boxes, converted to doubles. */
    private static DoubleVector load(float[] box, int offset) {
        return (DoubleVector) FloatVector.fromArray(F4, box, offset).convertShape(VectorOperators.F2D, D4, 0);
    }
}
