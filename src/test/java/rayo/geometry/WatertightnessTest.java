package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import rayo.io.ObjReader;
import rayo.math.EulerAngles;
import rayo.math.Transform;
import rayo.math.Vector3;
import rayo.scene.Scene;
import rayo.testing.Scale;

/**
 * No ray slips through a shared edge or vertex of a closed mesh (issue 9, item 5): rays from
 * inside an icosphere, a cube of shared vertices and the bundled torus knot, aimed exactly
 * at every vertex, every edge midpoint and random points on every edge, must all hit, through
 * {@link Mesh}, through {@link Scene} and through its batch queries, at the identity (also with the
 * corners copied into the scene tree's leaves) and under a TRS transform. The same rays through Möller–Trumbore, the kernel rayo shipped before,
 * escape: the test can see a leak.
 */
class WatertightnessTest {

    /** Random points per edge besides its midpoint: a sample by default, 10⁶ rays in all with -Pfull. */
    private static final int RANDOM_PER_EDGE = Scale.cases(3, 100);

    private static final Transform TRS = Transform.trs(new Vector3(3.25, -1.5, 0.75),
            EulerAngles.ofDegrees(37, -21, 64), new Vector3(1.7, 0.6, 2.3));

    /** A closed mesh with points inside it from which its surface is aimed at. */
    record Closed(String name, Mesh mesh, Vector3[] interior) {
        @Override
        public String toString() {
            return name;
        }
    }

    static Stream<Arguments> closedMeshes() throws IOException {
        return Stream.of(Arguments.of(icosphere()), Arguments.of(cube()), Arguments.of(knot()));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("closedMeshes")
    void noRayEscapesThroughAnEdgeOrVertex(Closed closed) {
        for (Transform placement : new Transform[] {Transform.identity(), TRS}) {
            Mesh mesh = closed.mesh().withTransform(placement);
            List<Ray> rays = rays(closed, placement, 9);
            // At the identity the mesh goes in the scene's one tree, whose leaves can hold a copy of its corners;
            // under the TRS it is an instance with its own tree, which the copy does not change.
            for (boolean copy : placement == TRS ? new boolean[] {false} : new boolean[] {false, true}) {
                Scene scene = Scene.builder().add(mesh).copyCornersIntoLeaves(copy).build();
                assertNoEscapes(closed, placement, copy, mesh, scene, rays);
            }
        }
    }

    /** Asserts that no ray of {@code rays} escapes through the mesh's or the scene's queries, one by one or in batches. */
    private static void assertNoEscapes(Closed closed, Transform placement, boolean copy, Mesh mesh, Scene scene,
            List<Ray> rays) {
        int meshEscapes = 0, sceneEscapes = 0, anyHitEscapes = 0, intersectEscapes = 0, batchEscapes = 0;
        rayo.geometry.RayBatch batch = new rayo.geometry.RayBatch(256);
        // The rays as made, and again sorted by direction, so that the batches hold narrow bundles that
        // the scene walks as packets (where the vector walk runs: rayo.geometry.accel.PacketWalk).
        List<Ray> both = new java.util.ArrayList<>(rays);
        both.addAll(rays.stream().sorted(java.util.Comparator.comparingLong(WatertightnessTest::directionCell)).toList());
        for (int start = 0; start < both.size(); start += batch.capacity()) {
            batch.clear();
            for (int i = start; i < Math.min(both.size(), start + batch.capacity()); i++) {
                batch.add(both.get(i));
            }
            scene.intersect(batch);
            for (int i = 0; i < batch.size(); i++) {
                batchEscapes += batch.isHit(i) ? 0 : 1;
            }
            scene.intersects(batch);
            for (int i = 0; i < batch.size(); i++) {
                batchEscapes += batch.isHit(i) ? 0 : 1;
            }
        }
        for (Ray ray : rays) {
            if (mesh.hitDistance(ray) == Double.POSITIVE_INFINITY) {
                meshEscapes++;
            }
            if (scene.hitDistance(ray) == Double.POSITIVE_INFINITY) {
                sceneEscapes++;
            }
            if (!scene.intersects(ray)) {
                anyHitEscapes++;
            }
            if (!scene.intersect(ray).isHit()) {
                intersectEscapes++;
            }
        }
        String where = closed.name() + (placement == TRS ? " under a TRS" : "")
                + (copy ? ", corners copied into the leaves" : "") + ", " + rays.size() + " rays";
        assertEquals(0, meshEscapes, "escapes through Mesh.hitDistance, " + where);
        assertEquals(0, sceneEscapes, "escapes through Scene.hitDistance, " + where);
        assertEquals(0, anyHitEscapes, "escapes through Scene.intersects, " + where);
        assertEquals(0, intersectEscapes, "escapes through Scene.intersect, " + where);
        assertEquals(0, batchEscapes, "escapes through the batch queries, " + where);
    }

    /** The cell of a fine grid on the cube of directions that {@code ray}'s direction points through (one octant a cell). */
    private static long directionCell(Ray ray) {
        Vector3 d = ray.getDirection();
        double[] c = {d.x(), d.y(), d.z()};
        double m = Math.max(Math.abs(c[0]), Math.max(Math.abs(c[1]), Math.abs(c[2])));
        long cell = 0;
        for (double a : c) {
            cell = cell * 64 + (long) Math.floor((a / m + 1) * 16) * 2 + (a < 0 ? 1 : 0);
        }
        return cell;
    }

    /**
     * A ray through a shared edge or vertex hits every triangle there at the same {@code t}:
     * the walks name the least of their indices whatever order they meet them in, so the
     * binary walk (default run) and the wide walks (vector run) name the same triangle, and
     * so do {@code Mesh}, {@code Scene} and the batch query.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("closedMeshes")
    void aTieOfTrianglesNamesTheLeastIndex(Closed closed) {
        int ties = 0;
        for (Transform placement : new Transform[] {Transform.identity(), TRS}) {
            Mesh mesh = closed.mesh().withTransform(placement);
            Scene scene = Scene.builder().add(mesh).build();
            Triangle[] triangles = new Triangle[mesh.getTriangleCount()];
            for (int i = 0; i < triangles.length; i++) {
                triangles[i] = new Triangle(corner(mesh, i, 0), corner(mesh, i, 1), corner(mesh, i, 2), placement);
            }
            // The rays at vertices and edge midpoints, where triangles tie (rays() lists the
            // vertices, then per edge its midpoint and RANDOM_PER_EDGE random points): all of
            // them on the two small meshes, an even sample of the knot's (brute force is slow).
            List<Ray> all = rays(closed, placement, 11), tieRays = new ArrayList<>();
            int vertices = mesh.getVertexCount();
            for (int k = 0; k < all.size(); k++) {
                if (k < vertices || (k - vertices) % (1 + RANDOM_PER_EDGE) == 0) {
                    tieRays.add(all.get(k));
                }
            }
            int step = Math.max(1, tieRays.size() / 1500);
            RayBatch batch = new RayBatch(tieRays.size() / step + 1);
            List<Integer> expected = new ArrayList<>();
            for (int k = 0; k < tieRays.size(); k += step) {
                Ray ray = tieRays.get(k);
                double best = Double.POSITIVE_INFINITY;
                int least = -1, atBest = 0;
                for (int i = 0; i < triangles.length; i++) {
                    double t = triangles[i].hitDistance(ray);
                    if (t < best) {
                        best = t;
                        least = i;
                        atBest = 1;
                    } else if (t == best && t != Double.POSITIVE_INFINITY) {
                        atBest++;
                    }
                }
                ties += atBest > 1 ? 1 : 0;
                String what = closed.name() + (placement == TRS ? " under a TRS" : "") + ", ray " + k;
                assertEquals(least, mesh.checkCollision(ray).getTriangleIndex(), "Mesh, " + what);
                assertEquals(least, scene.intersect(ray).getTriangleIndex(), "Scene, " + what);
                expected.add(least);
                batch.add(ray);
            }
            scene.intersect(batch);
            for (int i = 0; i < batch.size(); i++) {
                assertEquals((int) expected.get(i), batch.getTriangleIndex(i), "the batch query, ray " + i);
            }
        }
        // (Fewer under the TRS, whose rounding parts the tied t's more often.)
        assertTrue(ties >= 20, "rays through edges and vertices must tie often enough to test something: " + ties);
    }

    @Test
    void mollerTrumboreLetsTheSameRaysThrough() {
        Closed sphere = icosphere();
        Mesh mesh = sphere.mesh();
        List<Ray> rays = rays(sphere, Transform.identity(), 10);
        int escapes = 0;
        for (Ray ray : rays) {
            boolean hit = false;
            for (int tri = 0; tri < mesh.getTriangleCount() && !hit; tri++) {
                Vector3 a = corner(mesh, tri, 0), b = corner(mesh, tri, 1), c = corner(mesh, tri, 2);
                hit = MollerTrumboreReference.intersect(a, b, c, ray) != Double.POSITIVE_INFINITY;
            }
            escapes += hit ? 0 : 1;
        }
        assertTrue(escapes > 0, "Möller–Trumbore should leak on some of " + rays.size() + " edge and vertex rays");
    }

    /**
     * Rays from interior points to every vertex, every edge midpoint and random points of
     * every edge, carried to the world by {@code placement}. Each target is aimed at from the
     * interior point nearest to it, with a direction of arbitrary length.
     */
    private static List<Ray> rays(Closed closed, Transform placement, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        Mesh mesh = closed.mesh();
        List<Vector3> targets = new ArrayList<>();
        for (int v = 0; v < mesh.getVertexCount(); v++) {
            targets.add(mesh.getVertex(v));
        }
        Map<Long, Boolean> edges = new HashMap<>();
        for (int tri = 0; tri < mesh.getTriangleCount(); tri++) {
            for (int k = 0; k < 3; k++) {
                int i = mesh.getTriangleVertex(tri, k), j = mesh.getTriangleVertex(tri, (k + 1) % 3);
                long key = (long) Math.min(i, j) << 32 | Math.max(i, j);
                if (edges.putIfAbsent(key, Boolean.TRUE) != null) {
                    continue;
                }
                Vector3 p = mesh.getVertex(i), q = mesh.getVertex(j);
                targets.add(p.add(q).scale(0.5));
                for (int r = 0; r < RANDOM_PER_EDGE; r++) {
                    double s = random.nextDouble();
                    targets.add(p.scale(1 - s).add(q.scale(s)));
                }
            }
        }
        List<Ray> rays = new ArrayList<>(targets.size());
        for (Vector3 target : targets) {
            Vector3 from = nearest(closed.interior(), target);
            Vector3 o = placement.transformPoint(from), x = placement.transformPoint(target);
            Vector3 d = x.subtract(o).scale(0.5 + random.nextDouble());
            rays.add(new Ray(o, d));
        }
        return rays;
    }

    private static Vector3 nearest(Vector3[] points, Vector3 to) {
        Vector3 best = points[0];
        for (Vector3 p : points) {
            if (p.subtract(to).magnitude() < best.subtract(to).magnitude()) {
                best = p;
            }
        }
        return best;
    }

    private static Vector3 corner(Mesh mesh, int triangle, int k) {
        return mesh.getVertex(mesh.getTriangleVertex(triangle, k));
    }

    /** An icosahedron subdivided three times onto the unit sphere: 642 shared vertices, 1280 triangles. */
    static Closed icosphere() {
        double g = (1 + Math.sqrt(5)) / 2;
        List<double[]> v = new ArrayList<>();
        double[][] base = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g}, {0, -1, -g},
            {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
        for (double[] p : base) {
            v.add(unit(p));
        }
        int[] faces = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
            3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
        for (int level = 0; level < 3; level++) {
            Map<Long, Integer> middle = new HashMap<>();
            int[] next = new int[faces.length * 4];
            int n = 0;
            for (int f = 0; f < faces.length; f += 3) {
                int a = faces[f], b = faces[f + 1], c = faces[f + 2];
                int ab = mid(v, middle, a, b), bc = mid(v, middle, b, c), ca = mid(v, middle, c, a);
                int[] four = {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca};
                System.arraycopy(four, 0, next, n, 12);
                n += 12;
            }
            faces = next;
        }
        double[] p = new double[3 * v.size()];
        for (int i = 0; i < v.size(); i++) {
            System.arraycopy(v.get(i), 0, p, 3 * i, 3);
        }
        Vector3[] inside = {Vector3.ZERO, new Vector3(0.31, -0.17, 0.22), new Vector3(-0.4, 0.35, -0.3)};
        return new Closed("icosphere", new Mesh(p, faces), inside);
    }

    private static int mid(List<double[]> v, Map<Long, Integer> middle, int a, int b) {
        long key = (long) Math.min(a, b) << 32 | Math.max(a, b);
        return middle.computeIfAbsent(key, k -> {
            double[] p = v.get(a), q = v.get(b);
            v.add(unit(new double[] {p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
            return v.size() - 1;
        });
    }

    private static double[] unit(double[] p) {
        double len = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        return new double[] {p[0] / len, p[1] / len, p[2] / len};
    }

    /** The cube [−1, 1]³ of 8 shared vertices and 12 triangles, counter-clockwise from outside. */
    static Closed cube() {
        double[] p = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
        int[] t = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4,
            3, 4, 7};
        Vector3[] inside = {Vector3.ZERO, new Vector3(0.5, -0.25, 0.125), new Vector3(-0.7, 0.6, -0.3)};
        return new Closed("cube", new Mesh(p, t), inside);
    }

    /** The bundled torus knot (scenes/meshes/knot.obj): the centre of each ring of 12 vertices lies inside the tube. */
    static Closed knot() throws IOException {
        Mesh mesh = ObjReader.read(Path.of("scenes", "meshes", "knot.obj")).objects().get(0).mesh();
        int sides = 12, rings = mesh.getVertexCount() / sides;
        Vector3[] inside = new Vector3[rings];
        for (int i = 0; i < rings; i++) {
            Vector3 sum = Vector3.ZERO;
            for (int j = 0; j < sides; j++) {
                sum = sum.add(mesh.getVertex(i * sides + j));
            }
            inside[i] = sum.scale(1.0 / sides);
        }
        return new Closed("torus knot", mesh, inside);
    }
}
