package rayo.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.atomic.AtomicInteger;
import rayo.geometry.Ray;
import rayo.scene.Scene;

/**
 * Diagnostic (stop 26): one thread against two, each round three passes back to back: one
 * thread; two kept threads taking every other block of 256 rays (RayBench's split until stop
 * 26); two kept threads taking chunks of 1024 from a shared counter (embree_ref's split). Prints each
 * worker's CPU time, so a slower core shows.
 * <pre>
 * java --add-modules jdk.incubator.vector -cp target/benchmarks.jar rayo.bench.SplitScaling SCENE.obj RAYS.rays ROUNDS [any]
 * </pre>
 */
public final class SplitScaling {
    static volatile long sink;
    static final AtomicInteger NEXT = new AtomicInteger();
    static volatile boolean dynamic;

    public static void main(String[] a) throws Exception {
        Scene scene = Scene.load(Path.of(a[0]));
        Ray[] rays = RayBench.readRays(Path.of(a[1]));
        int rounds = Integer.parseInt(a[2]);
        RayBench.Query query = a.length > 3 && a[3].equals("any") ? RayBench.Query.INTERSECTS : RayBench.Query.HIT_DISTANCE;
        ThreadMXBean bean = ManagementFactory.getThreadMXBean();
        for (int w = 0; w < 5; w++) {
            sink += RayBench.cast(scene, rays, query, 0, rays.length);
        }
        CyclicBarrier go = new CyclicBarrier(3), done = new CyclicBarrier(3);
        long[] cpu = new long[2];
        for (int k = 0; k < 2; k++) {
            int first = k;
            Thread th = new Thread(() -> {
                try {
                    while (true) {
                        go.await();
                        long c0 = bean.getCurrentThreadCpuTime();
                        sink += dynamic ? RayBench.castChunks(scene, rays, query, NEXT) : blocks(scene, rays, query, first, 2);
                        cpu[first] = bean.getCurrentThreadCpuTime() - c0;
                        done.await();
                    }
                } catch (Exception e) {
                    return;
                }
            });
            th.setDaemon(true);
            th.start();
        }
        for (int r = 0; r < rounds; r++) {
            long t0 = System.nanoTime();
            sink += RayBench.cast(scene, rays, query, 0, rays.length);
            long one = System.nanoTime() - t0;
            StringBuilder line = new StringBuilder(String.format("1T %6.1f ms", one / 1e6));
            for (boolean d : new boolean[] {false, true}) {
                dynamic = d;
                NEXT.set(0);
                t0 = System.nanoTime();
                go.await();
                done.await();
                long two = System.nanoTime() - t0;
                line.append(String.format(" | %s 2T %6.1f ms %.2fx (workers' CPU %6.1f, %6.1f ms)",
                        d ? "chunks of 1024" : "every other 256", two / 1e6, (double) one / two, cpu[0] / 1e6, cpu[1] / 1e6));
            }
            System.out.println(line);
        }
    }

    /** Blocks {@code first, first + step, …} of 256 rays: RayBench's split until stop 26. */
    static long blocks(Scene s, Ray[] rays, RayBench.Query query, int first, int step) {
        long sum = 0;
        for (int b = first * 256; b < rays.length; b += step * 256) {
            sum += RayBench.cast(s, rays, query, b, Math.min(rays.length, b + 256));
        }
        return sum;
    }
}
