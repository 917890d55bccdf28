package rayo.bench;
import java.nio.file.*;
import rayo.geometry.*;
import rayo.scene.Scene;
public class Probe2 {
  public static void main(String[] a) throws Exception {
    Scene scene = Scene.load(Path.of("scenes/lecture/lecture.obj"));
    Path rp = Path.of(a.length > 1 ? a[1] : "target/side-by-side/rays/lecture.primary.rays");
    Ray[] rays = RayBench.inTiles(rp, RayBench.readRays(rp));
    int size = Integer.parseInt(a[0]);
    RayBatch batch = new RayBatch(size);
    Class<?> c = Class.forName("rayo.geometry.accel.PacketWalk");
    String[] F = {"NODES","LEAVES","RAYGROUPS","RAYLEAF","TRIS","TESTS","QUADCALLS"};
    for (int k = 0; k < Integer.getInteger("passes", 9); k++) {
      for (String f : F) c.getField(f).setLong(null, 0);
      long t0 = System.nanoTime();
      for (int from = 0; from < rays.length; from += size) {
        batch.clear();
        for (int i = from; i < Math.min(rays.length, from + size); i++) batch.add(rays[i]);
        scene.intersect(batch);
      }
      long el = System.nanoTime() - t0;
      StringBuilder sb = new StringBuilder();
      for (String f : F) sb.append(f).append('=').append(String.format("%.3f ", c.getField(f).getLong(null) / (double) rays.length));
      if (k % 3 == 2) System.out.printf("batch %d: %.2f M/s %.1f ns/ray | per ray %s%n", size, rays.length / (el / 1e9) / 1e6, el / (double) rays.length, sb);
    }
  }
}
