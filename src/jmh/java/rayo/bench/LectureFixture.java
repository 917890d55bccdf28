package rayo.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.SplittableRandom;
import rayo.geometry.AABB;
import rayo.geometry.Ray;
import rayo.geometry.Visibility;
import rayo.io.LectureScene;
import rayo.math.Vector3;
import rayo.scene.Camera;
import rayo.scene.PointLight;
import rayo.scene.Scene;

/**
 * The lecture-scale scene and the ray sets the scene benchmarks share: 1278 objects and
 * about 465k triangles ({@code scenes/lecture.json}, whose OBJ is generated on first use by
 * {@link LectureScene#ensure}), loaded once per JVM.
 *
 * <ul>
 * <li><b>camera</b>: the primary rays of a {@value #WIDTH}×{@value #HEIGHT} picture from the
 *     scene's camera, row by row (coherent: neighbours take nearly the same path);</li>
 * <li><b>incoherent</b>: as many rays with seeded random origins in the scene's box (above
 *     the ground) and directions uniform on the sphere: each one goes its own way;</li>
 * <li><b>shadow</b>: for every camera ray that hits, the segment from its hit point to the
 *     scene's first light, as the renderer's visibility test builds it
 *     ({@link Visibility#shadowRay}), repeated in order up to the same number of rays;</li>
 * <li><b>blocked</b>: those of the shadow segments that something blocks (points in shadow),
 *     likewise repeated.</li>
 * </ul>
 */
final class LectureFixture {

    static final int WIDTH = 640, HEIGHT = 480, RAYS = WIDTH * HEIGHT;
    static final Path SCENE = Path.of(System.getProperty("rayo.lecture", "scenes/lecture.json"));
    static final Path OBJ = SCENE.resolveSibling("lecture/lecture.obj");

    private static Scene scene;

    private LectureFixture() {
    }

    static synchronized Scene scene() {
        if (scene == null) {
            try {
                LectureScene.ensure(OBJ);
                scene = Scene.load(SCENE);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return scene;
    }

    static Ray[] cameraRays(Scene scene) {
        Camera camera = scene.getCamera().orElseThrow();
        Ray[] rays = new Ray[RAYS];
        for (int y = 0; y < HEIGHT; y++) {
            for (int x = 0; x < WIDTH; x++) {
                rays[y * WIDTH + x] = camera.ray(x + 0.5, y + 0.5, WIDTH, HEIGHT);
            }
        }
        return rays;
    }

    /**
     * The same camera rays in tiles of 8 × 8 pixels, left to right and top to bottom, each tile's
     * rows in turn: the order a renderer that traces tiles casts them in.
     */
    static Ray[] cameraTiles(Scene scene) {
        Camera camera = scene.getCamera().orElseThrow();
        Ray[] rays = new Ray[RAYS];
        int k = 0;
        for (int ty = 0; ty < HEIGHT; ty += 8) {
            for (int tx = 0; tx < WIDTH; tx += 8) {
                for (int y = ty; y < Math.min(HEIGHT, ty + 8); y++) {
                    for (int x = tx; x < Math.min(WIDTH, tx + 8); x++) {
                        rays[k++] = camera.ray(x + 0.5, y + 0.5, WIDTH, HEIGHT);
                    }
                }
            }
        }
        return rays;
    }

    static Ray[] incoherentRays(Scene scene) {
        AABB b = scene.getBounds();
        SplittableRandom random = new SplittableRandom(20261215);
        Ray[] rays = new Ray[RAYS];
        for (int i = 0; i < RAYS; i++) {
            Vector3 o = new Vector3(b.getMin().x() + b.getSize().x() * random.nextDouble(),
                    b.getMin().y() + b.getSize().y() * random.nextDouble(),
                    Math.max(0.01, b.getMin().z()) + b.getSize().z() * random.nextDouble());
            double z = 2 * random.nextDouble() - 1, phi = 2 * Math.PI * random.nextDouble(), s = Math.sqrt(1 - z * z);
            rays[i] = new Ray(o, new Vector3(s * Math.cos(phi), s * Math.sin(phi), z));
        }
        return rays;
    }

    /** The shadow segments that something blocks (the points in shadow), cycled to {@link #RAYS}. */
    static Ray[] blockedShadowRays(Scene scene, Ray[] shadowRays) {
        Ray[] rays = new Ray[RAYS];
        int n = 0;
        for (int i = 0; i < RAYS && i < shadowRays.length; i++) {
            if (scene.intersects(shadowRays[i])) {
                rays[n++] = shadowRays[i];
            }
        }
        if (n == 0) {
            throw new IllegalStateException("no shadow segment is blocked");
        }
        for (int i = n; i < rays.length; i++) {
            rays[i] = rays[i - n];
        }
        return rays;
    }

    static Ray[] shadowRays(Scene scene, Ray[] cameraRays) {
        PointLight light = scene.getLights().get(0);
        Ray[] rays = new Ray[cameraRays.length];
        int n = 0;
        for (Ray ray : cameraRays) {
            double t = scene.hitDistance(ray);
            if (t != Double.POSITIVE_INFINITY) {
                Ray shadow = Visibility.shadowRay(ray.pointAt(t), light.getPosition());
                if (shadow != null) {
                    rays[n++] = shadow;
                }
            }
        }
        if (n == 0) {
            throw new IllegalStateException("no camera ray hits the scene");
        }
        for (int i = n; i < rays.length; i++) { // cycle, so that every set has RAYS rays
            rays[i] = rays[i - n];
        }
        return rays;
    }
}
