package rayo.render;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicInteger;
import rayo.geometry.CollisionData;
import rayo.geometry.Ray;
import rayo.geometry.RayBatch;
import rayo.image.Image;
import rayo.image.Picture;
import rayo.image.Srgb;
import rayo.math.Vector3;
import rayo.scene.Camera;
import rayo.scene.Lambert;
import rayo.scene.Scene;

/**
 * Renders a {@link Scene} into a {@link Picture}, one primary ray through the centre of each
 * pixel, {@code camera.ray(x + 0.5, y + 0.5, width, height)}.
 *
 * <p>The camera is the scene's own, or {@link DefaultFraming#frame} of its bounds when it
 * has none. What a pixel shows depends on the {@link RenderMode}; in shaded mode it is
 * <pre>
 * pixel = Srgb.toByte(toneMap(exposure · L))   per channel, L from {@link Lambert}
 * </pre>
 * and the background colour where the ray misses: each {@code L} is stored in a linear
 * {@link Image}, which {@link Image#toPicture} encodes, so that a loop of one's own over
 * {@code Lambert.shade} and an {@code Image} gives the same picture bit for bit.
 *
 * <p><b>Threads.</b> Each row is one task on a fixed pool of {@code options.threads()}
 * threads. A pixel depends only on its own ray, and each task writes only its own row, so
 * the picture is the same bit for bit whatever the number of threads; the modes that
 * normalise (depth, cost) do it after every row is done. The scene is only read, as
 * {@code Scene} allows from many threads.
 */
public final class Renderer {

    private final RenderOptions options;

    public Renderer(RenderOptions options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    public RenderOptions getOptions() {
        return options;
    }

    /** {@link #render(Scene, ProgressListener)} without progress reports. */
    public Rendering render(Scene scene) {
        return render(scene, ProgressListener.NONE);
    }

    /**
     * Renders {@code scene}, telling {@code progress} as rows finish.
     *
     * @throws RuntimeException whatever a query of the scene threw, as it was thrown
     */
    public Rendering render(Scene scene, ProgressListener progress) {
        Objects.requireNonNull(scene, "scene");
        Objects.requireNonNull(progress, "progress");
        long start = System.nanoTime();
        Frame frame = new Frame(scene, options);
        long shadowRays = runRows(frame, progress);
        Picture picture = frame.finish();
        long nanos = System.nanoTime() - start;
        long pixels = (long) options.width() * options.height();
        RenderStats stats = new RenderStats(options.width(), options.height(), options.threads(), nanos, pixels,
                shadowRays, frame.meanCost(), frame.maxCost());
        return new Rendering(picture, stats);
    }

    /** Runs every band of {@value Frame#TILE} rows of {@code frame} on the pool; returns the shadow rays cast. */
    private long runRows(Frame frame, ProgressListener progress) {
        int height = options.height();
        AtomicInteger finished = new AtomicInteger();
        ExecutorService pool = Executors.newFixedThreadPool(options.threads(), new WorkerThreads());
        try {
            List<Future<Long>> rows = new ArrayList<>(height / Frame.TILE + 1);
            for (int y = 0; y < height; y += Frame.TILE) {
                int band = y, count = Math.min(Frame.TILE, height - y);
                rows.add(pool.submit(() -> {
                    long shadow = frame.renderBand(band);
                    for (int k = 0; k < count; k++) {
                        progress.rowsFinished(finished.incrementAndGet(), height); // (each row of the band once)
                    }
                    return shadow;
                }));
            }
            long shadowRays = 0;
            for (Future<Long> row : rows) {
                shadowRays += row.get();
            }
            return shadowRays;
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException r) {
                throw r;
            }
            if (cause instanceof Error error) {
                throw error;
            }
            throw new IllegalStateException(cause);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("the render was interrupted", e);
        } finally {
            pool.shutdownNow();
        }
    }

    /** The per-render state: camera, shader and the arrays the rows write. */
    private static final class Frame {

        /** The side of a tile, in pixels: its {@code TILE²} rays fill one packet of the scene's walk. */
        static final int TILE = 8;

        private final Scene scene;
        private final RenderOptions options;
        private final Camera camera;
        private final Lambert lambert;
        private final int width;
        private final int[] rgb;
        /** Shaded mode: the radiance of each hit; the misses are marked in {@link #missed}. */
        private final Image radiance;
        private final boolean[] missed;
        /** Depth mode: the distance of each pixel's hit, +∞ for a miss. */
        private final double[] depth;
        /** Cost mode: each pixel's traversal cost. */
        private final int[] cost;

        Frame(Scene scene, RenderOptions options) {
            this.scene = scene;
            this.options = options;
            this.width = options.width();
            this.camera = scene.getCamera()
                    .orElseGet(() -> DefaultFraming.frame(scene.getBounds(), options.width(), options.height()));
            this.lambert = new Lambert(scene, options.ambient());
            int pixels = options.width() * options.height();
            this.rgb = new int[pixels];
            this.radiance = options.mode() == RenderMode.SHADED ? new Image(options.width(), options.height()) : null;
            this.missed = options.mode() == RenderMode.SHADED ? new boolean[pixels] : null;
            this.depth = options.mode() == RenderMode.DEPTH ? new double[pixels] : null;
            this.cost = options.mode() == RenderMode.COST ? new int[pixels] : null;
        }

        /**
         * Renders the band of rows {@code y0 .. y0 + }{@value #TILE}{@code  − 1} (fewer at the
         * picture's foot), tile by tile; returns the shadow rays it cast. Each tile of
         * {@value #TILE} × {@value #TILE} pixels goes to the scene as one {@link RayBatch} (the
         * closest hits of all its camera rays, then the shading of each hit): rays that leave one
         * eye close together, which the scene walks as one packet, and the same answers as one
         * query per pixel.
         */
        long renderBand(int y0) {
            long shadowRays = 0;
            double[] shade = new double[3];
            int height = options.height(), y1 = Math.min(height, y0 + TILE);
            RayBatch batch = new RayBatch(TILE * TILE);
            for (int x0 = 0; x0 < width; x0 += TILE) {
                int x1 = Math.min(width, x0 + TILE);
                batch.clear();
                for (int y = y0; y < y1; y++) {
                    for (int x = x0; x < x1; x++) {
                        camera.addRay(batch, x + 0.5, y + 0.5, width, height);
                    }
                }
                if (options.mode() == RenderMode.COST) {
                    for (int k = 0; k < batch.size(); k++) {
                        cost[pixel(x0, x1, y0, k)] = scene.traversalCost(batch.getRay(k));
                    }
                    continue;
                }
                scene.intersect(batch);
                for (int k = 0; k < batch.size(); k++) {
                    int i = pixel(x0, x1, y0, k);
                    switch (options.mode()) {
                        case SHADED -> {
                            if (batch.isHit(k)) {
                                CollisionData hit = scene.collisionData(batch, k);
                                shadowRays += lambert.shade(hit, batch.getRay(k), shade);
                                radiance.set(i % width, i / width, shade[0], shade[1], shade[2]);
                            } else {
                                missed[i] = true;
                            }
                        }
                        case NORMALS -> rgb[i] = batch.isHit(k) ? normalColour(scene.collisionData(batch, k).getNormal()) : 0;
                        case DEPTH -> depth[i] = batch.getT(k);
                        default -> throw new AssertionError(options.mode());
                    }
                }
            }
            return shadowRays;
        }

        /** The pixel (row-major index) of ray {@code k} of the tile of columns {@code x0 .. x1 − 1} from row {@code y0}. */
        private int pixel(int x0, int x1, int y0, int k) {
            int across = x1 - x0;
            return (y0 + k / across) * width + x0 + k % across;
        }

        /**
         * The finished picture: the shaded image is encoded and the background put where rays
         * missed, depth and cost are normalised, once every row is in.
         */
        Picture finish() {
            if (radiance != null) {
                int[] shaded = radiance.toPicture(options.toneMap(), options.exposure()).toArray();
                for (int i = 0; i < shaded.length; i++) {
                    rgb[i] = missed[i] ? options.background() : shaded[i];
                }
            }
            if (depth != null) {
                normaliseDepth();
            }
            if (cost != null) {
                int max = maxCost();
                for (int i = 0; i < cost.length; i++) {
                    rgb[i] = HeatRamp.rgb(max == 0 ? 0 : (double) cost[i] / max);
                }
            }
            return new Picture(width, options.height(), rgb);
        }

        /** Grey {@code (1/t − 1/t_max)/(1/t_min − 1/t_max)}, as {@link RenderMode#DEPTH} explains. */
        private void normaliseDepth() {
            double near = Double.POSITIVE_INFINITY;
            double far = Double.NEGATIVE_INFINITY;
            for (double t : depth) {
                if (t < Double.POSITIVE_INFINITY) {
                    near = Math.min(near, t);
                    far = Math.max(far, t);
                }
            }
            double nearInverse = 1 / near;
            double farInverse = 1 / far;
            double range = nearInverse - farInverse;
            for (int i = 0; i < depth.length; i++) {
                double t = depth[i];
                if (t == Double.POSITIVE_INFINITY) {
                    rgb[i] = 0;
                } else {
                    int grey = Srgb.linearByte(range > 0 ? (1 / t - farInverse) / range : 1);
                    rgb[i] = grey * 0x010101;
                }
            }
        }

        double meanCost() {
            if (cost == null) {
                return Double.NaN;
            }
            long sum = 0;
            for (int c : cost) {
                sum += c;
            }
            return (double) sum / cost.length;
        }

        int maxCost() {
            if (cost == null) {
                return -1;
            }
            int max = 0;
            for (int c : cost) {
                max = Math.max(max, c);
            }
            return max;
        }

        /** {@code (n + 1)/2} per channel, without gamma. */
        private static int normalColour(Vector3 n) {
            int r = Srgb.linearByte((n.x() + 1) / 2);
            int g = Srgb.linearByte((n.y() + 1) / 2);
            int b = Srgb.linearByte((n.z() + 1) / 2);
            return (r << 16) | (g << 8) | b;
        }
    }

    /** Daemon workers, so an abandoned render never keeps the JVM alive; named for thread dumps. */
    private static final class WorkerThreads implements ThreadFactory {

        private final AtomicInteger count = new AtomicInteger();

        @Override
        public Thread newThread(Runnable task) {
            Thread thread = new Thread(task, "rayo-render-" + count.incrementAndGet());
            thread.setDaemon(true);
            return thread;
        }
    }
}
