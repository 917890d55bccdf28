package rayo.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import rayo.geometry.CollisionData;
import rayo.geometry.Ray;
import rayo.geometry.RayBatch;
import rayo.scene.Scene;

/**
 * One build's side of {@link BuildComparison}: a scene and its ray sets, loaded by that
 * build's own class loader, and single timed passes over a set. Public only for reflection.
 */
public final class PassRunner {

    /** The rays per batch of the batch queries: a 16 × 16 tile's worth. */
    public static final int BATCH = 256;

    private final Scene scene;
    private final Ray[][] sets;
    /** The same rays as numbers, seven a ray ({@link RayBench#numbers}). */
    private final double[][] numbers;
    private final RayBatch batch = new RayBatch(BATCH);

    /**
     * Loads {@code obj} and the raybench ray files, and runs one query of each kind, so that
     * the walk's classes are initialised while the caller's system properties are set; with
     * {@code -Drayo.bench.copyCorners=true} the scene is built with its corners copied into the
     * leaves ({@link Scene.Builder#copyCornersIntoLeaves}).
     *
     * @throws java.io.IOException if a file cannot be read
     */
    public PassRunner(String obj, String[] rayFiles) throws java.io.IOException {
        Scene loaded = Scene.load(Path.of(obj));
        scene = Boolean.getBoolean("rayo.bench.copyCorners") ? loaded.toBuilder().copyCornersIntoLeaves(true).build()
                : loaded;
        sets = new Ray[rayFiles.length][];
        numbers = new double[rayFiles.length][];
        for (int i = 0; i < rayFiles.length; i++) {
            sets[i] = RayBench.readRays(Path.of(rayFiles[i]));
            numbers[i] = RayBench.numbers(sets[i]);
        }
        Ray first = sets[0][0];
        if (scene.intersect(first).isHit() != scene.intersects(first)) {
            throw new IllegalStateException("closest and any hit disagree on the first ray");
        }
    }

    /** The number of rays of set {@code set}. */
    public int size(int set) {
        return sets[set].length;
    }

    /**
     * This thread's CPU nanoseconds for one pass over set {@code set} with {@code query}
     * ({@code "hitDistance"}, {@code "intersects"} or {@code "intersect"}; or
     * {@code "hitDistanceTwice"}, {@code "intersectsTwice"}: each ray cast twice in a row; or
     * {@code "hitDistanceBatch"}, {@code "intersectsBatch"}: the rays {@value #BATCH} at a time
     * through {@code Scene.intersect(RayBatch)} and {@code Scene.intersects(RayBatch)}; or
     * {@code "hitDistanceNumbers"}, {@code "intersectsNumbers"}: the same, each batch filled
     * from the rays' numbers instead of their {@code Ray} objects).
     */
    public long pass(int set, String query) {
        ThreadMXBean bean = ManagementFactory.getThreadMXBean();
        long start = bean.getCurrentThreadCpuTime();
        long sum = 0;
        if (query.endsWith("Batch") || query.endsWith("Numbers")) {
            boolean anyHit = query.startsWith("intersects"), fromNumbers = query.endsWith("Numbers");
            Ray[] rays = sets[set];
            double[] r = numbers[set];
            for (int first = 0; first < rays.length; first += BATCH) {
                batch.clear();
                for (int i = first, end = Math.min(rays.length, first + BATCH); i < end; i++) {
                    if (fromNumbers) {
                        int at = 7 * i;
                        batch.add(r[at], r[at + 1], r[at + 2], r[at + 3], r[at + 4], r[at + 5], r[at + 6]);
                    } else {
                        batch.add(rays[i]);
                    }
                }
                if (anyHit) {
                    scene.intersects(batch);
                } else {
                    scene.intersect(batch);
                }
                for (int i = 0; i < batch.size(); i++) {
                    sum += batch.isHit(i) ? batch.getTriangleIndex(i) : -1;
                }
            }
            long elapsed = bean.getCurrentThreadCpuTime() - start;
            return sum == Long.MIN_VALUE ? -elapsed : elapsed;
        }
        for (Ray ray : sets[set]) {
            switch (query) {
                case "intersect" -> {
                    CollisionData hit = scene.intersect(ray);
                    sum += hit.isHit() ? hit.getTriangleIndex() : -1;
                }
                case "hitDistance" -> sum += Double.doubleToRawLongBits(scene.hitDistance(ray));
                case "intersects" -> sum += scene.intersects(ray) ? 1 : 0;
                // Each ray cast twice in a row: the second cast finds its nodes and triangles in the
                // cache, so (twice − once) is a ray's cost without waiting on memory.
                case "hitDistanceTwice" -> sum += Double.doubleToRawLongBits(scene.hitDistance(ray))
                        + Double.doubleToRawLongBits(scene.hitDistance(ray));
                case "intersectsTwice" -> sum += (scene.intersects(ray) ? 1 : 0) + (scene.intersects(ray) ? 1 : 0);
                default -> throw new IllegalArgumentException("no query " + query);
            }
        }
        long elapsed = bean.getCurrentThreadCpuTime() - start;
        return sum == Long.MIN_VALUE ? -elapsed : elapsed; // (the sum is used, so no pass is dead code)
    }
}
