package rayo.bench;

import java.io.File;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Two or more builds of rayo timed in one JVM, pass for pass: each build's benchmarks jar is
 * loaded by its own class loader (its own classes, its own JIT-compiled code), and passes over
 * each ray set alternate between the builds (A B, B A, …), so that the shared machine's drift
 * falls on all of them alike. Reports, per set, each build's median CPU time per ray and its
 * speed relative to the first build: the median and range of the per-round ratios.
 *
 * <pre>
 * java --add-modules jdk.incubator.vector -Xmx14g -cp target/benchmarks.jar rayo.bench.BuildComparison \
 *     ROUNDS SCENE.obj 'A.jar' 'B.jar[|prop=value,query=intersect]' ... -- RAYS...
 * </pre>
 * After {@code |}: system properties set while that build loads (the walk reads its flags
 * then), and {@code query=} to time {@code intersect}, {@code hitDistance} or
 * {@code intersects} instead of the default ({@code intersects} on sets named "shadow",
 * {@code hitDistance} on the others), or {@code twice}: that default query with each ray
 * cast twice in a row ({@code hitDistanceTwice}, {@code intersectsTwice}: the second cast runs from the cache, so the difference to
 * one cast is what a ray costs without waiting on memory), or {@code batch}: that query through
 * a {@link rayo.geometry.RayBatch} of {@value PassRunner#BATCH} rays ({@code hitDistanceBatch}
 * runs {@code Scene.intersect(batch)}, {@code intersectsBatch} {@code Scene.intersects(batch)}), or {@code numbers}: the
 * same, the batch filled from the rays' numbers ({@code RayBatch.add(ox, oy, oz, dx, dy, dz, tMax)}) instead of their
 * {@code Ray} objects ({@code hitDistanceNumbers}, {@code intersectsNumbers}), or {@code scene=PATH}:
 * that build loads this OBJ instead of {@code SCENE.obj} (the same geometry written another way, say). {@code scripts/compare-builds.sh}
 * builds the jars.
 *
 * <p>Used for the stop-10 technique measurements in docs/benchmarks.md: the median ratio of
 * a build against itself came out within ±5 %, where separate JVMs minutes apart varied by
 * ±20 %. Compare builds that walk the same tree width: the builds share the JDK's Vector API
 * classes, and one that runs a 4-wide walk beside 8-wide ones slowed itself 1.1–3×.</p>
 *
 * <p>The build loaded first runs slower than the same jar loaded later (stop 12: 1.03–1.26×
 * in one run), so a fair comparison loads a throw-away copy first and takes the ratios
 * against a later build: {@code -Dcompare.reference=K} (default 0) names the build the
 * ratios are taken against.</p>
 */
public final class BuildComparison {

    private BuildComparison() {
    }

    public static void main(String[] args) throws Exception {
        int separator = Arrays.asList(args).indexOf("--");
        if (args.length < 5 || separator < 3 || separator == args.length - 1) {
            System.err.println("usage: BuildComparison ROUNDS SCENE.obj JAR[|k=v,...] JAR[|...]... -- RAYS...");
            System.exit(2);
        }
        int rounds = Integer.parseInt(args[0]);
        int reference = Integer.getInteger("compare.reference", 0);
        String obj = args[1];
        List<String> builds = Arrays.asList(args).subList(2, separator);
        String[] rays = Arrays.copyOfRange(args, separator + 1, args.length);
        int n = builds.size();
        if (reference < 0 || reference >= n) {
            System.err.println("compare.reference=" + reference + " names no build: there are " + n);
            System.exit(2);
        }
        Object[] runner = new Object[n];
        Method[] pass = new Method[n];
        String[] query = new String[n];
        String[] scene = new String[n];
        int[] size = new int[rays.length];
        for (int b = 0; b < n; b++) {
            String[] parts = builds.get(b).split("\\|", 2);
            List<String> set = new ArrayList<>();
            for (String kv : parts.length > 1 ? parts[1].split(",") : new String[0]) {
                String[] p = kv.split("=", 2);
                if (p[0].equals("query")) {
                    query[b] = p[1];
                } else if (p[0].equals("scene")) {
                    scene[b] = p[1];
                } else {
                    System.setProperty(p[0], p[1]);
                    set.add(p[0]);
                }
            }
            URLClassLoader loader = new URLClassLoader(new URL[] {new File(parts[0]).toURI().toURL()},
                    ClassLoader.getPlatformClassLoader());
            Class<?> k = loader.loadClass(PassRunner.class.getName());
            runner[b] = k.getConstructor(String.class, String[].class).newInstance(scene[b] != null ? scene[b] : obj, rays);
            pass[b] = k.getMethod("pass", int.class, String.class);
            for (int s = 0; s < rays.length; s++) {
                size[s] = (Integer) k.getMethod("size", int.class).invoke(runner[b], s);
            }
            set.forEach(System::clearProperty);
            System.out.println("[" + b + "] " + builds.get(b));
        }
        for (int s = 0; s < rays.length; s++) {
            String name = new File(rays[s]).getName();
            String[] q = new String[n];
            for (int b = 0; b < n; b++) {
                String plain = name.contains("shadow") ? "intersects" : "hitDistance";
                q[b] = query[b] == null ? plain
                        : query[b].equals("twice") || query[b].equals("batch") || query[b].equals("numbers") ? plain + query[b].substring(0, 1)
                                .toUpperCase() + query[b].substring(1) : query[b];
            }
            for (int warm = 0; warm < 3; warm++) {
                for (int b = 0; b < n; b++) {
                    pass[b].invoke(runner[b], s, q[b]);
                }
            }
            long[][] ns = new long[n][rounds];
            for (int r = 0; r < rounds; r++) {
                for (int i = 0; i < n; i++) {
                    int b = r % 2 == 0 ? i : n - 1 - i;
                    ns[b][r] = Math.abs((Long) pass[b].invoke(runner[b], s, q[b]));
                }
            }
            System.out.println(name + " (" + size[s] + " rays)");
            for (int b = 0; b < n; b++) {
                long[] sorted = ns[b].clone();
                Arrays.sort(sorted);
                double[] ratio = new double[rounds];
                for (int r = 0; r < rounds; r++) {
                    ratio[r] = (double) ns[reference][r] / ns[b][r];
                }
                Arrays.sort(ratio);
                System.out.printf(Locale.ROOT, "  [%d] %-11s %6.0f ns/ray (%.2f Mrays/s)  speed vs [%d]: %.3f (%.3f .. %.3f)%n",
                        b, q[b], (double) sorted[rounds / 2] / size[s], 1e3 * size[s] / sorted[rounds / 2],
                        reference, ratio[rounds / 2], ratio[0], ratio[rounds - 1]);
            }
        }
    }
}
