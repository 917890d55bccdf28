package rayo.geometry.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rayo.testing.Scale;

/**
 * The packet walk ({@link TriangleBvh#walkPacket}, {@link PacketWalk}) gives every ray of a
 * packet what the single-ray walk gives it, bit for bit: the same {@code t}, part, triangle and
 * barycentrics, and the same any-hit verdict; it takes the packets it says it takes, refuses the
 * others, and lets no ray through a closed mesh. Run by every test execution: where the tree is
 * not 8 wide with float boxes (no vector module, or another width), it must refuse every packet.
 */
class PacketWalkTest {

    private static final int PACKETS = Scale.cases(120, 4000);

    /** A terrain of 48 × 48 cells (two triangles each, random heights) and a second part of loose triangles above it. */
    private static final TriangleBvh TREE = scene(1);
    /**
     * The same scene shrunk by {@code 2⁻²⁷⁰}: every sheared coordinate is below {@code 2⁻²⁵⁰}, so
     * the kernel takes its rescaled path for every triangle a ray is not outside of.
     */
    private static final double TINY = 0x1p-270;

    /** The terrain and the loose triangles, every coordinate times {@code scale}. */
    private static TriangleBvh scene(double scale) {
        SplittableRandom random = new SplittableRandom(33);
        int n = 48;
        double[] terrain = new double[3 * (n + 1) * (n + 1)];
        for (int y = 0, v = 0; y <= n; y++) {
            for (int x = 0; x <= n; x++, v++) {
                terrain[3 * v] = scale * (x - n / 2.0);
                terrain[3 * v + 1] = scale * (y - n / 2.0);
                terrain[3 * v + 2] = scale * random.nextDouble(-0.8, 0.8);
            }
        }
        int[] cells = new int[6 * n * n];
        for (int y = 0, k = 0; y < n; y++) {
            for (int x = 0; x < n; x++) {
                int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
                int[] two = {a, b, d, a, d, c};
                System.arraycopy(two, 0, cells, k, 6);
                k += 6;
            }
        }
        int loose = 300;
        double[] floating = new double[9 * loose];
        int[] tris = new int[3 * loose];
        for (int t = 0; t < loose; t++) {
            double cx = random.nextDouble(-20, 20), cy = random.nextDouble(-20, 20), cz = random.nextDouble(1, 6);
            for (int k = 0; k < 3; k++) {
                floating[9 * t + 3 * k] = scale * (cx + random.nextDouble(-1.5, 1.5));
                floating[9 * t + 3 * k + 1] = scale * (cy + random.nextDouble(-1.5, 1.5));
                floating[9 * t + 3 * k + 2] = scale * (cz + random.nextDouble(-1.5, 1.5));
                tris[3 * t + k] = 3 * t + k;
            }
        }
        return TriangleBvh.build(new double[][] {terrain, floating}, new int[][] {cells, tris},
                new long[][] {new long[(2 * n * n + 63) / 64], new long[5]});
    }

    @Test
    void packetsAreTakenExactlyWhenTheTreeTestsFloatBoxes() {
        assertEquals(VectorSupport.ENABLED && VectorSupport.FLOAT_BOXES,
                TREE.takesPackets());
    }

    @Test
    void aCamerasTilesGiveEveryRayItsSingleWalksAnswer() {
        cameraTiles(TREE, 1, 5);
    }

    @Test
    void trianglesTheKernelRescalesGiveThePacketTheSameAnswersToo() {
        // The quad's lanes whose det is out of the kernel's safe range go to the kernel itself.
        cameraTiles(scene(TINY), TINY, 6);
    }

    /**
     * {@link #PACKETS} 8 × 8 tiles (every tenth smaller) of pinhole cameras above the scene
     * {@code tree} (built at {@code scale}), each walked as a packet and compared ray by ray
     * with the single walk, for the closest and for any hit.
     */
    private static void cameraTiles(TriangleBvh tree, double scale, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        int taken = 0, hits = 0;
        for (int k = 0; k < PACKETS; k++) {
            // A pinhole camera above the terrain, an 8 × 8 tile of its pixels,
            // its view at least 2 off the vertical on x and y (more than the tile's spread: one octant).
            double[] eye = {random.nextDouble(-30, 30), random.nextDouble(-30, 30), random.nextDouble(8, 30)};
            double[] view = {sign(random) * random.nextDouble(2, 25), sign(random) * random.nextDouble(2, 25), -eye[2]};
            double[] right = unit(cross(view, new double[] {0, 0, 1})), up = unit(cross(right, view));
            double pixel = random.nextDouble(0.0005, 0.003) * length(view);
            // (Every tenth a smaller square, as a tile at the picture's corner may be; a thin strip of
            // more than 8 rays is no compact bundle, packetsTheWalkCannotTakeAreRefusedWithNothingWalked.)
            int side = k % 10 == 0 ? 1 + random.nextInt(8) : 8, n = side * side;
            double[][] rays = new double[n][];
            double[] origin = {scale * eye[0], scale * eye[1], scale * eye[2]};
            for (int r = 0; r < n; r++) {
                double sx = pixel * (r % side - 3.5), sy = pixel * (r / side - 3.5);
                double[] d = {view[0] + sx * right[0] + sy * up[0], view[1] + sx * right[1] + sy * up[1],
                    view[2] + sx * right[2] + sy * up[2]};
                rays[r] = ray(origin, d, k % 7 == 0 ? scale * random.nextDouble(5, 40) : Double.POSITIVE_INFINITY);
            }
            int closest = compare(tree, rays, false), any = compare(tree, rays, true);
            if (closest >= 0) {
                taken++;
                hits += closest;
                assertEquals(closest, any, "the any-hit walk finds a hit for the rays that have one");
            }
        }
        assertEquals(tree.takesPackets() ? PACKETS : 0, taken, "packets of one octant from one eye are all taken");
        assertTrue(!tree.takesPackets() || hits > PACKETS * 20, "the tiles must hit often enough to test something: " + hits);
    }

    @Test
    void raysFromManyOriginsInOneOctantGiveTheSameAnswersToo() {
        SplittableRandom random = new SplittableRandom(9);
        int taken = 0, hits = 0;
        for (int k = 0; k < PACKETS; k++) {
            // A narrow bundle (slopes within 0.1 of one direction, seen along z) from origins anywhere in a slab.
            double[] direction = {random.nextDouble(0.2, 1), random.nextDouble(0.2, 1), -1};
            double[][] rays = new double[RayPacket.SIZE][];
            for (int r = 0; r < rays.length; r++) {
                double[] o = {random.nextDouble(-30, 10), random.nextDouble(-30, 10), random.nextDouble(-1, 9)};
                double scale = random.nextDouble(0.5, 2);
                double[] d = {scale * (direction[0] + random.nextDouble(0.1)), scale * (direction[1] + random.nextDouble(0.1)),
                    scale * direction[2]};
                rays[r] = ray(o, d, r % 3 == 0 ? random.nextDouble(0.5, 30) : Double.POSITIVE_INFINITY);
            }
            int closest = compare(rays, false), any = compare(rays, true);
            if (closest >= 0) {
                taken++;
                hits += closest;
                assertEquals(closest, any, "the any-hit walk finds a hit for the rays that have one");
            }
        }
        assertEquals(TREE.takesPackets() ? PACKETS : 0, taken);
        assertTrue(!TREE.takesPackets() || hits > PACKETS * 10, "the rays must hit often enough to test something: " + hits);
    }

    @Test
    void theFourLaneSetUpFillsTheSlotsAsTheScalarSetUpDoesBitForBit() {
        SplittableRandom random = new SplittableRandom(21);
        RayPacket scalar = new RayPacket(), lanes = new RayPacket();
        double extent = 40;
        double[] limits = {Double.POSITIVE_INFINITY, 0, -0.0, 1e-300, 3.5, 1e300, Double.MAX_VALUE};
        int taken = 0, refused = 0, oneByOne = 0;
        for (int k = 0; k < 3000; k++) {
            // Four rays about one direction: now and then one across the diagonal where the largest
            // component changes, of another sign, nearly parallel to a slab, or from beyond the floats' reach.
            double[] base = {sign(random) * random.nextDouble(0.05, 1), sign(random) * random.nextDouble(0.05, 1),
                sign(random) * random.nextDouble(0.05, 1)};
            double[][] a = new double[9][4];
            double[] limit = new double[4];
            for (int j = 0; j < 4; j++) {
                for (int c = 0; c < 3; c++) {
                    a[c][j] = random.nextDouble(-30, 30);
                    a[3 + c][j] = base[c] * random.nextDouble(0.9, 1.1);
                }
                switch (random.nextInt(40)) {
                    case 0 -> a[3 + random.nextInt(3)][j] *= -1;
                    case 1 -> a[3 + random.nextInt(3)][j] = 1e-14;
                    case 2 -> a[random.nextInt(3)][j] = 1e4;
                    default -> { }
                }
                for (int c = 0; c < 3; c++) {
                    a[6 + c][j] = 1 / a[3 + c][j];
                }
                limit[j] = random.nextInt(3) == 0 ? random.nextDouble(0, 50) : limits[random.nextInt(limits.length)];
            }
            int axis = Watertight.axisZ(a[3][0], a[4][0], a[5][0]), expected = -2;
            boolean ownAxes = true;
            for (int j = 0; j < 4; j++) {
                int got = scalar.setUp(j, a[0][j], a[1][j], a[2][j], a[3][j], a[4][j], a[5][j], a[6][j], a[7][j], a[8][j],
                        limit[j], extent, axis);
                expected = got < 0 || expected != -2 && got != expected ? -1 : got;
                ownAxes &= Watertight.axisZ(a[3][j], a[4][j], a[5][j]) == axis;
                if (got >= 0) {
                    // The scalar set-up itself, against the formulas it states.
                    assertEquals((float) a[0][j], scalar.ox[j]);
                    assertEquals((float) a[6][j], scalar.ix[j]);
                    assertEquals(1 / a[3 + scalar.kz[j]][j], scalar.sz[j]);
                    assertEquals(-a[3 + scalar.kx[j]][j] * scalar.sz[j], scalar.sx[j]);
                    assertEquals(FloatBoxes.cull(limit[j]), scalar.cull[j]);
                }
            }
            if (!VectorSupport.ENABLED) {
                refused += expected < 0 ? 1 : 0;
                continue; // (no Vector API here: the packet walk is not taken at all)
            }
            System.arraycopy(limit, 0, lanes.limit, 0, 4);
            int got = PacketWalk.setUp4(lanes, 0, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], 0, extent, axis);
            if (got == PacketWalk.ONE_BY_ONE) {
                assertFalse(ownAxes, "left to the scalar set-up only where a ray's frame axis differs");
                oneByOne++;
                continue;
            }
            assertTrue(ownAxes || expected < 0, "a ray of another frame axis is refused or left to the scalar set-up");
            assertEquals(expected, got, "the same verdict and signs");
            if (got < 0) {
                refused++;
                continue;
            }
            taken++;
            for (int j = 0; j < 4; j++) {
                float[][] floats = {scalar.ox, lanes.ox, scalar.oy, lanes.oy, scalar.oz, lanes.oz, scalar.ix, lanes.ix,
                    scalar.iy, lanes.iy, scalar.iz, lanes.iz, scalar.cull, lanes.cull};
                for (int f = 0; f < floats.length; f += 2) {
                    assertEquals(Float.floatToRawIntBits(floats[f][j]), Float.floatToRawIntBits(floats[f + 1][j]),
                            "float " + f / 2 + " of ray " + j);
                }
                double[][] doubles = {scalar.okx, lanes.okx, scalar.oky, lanes.oky, scalar.okz, lanes.okz, scalar.sx,
                    lanes.sx, scalar.sy, lanes.sy, scalar.sz, lanes.sz, scalar.slopeU, lanes.slopeU, scalar.slopeV,
                    lanes.slopeV, scalar.best, lanes.best};
                for (int d = 0; d < doubles.length; d += 2) {
                    assertEquals(Double.doubleToRawLongBits(doubles[d][j]), Double.doubleToRawLongBits(doubles[d + 1][j]),
                            "double " + d / 2 + " of ray " + j);
                }
                int[][] ints = {scalar.kx, lanes.kx, scalar.ky, lanes.ky, scalar.kz, lanes.kz, scalar.bestEntry,
                    lanes.bestEntry};
                for (int i = 0; i < ints.length; i += 2) {
                    assertEquals(ints[i][j], ints[i + 1][j], "int " + i / 2 + " of ray " + j);
                }
            }
        }
        assertTrue(refused > 300, "refusals met: " + refused);
        assertTrue(!VectorSupport.ENABLED || taken > 1000 && oneByOne > 20, taken + " taken, " + oneByOne + " one by one");
    }

    @Test
    void packetsTheWalkCannotTakeAreRefusedWithNothingWalked() {
        double[] eye = {0, 0, 20};
        List<double[][]> refused = new ArrayList<>();
        // Directions of two octants (x of both signs).
        refused.add(new double[][] {ray(eye, new double[] {0.1, 0.2, -1}, Double.POSITIVE_INFINITY),
            ray(eye, new double[] {-0.1, 0.2, -1}, Double.POSITIVE_INFINITY)});
        // A component the float test takes as zero (parallel to the slabs of y).
        refused.add(new double[][] {ray(eye, new double[] {0.1, 0.2, -1}, Double.POSITIVE_INFINITY),
            ray(eye, new double[] {0.1, 0, -1}, Double.POSITIVE_INFINITY)});
        // An origin far beyond the boxes (the float test would move it).
        refused.add(new double[][] {ray(new double[] {0, 0, 1e6}, new double[] {0.1, 0.2, -1},
            Double.POSITIVE_INFINITY)});
        // A row of pixels: 64 directions along one line (their frustum 64 times longer than wide).
        double[][] row = new double[RayPacket.SIZE][];
        for (int r = 0; r < row.length; r++) {
            row[r] = ray(eye, new double[] {0.1 + 0.002 * r, 0.2, -1}, Double.POSITIVE_INFINITY);
        }
        refused.add(row);
        // A wide bundle: slopes 0.3 apart.
        refused.add(new double[][] {ray(eye, new double[] {0.1, 0.2, -1}, Double.POSITIVE_INFINITY),
            ray(eye, new double[] {0.4, 0.5, -1}, Double.POSITIVE_INFINITY)});
        for (double[][] rays : refused) {
            assertFalse(walk(rays, false, TraversalStack.get().packet()), "refused: " + rays.length + " rays");
        }
        double[][] tooMany = new double[RayPacket.SIZE + 1][];
        for (int r = 0; r < tooMany.length; r++) {
            tooMany[r] = ray(eye, new double[] {0.1, 0.2, -1}, Double.POSITIVE_INFINITY);
        }
        assertFalse(walk(tooMany, false, TraversalStack.get().packet()), "more rays than a packet holds");
    }

    @Test
    void noRayFromInsideAClosedMeshEscapesThroughAPacket() {
        // A sphere from a subdivided octahedron, turned so that no direction to a vertex has a zero component.
        List<double[]> vertices = new ArrayList<>();
        List<int[]> faces = new ArrayList<>();
        sphere(vertices, faces, 4);
        double[] positions = new double[3 * vertices.size()];
        for (int v = 0; v < vertices.size(); v++) {
            System.arraycopy(vertices.get(v), 0, positions, 3 * v, 3);
        }
        int[] triangles = faces.stream().flatMapToInt(java.util.Arrays::stream).toArray();
        TriangleBvh closed = TriangleBvh.build(new double[][] {positions}, new int[][] {triangles},
                new long[][] {new long[(faces.size() + 63) / 64]});
        double[] centre = {0.013, -0.021, 0.007};
        // Rays at every vertex and edge midpoint, in packets of the rays through one cell of a fine grid of
        // directions (within one octant: the cells are the grid's on the cube of directions).
        java.util.Map<Long, List<double[]>> cells = new java.util.TreeMap<>();
        for (int[] f : faces) {
            for (int k = 0; k < 3; k++) {
                double[] p = vertices.get(f[k]), q = vertices.get(f[(k + 1) % 3]);
                for (double[] target : new double[][] {p, {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2}}) {
                    double[] d = {target[0] - centre[0], target[1] - centre[1], target[2] - centre[2]};
                    double m = Math.max(Math.abs(d[0]), Math.max(Math.abs(d[1]), Math.abs(d[2])));
                    long cell = 0;
                    for (int a = 0; a < 3; a++) {
                        cell = cell * 64 + (long) Math.floor((d[a] / m + 1) * 16) * 2 + (d[a] < 0 ? 1 : 0);
                    }
                    cells.computeIfAbsent(cell, c -> new ArrayList<>()).add(ray(centre, d, Double.POSITIVE_INFINITY));
                }
            }
        }
        List<List<double[]>> bundles = new ArrayList<>(cells.values());
        int escapes = 0, rays = 0, taken = 0, packets = 0;
        RayPacket packet = TraversalStack.get().packet();
        for (List<double[]> bundle : bundles) {
            for (int from = 0; from < bundle.size(); from += RayPacket.SIZE) {
                double[][] group = bundle.subList(from, Math.min(bundle.size(), from + RayPacket.SIZE))
                        .toArray(double[][]::new);
                for (boolean anyHit : new boolean[] {false, true}) {
                    if (walk(group, anyHit, packet, closed)) {
                        taken++;
                        for (int r = 0; r < group.length; r++) {
                            escapes += packet.t[r] == Double.POSITIVE_INFINITY ? 1 : 0;
                        }
                    }
                }
                rays += group.length;
                packets++;
            }
        }
        assertEquals(0, escapes, "escapes through the packet walk, " + rays + " rays");
        assertTrue(closed.takesPackets() ? taken > packets : taken == 0, "packets taken: " + taken + " of 2 × " + packets);
    }

    /**
     * Walks {@code rays} as one packet and, if it was taken, compares each ray's answer with the
     * single walk's; returns the rays that hit, or −1 if it was not taken.
     */
    private static int compare(double[][] rays, boolean anyHit) {
        return compare(TREE, rays, anyHit);
    }

    /** {@link #compare(double[][], boolean)} through {@code tree}. */
    private static int compare(TriangleBvh tree, double[][] rays, boolean anyHit) {
        TraversalStack stacks = TraversalStack.get();
        RayPacket packet = stacks.packet();
        if (!walk(rays, anyHit, packet, tree)) {
            return -1;
        }
        double[] t = packet.t.clone(), b1 = packet.b1.clone(), b2 = packet.b2.clone();
        int[] part = packet.part.clone(), triangle = packet.triangle.clone();
        int hits = 0;
        for (int r = 0; r < rays.length; r++) {
            double[] q = rays[r];
            double single = tree.walk(q[0], q[1], q[2], q[3], q[4], q[5], 1 / q[3], 1 / q[4], 1 / q[5], q[6], anyHit,
                    null, stacks);
            String which = "ray " + r + " of " + rays.length + (anyHit ? ", any hit" : "");
            if (anyHit) {
                assertEquals(single == Double.POSITIVE_INFINITY, t[r] == Double.POSITIVE_INFINITY, which);
                hits += single == Double.POSITIVE_INFINITY ? 0 : 1;
                continue;
            }
            assertEquals(Double.doubleToRawLongBits(single), Double.doubleToRawLongBits(t[r]), which);
            if (single == Double.POSITIVE_INFINITY) {
                assertEquals(-1, triangle[r], which);
                continue;
            }
            hits++;
            assertEquals(stacks.hitPart, part[r], which);
            assertEquals(stacks.hitTriangle, triangle[r], which);
            assertEquals(Double.doubleToRawLongBits(stacks.hitBary[0]), Double.doubleToRawLongBits(b1[r]), which);
            assertEquals(Double.doubleToRawLongBits(stacks.hitBary[1]), Double.doubleToRawLongBits(b2[r]), which);
        }
        return hits;
    }

    private static boolean walk(double[][] rays, boolean anyHit, RayPacket packet) {
        return walk(rays, anyHit, packet, TREE);
    }

    /** Walks {@code rays} ({@link #ray}'s seven numbers each) through {@code tree} as one packet. */
    private static boolean walk(double[][] rays, boolean anyHit, RayPacket packet, TriangleBvh tree) {
        int n = rays.length;
        double[][] a = new double[9][n];
        for (int r = 0; r < n; r++) {
            for (int k = 0; k < 6; k++) {
                a[k][r] = rays[r][k];
            }
            for (int k = 0; k < 3; k++) {
                a[6 + k][r] = 1 / rays[r][3 + k];
            }
            if (r < RayPacket.SIZE) {
                packet.limit[r] = rays[r][6];
            }
        }
        return tree.walkPacket(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], 0, n, anyHit, packet);
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static double length(double[] a) {
        return Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    }

    private static double[] unit(double[] a) {
        double l = length(a);
        return new double[] {a[0] / l, a[1] / l, a[2] / l};
    }

    private static double sign(SplittableRandom random) {
        return random.nextBoolean() ? 1 : -1;
    }

    /** A ray as seven numbers: origin, direction, maximum distance. */
    private static double[] ray(double[] o, double[] d, double maxDistance) {
        return new double[] {o[0], o[1], o[2], d[0], d[1], d[2], maxDistance};
    }

    /** An octahedron's faces split {@code levels} times, its vertices pushed onto the unit sphere and turned; vertices shared. */
    private static void sphere(List<double[]> vertices, List<int[]> faces, int levels) {
        double[][] start = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (double[] v : start) {
            vertices.add(v);
        }
        int[][] octahedron = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
        List<int[]> current = new ArrayList<>(List.of(octahedron));
        java.util.Map<Long, Integer> middle = new java.util.HashMap<>();
        for (int level = 0; level < levels; level++) {
            List<int[]> next = new ArrayList<>();
            for (int[] f : current) {
                int ab = mid(vertices, middle, f[0], f[1]), bc = mid(vertices, middle, f[1], f[2]);
                int ca = mid(vertices, middle, f[2], f[0]);
                next.add(new int[] {f[0], ab, ca});
                next.add(new int[] {ab, f[1], bc});
                next.add(new int[] {ca, bc, f[2]});
                next.add(new int[] {ab, bc, ca});
            }
            current = next;
        }
        faces.addAll(current);
        double c = Math.cos(0.7), s = Math.sin(0.7), c2 = Math.cos(0.4), s2 = Math.sin(0.4);
        for (int v = 0; v < vertices.size(); v++) {
            double[] p = vertices.get(v);
            double len = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            double x = p[0] / len, y = p[1] / len, z = p[2] / len;
            double x1 = c * x - s * y, y1 = s * x + c * y;
            vertices.set(v, new double[] {x1, c2 * y1 - s2 * z, s2 * y1 + c2 * z});
        }
    }

    private static int mid(List<double[]> vertices, java.util.Map<Long, Integer> middle, int a, int b) {
        long key = (long) Math.min(a, b) << 32 | Math.max(a, b);
        return middle.computeIfAbsent(key, k -> {
            double[] p = vertices.get(a), q = vertices.get(b);
            vertices.add(new double[] {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
            return vertices.size() - 1;
        });
    }
}
