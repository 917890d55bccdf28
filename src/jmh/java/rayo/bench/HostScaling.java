package rayo.bench;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;
import rayo.geometry.Ray;
import rayo.scene.Scene;

/**
 * Diagnostic (stop 27): one query's rate on {@code THREADS} threads, timed from a wall-clock
 * instant given on the command line, so that two JVMs started together time the same seconds.
 * {@code scripts/two-process-scaling.sh} runs it alone, twice at once (two processes: only the
 * host is shared, not the heap, the JIT or the collector) and on two threads, to tell whether a
 * two-thread speed-up under 1.8× belongs to the JVM or to the host.
 * <pre>
 * java --add-modules jdk.incubator.vector -cp target/benchmarks.jar rayo.bench.HostScaling
 *      SCENE.obj RAYS.rays hitDistance|intersect|intersects THREADS START_EPOCH_MS PASSES
 * </pre>
 * Prints the median of the passes' rates in rays per second; each pass casts the whole file on
 * {@code THREADS} new threads as {@link RayBench} does (1024-ray chunks from a shared counter),
 * or, with {@code THREADS} 0, on the main thread in one loop as {@link RayBench}'s one-thread
 * passes do.
 */
public final class HostScaling {

    private HostScaling() {
    }

    /** One pass over the file: on the main thread when {@code threads} is 0, else on that many new threads. */
    private static void pass(Scene scene, Ray[] rays, RayBench.Query query, int threads, AtomicLong sink)
            throws InterruptedException {
        if (threads == 0) {
            sink.addAndGet(RayBench.cast(scene, rays, query, 0, rays.length));
        } else {
            RayBench.castOnThreads(scene, rays, query, threads, sink);
        }
    }

    /** Runs the diagnostic; see the class comment for the arguments. */
    public static void main(String[] args) throws Exception {
        if (args.length != 6) {
            throw new IllegalArgumentException("usage: HostScaling SCENE.obj RAYS.rays QUERY THREADS START_EPOCH_MS PASSES");
        }
        Scene scene = Scene.load(Path.of(args[0]));
        Ray[] rays = RayBench.readRays(Path.of(args[1]));
        RayBench.Query query = RayBench.Query.named(args[2]);
        int threads = Integer.parseInt(args[3]);
        long start = Long.parseLong(args[4]);
        int passes = Integer.parseInt(args[5]);
        AtomicLong sink = new AtomicLong();
        for (int w = 0; w < 5; w++) {
            pass(scene, rays, query, threads, sink);
        }
        long wait = start - System.currentTimeMillis();
        if (wait < 0) {
            throw new IllegalStateException("warmed up " + -wait + " ms after the start time: give a later one");
        }
        Thread.sleep(wait);
        double[] rate = new double[passes];
        for (int p = 0; p < passes; p++) {
            long t0 = System.nanoTime();
            pass(scene, rays, query, threads, sink);
            rate[p] = rays.length / ((System.nanoTime() - t0) / 1e9);
        }
        Arrays.sort(rate);
        System.out.printf(Locale.ROOT, "%s %d threads: %.4f Mrays/s (median of %d passes; checksum %d)%n", query.label, threads,
                rate[passes / 2] / 1e6, passes, sink.get() & 1);
    }
}
