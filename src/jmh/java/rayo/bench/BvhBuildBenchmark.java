package rayo.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import rayo.geometry.Mesh;
import rayo.geometry.Primitive;
import rayo.math.Transform;
import rayo.math.Vector3;
import rayo.scene.Scene;
import rayo.scene.SceneObject;

/**
 * The time to build the hierarchies of the lecture-scale scene's 465k triangles, from the
 * flat arrays the OBJ reader produces (copied out of the loaded meshes in {@code @Setup}).
 *
 * <ul>
 * <li>{@code objects}: the scene as it is, 1278 meshes placed as they are, over whose
 *     triangles {@link Scene} builds one tree (the meshes build none of their own);</li>
 * <li>{@code single}: all the triangles as one mesh, one BVH of 465k leaves' worth — the
 *     harder build, the one the target names.</li>
 * </ul>
 * The {@code Mesh} constructor also copies its arrays and flags degenerate triangles; that
 * is included, it is part of making a mesh.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xmx4g"})
@Warmup(iterations = 5, time = 2)
@Measurement(iterations = 8, time = 2)
public class BvhBuildBenchmark {

    @Param({"objects", "single"})
    String layout;

    List<double[]> positions = new ArrayList<>();
    List<int[]> triangles = new ArrayList<>();
    List<Transform> transforms = new ArrayList<>();

    @Setup
    public void setUp() {
        Scene scene = LectureFixture.scene();
        List<Mesh> meshes = new ArrayList<>();
        for (SceneObject object : scene.getObjects()) {
            if (object.primitive() instanceof Mesh mesh) {
                meshes.add(mesh);
            }
        }
        if (layout.equals("objects")) {
            for (Mesh mesh : meshes) {
                add(List.of(mesh));
            }
        } else {
            add(meshes);
        }
    }

    /** The arrays of {@code meshes} put together as one mesh, in world space. */
    private void add(List<Mesh> meshes) {
        int vertices = 0, tris = 0;
        for (Mesh m : meshes) {
            vertices += m.getVertexCount();
            tris += m.getTriangleCount();
        }
        double[] p = new double[3 * vertices];
        int[] t = new int[3 * tris];
        int v0 = 0, k = 0;
        for (Mesh m : meshes) {
            Transform placement = meshes.size() == 1 ? Transform.identity() : m.getTransform();
            for (int v = 0; v < m.getVertexCount(); v++) {
                Vector3 x = placement.transformPoint(m.getVertex(v));
                p[3 * (v0 + v)] = x.x();
                p[3 * (v0 + v) + 1] = x.y();
                p[3 * (v0 + v) + 2] = x.z();
            }
            for (int i = 0; i < m.getTriangleCount(); i++) {
                for (int c = 0; c < 3; c++) {
                    t[k++] = v0 + m.getTriangleVertex(i, c);
                }
            }
            v0 += m.getVertexCount();
        }
        positions.add(p);
        triangles.add(t);
        transforms.add(meshes.size() == 1 ? meshes.get(0).getTransform() : Transform.identity());
    }

    @Benchmark
    public Scene build() {
        Scene.Builder builder = Scene.builder();
        for (int i = 0; i < positions.size(); i++) {
            Primitive mesh = new Mesh(positions.get(i), triangles.get(i), null, null, transforms.get(i));
            builder.add(mesh);
        }
        return builder.build();
    }
}
