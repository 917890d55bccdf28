package rayo.bench;
import java.nio.file.*;
import rayo.geometry.*;
import rayo.scene.Scene;
public class Probe3 {
  public static void main(String[] a) throws Exception {
    Scene scene = Scene.load(Path.of("scenes/lecture/lecture.obj"));
    Path rp = Path.of("target/side-by-side/rays/lecture.primary.rays");
    Ray[] rays = RayBench.inTiles(rp, RayBench.readRays(rp));
    int size = 64;
    int tile = Integer.parseInt(a[0]); // which tile
    RayBatch batch = new RayBatch(size);
    for (int i = tile * 64; i < tile * 64 + 64; i++) batch.add(rays[i]);
    Class<?> c = Class.forName("rayo.geometry.accel.PacketWalk");
    for (int k = 0; k < 10; k++) {
      c.getField("NODES").setLong(null, 0); c.getField("LEAVES").setLong(null, 0);
      int reps = 20000;
      long t0 = System.nanoTime();
      for (int r = 0; r < reps; r++) scene.intersect(batch);
      long el = System.nanoTime() - t0;
      System.out.printf("%.1f ns per packet, %.1f ns/ray; nodes %.1f leaves %.1f per packet%n", el / (double) reps, el / (double) reps / 64, c.getField("NODES").getLong(null) / (double) reps, c.getField("LEAVES").getLong(null) / (double) reps);
    }
  }
}
