package rayo.render;

import java.util.Locale;

/**
 * What a render cost: its size, threads, wall time and rays, and in {@link RenderMode#COST}
 * mode the traversal cost per primary ray.
 *
 * @param width the picture width
 * @param height the picture height
 * @param threads the worker threads used
 * @param nanos the wall time of the render, from the first ray to the finished picture
 * @param primaryRays rays from the eye: one per pixel
 * @param shadowRays rays towards lights (one per light per hit facing it, in shaded mode)
 * @param meanCost the mean of {@code traversalCost} over the primary rays ({@code NaN} outside cost mode)
 * @param maxCost the largest {@code traversalCost} of a primary ray ({@code -1} outside cost mode)
 */
public record RenderStats(int width, int height, int threads, long nanos, long primaryRays, long shadowRays,
        double meanCost, int maxCost) {

    /** Primary plus shadow rays. */
    public long rays() {
        return primaryRays + shadowRays;
    }

    /** The wall time in seconds. */
    public double seconds() {
        return nanos / 1e9;
    }

    /** Rays per second of wall time ({@code +∞} for a render too fast to time). */
    public double raysPerSecond() {
        return nanos > 0 ? rays() / seconds() : Double.POSITIVE_INFINITY;
    }

    /** Whether the render measured the traversal cost (cost mode). */
    public boolean hasCost() {
        return maxCost >= 0;
    }

    /**
     * The line the command prints at the end, such as
     * {@code rendered 800x600 in 1.23 s, 1.1 M rays (0.9 M rays/s), 2 threads}. The size is
     * written with an ASCII {@code x}, readable in any terminal encoding.
     */
    public String summary() {
        return String.format(Locale.ROOT, "rendered %dx%d in %.2f s, %s rays (%s rays/s), %d thread%s", width, height,
                seconds(), count(rays()), count(raysPerSecond()), threads, threads == 1 ? "" : "s");
    }

    /**
     * The cost line of cost mode, such as
     * {@code traversal cost per primary ray: mean 12.3, max 57 (boxes + primitives tested)}.
     *
     * @throws IllegalStateException outside cost mode
     */
    public String costSummary() {
        if (!hasCost()) {
            throw new IllegalStateException("only a cost-mode render measures the traversal cost");
        }
        return String.format(Locale.ROOT,
                "traversal cost per primary ray: mean %.1f, max %d (bounding boxes + primitives tested)", meanCost,
                maxCost);
    }

    /** {@code 950}, {@code 12.3 k}, {@code 1.1 M}, {@code 2.0 G}: three significant figures at most. */
    static String count(double n) {
        if (n == Double.POSITIVE_INFINITY) {
            return "∞";
        }
        if (n < 1e3) {
            return String.format(Locale.ROOT, "%.0f", n);
        }
        if (n < 1e6) {
            return String.format(Locale.ROOT, "%.1f k", n / 1e3);
        }
        if (n < 1e9) {
            return String.format(Locale.ROOT, "%.1f M", n / 1e6);
        }
        return String.format(Locale.ROOT, "%.1f G", n / 1e9);
    }
}
