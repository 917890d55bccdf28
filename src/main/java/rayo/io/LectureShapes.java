package rayo.io;

import java.util.HashMap;
import java.util.Map;
import java.util.SplittableRandom;

/**
 * The procedural shapes of {@link LectureScene}, each built in its own local frame standing on
 * {@code z = 0} (Z up), with outward counter-clockwise faces, normals and UVs. Every builder
 * states its triangle count, which {@link LectureScene} uses to plan the scene without
 * building it; the tests check that the two agree.
 */
final class LectureShapes {

    private static final double TAU = 2 * StrictMath.PI;

    private LectureShapes() {
    }

    /**
     * A UV sphere of radius {@code r} resting on the ground (centre at {@code z = r}):
     * {@code m + 1} rings of {@code n + 1} vertices (the seam and the poles repeated for the
     * UVs), pole triangles and quad bands. Triangles: {@code 2n(m − 1)}.
     */
    static ShapeMesh sphere(double r, int n, int m) {
        ShapeMesh mesh = new ShapeMesh();
        for (int i = 0; i <= m; i++) {
            double theta = StrictMath.PI * i / m;
            double st = StrictMath.sin(theta), ct = StrictMath.cos(theta);
            for (int j = 0; j <= n; j++) {
                double phi = TAU * j / n;
                double nx = st * StrictMath.cos(phi), ny = st * StrictMath.sin(phi);
                mesh.vertex(r * nx, r * ny, r + r * ct, nx, ny, ct, (double) j / n, 1 - (double) i / m);
            }
        }
        int row = n + 1;
        for (int j = 0; j < n; j++) {
            mesh.triangle(j, row + j, row + j + 1);
        }
        for (int i = 1; i < m - 1; i++) {
            for (int j = 0; j < n; j++) {
                int a = i * row + j;
                mesh.quad(a, a + row, a + row + 1, a + 1);
            }
        }
        for (int j = 0; j < n; j++) {
            int a = (m - 1) * row + j;
            mesh.triangle(a, a + row, a + 1);
        }
        return mesh;
    }

    static int sphereTriangles(int n, int m) {
        return 2 * n * (m - 1);
    }

    /**
     * A torus lying flat on the ground: ring radius {@code major}, tube radius {@code minor},
     * {@code a} segments around the ring and {@code b} around the tube. Triangles: {@code 2ab}.
     */
    static ShapeMesh torus(double major, double minor, int a, int b) {
        ShapeMesh mesh = new ShapeMesh();
        for (int i = 0; i <= a; i++) {
            double phi = TAU * i / a;
            double cp = StrictMath.cos(phi), sp = StrictMath.sin(phi);
            for (int j = 0; j <= b; j++) {
                double psi = TAU * j / b;
                double cq = StrictMath.cos(psi), sq = StrictMath.sin(psi);
                double ring = major + minor * cq;
                mesh.vertex(ring * cp, ring * sp, minor + minor * sq, cq * cp, cq * sp, sq, (double) i / a,
                        (double) j / b);
            }
        }
        int row = b + 1;
        for (int i = 0; i < a; i++) {
            for (int j = 0; j < b; j++) {
                int v = i * row + j;
                mesh.quad(v, v + row, v + row + 1, v + 1);
            }
        }
        return mesh;
    }

    static int torusTriangles(int a, int b) {
        return 2 * a * b;
    }

    /**
     * A rock: an icosahedron subdivided {@code level} times onto the unit sphere, its radius
     * displaced by four seeded sine waves along random directions, scaled to
     * {@code r × r·sy × r·sz}, and sunk 3% of {@code r} into the ground. Area-weighted normals,
     * spherical UVs. Triangles: {@code 20 · 4^level}.
     */
    static ShapeMesh rock(double r, int level, SplittableRandom random) {
        double sy = random.nextDouble(0.7, 1.0), sz = random.nextDouble(0.45, 0.8);
        double[][] waves = new double[4][];
        for (int w = 0; w < 4; w++) {
            double[] d = unitVector(random);
            waves[w] = new double[] {d[0], d[1], d[2], random.nextDouble(2, 3 + 3 * w),
                random.nextDouble(0, TAU), 0.12 / (1 + w)};
        }
        // The icosahedron: 12 vertices, 20 faces (wound outward below).
        double g = (1 + StrictMath.sqrt(5)) / 2;
        double[][] start = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g}, {0, -1, -g},
            {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
        int[] faces = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
            3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
        double[] unit = new double[3 * 12 * (1 << (2 * level)) + 30];
        int count = 0;
        for (double[] p : start) {
            double l = StrictMath.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            unit[3 * count] = p[0] / l;
            unit[3 * count + 1] = p[1] / l;
            unit[3 * count + 2] = p[2] / l;
            count++;
        }
        for (int s = 0; s < level; s++) {
            Map<Long, Integer> midpoints = new HashMap<>();
            int[] next = new int[4 * faces.length];
            int k = 0;
            for (int f = 0; f < faces.length; f += 3) {
                int a = faces[f], b = faces[f + 1], c = faces[f + 2];
                int ab = 0, bc = 0, ca = 0;
                for (int e = 0; e < 3; e++) {
                    int u = e == 0 ? a : e == 1 ? b : c, v = e == 0 ? b : e == 1 ? c : a;
                    long key = (long) Math.min(u, v) << 32 | Math.max(u, v);
                    Integer mid = midpoints.get(key);
                    if (mid == null) {
                        double x = unit[3 * u] + unit[3 * v], y = unit[3 * u + 1] + unit[3 * v + 1],
                                z = unit[3 * u + 2] + unit[3 * v + 2];
                        double l = StrictMath.sqrt(x * x + y * y + z * z);
                        unit[3 * count] = x / l;
                        unit[3 * count + 1] = y / l;
                        unit[3 * count + 2] = z / l;
                        mid = count++;
                        midpoints.put(key, mid);
                    }
                    if (e == 0) {
                        ab = mid;
                    } else if (e == 1) {
                        bc = mid;
                    } else {
                        ca = mid;
                    }
                }
                int[] four = {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca};
                System.arraycopy(four, 0, next, k, 12);
                k += 12;
            }
            faces = next;
        }
        ShapeMesh mesh = new ShapeMesh();
        double lowest = Double.POSITIVE_INFINITY;
        for (int v = 0; v < count; v++) {
            double x = unit[3 * v], y = unit[3 * v + 1], z = unit[3 * v + 2];
            double radius = 1;
            for (double[] w : waves) {
                radius += w[5] * StrictMath.sin(w[3] * (w[0] * x + w[1] * y + w[2] * z) + w[4]);
            }
            double px = r * radius * x, py = r * sy * radius * y, pz = r * sz * radius * z;
            lowest = Math.min(lowest, pz);
            double u = (StrictMath.atan2(y, x) + StrictMath.PI) / TAU;
            double vv = StrictMath.acos(Math.max(-1, Math.min(1, z))) / StrictMath.PI;
            mesh.vertex(px, py, pz, x, y, z, u, 1 - vv);
        }
        for (int f = 0; f < faces.length; f += 3) {
            int a = faces[f], b = faces[f + 1], c = faces[f + 2];
            if (outward(unit, a, b, c)) {
                mesh.triangle(a, b, c);
            } else {
                mesh.triangle(a, c, b);
            }
        }
        for (int v = 0; v < count; v++) {
            mesh.positions[3 * v + 2] -= lowest + 0.03 * r;
        }
        int[] slot = new int[count];
        for (int v = 0; v < count; v++) {
            slot[v] = v;
        }
        mesh.areaWeightedNormals(slot, count);
        return mesh;
    }

    static int rockTriangles(int level) {
        return 20 << (2 * level);
    }

    /**
     * A column or vase, a surface of revolution standing on the ground: {@code layers + 1} rings of
     * {@code n + 1} vertices up to {@code height}, ring radius
     * {@code ρ(t)·(1 + lobeDepth·cos(lobes·θ))} at height fraction {@code t}, turned by
     * {@code twist·t} (a fluted, twisted column when {@code lobes > 0}), closed by a bottom and a
     * top cap. Column caps ({@code lobes > 0}, not convex) are fans of triangles around a centre
     * vertex; vase caps (circular, convex) are single n-gons, which the reader fans.
     * Triangles: {@code 2n·layers + 2n} with lobes, {@code 2n·layers + 2(n − 2)} without.
     */
    static ShapeMesh lathe(double[] profile, double height, int n, int layers, double twist, int lobes,
            double lobeDepth) {
        ShapeMesh mesh = new ShapeMesh();
        int row = n + 1;
        for (int l = 0; l <= layers; l++) {
            double t = (double) l / layers;
            double radius = radiusAt(profile, t);
            for (int j = 0; j <= n; j++) {
                double theta = TAU * j / n;
                double rho = radius * (1 + lobeDepth * StrictMath.cos(lobes * theta));
                double angle = theta + twist * t;
                mesh.vertex(rho * StrictMath.cos(angle), rho * StrictMath.sin(angle), height * t, 0, 0, 1,
                        (double) j / n, t);
            }
        }
        for (int l = 0; l < layers; l++) {
            for (int j = 0; j < n; j++) {
                int a = l * row + j;
                mesh.quad(a, a + 1, a + row + 1, a + row);
            }
        }
        int sideVertices = mesh.vertexCount;
        for (int cap = 0; cap < 2; cap++) {
            int l = cap == 0 ? 0 : layers;
            double nz = cap == 0 ? -1 : 1;
            int first = mesh.vertexCount;
            for (int j = 0; j < n; j++) {
                int s = l * row + j;
                double x = mesh.positions[3 * s], y = mesh.positions[3 * s + 1], z = mesh.positions[3 * s + 2];
                mesh.vertex(x, y, z, 0, 0, nz, 0.5 + 0.5 * StrictMath.cos(TAU * j / n),
                        0.5 + 0.5 * StrictMath.sin(TAU * j / n));
            }
            if (lobes > 0) {
                int centre = mesh.vertex(0, 0, height * l / layers, 0, 0, nz, 0.5, 0.5);
                for (int j = 0; j < n; j++) {
                    int a = first + j, b = first + (j + 1) % n;
                    if (cap == 0) {
                        mesh.triangle(centre, b, a);
                    } else {
                        mesh.triangle(centre, a, b);
                    }
                }
            } else {
                int[] polygon = new int[n];
                for (int j = 0; j < n; j++) {
                    polygon[j] = cap == 0 ? first + (n - j) % n : first + j;
                }
                mesh.polygon(polygon);
            }
        }
        // Side normals smooth across the UV seam (column n is column 0 again); cap vertices on their own.
        int[] slot = new int[mesh.vertexCount];
        for (int v = 0; v < mesh.vertexCount; v++) {
            slot[v] = v < sideVertices ? (v / row) * n + (v % row) % n : v;
        }
        mesh.areaWeightedNormals(slot, mesh.vertexCount);
        return mesh;
    }

    static int latheTriangles(int n, int layers, int lobes) {
        return 2 * n * layers + (lobes > 0 ? 2 * n : 2 * (n - 2));
    }

    /**
     * The ground: a flat {@code size × size} square centred on the origin at {@code z = 0},
     * {@code d × d} quads, normal +Z, UVs over [0, 1]². Triangles: {@code 2d²}.
     */
    static ShapeMesh ground(double size, int d) {
        ShapeMesh mesh = new ShapeMesh();
        for (int i = 0; i <= d; i++) {
            for (int j = 0; j <= d; j++) {
                double u = (double) j / d, v = (double) i / d;
                mesh.vertex(size * (u - 0.5), size * (v - 0.5), 0, 0, 0, 1, u, v);
            }
        }
        int row = d + 1;
        for (int i = 0; i < d; i++) {
            for (int j = 0; j < d; j++) {
                int a = i * row + j;
                mesh.quad(a, a + 1, a + row + 1, a + row);
            }
        }
        return mesh;
    }

    static int groundTriangles(int d) {
        return 2 * d * d;
    }

    /** Piecewise-linear interpolation of {@code profile} (equally spaced over t ∈ [0, 1]). */
    private static double radiusAt(double[] profile, double t) {
        double x = t * (profile.length - 1);
        int i = Math.min((int) x, profile.length - 2);
        double f = x - i;
        return profile[i] * (1 - f) + profile[i + 1] * f;
    }

    private static boolean outward(double[] p, int a, int b, int c) {
        double e1x = p[3 * b] - p[3 * a], e1y = p[3 * b + 1] - p[3 * a + 1], e1z = p[3 * b + 2] - p[3 * a + 2];
        double e2x = p[3 * c] - p[3 * a], e2y = p[3 * c + 1] - p[3 * a + 1], e2z = p[3 * c + 2] - p[3 * a + 2];
        double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
        return nx * (p[3 * a] + p[3 * b] + p[3 * c]) + ny * (p[3 * a + 1] + p[3 * b + 1] + p[3 * c + 1])
                + nz * (p[3 * a + 2] + p[3 * b + 2] + p[3 * c + 2]) > 0;
    }

    private static double[] unitVector(SplittableRandom random) {
        double z = random.nextDouble(-1, 1), phi = random.nextDouble(0, TAU);
        double s = StrictMath.sqrt(1 - z * z);
        return new double[] {s * StrictMath.cos(phi), s * StrictMath.sin(phi), z};
    }
}
