package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import rayo.geometry.accel.TraversalStack;
import rayo.geometry.accel.TriangleBvh;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * Which primitives go in the aggregate's one tree over triangles (meshes placed as they are)
 * and which in its tree of objects, and the limits of the one tree's leaf entries. The answers
 * themselves are checked against brute force in {@code SceneBruteForceTest}.
 */
class AggregateTest {

    @Test
    void meshesPlacedAsTheyAreGoInOneTreeAndInstancesInTheTreeOfObjects() {
        Mesh a = TestMeshes.sphere(6, 12, 1);
        Mesh b = TestMeshes.grid(4, (i, j) -> 0);
        Mesh instance = a.withTransform(Transform.translation(new Vector3(5, 0, 0)));
        Aggregate aggregate = new Aggregate(List.of(a, new Sphere(1, Transform.translation(new Vector3(0, 5, 0))), b,
                instance, new Plane(Vector3.UNIT_Z)));
        String d = aggregate.toString();
        assertTrue(d.contains("2 meshes in one tree") && d.contains("1 unbounded") && d.contains("nodes over objects"), d);
        // The one tree reports the object index of each mesh in the list, and its triangle.
        Ray down = new Ray(new Vector3(0.05, 0.1, 3), new Vector3(0, 0, -1));
        CollisionData hit = aggregate.intersect(down);
        assertEquals(0, hit.getObjectIndex());
        assertEquals(a.checkCollision(down).getTriangleIndex(), hit.getTriangleIndex());
        assertEquals(a.hitDistance(down), hit.getT());
        Ray onSheet = new Ray(new Vector3(2.5, 2.5, 3).add(new Vector3(-2.4, -2.4, 0)), new Vector3(0, 0, -1));
        assertEquals(b.hitDistance(onSheet) < a.hitDistance(onSheet) ? 2 : 0, aggregate.intersect(onSheet).getObjectIndex());
        CollisionData far = aggregate.intersect(new Ray(new Vector3(5, 0, 3), new Vector3(0, 0, -1)));
        assertEquals(3, far.getObjectIndex(), "the instance, from the tree of objects");
    }

    @Test
    void aMeshesOwnHierarchyIsBuiltOnlyWhenItIsQueriedAlone() {
        Mesh a = TestMeshes.sphere(6, 12, 1);
        new Aggregate(List.of(a, TestMeshes.sphere(4, 8, 2))).hitDistance(new Ray(new Vector3(0, 0, 5), new Vector3(0, 0, -1)));
        assertFalse(a.hierarchyBuilt(), "walked within the aggregate's one tree");
        a.hitDistance(new Ray(new Vector3(0, 0, 5), new Vector3(0, 0, -1)));
        assertTrue(a.hierarchyBuilt());
        assertTrue(a.withTransform(Transform.translation(Vector3.UNIT_X)).hierarchyBuilt(), "instances share it");
    }

    @Test
    void theLeafEntriesLimitWhatOneTreeHolds() {
        // One part: the whole 31 bits; 2048 parts (11 bits): at most 2^20 triangles each.
        assertTrue(TriangleBvh.fits(1, Mesh.MAX_TRIANGLES, Mesh.MAX_TRIANGLES));
        assertTrue(TriangleBvh.fits(2048, 1 << 20, 1 << 26));
        assertFalse(TriangleBvh.fits(2048, (1 << 20) + 1, 1 << 26));
        assertFalse(TriangleBvh.fits(2049, 1 << 20, 1 << 26), "12 bits of part leave 19");
        assertTrue(TriangleBvh.fits(2049, 1 << 19, 1 << 26));
        assertFalse(TriangleBvh.fits(3, 10, Mesh.MAX_TRIANGLES + 1L), "more than one hierarchy holds");
        assertFalse(TriangleBvh.fits(0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> TriangleBvh.build(new double[0][], new int[0][], new long[0][]));
        // The leaves' copy of the corners: nine doubles a triangle in one array.
        assertTrue(TriangleBvh.cornersFit(Integer.MAX_VALUE / 9));
        assertFalse(TriangleBvh.cornersFit(Integer.MAX_VALUE / 9 + 1));
    }

    @Test
    void theCornersGoInTheLeavesOnlyWhenAskedAndChangeNoAnswer() {
        Mesh a = TestMeshes.sphere(6, 12, 1);
        Mesh b = TestMeshes.grid(4, (i, j) -> 0.3 * i * j);
        Aggregate compact = new Aggregate(List.of(a, b));
        Aggregate copied = new Aggregate(List.of(a, b), true);
        assertFalse(compact.toString().contains("corners copied"), compact.toString());
        assertTrue(copied.toString().contains("2 meshes in one tree (corners copied into its leaves)"), copied.toString());
        java.util.SplittableRandom r = new java.util.SplittableRandom(5);
        int hits = 0;
        for (int i = 0; i < 2000; i++) {
            Ray ray = new Ray(new Vector3(4 * r.nextDouble() - 2, 4 * r.nextDouble() - 2, 4 * r.nextDouble() - 2),
                    new Vector3(r.nextDouble() - 0.5, r.nextDouble() - 0.5, r.nextDouble() - 0.5));
            if (SameAnswers.assertSameHit(compact.intersect(ray), copied.intersect(ray), "ray " + i)) {
                hits++;
            }
            assertEquals(compact.intersects(ray), copied.intersects(ray), "ray " + i);
        }
        assertTrue(hits > 400, hits + " of 2000 rays hit: too few to compare");
    }

    @Test
    void theWinnerRecordNamesThePartAndTheTriangle() {
        Mesh a = TestMeshes.grid(3, (i, j) -> 0), b = TestMeshes.grid(3, (i, j) -> 1);
        TriangleBvh tree = TriangleBvh.build(new double[][] {a.positionArray(), b.positionArray()},
                new int[][] {a.triangleArray(), b.triangleArray()}, new long[][] {a.degenerateFlags(), b.degenerateFlags()});
        TraversalStack stacks = TraversalStack.get();
        double t = tree.walk(0.3, 0.4, 5, 0, 0, -1, 1 / 0.0, 1 / 0.0, -1, Double.POSITIVE_INFINITY, false, null, stacks);
        int part = stacks.hitPart, triangle = stacks.hitTriangle;
        Object geometry = stacks.hitGeometry;
        Ray down = new Ray(new Vector3(0.3, 0.4, 5), new Vector3(0, 0, -1));
        assertEquals(b.hitDistance(down), t);
        assertEquals(1, part, "the upper sheet, part 1");
        assertEquals(b.checkCollision(down).getTriangleIndex(), triangle);
        assertTrue(geometry == b.triangleArray());
        assertEquals(Double.POSITIVE_INFINITY, tree.walk(0.3, 0.4, 5, 0, 0, 1, 1 / 0.0, 1 / 0.0, 1, Double.POSITIVE_INFINITY, true, null, stacks));
    }

    /**
     * Whether two hierarchies walk the same tree: the binary tree itself, or a wide tree with the
     * same boxes, children and entries (a copy of the corners changes only the entries' payloads).
     */
    private static boolean sameTree(Object x, Object y) {
        if (x instanceof rayo.geometry.accel.WideBvh a && y instanceof rayo.geometry.accel.WideBvh b) {
            if (a.nodeCount() != b.nodeCount() || a.width != b.width
                    || !java.util.Arrays.equals(a.entryOrder(), b.entryOrder())) {
                return false;
            }
            for (int node = 0; node < a.nodeCount(); node++) {
                for (int c = 0; c < a.width; c++) {
                    for (int face = 0; face < 6; face++) {
                        if (Float.compare(a.box(node, face, c), b.box(node, face, c)) != 0) {
                            return false;
                        }
                    }
                    if (a.child(node, c) != b.child(node, c)) {
                        return false;
                    }
                }
            }
            return true;
        }
        return x == y;
    }

    @Test
    void theCornersGoInAndOutOfTheLeavesWithoutASecondBuild() {
        Mesh a = TestMeshes.sphere(6, 12, 1);
        Mesh b = TestMeshes.grid(4, (i, j) -> 0.3 * i * j);
        TriangleBvh tree = TriangleBvh.build(new double[][] {a.positionArray(), b.positionArray()},
                new int[][] {a.triangleArray(), b.triangleArray()}, new long[][] {a.degenerateFlags(), b.degenerateFlags()});
        TriangleBvh withCopy = tree.withCornersCopied(true);
        assertTrue(withCopy.copiesCorners());
        assertTrue(sameTree(withCopy.nodes(), tree.nodes()), "the same tree, not built again");
        assertTrue(tree.withCornersCopied(false) == tree, "already so: itself");
        assertFalse(withCopy.withCornersCopied(false).copiesCorners());
        assertTrue(sameTree(withCopy.withCornersCopied(false).nodes(), tree.nodes()));

        Aggregate compact = new Aggregate(List.of(a, b, new Sphere(0.5, Transform.translation(new Vector3(1.5, 0, 0)))));
        Aggregate derived = compact.withCornersCopiedIntoLeaves(true);
        Aggregate built = new Aggregate(List.of(a, b, compact.get(2)), true);
        assertFalse(compact.copiesCornersIntoLeaves());
        assertTrue(derived.copiesCornersIntoLeaves());
        assertTrue(compact.withCornersCopiedIntoLeaves(false) == compact);
        assertTrue(derived.withCornersCopiedIntoLeaves(true) == derived);
        assertFalse(derived.withCornersCopiedIntoLeaves(false).copiesCornersIntoLeaves());
        assertEquals(built.toString(), derived.toString());
        Aggregate noMeshes = new Aggregate(List.of(new Sphere(1)));
        assertTrue(noMeshes.withCornersCopiedIntoLeaves(true) == noMeshes, "nothing to copy");
        assertFalse(noMeshes.copiesCornersIntoLeaves());

        java.util.SplittableRandom r = new java.util.SplittableRandom(9);
        int hits = 0;
        for (int i = 0; i < 2000; i++) {
            Ray ray = new Ray(new Vector3(4 * r.nextDouble() - 2, 4 * r.nextDouble() - 2, 4 * r.nextDouble() - 2),
                    new Vector3(r.nextDouble() - 0.5, r.nextDouble() - 0.5, r.nextDouble() - 0.5));
            CollisionData y = derived.intersect(ray);
            SameAnswers.assertSameHit(compact.intersect(ray), y, "ray " + i);
            if (SameAnswers.assertSameHit(built.intersect(ray), y, "ray " + i)) {
                hits++;
            }
            assertEquals(built.intersects(ray), derived.intersects(ray), "ray " + i);
        }
        assertTrue(hits > 400, hits + " of 2000 rays hit: too few to compare");
    }
}
