package rayo.bench;

import java.nio.file.Path;
import rayo.geometry.Ray;
import rayo.geometry.RayBatch;
import rayo.scene.Scene;

/**
 * Stop 33's probe: a camera's rays through the batch query in 8 x 8 tiles (64 rays a batch)
 * against hitDistance one by one, alternated in one JVM. "raybench": the lecture OBJ and
 * raybench's camera set (tiled from lecture.rays.json); "fixture": scenes/lecture.json's
 * 640 x 480 camera (the JMH fixture's view), single rays in row order.
 */
public final class TilesProbe {
    public static void main(String[] a) throws Exception {
        boolean fixture = a.length > 0 && a[0].equals("fixture");
        Scene scene = Scene.load(Path.of(fixture ? "scenes/lecture.json" : "scenes/lecture/lecture.obj"));
        Path file = Path.of("target/side-by-side/rays/lecture.primary.rays");
        Ray[] tiles = fixture ? LectureFixture.cameraTiles(scene) : RayBench.inTiles(file, RayBench.readRays(file));
        Ray[] single = fixture ? LectureFixture.cameraRays(scene) : tiles;
        RayBatch batch = new RayBatch(64);
        for (int round = 0; round < 12; round++) {
            long start = System.nanoTime();
            for (int from = 0; from < tiles.length; from += 64) {
                batch.clear();
                for (int i = from; i < Math.min(tiles.length, from + 64); i++) {
                    batch.add(tiles[i]);
                }
                scene.intersect(batch);
            }
            long batched = System.nanoTime() - start;
            start = System.nanoTime();
            long sum = 0;
            for (Ray ray : single) {
                sum += Double.doubleToRawLongBits(scene.hitDistance(ray));
            }
            long alone = System.nanoTime() - start;
            if (round % 3 == 2) {
                System.out.printf("tiles batch %.2f M/s | single %.2f M/s | %.2fx (%d)%n", tiles.length / (batched / 1e9) / 1e6,
                        single.length / (alone / 1e9) / 1e6, (double) alone / batched, sum & 1);
            }
        }
    }
}
