package rayo.geometry;


/** Meshes the BVH and scene tests share: a UV sphere and a height-field grid. */
public final class TestMeshes {

    /** Heights of a grid: {@code z(i, j)} at vertex column {@code i}, row {@code j}. */
    @FunctionalInterface
    public interface Height {
        double at(int i, int j);
    }

    private TestMeshes() {
    }

    /**
     * A UV sphere of {@code rings × segments} quads (two triangles each), counter-clockwise
     * seen from outside; the pole rows are degenerate (repeated positions), kept and flagged.
     */
    public static Mesh sphere(int rings, int segments, double radius) {
        int vertices = (rings + 1) * (segments + 1);
        double[] p = new double[3 * vertices];
        for (int i = 0; i <= rings; i++) {
            double theta = Math.PI * i / rings;
            for (int j = 0; j <= segments; j++) {
                double phi = 2 * Math.PI * j / segments;
                int v = 3 * (i * (segments + 1) + j);
                p[v] = radius * Math.sin(theta) * Math.cos(phi);
                p[v + 1] = radius * Math.sin(theta) * Math.sin(phi);
                p[v + 2] = radius * Math.cos(theta);
            }
        }
        return new Mesh(p, quads(rings, segments));
    }

    /** An {@code n × n} grid of unit squares over {@code [0, n]²}, vertex {@code (i, j)} at height {@code z(i, j)}. */
    public static Mesh grid(int n, Height z) {
        double[] p = new double[3 * (n + 1) * (n + 1)];
        for (int i = 0; i <= n; i++) {
            for (int j = 0; j <= n; j++) {
                int v = 3 * (i * (n + 1) + j);
                p[v] = i;
                p[v + 1] = j;
                p[v + 2] = z.at(i, j);
            }
        }
        return new Mesh(p, quads(n, n));
    }

    /** Two triangles per cell of a {@code rows × columns} lattice of {@code (rows + 1)(columns + 1)} vertices. */
    private static int[] quads(int rows, int columns) {
        int[] t = new int[6 * rows * columns];
        int k = 0;
        for (int i = 0; i < rows; i++) {
            for (int j = 0; j < columns; j++) {
                int a = i * (columns + 1) + j, b = a + columns + 1;
                t[k++] = a; t[k++] = b; t[k++] = a + 1;
                t[k++] = a + 1; t[k++] = b; t[k++] = b + 1;
            }
        }
        return t;
    }
}
