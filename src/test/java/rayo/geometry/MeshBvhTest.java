package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.Function;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.api.Test;
import rayo.geometry.accel.BvhBuilder;
import rayo.geometry.accel.TraversalStack;
import rayo.geometry.accel.BinaryBvh;
import rayo.geometry.accel.WideBvh;
import rayo.math.EulerAngles;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The mesh hierarchy against brute force: for every test mesh and many rays, the BVH's
 * closest hit equals the minimum over all its triangles tested one by one (same kernel, so
 * the same {@code t} bit for bit), its any-hit answer equals "some triangle is hit", and the
 * tree keeps its invariants.
 */
class MeshBvhTest {

    private static final int RAYS = 4000;

    static Stream<Arguments> meshes() {
        return Stream.of(
                Arguments.of("random soup", soup(600, 1, 7)),
                Arguments.of("closed sphere", TestMeshes.sphere(24, 48, 1)),
                Arguments.of("flat grid in z = 0", TestMeshes.grid(40, (x, y) -> 0)),
                Arguments.of("far from the origin", offset(TestMeshes.sphere(12, 24, 3), 1e6)),
                Arguments.of("with degenerate triangles", withDegenerates(soup(300, 1, 11))),
                Arguments.of("identical triangles", identical(50)),
                Arguments.of("exponentially spaced", exponential(200)),
                Arguments.of("one triangle", soup(1, 1, 3)),
                Arguments.of("2^21 vertices", spread(soup(200, 1, 17), 1 << 21)),
                Arguments.of("more than 2^21 vertices", spread(soup(200, 1, 13), (1 << 21) + 600)));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("meshes")
    void theWideWalkReadsCornersInLeafOrderUnlessAVertexIndexNeedsMoreThan21Bits(String name, Mesh mesh) {
        // (The scalar walk never does: its binary nodes leave no room in the memory budget.)
        boolean fits = mesh.getVertexCount() <= 1 << 21;
        assertEquals(mesh.tree() instanceof WideBvh && fits, mesh.hierarchy().packsVertices(), name);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("meshes")
    void closestHitEqualsBruteForce(String name, Mesh mesh) {
        checkAgainstBruteForce(mesh, 101);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("meshes")
    void anInstanceUnderATransformEqualsBruteForce(String name, Mesh mesh) {
        Mesh instance = mesh.withTransform(Transform.trs(new Vector3(0.5, -2, 3),
                EulerAngles.ofDegrees(30, -20, 75), new Vector3(2, 0.5, 1.5)));
        assertTrue(instance.sharesGeometryWith(mesh));
        assertTrue(instance.tree() == mesh.tree(), "an instance shares the hierarchy");
        checkAgainstBruteForce(instance, 202);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("meshes")
    void theTreeKeepsItsInvariants(String name, Mesh mesh) {
        BinaryBvh bvh = mesh.buildTree();
        int[] seen = new int[mesh.getTriangleCount()];
        checkNode(mesh, bvh, 0, seen, 0);
        for (int tri = 0; tri < seen.length; tri++) {
            assertEquals(mesh.isDegenerate(tri) ? 0 : 1, seen[tri], "triangle " + tri + " appears once unless degenerate");
        }
        assertTrue(bvh.depth <= BvhBuilder.MAX_SAH_DEPTH + 32 - Integer.numberOfLeadingZeros(seen.length) + 1,
                "depth " + bvh.depth);
        assertTrue(bvh.depth < TraversalStack.SIZE, "the walk's stack fits");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("meshes")
    void theWideTreesKeepTheirInvariants(String name, Mesh mesh) {
        BinaryBvh binary = mesh.buildTree();
        for (int width : new int[] {4, 8}) {
            WideBvh fixed = WideBvh.collapse(binary, width);
            assertTrue(fixed.order == binary.order, "the wide tree shares the binary tree's leaf order");
            long[] payload = new long[fixed.order.length];
            java.util.Arrays.setAll(payload, k -> 0x9E3779B97F4A7C15L * (fixed.order[k] + 1));
            for (WideBvh wide : new WideBvh[] {fixed, fixed.withEntriesInline(payload)}) {
                assertEquals(width, wide.width);
                assertEquals(fixed.nodeCount(), wide.nodeCount(), "the same nodes with the entries inline");
                int[] seen = new int[mesh.getTriangleCount()];
                int[] nodesSeen = new int[wide.nodeCount()];
                int depth = checkWideNode(mesh, wide, 0, seen, nodesSeen);
                for (int tri = 0; tri < seen.length; tri++) {
                    assertEquals(mesh.isDegenerate(tri) ? 0 : 1, seen[tri], "triangle " + tri + " appears once unless degenerate");
                }
                for (int n = 0; n < nodesSeen.length; n++) {
                    assertEquals(1, nodesSeen[n], "node " + n + " is reached once");
                }
                assertTrue(depth <= binary.depth + 1, "no deeper than the binary tree: " + depth + " > " + binary.depth);
                assertTrue(wide.stackNeed <= TraversalStack.WIDE_SIZE, "the walk's stack fits");
                assertTrue(wide.nodeCount() <= Math.max(1, binary.nodeCount() / 2),
                        wide.nodeCount() + " wide nodes for " + binary.nodeCount() + " binary ones");
                for (int near : new int[] {wide.nearX(1), wide.nearX(-1), wide.nearY(1), wide.nearY(-1), wide.nearZ(1),
                        wide.nearZ(-1)}) {
                    assertEquals(near, wide.far(wide.far(near)), "far of far is near");
                    assertEquals(3 * width, Math.abs(wide.far(near) - near), "near and far of one axis are 3w apart");
                }
            }
        }
    }

    /**
     * With the entries inline, each node is its {@code 7w} floats and then its leaf children's
     * entries (id, payload), padded to 16 floats, the nodes in the fixed layout's order; the walks
     * read an inner child as its start ÷ 16 and the entries where its leaf code says.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("meshes")
    void theEntriesInlineFollowTheirNode(String name, Mesh mesh) {
        BinaryBvh binary = mesh.buildTree();
        for (int width : new int[] {4, 8}) {
            WideBvh fixed = WideBvh.collapse(binary, width);
            long[] payload = new long[fixed.order.length];
            java.util.Arrays.setAll(payload, k -> ~(long) k << 20 | k);
            WideBvh inline = fixed.withEntriesInline(payload);
            assertTrue(inline.entriesInline && inline.order == null && !fixed.entriesInline);
            int end = 0;
            for (int node = 0; node < inline.nodeCount(); node++) {
                int base = inline.base(node);
                assertEquals(end, base, "node " + node + " starts where the one before it ends");
                assertEquals(0, base % WideBvh.NODE_ALIGN, "node " + node + " starts at a multiple of 16 floats");
                int at = base + 7 * width;
                for (int c = 0; c < width; c++) {
                    for (int face = 0; face < 6; face++) {
                        assertEquals(fixed.box(node, face, c), inline.box(node, face, c), "the same boxes");
                    }
                    int raw = Float.floatToRawIntBits(inline.nodes[base + 6 * width + c]), child = fixed.child(node, c);
                    if (child >= 0 || child == WideBvh.EMPTY) {
                        assertEquals(child, inline.child(node, c), "the same inner child, or an empty slot");
                    } else {
                        assertEquals(raw, inline.child(node, c), "a leaf's code as stored");
                    }
                    if (child >= 0) {
                        assertEquals(inline.base(child), WideBvh.NODE_ALIGN * raw, "an inner child is stored as its start ÷ 16");
                    } else if (child != WideBvh.EMPTY) {
                        int count = WideBvh.leafCount(child), first = WideBvh.leafFirst(child);
                        assertEquals(count, WideBvh.leafCount(raw));
                        assertEquals(at, WideBvh.leafFirst(raw), "node " + node + "'s leaves follow it, in slot order");
                        for (int i = 0; i < count; i++) {
                            assertEquals(fixed.order[first + i], inline.leafEntry(raw, i));
                            assertEquals(payload[first + i], inline.leafPayload(raw, i));
                        }
                        at += WideBvh.ENTRY_FLOATS * count;
                    } else {
                        assertEquals(WideBvh.EMPTY, raw);
                    }
                }
                end = (at + WideBvh.NODE_ALIGN - 1) / WideBvh.NODE_ALIGN * WideBvh.NODE_ALIGN;
                for (int pad = at; pad < end; pad++) {
                    assertEquals(0, Float.floatToRawIntBits(inline.nodes[pad]), "the padding is zeros");
                }
            }
            assertEquals(end, inline.nodes.length, "nothing after the last node");
            long[] other = new long[payload.length];
            java.util.Arrays.setAll(other, k -> 3L * k - 7);
            WideBvh again = inline.withPayloads(other);
            int[] ids = inline.entryOrder();
            assertArrayEquals(ids, again.entryOrder(), "new payloads, the same entries");
            int k = 0;
            for (int node = 0; node < again.nodeCount(); node++) {
                for (int c = 0; c < width; c++) {
                    int child = again.child(node, c);
                    for (int i = 0; child < 0 && child != WideBvh.EMPTY && i < WideBvh.leafCount(child); i++, k++) {
                        assertEquals(other[k], again.leafPayload(child, i), "payload k goes to entry k of entryOrder");
                    }
                }
            }
            assertEquals(ids.length, k);
            assertThrows(IllegalArgumentException.class, () -> inline.withEntriesInline(payload), "already inline");
            assertThrows(IllegalArgumentException.class, () -> fixed.withEntriesInline(new long[payload.length + 1]));
            assertThrows(IllegalArgumentException.class, () -> inline.withPayloads(new long[payload.length - 1]));
            assertThrows(IllegalArgumentException.class, () -> fixed.withPayloads(payload), "not inline: no payloads to replace");
            assertThrows(IllegalStateException.class, () -> fixed.leafPayload(WideBvh.leafCode(0, 1), 0));
        }
    }

    /**
     * The optimal collapse is no worse in its own cost model than the greedy one it replaced
     * (open the inner child of largest area until the node is full), computed here from the
     * trees alone: {@code c_node} per node's box area, {@code c_tri} per triangle of a leaf's.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("meshes")
    void theCollapseCostsNoMoreThanTheGreedyOne(String name, Mesh mesh) {
        BinaryBvh binary = mesh.buildTree();
        if (binary.links[1] >= 0) {
            return; // a single leaf: nothing to collapse
        }
        for (int width : new int[] {4, 8}) {
            WideBvh wide = WideBvh.collapse(binary, width);
            double optimal = wideCost(wide, 0, area(binary.bounds, 0));
            double greedy = greedyCost(binary, 0, width);
            assertTrue(optimal <= greedy * (1 + 1e-12), name + ", " + width + " wide: " + optimal + " > greedy " + greedy);
        }
    }

    /** The model cost of wide node {@code node}, whose box has area {@code area}, and all below it. */
    private static double wideCost(WideBvh wide, int node, double area) {
        int w = wide.width;
        double cost = WideBvh.NODE_COST * area;
        for (int c = 0; c < w; c++) {
            int child = wide.child(node, c);
            if (child == WideBvh.EMPTY) {
                continue;
            }
            double dx = (double) wide.box(node, 3, c) - wide.box(node, 0, c);
            double dy = (double) wide.box(node, 4, c) - wide.box(node, 1, c);
            double dz = (double) wide.box(node, 5, c) - wide.box(node, 2, c);
            double a = dx * dy + dy * dz + dz * dx;
            cost += child >= 0 ? wideCost(wide, child, a) : WideBvh.TRIANGLE_COST * a * WideBvh.leafCount(child);
        }
        return cost;
    }

    /** The model cost of the greedy collapse of binary inner node {@code node}. */
    private static double greedyCost(BinaryBvh bvh, int node, int width) {
        List<Integer> slots = new ArrayList<>(List.of(node + 1, bvh.links[2 * node]));
        while (slots.size() < width) {
            int pick = -1;
            for (int i = 0; i < slots.size(); i++) {
                if (bvh.links[2 * slots.get(i) + 1] < 0
                        && (pick < 0 || area(bvh.bounds, slots.get(i)) > area(bvh.bounds, slots.get(pick)))) {
                    pick = i;
                }
            }
            if (pick < 0) {
                break;
            }
            int opened = slots.remove(pick);
            slots.add(pick, bvh.links[2 * opened]);
            slots.add(pick, opened + 1);
        }
        double cost = WideBvh.NODE_COST * area(bvh.bounds, node);
        for (int s : slots) {
            int meta = bvh.links[2 * s + 1];
            cost += meta >= 0 ? WideBvh.TRIANGLE_COST * area(bvh.bounds, s) * meta : greedyCost(bvh, s, width);
        }
        return cost;
    }

    private static double area(float[] bounds, int node) {
        int s = 6 * node;
        double dx = (double) bounds[s + 3] - bounds[s], dy = (double) bounds[s + 4] - bounds[s + 1];
        double dz = (double) bounds[s + 5] - bounds[s + 2];
        return dx * dy + dy * dz + dz * dx;
    }

    @Test
    void aWideTreeIsFourOrEightWide() {
        BinaryBvh binary = TestMeshes.sphere(6, 12, 1).buildTree();
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> WideBvh.collapse(binary, 6));
    }

    /** Checks a wide node and below; returns the depth below it in nodes (1 for a node of leaves). */
    private static int checkWideNode(Mesh mesh, WideBvh wide, int node, int[] seen, int[] nodesSeen) {
        nodesSeen[node]++;
        int w = wide.width, depth = 0, used = 0, previousInner = -1;
        boolean emptySeen = false;
        double previousArea = Double.POSITIVE_INFINITY;
        for (int c = 0; c < w; c++) {
            int child = wide.child(node, c);
            if (!wide.entriesInline) {
                assertEquals(Float.floatToRawIntBits(wide.nodes[8 * w * node + 6 * w + c]), child,
                        "a child is stored in its node, after the boxes");
                assertEquals(0, Float.floatToRawIntBits(wide.nodes[wide.base(node) + 7 * w + c]), "the node's padding is zeros");
            }
            if (child != WideBvh.EMPTY) {
                double dx = (double) wide.box(node, 3, c) - wide.box(node, 0, c);
                double dy = (double) wide.box(node, 4, c) - wide.box(node, 1, c);
                double dz = (double) wide.box(node, 5, c) - wide.box(node, 2, c);
                double area = dx * dy + dy * dz + dz * dx;
                assertTrue(area <= previousArea, "node " + node + "'s slots are ordered largest box first: slot " + c
                        + " has area " + area + " after " + previousArea);
                previousArea = area;
            }
            if (child == WideBvh.EMPTY) {
                emptySeen = true;
                for (int a = 0; a < 3; a++) {
                    assertEquals(Float.POSITIVE_INFINITY, wide.box(node, a, c), "an empty slot's box is empty");
                    assertEquals(Float.NEGATIVE_INFINITY, wide.box(node, 3 + a, c), "an empty slot's box is empty");
                }
                continue;
            }
            assertTrue(!emptySeen, "empty slots come last");
            used++;
            if (child >= 0) {
                assertTrue(child > node, "children after their parent");
                assertTrue(previousInner < 0 || child == previousInner + 1,
                        "node " + node + "'s inner children are side by side: " + child + " after " + previousInner);
                previousInner = child;
                depth = Math.max(depth, checkWideNode(mesh, wide, child, seen, nodesSeen));
                continue;
            }
            int count = WideBvh.leafCount(child);
            assertTrue(count >= 1 && count <= BvhBuilder.MAX_LEAF, "leaf size " + count);
            for (int i = 0; i < count; i++) {
                int tri = wide.leafEntry(child, i);
                seen[tri]++;
                for (int corner = 0; corner < 3; corner++) {
                    Vector3 v = mesh.getVertex(mesh.getTriangleVertex(tri, corner));
                    double[] x = {v.x(), v.y(), v.z()};
                    for (int a = 0; a < 3; a++) {
                        assertTrue(wide.box(node, a, c) < x[a] && x[a] < wide.box(node, 3 + a, c),
                                "the child box strictly contains triangle " + tri);
                    }
                }
            }
        }
        assertTrue(used >= 1 && used == wide.childCount(node), "node " + node + " has " + used + " children");
        return depth + 1;
    }

    @Test
    void aMeshOfOnlyDegenerateTrianglesHasNoTreeAndIsNeverHit() {
        Mesh mesh = new Mesh(new double[] {0, 0, 0, 1, 1, 1, 2, 2, 2}, new int[] {0, 1, 2, 0, 0, 1});
        assertNull(mesh.tree());
        Ray ray = new Ray(new Vector3(1, 1, 5), new Vector3(0, 0, -1));
        assertEquals(Double.POSITIVE_INFINITY, mesh.hitDistance(ray));
        assertTrue(!mesh.intersects(ray));
        assertTrue(!mesh.checkCollision(ray).isHit());
    }

    @Test
    void theCostCountsBoxesAndTriangles() {
        Mesh mesh = TestMeshes.sphere(24, 48, 1);
        Ray miss = new Ray(new Vector3(5, 5, 5), new Vector3(1, 0, 0));
        // The binary walk tests the root's box; the wide one the root's children's, in one visit,
        // unless it tests floats: then an origin this far (beyond 4 radii) meets the root's box first.
        int missCost = mesh.tree() instanceof WideBvh wide && !wide.floatBoxes ? wide.childCount(0) : 1;
        assertEquals(missCost, mesh.traversalCost(miss), "a ray away from the root box tests the root's boxes only");
        Ray through = new Ray(new Vector3(0.01, 0.02, 5), new Vector3(0, 0, -1));
        int cost = mesh.traversalCost(through);
        assertTrue(cost > 2 && cost < mesh.getTriangleCount() / 4, "cost " + cost);
    }

    private static void checkNode(Mesh mesh, BinaryBvh bvh, int node, int[] seen, int level) {
        assertTrue(level <= bvh.depth);
        int meta = bvh.links[2 * node + 1];
        if (meta < 0) {
            assertTrue(meta >= -8 && BinaryBvh.splitAxis(meta) <= 2, "axis");
            int first = node + 1, second = bvh.links[2 * node];
            assertTrue(second > first, "depth-first layout");
            assertEquals(area(bvh.bounds, second) < area(bvh.bounds, first), BinaryBvh.secondIsSmaller(meta),
                    "node " + node + " marks whether its second child's box is the smaller");
            for (int child : new int[] {first, second}) {
                for (int a = 0; a < 3; a++) {
                    assertTrue(bvh.bounds[6 * node + a] <= bvh.bounds[6 * child + a]);
                    assertTrue(bvh.bounds[6 * node + 3 + a] >= bvh.bounds[6 * child + 3 + a]);
                }
                checkNode(mesh, bvh, child, seen, level + 1);
            }
            return;
        }
        assertTrue(meta >= 1 && meta <= BvhBuilder.MAX_LEAF, "leaf size " + meta);
        for (int k = bvh.links[2 * node]; k < bvh.links[2 * node] + meta; k++) {
            int tri = bvh.order[k];
            seen[tri]++;
            for (int corner = 0; corner < 3; corner++) {
                Vector3 v = mesh.getVertex(mesh.getTriangleVertex(tri, corner));
                double[] c = {v.x(), v.y(), v.z()};
                for (int a = 0; a < 3; a++) {
                    assertTrue(bvh.bounds[6 * node + a] < c[a] && c[a] < bvh.bounds[6 * node + 3 + a],
                            "the box strictly contains triangle " + tri);
                }
            }
        }
    }

    /** Compares the mesh with a loop over {@link Triangle}s built from its triangles under its transform. */
    private static void checkAgainstBruteForce(Mesh mesh, long seed) {
        Triangle[] triangles = new Triangle[mesh.getTriangleCount()];
        for (int i = 0; i < triangles.length; i++) {
            if (!mesh.isDegenerate(i)) {
                triangles[i] = new Triangle(corner(mesh, i, 0), corner(mesh, i, 1), corner(mesh, i, 2), mesh.getTransform());
            }
        }
        AABB bounds = mesh.getWorldBounds();
        SplittableRandom random = new SplittableRandom(seed);
        Function<SplittableRandom, Ray> rays = r -> randomRay(r, bounds, triangles);
        int hits = 0;
        for (int k = 0; k < RAYS; k++) {
            Ray ray = rays.apply(random);
            double expected = Double.POSITIVE_INFINITY;
            int expectedTriangle = -1;
            for (int i = 0; i < triangles.length; i++) {
                if (triangles[i] == null) {
                    continue;
                }
                double t = triangles[i].hitDistance(ray);
                if (t < expected) {
                    expected = t;
                    expectedTriangle = i;
                }
            }
            double t = mesh.hitDistance(ray);
            if (t != expected) {
                fail("ray " + k + " " + ray + ": BVH t = " + t + ", brute force t = " + expected
                        + " (triangle " + expectedTriangle + ")");
            }
            assertEquals(expected != Double.POSITIVE_INFINITY, mesh.intersects(ray), () -> "any-hit, " + ray);
            CollisionData hit = mesh.checkCollision(ray);
            assertEquals(expected, hit.getT(), "checkCollision agrees with hitDistance");
            if (hit.isHit()) {
                hits++;
                // Of triangles tied at t, the walks name the least index (the first the loop found).
                assertEquals(expectedTriangle, hit.getTriangleIndex(), () -> "triangle index, " + ray);
                // The barycentrics come from the walk's record: they must be the winner's own.
                CollisionData alone = triangles[expectedTriangle].checkCollision(ray);
                assertEquals(alone.getB1(), hit.getB1(), () -> "b1 from the walk's record, " + ray);
                assertEquals(alone.getB2(), hit.getB2(), () -> "b2 from the walk's record, " + ray);
            }
        }
        assertTrue(hits > RAYS / 20, "the ray set must hit often enough to test something: " + hits);
    }

    private static Vector3 corner(Mesh mesh, int triangle, int corner) {
        return mesh.getVertex(mesh.getTriangleVertex(triangle, corner));
    }

    /**
     * A mix: rays between random points around the bounds, rays aimed at random vertices and
     * edge midpoints of triangles (so edges and vertices are crossed exactly), axis-aligned
     * rays (zero direction components), and short rays whose maximum distance cuts hits off.
     */
    private static Ray randomRay(SplittableRandom r, AABB b, Triangle[] triangles) {
        double pad = 0.05 * b.getSize().magnitude();
        Vector3 min = b.getMin().subtract(new Vector3(pad, pad, pad)), max = b.getMax().add(new Vector3(pad, pad, pad));
        Vector3 size = max.subtract(min);
        Vector3 from = new Vector3(min.x() - size.x() + 3 * size.x() * r.nextDouble(),
                min.y() - size.y() + 3 * size.y() * r.nextDouble(), min.z() - size.z() + 3 * size.z() * r.nextDouble());
        Vector3 to;
        int kind = r.nextInt(8);
        if (kind >= 5) {
            return extremeRay(r, kind, min, size, triangles);
        }
        Triangle target = triangles[r.nextInt(triangles.length)];
        if (kind == 0 || target == null) {
            to = new Vector3(min.x() + size.x() * r.nextDouble(), min.y() + size.y() * r.nextDouble(),
                    min.z() + size.z() * r.nextDouble());
        } else if (kind == 1) {
            to = world(target, r.nextInt(3));
        } else if (kind == 2) {
            int c = r.nextInt(3);
            to = world(target, c).add(world(target, (c + 1) % 3)).scale(0.5);
        } else if (kind == 3) {
            Vector3 inside = new Vector3(min.x() + size.x() * r.nextDouble(), min.y() + size.y() * r.nextDouble(),
                    min.z() + size.z() * r.nextDouble());
            int axis = r.nextInt(3);
            Vector3 d = axis == 0 ? Vector3.UNIT_X : axis == 1 ? Vector3.UNIT_Y : Vector3.UNIT_Z;
            return new Ray(inside, r.nextBoolean() ? d : d.negate());
        } else {
            Vector3 t = world(target, 0).scale(0.3).add(world(target, 1).scale(0.3))
                    .add(world(target, 2).scale(0.4));
            return new Ray(from, t.subtract(from).scale(0.5 + r.nextDouble()), r.nextDouble() * 2);
        }
        Vector3 d = to.subtract(from);
        return d.magnitude() > 0 ? new Ray(from, d.scale(0.25 + r.nextDouble())) : new Ray(from, Vector3.UNIT_Z);
    }

    /**
     * The rays the 8-wide float box test sets up apart ({@code FloatBoxes}): from far away (40
     * to 1000 sizes of the bounds) at a triangle's point; nearly along an axis with the other
     * components {@code 10⁻¹⁷} or {@code 10⁻¹³} of the largest (taken as zero) or {@code 10⁻¹¹}
     * (tested with their huge inverse); and of a direction scaled far down.
     */
    private static Ray extremeRay(SplittableRandom r, int kind, Vector3 min, Vector3 size, Triangle[] triangles) {
        Triangle target = triangles[r.nextInt(triangles.length)];
        Vector3 inside = new Vector3(min.x() + size.x() * r.nextDouble(), min.y() + size.y() * r.nextDouble(),
                min.z() + size.z() * r.nextDouble());
        Vector3 at = target == null ? inside : world(target, 0).scale(0.2).add(world(target, 1).scale(0.3))
                .add(world(target, 2).scale(0.5));
        if (kind == 5) {
            Vector3 away = new Vector3(r.nextDouble() - 0.5, r.nextDouble() - 0.5, r.nextDouble() - 0.5);
            double far = size.magnitude() * (40 + 960 * r.nextDouble());
            Vector3 from = at.add(away.scale(far / Math.max(away.magnitude(), 1e-3)));
            return new Ray(from, at.subtract(from));
        }
        if (kind == 6) {
            double[] tiny = {1e-17, -6e-17, 1e-13, -3e-13, 1e-11, -2e-11, 0};
            int axis = r.nextInt(3);
            double[] d = {tiny[r.nextInt(tiny.length)], tiny[r.nextInt(tiny.length)], tiny[r.nextInt(tiny.length)]};
            d[axis] = r.nextBoolean() ? 1 : -1;
            Vector3 dir = new Vector3(d[0], d[1], d[2]);
            // From outside the bounds along the axis, through a triangle's point.
            return new Ray(at.subtract(dir.scale(size.magnitude() * (1 + r.nextDouble()))), dir);
        }
        Vector3 from = at.add(new Vector3(r.nextDouble() - 0.5, r.nextDouble() - 0.5, r.nextDouble() - 0.5)
                .scale(3 * size.magnitude()));
        return new Ray(from, at.subtract(from).scale(0x1p-50));
    }

    private static Vector3 world(Triangle t, int corner) {
        return t.getTransform().transformPoint(t.getVertex(corner));
    }

    // ---- test meshes ----

    static Mesh soup(int count, double size, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        double[] p = new double[9 * count];
        int[] t = new int[3 * count];
        for (int i = 0; i < count; i++) {
            double cx = 10 * r.nextDouble(), cy = 10 * r.nextDouble(), cz = 10 * r.nextDouble();
            for (int c = 0; c < 3; c++) {
                p[9 * i + 3 * c] = cx + size * (r.nextDouble() - 0.5);
                p[9 * i + 3 * c + 1] = cy + size * (r.nextDouble() - 0.5);
                p[9 * i + 3 * c + 2] = cz + size * (r.nextDouble() - 0.5);
                t[3 * i + c] = 3 * i + c;
            }
        }
        return new Mesh(p, t);
    }

    /**
     * {@code mesh} with its vertices moved to the last of {@code vertices} slots (the others at
     * the origin, used by no triangle), so that its vertex indices end at {@code vertices − 1}.
     */
    static Mesh spread(Mesh mesh, int vertices) {
        int n = mesh.getVertexCount(), first = vertices - n;
        double[] p = new double[3 * vertices];
        for (int v = 0; v < n; v++) {
            Vector3 x = mesh.getVertex(v);
            p[3 * (first + v)] = x.x();
            p[3 * (first + v) + 1] = x.y();
            p[3 * (first + v) + 2] = x.z();
        }
        int[] t = triangles(mesh);
        for (int i = 0; i < t.length; i++) {
            t[i] += first;
        }
        return new Mesh(p, t);
    }

    static Mesh offset(Mesh mesh, double by) {
        double[] p = new double[3 * mesh.getVertexCount()];
        for (int v = 0; v < mesh.getVertexCount(); v++) {
            Vector3 x = mesh.getVertex(v);
            p[3 * v] = x.x() + by;
            p[3 * v + 1] = x.y() - by;
            p[3 * v + 2] = x.z() + by;
        }
        return new Mesh(p, triangles(mesh));
    }

    static Mesh withDegenerates(Mesh mesh) {
        int n = mesh.getTriangleCount();
        double[] p = new double[3 * mesh.getVertexCount() + 9];
        for (int v = 0; v < mesh.getVertexCount(); v++) {
            Vector3 x = mesh.getVertex(v);
            p[3 * v] = x.x();
            p[3 * v + 1] = x.y();
            p[3 * v + 2] = x.z();
        }
        int base = mesh.getVertexCount();
        double[] line = {2, 2, 2, 4, 4, 4, 8, 8, 8}; // collinear, through the soup
        System.arraycopy(line, 0, p, 3 * base, 9);
        int[] t = java.util.Arrays.copyOf(triangles(mesh), 3 * n + 6);
        t[3 * n] = base; t[3 * n + 1] = base + 1; t[3 * n + 2] = base + 2;
        t[3 * n + 3] = 0; t[3 * n + 4] = 0; t[3 * n + 5] = 1;
        return new Mesh(p, t);
    }

    static Mesh identical(int copies) {
        double[] p = {0, 0, 0, 1, 0, 0, 0, 1, 0.5};
        int[] t = new int[3 * copies];
        for (int i = 0; i < t.length; i++) {
            t[i] = i % 3;
        }
        return new Mesh(p, t);
    }

    static Mesh exponential(int count) {
        double[] p = new double[9 * count];
        int[] t = new int[3 * count];
        for (int i = 0; i < count; i++) {
            double x = Math.pow(1.1, i) * 1e-6;
            double[] tri = {x, 0, 0, x, 1, 0, x, 0, 1};
            System.arraycopy(tri, 0, p, 9 * i, 9);
            t[3 * i] = 3 * i; t[3 * i + 1] = 3 * i + 1; t[3 * i + 2] = 3 * i + 2;
        }
        return new Mesh(p, t);
    }

    private static int[] triangles(Mesh mesh) {
        int[] t = new int[3 * mesh.getTriangleCount()];
        for (int i = 0; i < t.length; i++) {
            t[i] = mesh.getTriangleVertex(i / 3, i % 3);
        }
        return t;
    }
}
