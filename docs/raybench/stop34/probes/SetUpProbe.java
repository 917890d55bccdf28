package rayo.geometry.accel;

import java.lang.reflect.Field;
import java.util.SplittableRandom;

/**
 * Stop 34's probe: what the packet walk's set-up costs a ray, without the walk. A camera's 8 x 8
 * tile (one eye, directions 0.001 apart about (0, 0.868, -0.496), the lecture view's) is handed
 * to TriangleBvh.walkPacket 200,000 times over a tree of 4,000 small triangles that the tile
 * misses at the root, so the time is the set-up (the rays' float boxes, frames, culls, bounds,
 * compactness), the root's one packet test and the copy of the answers; the best of 25 rounds.
 * Part 0: RayPacket.setUp one ray at a time; 1: PacketWalk.bound; 2: the walk of the root alone;
 * 3: the whole walkPacket (the figure in docs/benchmarks.md); 4: PacketWalk.setUp4 four at a time.
 * Compile against target/classes (it reads TriangleBvh's package-private parts):
 *
 *     javac --add-modules jdk.incubator.vector -cp target/classes -d /tmp/probe docs/raybench/stop34/probes/SetUpProbe.java
 *     java --add-modules jdk.incubator.vector -Dpart=3 -DpartEnd=4 -cp target/classes:/tmp/probe rayo.geometry.accel.SetUpProbe
 */
public final class SetUpProbe {

    public static void main(String[] args) throws ReflectiveOperationException {
        int m = 4000;
        SplittableRandom random = new SplittableRandom(1);
        double[][] positions = {new double[9 * m]};
        int[][] triangles = {new int[3 * m]};
        for (int t = 0; t < m; t++) {
            double[] centre = {random.nextDouble(20, 30), random.nextDouble(-5, 5), random.nextDouble(-5, 5)};
            for (int k = 0; k < 9; k++) {
                positions[0][9 * t + k] = centre[k % 3] + random.nextDouble(-0.5, 0.5);
            }
            for (int k = 0; k < 3; k++) {
                triangles[0][3 * t + k] = 3 * t + k;
            }
        }
        TriangleBvh tree = TriangleBvh.build(positions, triangles, new long[][] {new long[(m + 63) / 64]});
        if (!tree.takesPackets()) {
            throw new IllegalStateException("no packets here: start the JVM with --add-modules jdk.incubator.vector");
        }
        WideBvh bvh = (WideBvh) field(tree, "wide");
        boolean packed = (Boolean) field(tree, "packed");
        double[][] pos = (double[][]) field(tree, "positions");
        int[][] tris = (int[][]) field(tree, "triangles");
        int shift = (Integer) field(tree, "shift");
        int n = RayPacket.SIZE;
        double[] ox = new double[n], oy = new double[n], oz = new double[n];
        double[] dx = new double[n], dy = new double[n], dz = new double[n];
        double[] ix = new double[n], iy = new double[n], iz = new double[n];
        for (int r = 0; r < n; r++) {
            oy[r] = -70;
            oz[r] = 40;
            dx[r] = 0.0005 + 0.001 * (r % 8);
            dy[r] = 0.868;
            dz[r] = -0.496 + 0.001 * (r / 8);
            ix[r] = 1 / dx[r];
            iy[r] = 1 / dy[r];
            iz[r] = 1 / dz[r];
        }
        RayPacket p = TraversalStack.get().packet();
        String[] names = {"setUp, one ray at a time", "bound", "the walk (a miss at the root)", "walkPacket", "setUp4"};
        for (int part = Integer.getInteger("part", 0); part < Integer.getInteger("partEnd", 5); part++) {
            double best = Double.POSITIVE_INFINITY;
            long sink = 0;
            for (int round = 0; round < 25; round++) {
                long start = System.nanoTime();
                for (int k = 0; k < 200_000; k++) {
                    switch (part) {
                        case 0 -> {
                            for (int r = 0; r < n; r++) {
                                sink += p.setUp(r, ox[r], oy[r], oz[r], dx[r], dy[r], dz[r], ix[r], iy[r], iz[r],
                                        Double.POSITIVE_INFINITY, bvh.floatExtent, 1);
                            }
                        }
                        case 1 -> sink += PacketWalk.bound(p, n) ? 1 : 0;
                        case 2 -> {
                            PacketWalk.walk(bvh, null, packed, pos, tris, shift, p, n, false);
                            sink += p.bestEntry[3];
                        }
                        case 3 -> {
                            for (int r = 0; r < n; r++) {
                                p.limit[r] = Double.POSITIVE_INFINITY;
                            }
                            sink += tree.walkPacket(ox, oy, oz, dx, dy, dz, ix, iy, iz, 0, n, false, p) ? 1 : 0;
                        }
                        default -> {
                            for (int r = 0; r < n; r += 4) {
                                sink += PacketWalk.setUp4(p, r, ox, oy, oz, dx, dy, dz, ix, iy, iz, r, bvh.floatExtent, 1);
                            }
                        }
                    }
                }
                best = Math.min(best, (System.nanoTime() - start) / (200_000.0 * n));
            }
            System.out.printf("%s: %.1f ns a ray (checksum %d)%n", names[part], best, sink);
        }
    }

    private static Object field(TriangleBvh tree, String name) throws ReflectiveOperationException {
        Field f = TriangleBvh.class.getDeclaredField(name);
        f.setAccessible(true);
        return f.get(tree);
    }
}
