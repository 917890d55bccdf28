package rayo.bench;
import java.nio.file.*;
import rayo.geometry.*;
import rayo.scene.Scene;
public class Probe {
  public static void main(String[] a) throws Exception {
    Scene scene = Scene.load(Path.of("scenes/lecture/lecture.obj"));
    Path rp = Path.of(a.length > 1 ? a[1] : "target/side-by-side/rays/lecture.primary.rays");
    Ray[] rays = RayBench.inTiles(rp, RayBench.readRays(rp));
    int size = Integer.parseInt(a[0]);
    RayBatch batch = new RayBatch(size);
    for (int k = 0; k < 12; k++) {
      long t0 = System.nanoTime();
      for (int from = 0; from < rays.length; from += size) {
        batch.clear();
        for (int i = from; i < Math.min(rays.length, from + size); i++) batch.add(rays[i]);
        scene.intersect(batch);
      }
      long el = System.nanoTime() - t0;
      long t1 = System.nanoTime(); long sum = 0;
      for (Ray r : rays) sum += Double.doubleToRawLongBits(scene.hitDistance(r));
      long el2 = System.nanoTime() - t1;
      if (k % 3 == 2) System.out.printf("batch %d: %.2f M/s | single hitDistance (same order) %.2f M/s | %.2fx%n", size, rays.length / (el / 1e9) / 1e6, rays.length / (el2 / 1e9) / 1e6, (double) el2 / el);
    }
  }
}
