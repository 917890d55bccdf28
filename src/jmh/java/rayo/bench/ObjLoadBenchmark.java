package rayo.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import rayo.geometry.Mesh;
import rayo.io.LectureScene;
import rayo.io.ObjModel;
import rayo.io.ObjObject;
import rayo.io.ObjReader;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * Loading the lecture-scale OBJ file ({@link LectureScene}: 1278 objects, 465,084 triangles,
 * 29.1 MB), one whole file per operation, in milliseconds.
 *
 * <ul>
 * <li>{@code load}: {@code ObjReader.read(path)}, the whole job: read the file, parse,
 *     de-index, smooth normals for the objects without {@code vn}, build every {@code Mesh}.</li>
 * <li>{@code loadFlat}: the same with {@link ObjReader.Normals#FLAT}.</li>
 * <li>{@code loadFromMemory}: from the bytes already in memory, so without the disk read.</li>
 * <li>{@code readBytes}: {@code Files.readAllBytes} alone (from the page cache), the floor.</li>
 * <li>{@code meshConstructors}: only the {@code Mesh} constructors on the same arrays
 *     (positions, triangles, a normal per vertex; copied, normals normalised, degenerate
 *     triangles found, bounds), to show the share of the load that is not the reader's.</li>
 * </ul>
 *
 * The file is generated in {@code @Setup} if missing ({@code scenes/lecture/lecture.obj},
 * relative to the working directory, or the path in {@code -Drayo.lecture=...}).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xmx2g"})
@Warmup(iterations = 5, time = 2)
@Measurement(iterations = 10, time = 2)
public class ObjLoadBenchmark {

    private Path file;
    private byte[] content;
    private final List<double[]> positions = new ArrayList<>();
    private final List<int[]> triangles = new ArrayList<>();
    private final List<double[]> normals = new ArrayList<>();

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        file = Path.of(System.getProperty("rayo.lecture", LectureScene.DEFAULT_FILE.toString()));
        if (LectureScene.ensure(file)) {
            System.out.println("generated " + file);
        }
        content = Files.readAllBytes(file);
        ObjModel model = ObjReader.read(file);
        if (model.objects().size() != LectureScene.OBJECTS) {
            throw new IllegalStateException(file + " has " + model.objects().size() + " objects, not "
                    + LectureScene.OBJECTS + ": delete it to regenerate");
        }
        // The same arrays again, from the public API, for the Mesh constructor alone.
        for (ObjObject object : model.objects()) {
            Mesh mesh = object.mesh();
            double[] p = new double[3 * mesh.getVertexCount()];
            double[] n = new double[p.length];
            for (int v = 0; v < mesh.getVertexCount(); v++) {
                Vector3 q = mesh.getVertex(v);
                p[3 * v] = q.x();
                p[3 * v + 1] = q.y();
                p[3 * v + 2] = q.z();
                n[3 * v + 2] = 1;
            }
            int[] t = new int[3 * mesh.getTriangleCount()];
            for (int i = 0; i < t.length; i++) {
                t[i] = mesh.getTriangleVertex(i / 3, i % 3);
            }
            positions.add(p);
            triangles.add(t);
            normals.add(n);
        }
        System.out.printf("%s: %d bytes, %d objects, %d triangles%n", file, content.length, model.objects().size(),
                model.getTriangleCount());
    }

    @Benchmark
    public ObjModel load() throws IOException {
        return ObjReader.read(file);
    }

    @Benchmark
    public ObjModel loadFlat() throws IOException {
        return ObjReader.read(file, ObjReader.Normals.FLAT);
    }

    @Benchmark
    public ObjModel loadFromMemory() throws IOException {
        return ObjReader.read(content, file.toString(), ObjReader.Normals.SMOOTH);
    }

    @Benchmark
    public byte[] readBytes() throws IOException {
        return Files.readAllBytes(file);
    }

    @Benchmark
    public Mesh[] meshConstructors() {
        Mesh[] meshes = new Mesh[positions.size()];
        for (int i = 0; i < meshes.length; i++) {
            meshes[i] = new Mesh(positions.get(i), triangles.get(i), normals.get(i), null, Transform.identity());
        }
        return meshes;
    }
}
