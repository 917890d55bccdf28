package rayo.bench;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * rayo against Embree in interleaved pairs, for {@link RayBench}'s {@code --embree}.
 *
 * <p>The side-by-side script times Embree, then rayo, then Embree again, minutes apart, and on
 * this shared machine Embree's own rate moved by up to 1.5× between its two passes of one run
 * (docs/benchmarks.md, stop 15), so one rayo figure gave ratios from 0.40 to 0.75 against
 * them. Here each pair is one run of {@code embree_ref} on one ray file (a fresh process: its
 * builds, then a warm-up and one timed pass of {@code rtcIntersect1} and of
 * {@code rtcOccluded1}) and, seconds apart, a warm-up and one timed pass of each of rayo's
 * queries in this JVM (already compiled by the passes before). Embree goes first in the
 * first, third, … pair and rayo in the others, so that a steady drift favours neither. Each
 * pair's ratios are taken on their own, and the median and range over the pairs are printed.
 */
final class EmbreePairs {

    /** A warm-up and one timed one-thread pass of a rayo query: rays per second. */
    interface Pass {
        double rate(RayBench.Query query) throws InterruptedException;
    }

    private static final Pattern INTERSECT1 = Pattern.compile("\\[high bvh\\] intersect1: 1T\\s+([0-9.]+) Mrays/s");
    private static final Pattern OCCLUDED1 = Pattern.compile("\\[high bvh\\] occluded1 : 1T\\s+([0-9.]+) Mrays/s");

    private EmbreePairs() {
    }

    /**
     * Times {@code pairs} interleaved pairs on {@code rays} and prints each pair and the
     * medians of the ratios {@code hitDistance ÷ rtcIntersect1}, {@code intersect ÷ rtcIntersect1},
     * {@code intersects ÷ rtcOccluded1} and {@code batch ÷ rtcIntersect1} (the batch query's closest
     * hits against Embree's single rays: the stretch target).
     */
    static void run(Path embreeRef, Path scene, Path rays, int pairs, Pass rayo)
            throws IOException, InterruptedException {
        if (pairs < 1) {
            throw new IllegalArgumentException("--embree-pairs must be at least 1, not " + pairs);
        }
        double[][] ratios = new double[4][pairs];
        for (int p = 0; p < pairs; p++) {
            double[] embree;
            double[] mine;
            if (p % 2 == 0) {
                embree = embree(embreeRef, scene, rays);
                mine = rayo(rayo);
            } else {
                mine = rayo(rayo);
                embree = embree(embreeRef, scene, rays);
            }
            ratios[0][p] = mine[0] / embree[0];
            ratios[1][p] = mine[1] / embree[0];
            ratios[2][p] = mine[2] / embree[1];
            ratios[3][p] = mine[3] / embree[0];
            System.out.printf(Locale.ROOT, "    pair %d (%s first): Embree intersect1 %.2f, occluded1 %.2f M | rayo"
                    + " hitDistance %.2f, intersect %.2f, intersects %.2f, batch %.2f M | %.3f %.3f %.3f %.3f%n", p + 1,
                    p % 2 == 0 ? "Embree" : "rayo", embree[0], embree[1], mine[0], mine[1], mine[2], mine[3],
                    ratios[0][p], ratios[1][p], ratios[2][p], ratios[3][p]);
        }
        System.out.printf(Locale.ROOT, "  vs Embree, %d interleaved pairs: hitDistance/intersect1 %s | intersect/intersect1"
                + " %s | intersects/occluded1 %s | batch/intersect1 %s%n", pairs, summary(ratios[0]), summary(ratios[1]),
                summary(ratios[2]), summary(ratios[3]));
    }

    /** rayo's one-thread rates in M rays/s: hitDistance, intersect, intersects, batch (closest hits through a {@code RayBatch}). */
    private static double[] rayo(Pass rayo) throws InterruptedException {
        return new double[] {rayo.rate(RayBench.Query.HIT_DISTANCE) / 1e6, rayo.rate(RayBench.Query.INTERSECT) / 1e6,
            rayo.rate(RayBench.Query.INTERSECTS) / 1e6, rayo.rate(RayBench.Query.BATCH) / 1e6};
    }

    /** One run of {@code embree_ref} on one ray file: its one-thread {@code rtcIntersect1} and {@code rtcOccluded1} rates, M rays/s. */
    private static double[] embree(Path embreeRef, Path scene, Path rays) throws IOException, InterruptedException {
        List<String> command = List.of(embreeRef.toString(), "--reps", "1", "--trace-quality", "high", "--no-results",
                scene.toString(), rays.toString());
        Process process = new ProcessBuilder(command).redirectErrorStream(true).start();
        String output = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        int exit = process.waitFor();
        if (exit != 0) {
            throw new IOException(String.join(" ", command) + " exited with " + exit + ":\n" + output);
        }
        return new double[] {number(INTERSECT1, output, command), number(OCCLUDED1, output, command)};
    }

    private static double number(Pattern pattern, String output, List<String> command) throws IOException {
        Matcher m = pattern.matcher(output);
        if (!m.find()) {
            throw new IOException("no line matching '" + pattern + "' in the output of " + String.join(" ", command)
                    + ":\n" + output);
        }
        return Double.parseDouble(m.group(1));
    }

    /** The median and range of {@code values}, as {@code "0.50 (0.47 .. 0.53)"}. */
    private static String summary(double[] values) {
        double[] sorted = values.clone();
        Arrays.sort(sorted);
        int n = sorted.length;
        double median = n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
        return String.format(Locale.ROOT, "%.3f (%.3f .. %.3f)", median, sorted[0], sorted[n - 1]);
    }
}
