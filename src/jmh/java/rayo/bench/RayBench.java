package rayo.bench;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import rayo.geometry.CollisionData;
import rayo.geometry.RayBatch;
import rayo.geometry.Ray;
import rayo.math.Vector3;
import rayo.scene.Scene;

/**
 * rayo's side of {@code shared/tools/raybench}: casts raybench's ray files through a scene
 * loaded from the same OBJ, times the queries the way {@code embree_ref} times Embree's
 * (warm-up passes, then the median of timed passes over the whole file, one and two
 * threads), and writes result files in raybench's format for {@code compare_results.py}.
 *
 * <pre>
 * java -cp target/benchmarks.jar rayo.bench.RayBench [--reps N] [--warmup N] [--threads N] [--pairs N]
 *      [--result-dir DIR] [--query intersect|hitDistance|intersects|batch] [--cost] [--copy-corners]
 *      [--embree PATH/embree_ref [--embree-pairs N]] SCENE.obj RAYS.rays...
 * </pre>
 *
 * {@code --copy-corners} builds the scene with its triangles' corners copied into the tree's
 * leaves ({@link rayo.scene.Scene.Builder#copyCornersIntoLeaves}).
 *
 * For each ray file it times {@code intersect} (the full {@link CollisionData}),
 * {@code hitDistance}, {@code intersects} (any hit) and {@code batch} (closest hits through
 * {@link Scene#intersect(RayBatch)}, {@value #BATCH_SIZE} rays a batch; a camera set that
 * raybench's {@code *.rays.json} beside it describes as an image is taken in tiles of 8 × 8
 * pixels, as a renderer would trace it, and its batch answers are checked against the single
 * rays'), on one thread and on
 * {@code --threads} threads (each takes the next 1024 rays from a shared counter until none are
 * left, as {@code embree_ref} splits the work; until stop 26 thread {@code k} took every k-th
 * block of 256, which left a pass waiting on whichever core the host ran slower), then the speed-up
 * again from {@code --pairs} back-to-back pairs of passes ({@code paired}: the median and range
 * of the pairs' ratios, which a shared machine's drift disturbs less), and writes
 * {@code NAME.rayo.result} (closest hit: t, object, triangle) beside the rays or in the result
 * folder ({@code --query} times that query alone and writes no result). With {@code --cost} it only reports the work per ray ({@link Scene#traversalCost}:
 * boxes and primitives tested), which the machine's load does not change. Rays are built once, before timing, as a renderer holds its rays.
 *
 * <p>With {@code --embree}, each ray file is also timed against Embree in interleaved pairs
 * ({@link EmbreePairs}): the ratio to Embree from passes seconds apart, not minutes.
 */
public final class RayBench {

    /** The rays a thread takes at a time from the shared counter: {@code embree_ref}'s {@code kChunk}. */
    static final int CHUNK = 1024;
    /** The rays of one batch of the batch query: a tile of 8 × 8 pixels (the library's packet size). */
    static final int BATCH_SIZE = 64;

    private RayBench() {
    }

    /** Runs the benchmark; see the class comment for the arguments. */
    public static void main(String[] args) throws Exception {
        int reps = 5, warmup = 3, threads = 2, pairs = 9, embreePairs = 9;
        Path embree = null;
        boolean costOnly = false, copyCorners = false;
        String only = null;
        Path resultDir = null;
        List<String> files = new ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--reps" -> reps = count(args, ++i, 1);
                case "--pairs" -> pairs = count(args, ++i, 1);
                case "--warmup" -> warmup = count(args, ++i, 0);
                case "--threads" -> threads = count(args, ++i, 1);
                case "--result-dir" -> resultDir = Path.of(value(args, ++i));
                case "--cost" -> costOnly = true;
                case "--copy-corners" -> copyCorners = true;
                case "--query" -> only = value(args, ++i);
                case "--embree" -> embree = Path.of(value(args, ++i));
                case "--embree-pairs" -> embreePairs = count(args, ++i, 1);
                default -> files.add(args[i]);
            }
        }
        if (files.size() < 2) {
            System.err.println("usage: RayBench [--reps N] [--warmup N] [--threads N] [--pairs N] [--result-dir DIR]"
                    + " [--query Q] [--cost] [--copy-corners] [--embree PATH [--embree-pairs N]] SCENE.obj RAYS...");
            System.exit(2);
        }
        if (only != null) {
            Query.named(only); // refuses an unknown name before the scene is loaded
        }
        if (embree != null && !Files.isExecutable(embree)) {
            throw new IllegalArgumentException("--embree " + embree + ": not an executable file (build it with"
                    + " ../shared/tools/raybench/build.sh)");
        }
        long t0 = System.nanoTime();
        Scene loaded = Scene.load(Path.of(files.get(0)));
        Scene scene = copyCorners ? loaded.toBuilder().copyCornersIntoLeaves(true).build() : loaded;
        System.out.printf(Locale.ROOT, "scene %s: %d objects, %d triangles, loaded and built in %.0f ms (java %s)%n",
                files.get(0), scene.getObjectCount(), scene.getTriangleCount(), (System.nanoTime() - t0) / 1e6,
                System.getProperty("java.version"));
        // The JVM's flags (the heap's size and pages change the rates; stop 31's huge pages).
        System.out.println("jvm: " + String.join(" ", ManagementFactory.getRuntimeMXBean().getInputArguments()));
        System.out.println("walk: " + rayo.geometry.Acceleration.describe()
                + (scene.copiesCornersIntoLeaves() ? "; corners copied into the leaves" : ""));
        for (String file : files.subList(1, files.size())) {
            Path path = Path.of(file);
            Ray[] rays = readRays(path);
            String name = path.getFileName().toString().replaceFirst("\\.rays$", "");
            System.out.printf(Locale.ROOT, "rays %s: %d%n", path.getFileName(), rays.length);
            Ray[] tiled = inTiles(path, rays);
            if (tiled != rays) {
                System.out.printf(Locale.ROOT, "  batch query: the rays in tiles of 8 x 8 pixels of %s%n",
                        Arrays.toString(imageOf(path)));
            }
            if (costOnly) {
                long work = 0, anyHit = 0;
                for (Ray ray : rays) {
                    work += scene.traversalCost(ray);
                    anyHit += scene.occlusionCost(ray);
                }
                System.out.printf(Locale.ROOT, "  traversal cost: %.2f box and primitive tests per ray (any hit: %.2f)%n",
                        (double) work / rays.length, (double) anyHit / rays.length);
                continue;
            }
            double[] t = new double[rays.length];
            int[] object = new int[rays.length];
            int[] triangle = new int[rays.length];
            for (Query query : Query.values()) {
                if (only != null && !only.equals(query.label)) {
                    continue;
                }
                Ray[] cast = query == Query.BATCH ? tiled : rays;
                double one = rate(scene, cast, query, 1, warmup, reps);
                double cpu = lastCpuRate;
                double two = rate(scene, cast, query, threads, Math.max(1, warmup / 2), reps);
                double[] paired = pairedScaling(scene, cast, query, threads, pairs);
                System.out.printf(Locale.ROOT, "  %-12s 1T %6.2f Mrays/s (CPU time %6.2f) | %dT %6.2f Mrays/s (%.2fx)"
                        + " | paired %.2fx (%.2f .. %.2f)%n", query.label, one / 1e6, cpu / 1e6, threads, two / 1e6,
                        two / one, paired[0], paired[1], paired[2]);
                if (query == Query.BATCH) {
                    System.out.println("  batch answers against single rays: " + batchDifferences(scene, tiled)
                            + " rays differ");
                }
            }
            if (embree != null) {
                EmbreePairs.run(embree, Path.of(files.get(0)), path, embreePairs,
                        query -> rate(scene, query == Query.BATCH ? tiled : rays, query, 1, 1, 1));
            }
            if (only != null) {
                continue;
            }
            // The result file, from one untimed closest-hit pass.
            for (int i = 0; i < rays.length; i++) {
                CollisionData hit = scene.intersect(rays[i]);
                t[i] = hit.isHit() ? hit.getT() : Double.POSITIVE_INFINITY;
                object[i] = hit.isHit() ? hit.getObjectIndex() : -1;
                triangle[i] = hit.isHit() ? hit.getTriangleIndex() : -1;
            }
            Path dir = resultDir == null ? path.toAbsolutePath().getParent() : Files.createDirectories(resultDir);
            Path out = dir.resolve(name + ".rayo.result");
            writeResults(out, t, object, triangle);
            System.out.println("  wrote " + out);
        }
    }

    /** The value after option {@code args[i − 1]}. */
    private static String value(String[] args, int i) {
        if (i >= args.length) {
            throw new IllegalArgumentException(args[i - 1] + " needs a value");
        }
        return args[i];
    }

    /** The whole number of at least {@code min} after option {@code args[i − 1]}. */
    private static int count(String[] args, int i, int min) {
        String text = value(args, i);
        try {
            int n = Integer.parseInt(text);
            if (n >= min) {
                return n;
            }
        } catch (NumberFormatException e) {
            // reported below, with the option's name
        }
        throw new IllegalArgumentException(args[i - 1] + " needs a whole number of at least " + min + ", not '" + text
                + "'");
    }

    enum Query {
        INTERSECT("intersect"), HIT_DISTANCE("hitDistance"), INTERSECTS("intersects"), BATCH("batch");

        final String label;

        Query(String label) {
            this.label = label;
        }

        /** The query of this label, as the command lines name it. */
        static Query named(String label) {
            for (Query query : values()) {
                if (query.label.equals(label)) {
                    return query;
                }
            }
            throw new IllegalArgumentException("the query must be intersect, hitDistance, intersects or batch, not "
                    + label);
        }
    }

    /** The rate of the last one-thread {@link #rate} by this thread's CPU time, which other processes' load disturbs less. */
    private static double lastCpuRate;

    /**
     * Rays per second, the median of {@code reps} timed passes after {@code warmup} untimed ones;
     * for one thread also by CPU time ({@link #lastCpuRate}).
     */
    private static double rate(Scene scene, Ray[] rays, Query query, int threads, int warmup, int reps)
            throws InterruptedException {
        double[] seconds = new double[reps];
        double[] cpuSeconds = new double[reps];
        java.lang.management.ThreadMXBean bean = java.lang.management.ManagementFactory.getThreadMXBean();
        for (int pass = -warmup; pass < reps; pass++) {
            long start = System.nanoTime();
            long cpuStart = bean.getCurrentThreadCpuTime();
            AtomicLong sink = new AtomicLong();
            if (threads == 1) {
                sink.addAndGet(cast(scene, rays, query, 0, rays.length));
            } else {
                castOnThreads(scene, rays, query, threads, sink);
            }
            long elapsed = System.nanoTime() - start;
            long cpuElapsed = bean.getCurrentThreadCpuTime() - cpuStart;
            if (sink.get() == Long.MIN_VALUE) {
                System.out.print("");
            }
            if (pass >= 0) {
                seconds[pass] = elapsed / 1e9;
                cpuSeconds[pass] = cpuElapsed / 1e9;
            }
        }
        Arrays.sort(seconds);
        Arrays.sort(cpuSeconds);
        if (threads == 1) {
            lastCpuRate = rays.length / cpuSeconds[reps / 2];
        }
        return rays.length / seconds[reps / 2];
    }

    /**
     * The {@code threads}-thread speed-up measured in {@code pairs} back-to-back pairs of passes
     * (one thread, then {@code threads}), each pair's ratio of times taken on its own: the median
     * and the range of those ratios. The two rates above are medians of passes seconds or
     * minutes apart, and on a shared machine whose speed drifts between them their quotient
     * moved from 1.2× to 2.5× between runs (stop 14); a pair's two passes see nearly the same
     * machine.
     */
    private static double[] pairedScaling(Scene scene, Ray[] rays, Query query, int threads, int pairs)
            throws InterruptedException {
        double[] ratio = new double[pairs];
        for (int p = 0; p < pairs; p++) {
            long start = System.nanoTime();
            long sum = cast(scene, rays, query, 0, rays.length);
            long one = System.nanoTime() - start;
            AtomicLong sink = new AtomicLong(sum);
            start = System.nanoTime();
            castOnThreads(scene, rays, query, threads, sink);
            long many = System.nanoTime() - start;
            if (sink.get() == Long.MIN_VALUE) {
                System.out.print("");
            }
            ratio[p] = (double) one / many;
        }
        Arrays.sort(ratio);
        return new double[] {ratio[pairs / 2], ratio[0], ratio[pairs - 1]};
    }

    /**
     * Casts all the rays on {@code threads} new threads, each taking the next {@value #CHUNK}
     * rays from a shared counter until none are left (so a thread on a core the host runs slower
     * takes fewer); adds their checksums to {@code sink}.
     */
    static void castOnThreads(Scene scene, Ray[] rays, Query query, int threads, AtomicLong sink)
            throws InterruptedException {
        Thread[] workers = new Thread[threads];
        AtomicInteger next = new AtomicInteger();
        for (int k = 0; k < threads; k++) {
            workers[k] = new Thread(() -> sink.addAndGet(castChunks(scene, rays, query, next)));
            workers[k].start();
        }
        for (Thread worker : workers) {
            worker.join();
        }
    }

    /** Casts the next {@value #CHUNK} rays from {@code next} until none are left (one worker's share); returns a checksum. */
    static long castChunks(Scene scene, Ray[] rays, Query query, AtomicInteger next) {
        long sum = 0;
        for (int start; (start = next.getAndAdd(CHUNK)) < rays.length; ) {
            sum += cast(scene, rays, query, start, Math.min(rays.length, start + CHUNK));
        }
        return sum;
    }

    /**
     * Casts rays {@code start .. end − 1}; returns a checksum so nothing is dead code. The batch
     * query hands them to {@link Scene#intersect(RayBatch)} {@value #BATCH_SIZE} at a time, as a
     * renderer would hand it a tile, filling the batch inside the timing.
     */
    static long cast(Scene scene, Ray[] rays, Query query, int start, int end) {
        long sum = 0;
        if (query == Query.BATCH) {
            RayBatch batch = new RayBatch(BATCH_SIZE);
            for (int from = start; from < end; from += BATCH_SIZE) {
                batch.clear();
                for (int i = from, last = Math.min(end, from + BATCH_SIZE); i < last; i++) {
                    batch.add(rays[i]);
                }
                scene.intersect(batch);
                for (int i = 0; i < batch.size(); i++) {
                    sum += batch.getTriangleIndex(i);
                }
            }
            return sum;
        }
        for (int i = start; i < end; i++) {
            switch (query) {
                case INTERSECT -> {
                    CollisionData hit = scene.intersect(rays[i]);
                    sum += hit.isHit() ? hit.getTriangleIndex() : -1;
                }
                case HIT_DISTANCE -> sum += Double.doubleToRawLongBits(scene.hitDistance(rays[i]));
                case INTERSECTS -> sum += scene.intersects(rays[i]) ? 1 : 0;
                default -> throw new AssertionError(query);
            }
        }
        return sum;
    }

    /**
     * The rays that {@code *.rays.json} beside {@code path} (raybench's description of its sets)
     * names as its camera set, row-major {@code width × height}: in tiles of 8 × 8 pixels, left
     * to right and top to bottom (a tile at the image's edge is cut short), made anew in that
     * order, as a renderer that traces tiles makes its rays, so that they lie in memory in the
     * order they are cast; otherwise {@code rays} itself.
     */
    static Ray[] inTiles(Path path, Ray[] rays) throws IOException {
        int[] image = imageOf(path);
        if (image == null || (long) image[0] * image[1] != rays.length) {
            return rays;
        }
        int width = image[0], height = image[1], k = 0;
        Ray[] tiled = new Ray[rays.length];
        for (int ty = 0; ty < height; ty += 8) {
            for (int tx = 0; tx < width; tx += 8) {
                for (int y = ty; y < Math.min(height, ty + 8); y++) {
                    for (int x = tx; x < Math.min(width, tx + 8); x++) {
                        Ray ray = rays[y * width + x];
                        tiled[k++] = new Ray(ray.getPosition(), ray.getDirection(), ray.getMaxDistance());
                    }
                }
            }
        }
        return tiled;
    }

    /** The {@code {width, height}} of the camera set that a {@code *.rays.json} beside {@code path} names as {@code path}'s, or null. */
    static int[] imageOf(Path path) throws IOException {
        Path dir = path.toAbsolutePath().getParent();
        try (var listing = Files.newDirectoryStream(dir, "*.rays.json")) {
            for (Path json : listing) {
                JsonNode primary = new ObjectMapper().readTree(json.toFile()).path("primary");
                if (primary.path("file").asText("").equals(path.getFileName().toString())
                        && primary.path("width").isInt() && primary.path("height").isInt()) {
                    return new int[] {primary.get("width").asInt(), primary.get("height").asInt()};
                }
            }
        }
        return null;
    }

    /**
     * How many of {@code rays}' batch answers ({@link Scene#intersect(RayBatch)}, {@value #BATCH_SIZE}
     * a batch) differ from the single rays' ({@link Scene#intersect(Ray)}) in {@code t}, object,
     * triangle or barycentrics.
     */
    static long batchDifferences(Scene scene, Ray[] rays) {
        RayBatch batch = new RayBatch(BATCH_SIZE);
        long differ = 0;
        for (int from = 0; from < rays.length; from += BATCH_SIZE) {
            batch.clear();
            for (int i = from; i < Math.min(rays.length, from + BATCH_SIZE); i++) {
                batch.add(rays[i]);
            }
            scene.intersect(batch);
            for (int i = 0; i < batch.size(); i++) {
                CollisionData single = scene.intersect(rays[from + i]);
                boolean same = single.isHit() == batch.isHit(i);
                if (same && single.isHit()) {
                    CollisionData batched = scene.collisionData(batch, i);
                    same = Double.compare(single.getT(), batch.getT(i)) == 0
                            && single.getObjectIndex() == batch.getObjectIndex(i)
                            && single.getTriangleIndex() == batch.getTriangleIndex(i)
                            && single.getPoint().equals(batched.getPoint())
                            && single.getNormal().equals(batched.getNormal());
                }
                differ += same ? 0 : 1;
            }
        }
        return differ;
    }

    /** raybench's rays: 7 little-endian doubles per ray, {@code ox oy oz dx dy dz tmax}. */
    /**
     * The numbers of {@code rays}, seven a ray as raybench's files hold them
     * ({@code ox oy oz dx dy dz tMax}), for filling a batch without its {@link Ray} objects
     * ({@link RayBatch#add(double, double, double, double, double, double, double)}).
     */
    static double[] numbers(Ray[] rays) {
        double[] numbers = new double[7 * rays.length];
        for (int i = 0; i < rays.length; i++) {
            Vector3 o = rays[i].getPosition(), d = rays[i].getDirection();
            int at = 7 * i;
            numbers[at] = o.x();
            numbers[at + 1] = o.y();
            numbers[at + 2] = o.z();
            numbers[at + 3] = d.x();
            numbers[at + 4] = d.y();
            numbers[at + 5] = d.z();
            numbers[at + 6] = rays[i].getMaxDistance();
        }
        return numbers;
    }

    static Ray[] readRays(Path path) throws IOException {
        ByteBuffer bytes = ByteBuffer.wrap(Files.readAllBytes(path)).order(ByteOrder.LITTLE_ENDIAN);
        int n = bytes.remaining() / 56;
        Ray[] rays = new Ray[n];
        for (int i = 0; i < n; i++) {
            double ox = bytes.getDouble(), oy = bytes.getDouble(), oz = bytes.getDouble();
            double dx = bytes.getDouble(), dy = bytes.getDouble(), dz = bytes.getDouble();
            double tmax = bytes.getDouble();
            rays[i] = new Ray(new Vector3(ox, oy, oz), new Vector3(dx, dy, dz), tmax);
        }
        return rays;
    }

    /** raybench's results: per ray 16 little-endian bytes, t, object, triangle. */
    static void writeResults(Path path, double[] t, int[] object, int[] triangle) throws IOException {
        ByteBuffer out = ByteBuffer.allocate(16 * t.length).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < t.length; i++) {
            out.putDouble(t[i]).putInt(object[i]).putInt(triangle[i]);
        }
        out.flip();
        try (FileChannel channel = FileChannel.open(path, StandardOpenOption.CREATE, StandardOpenOption.WRITE,
                StandardOpenOption.TRUNCATE_EXISTING)) {
            while (out.hasRemaining()) {
                channel.write(out);
            }
        }
    }
}
