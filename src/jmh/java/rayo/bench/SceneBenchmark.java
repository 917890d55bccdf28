package rayo.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import rayo.geometry.CollisionData;
import rayo.geometry.Ray;
import rayo.geometry.RayBatch;
import rayo.scene.Camera;
import rayo.scene.Scene;

/**
 * Rays per second on the lecture-scale scene ({@link LectureFixture}): closest hit for
 * camera rays and incoherent rays, and the visibility (any-hit) query against the closest
 * hit on the same shadow segments. The score is rays per second (one operation is one ray;
 * each invocation walks a whole ray set). Run with {@code -t 1} and {@code -t 2} for one and
 * two threads: the scene is shared ({@code Scope.Benchmark}), as a renderer shares it.
 *
 * <p>{@code hitDistance} is the allocation-free query a renderer's inner loop would use;
 * {@code intersect} adds the winner's full {@link CollisionData} (point, normals, UV).
 *
 * <p>The heap is committed and touched at start-up ({@code -Xms4g -XX:+AlwaysPreTouch}): in a
 * heap that grows while it is measured, {@code intersect}'s 64 bytes a query land on pages the
 * kernel has to fault in, and its iterations fell to a fifth at random (stop 12).
 *
 * <p>{@code -p copyCorners=false,true} times the scene as it is built by default and with its
 * triangles' corners copied into the tree's leaves ({@link Scene.Builder#copyCornersIntoLeaves}).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xms4g", "-Xmx4g", "-XX:+AlwaysPreTouch"})
@Warmup(iterations = 4, time = 2)
@Measurement(iterations = 6, time = 2)
public class SceneBenchmark {

    /** Whether the scene is built with its corners copied into the leaves (off by default, as in the library). */
    @Param({"false"})
    public boolean copyCorners;

    Scene scene;
    Ray[] camera;
    /** The camera rays in tiles of 8 × 8 ({@link LectureFixture#cameraTiles}). */
    Ray[] cameraTiles;
    Ray[] incoherent;
    Ray[] shadow;
    Ray[] blocked;

    @Setup
    public void setUp() {
        scene = copyCorners ? LectureFixture.scene().toBuilder().copyCornersIntoLeaves(true).build()
                : LectureFixture.scene();
        camera = LectureFixture.cameraRays(scene);
        cameraTiles = LectureFixture.cameraTiles(scene);
        incoherent = LectureFixture.incoherentRays(scene);
        shadow = LectureFixture.shadowRays(scene, camera);
        blocked = LectureFixture.blockedShadowRays(scene, shadow);
    }

    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_camera() {
        return sumOfDistances(camera);
    }

    /** {@code intersect} as a query: its t and object read, its surface (and a non-mesh object's leaf data) not asked for. */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_cameraIntersect() {
        double sum = 0;
        for (Ray ray : camera) {
            CollisionData hit = scene.intersect(ray);
            if (hit.isHit()) {
                sum += hit.getT() + hit.getObjectIndex();
            }
        }
        return sum;
    }

    /** {@code intersect} and then its surface: the normal is computed on this first access. */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_cameraCollisionData() {
        double sum = 0;
        for (Ray ray : camera) {
            CollisionData hit = scene.intersect(ray);
            if (hit.isHit()) {
                sum += hit.getT() + hit.getNormal().z() + hit.getObjectIndex();
            }
        }
        return sum;
    }

    /** One thread's reusable batch (a state per thread, so {@code -t 2} gives each thread its own). */
    @State(Scope.Thread)
    public static class Batch {
        final RayBatch rays = new RayBatch(256);
    }

    /**
     * The camera rays through the batch query, 256 at a time in row order (a 16 × 16 tile's worth
     * of rays, but 256 pixels of one row), against {@link #closestHit_camera}: inside, each ray
     * walks alone, since a row's 64 rays are no compact bundle for the packet walk (stop 33).
     */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_cameraBatch(Batch batch) {
        return inBatches(camera, batch.rays);
    }

    /** One thread's reusable batch of one tile ({@link #closestHit_cameraTiles}). */
    @State(Scope.Thread)
    public static class Tile {
        final RayBatch rays = new RayBatch(64);
    }

    /**
     * The camera rays through the batch query, a tile of 8 × 8 pixels at a time: each batch one
     * packet of the packet walk (stop 33), against {@link #closestHit_camera}.
     */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_cameraTiles(Tile tile) {
        return inBatches(cameraTiles, tile.rays);
    }

    /** {@code rays} through the batch query, {@code batch}'s capacity at a time; the sum of the hits' distances. */
    private double inBatches(Ray[] rays, RayBatch batch) {
        double sum = 0;
        for (int first = 0; first < rays.length; first += batch.capacity()) {
            batch.clear();
            for (int i = first, end = Math.min(rays.length, first + batch.capacity()); i < end; i++) {
                batch.add(rays[i]);
            }
            sum += traced(batch);
        }
        return sum;
    }

    /** Traces {@code batch}'s rays (closest hits); the sum of the hits' distances. */
    private double traced(RayBatch batch) {
        scene.intersect(batch);
        double sum = 0;
        for (int i = 0; i < batch.size(); i++) {
            if (batch.isHit(i)) {
                sum += batch.getT(i);
            }
        }
        return sum;
    }

    /**
     * A renderer's primary rays: each 8 × 8 tile's rays made by the camera and filled into the
     * batch from their numbers ({@link Camera#addRay}), then traced, inside the timing; with
     * {@code -prof gc}, what making and tracing a pixel's ray allocates (against
     * {@link #closestHit_cameraTilesMadeAsRays}).
     */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_cameraTilesMade(Tile tile) {
        return tilesMade(tile.rays, false);
    }

    /** {@link #closestHit_cameraTilesMade} with each ray made as a {@link Ray} ({@code camera.ray}) and added as one. */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_cameraTilesMadeAsRays(Tile tile) {
        return tilesMade(tile.rays, true);
    }

    private double tilesMade(RayBatch rays, boolean asRays) {
        Camera eye = scene.getCamera().orElseThrow();
        int width = LectureFixture.WIDTH, height = LectureFixture.HEIGHT;
        double sum = 0;
        for (int ty = 0; ty < height; ty += 8) {
            for (int tx = 0; tx < width; tx += 8) {
                rays.clear();
                for (int y = ty; y < Math.min(height, ty + 8); y++) {
                    for (int x = tx; x < Math.min(width, tx + 8); x++) {
                        if (asRays) {
                            rays.add(eye.ray(x + 0.5, y + 0.5, width, height));
                        } else {
                            eye.addRay(rays, x + 0.5, y + 0.5, width, height);
                        }
                    }
                }
                sum += traced(rays);
            }
        }
        return sum;
    }

    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public double closestHit_incoherent() {
        return sumOfDistances(incoherent);
    }

    /** The shadow segments by the any-hit query, which stops at the first blocker. */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public int visibility_anyHit() {
        int visible = 0;
        for (Ray ray : shadow) {
            if (!scene.intersects(ray)) {
                visible++;
            }
        }
        return visible;
    }

    /** The same segments by the closest-hit query: what the any-hit query saves. */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public int visibility_closestHit() {
        int visible = 0;
        for (Ray ray : shadow) {
            if (scene.hitDistance(ray) == Double.POSITIVE_INFINITY) {
                visible++;
            }
        }
        return visible;
    }

    /** The blocked segments alone by the any-hit query: here it can stop early. */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public int visibilityBlocked_anyHit() {
        int visible = 0;
        for (Ray ray : blocked) {
            if (!scene.intersects(ray)) {
                visible++;
            }
        }
        return visible;
    }

    /** The blocked segments by the closest-hit query. */
    @Benchmark
    @OperationsPerInvocation(LectureFixture.RAYS)
    public int visibilityBlocked_closestHit() {
        int visible = 0;
        for (Ray ray : blocked) {
            if (scene.hitDistance(ray) == Double.POSITIVE_INFINITY) {
                visible++;
            }
        }
        return visible;
    }

    private double sumOfDistances(Ray[] rays) {
        double sum = 0;
        for (Ray ray : rays) {
            double t = scene.hitDistance(ray);
            if (t != Double.POSITIVE_INFINITY) {
                sum += t;
            }
        }
        return sum;
    }
}
