package rayo.bench;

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
import rayo.scene.Scene;
import rayo.scene.SceneObject;

/**
 * What the corners in the leaves ({@link Scene.Builder#copyCornersIntoLeaves}) cost a scene
 * already loaded, the lecture-scale scene's 465k triangles:
 * <ul>
 * <li>{@code fromLoaded}: {@code loaded.toBuilder().copyCornersIntoLeaves(true).build()}, which
 *     keeps the loaded scene's trees and only copies the corners;</li>
 * <li>{@code fromScratch}: the same objects in a new builder with the option, which builds the
 *     trees again (what {@code fromLoaded} did before stop 20).</li>
 * </ul>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xmx6g"})
@Warmup(iterations = 4, time = 2)
@Measurement(iterations = 6, time = 2)
public class CornerCopyBenchmark {

    Scene loaded;

    @Setup
    public void setUp() {
        loaded = LectureFixture.scene();
    }

    @Benchmark
    public Scene fromLoaded() {
        return loaded.toBuilder().copyCornersIntoLeaves(true).build();
    }

    @Benchmark
    public Scene fromScratch() {
        Scene.Builder builder = Scene.builder().copyCornersIntoLeaves(true);
        for (SceneObject object : loaded.getObjects()) {
            builder.add(object);
        }
        return builder.build();
    }
}
