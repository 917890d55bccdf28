package rayo.bench;
import java.nio.file.*;
import rayo.geometry.*;
import rayo.scene.Scene;
public class Probe4 {
  public static void main(String[] a) throws Exception {
    Scene scene = Scene.load(Path.of("scenes/lecture.json"));
    Ray[] tiles = LectureFixture.cameraTiles(scene), rows = LectureFixture.cameraRays(scene);
    int size = Integer.parseInt(a[0]); RayBatch batch = new RayBatch(size);
    for (int k = 0; k < 12; k++) {
      long t0 = System.nanoTime();
      for (int from = 0; from < tiles.length; from += size) {
        batch.clear();
        for (int i = from; i < Math.min(tiles.length, from + size); i++) batch.add(tiles[i]);
        scene.intersect(batch);
      }
      long el = System.nanoTime() - t0;
      long t1 = System.nanoTime(); long sum = 0;
      for (Ray r : rows) sum += Double.doubleToRawLongBits(scene.hitDistance(r));
      long el2 = System.nanoTime() - t1;
      if (k % 3 == 2) System.out.printf("lecture.json tiles batch " + size + "  %.2f M/s | single rows %.2f M/s | %.2fx%n", tiles.length / (el / 1e9) / 1e6, rows.length / (el2 / 1e9) / 1e6, (double) el2 / el);
    }
  }
}
