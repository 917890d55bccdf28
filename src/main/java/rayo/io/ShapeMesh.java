package rayo.io;

import java.util.Arrays;

/**
 * A shape being tessellated for {@link LectureScene}: vertices with position, normal and UV
 * (one index for all three, as the generator builds them), and polygonal faces listed
 * counter-clockwise seen from outside. Arithmetic uses {@link StrictMath} only, so the
 * same shape comes out bit for bit on every JVM.
 */
final class ShapeMesh {

    double[] positions = new double[3 * 64];
    double[] normals = new double[3 * 64];
    double[] uvs = new double[2 * 64];
    int vertexCount;

    int[] corners = new int[256];
    int cornerCount;
    int[] faceSizes = new int[64];
    int faceCount;

    /** Adds a vertex and returns its 0-based index. */
    int vertex(double x, double y, double z, double nx, double ny, double nz, double u, double v) {
        if (3 * vertexCount + 3 > positions.length) {
            positions = Arrays.copyOf(positions, 2 * positions.length);
            normals = Arrays.copyOf(normals, 2 * normals.length);
            uvs = Arrays.copyOf(uvs, 2 * uvs.length);
        }
        int i = vertexCount++;
        positions[3 * i] = x;
        positions[3 * i + 1] = y;
        positions[3 * i + 2] = z;
        normals[3 * i] = nx;
        normals[3 * i + 1] = ny;
        normals[3 * i + 2] = nz;
        uvs[2 * i] = u;
        uvs[2 * i + 1] = v;
        return i;
    }

    void triangle(int a, int b, int c) {
        polygon(a, b, c);
    }

    void quad(int a, int b, int c, int d) {
        polygon(a, b, c, d);
    }

    /** A face of any number (≥ 3) of vertices, counter-clockwise seen from outside. */
    void polygon(int... vertices) {
        if (cornerCount + vertices.length > corners.length) {
            corners = Arrays.copyOf(corners, 2 * corners.length + vertices.length);
        }
        if (faceCount == faceSizes.length) {
            faceSizes = Arrays.copyOf(faceSizes, 2 * faceSizes.length);
        }
        System.arraycopy(vertices, 0, corners, cornerCount, vertices.length);
        cornerCount += vertices.length;
        faceSizes[faceCount++] = vertices.length;
    }

    /** Triangles after fan triangulation: Σ (size − 2). */
    int triangleCount() {
        int count = 0;
        for (int f = 0; f < faceCount; f++) {
            count += faceSizes[f] - 2;
        }
        return count;
    }

    /**
     * Replaces every vertex normal by the area-weighted normal {@code Σ (b − a) × (c − a)} over
     * the fan triangles around it, accumulated per {@code slot[v]} (vertices sharing a slot, such
     * as the two copies of a UV seam, get the same normal), normalised. A zero sum gives +Z.
     */
    void areaWeightedNormals(int[] slot, int slots) {
        double[] sum = new double[3 * slots];
        int c = 0;
        for (int f = 0; f < faceCount; f++) {
            int n = faceSizes[f];
            for (int k = 1; k < n - 1; k++) {
                int a = corners[c], b = corners[c + k], d = corners[c + k + 1];
                double[] p = positions;
                double e1x = p[3 * b] - p[3 * a], e1y = p[3 * b + 1] - p[3 * a + 1], e1z = p[3 * b + 2] - p[3 * a + 2];
                double e2x = p[3 * d] - p[3 * a], e2y = p[3 * d + 1] - p[3 * a + 1], e2z = p[3 * d + 2] - p[3 * a + 2];
                double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
                for (int v : new int[] {a, b, d}) {
                    int s = 3 * slot[v];
                    sum[s] += nx;
                    sum[s + 1] += ny;
                    sum[s + 2] += nz;
                }
            }
            c += n;
        }
        for (int v = 0; v < vertexCount; v++) {
            int s = 3 * slot[v];
            double x = sum[s], y = sum[s + 1], z = sum[s + 2];
            double length = StrictMath.sqrt(x * x + y * y + z * z);
            if (length > 0) {
                normals[3 * v] = x / length;
                normals[3 * v + 1] = y / length;
                normals[3 * v + 2] = z / length;
            } else {
                normals[3 * v] = 0;
                normals[3 * v + 1] = 0;
                normals[3 * v + 2] = 1;
            }
        }
    }

    /** Moves every vertex by {@code (dx, dy, dz)} after turning it by {@code angle} about Z. */
    void place(double angle, double dx, double dy, double dz) {
        double cos = StrictMath.cos(angle), sin = StrictMath.sin(angle);
        for (int v = 0; v < vertexCount; v++) {
            double x = positions[3 * v], y = positions[3 * v + 1];
            positions[3 * v] = cos * x - sin * y + dx;
            positions[3 * v + 1] = sin * x + cos * y + dy;
            positions[3 * v + 2] += dz;
            double nx = normals[3 * v], ny = normals[3 * v + 1];
            normals[3 * v] = cos * nx - sin * ny;
            normals[3 * v + 1] = sin * nx + cos * ny;
        }
    }
}
