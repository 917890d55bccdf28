package rayo.geometry.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/**
 * The float box test's per-ray set-up ({@link FloatBoxes}, for {@link VectorWalk#walk8Float}): which rays it takes, and
 * that its slack and cull bound what the proof in its comment needs. The walk's answers against
 * brute force are checked by {@code MeshBvhTest}, {@code RaysFromBoxFacesTest} and the other
 * geometry tests, which run it whenever the 8-wide walk tests floats.
 */
class FloatBoxWalkTest {

    @Test
    void theInverseDirectionIsTheFloatOneZeroForTinyComponentsAndRefusedOutOfRange() {
        assertEquals(0.5f, FloatBoxes.inverse(2, 0.5, 2));
        assertEquals(Float.POSITIVE_INFINITY, FloatBoxes.inverse(0.0, Double.POSITIVE_INFINITY, 1));
        assertEquals(Float.NEGATIVE_INFINITY, FloatBoxes.inverse(-0.0, Double.NEGATIVE_INFINITY, 1));
        // 2^-40 of the largest component and less: as if zero, with d's sign.
        assertEquals(Float.POSITIVE_INFINITY, FloatBoxes.inverse(0x1p-40, 0x1p40, 1));
        assertEquals(Float.NEGATIVE_INFINITY, FloatBoxes.inverse(-6e-17, -1 / 6e-17, 1));
        assertEquals((float) (1 / 1e-12), FloatBoxes.inverse(1e-12, 1 / 1e-12, 1), "above 2^-40 of the largest: tested");
        assertEquals((float) (1 / 0x1.8p-44), FloatBoxes.inverse(0x1.8p-44, 1 / 0x1.8p-44, 0x1p-4), "|1/d| up to 2^44");
        assertEquals(Float.POSITIVE_INFINITY, FloatBoxes.inverse(0x1p-44, 0x1p44, 0x1p-4), "2^-40 of 2^-4: as if zero");
        assertTrue(Float.isNaN(FloatBoxes.inverse(0x1p-45, 0x1p45, 0x1p-45)), "a direction scaled far down");
        assertTrue(Float.isNaN(FloatBoxes.inverse(0x1p41, 0x1p-41, 0x1p41)), "|1/d| below 2^-40");
        assertTrue(Float.isNaN(FloatBoxes.inverse(Double.NaN, Double.NaN, 1)), "NaN is never taken");
    }

    @Test
    void aRayIsTakenAsItIsMovedToTheRootsBoxMissedOrLeftToTheDoubleWalk() {
        WideBvh tree = WideBvh.collapse(BvhBuilder.build(inputBoxes(0), ids(50)), 8).widenedForFloatBoxes();
        double x = tree.floatExtent;
        assertTrue(x > 10 && x < 12, "the boxes lie within about ±11: " + x);
        TraversalStack stacks = TraversalStack.get();
        // Within ±4X: as it is.
        assertEquals(FloatBoxes.AS_IS, setUp(tree, 4 * x, -4 * x, 1, 1, 2, 0.5, stacks));
        assertEquals((float) (4 * x), stacks.floatRay[0]);
        assertEquals(0.5f, stacks.floatRay[4]);
        assertEquals(0f, stacks.floatRay[6]);
        assertEquals(0, stacks.floatShift);
        // From far away at the boxes: moved to where it enters the root's box.
        assertEquals(FloatBoxes.MOVED, setUp(tree, 5, 5, 1e6, 0, 0, -1, stacks));
        double shift = stacks.floatShift;
        float top = tree.rootBox[5];
        assertTrue(shift <= 1e6 - top && shift > 1e6 - top - 1e-6, "t_s is the entry into the root's box: " + shift);
        assertEquals((float) (1e6 - shift), stacks.floatRay[2]);
        assertEquals(FloatBoxes.down(-shift), stacks.floatRay[6]);
        assertTrue(stacks.floatRay[6] <= -shift);
        // From far away past the boxes, or stopping short of them: a miss.
        assertEquals(FloatBoxes.MISS, setUp(tree, 100, 5, 1e6, 0, 0, -1, stacks));
        assertEquals(FloatBoxes.MISS, FloatBoxes.setUp(tree, 5, 5, 1e6, 0, 0, -1, 1 / 0.0, 1 / 0.0, -1, 1e5, stacks));
        // A direction scaled far down: the double walk.
        assertEquals(FloatBoxes.DOUBLES, setUp(tree, 1, 1, 1, 0x1p-46, 0x1p-46, 0x1p-46, stacks));
    }

    private static int setUp(WideBvh tree, double ox, double oy, double oz, double dx, double dy, double dz,
            TraversalStack stacks) {
        return FloatBoxes.setUp(tree, ox, oy, oz, dx, dy, dz, 1 / dx, 1 / dy, 1 / dz, Double.POSITIVE_INFINITY, stacks);
    }

    @Test
    void aTreeFarFromTheOriginOfItsCoordinatesForItsSizeIsNotTestedInFloats() {
        assertTrue(FloatBoxes.treeTaken(52, 104), "the lecture scene");
        assertTrue(FloatBoxes.treeTaken(80, 10));
        assertFalse(FloatBoxes.treeTaken(81, 10), "beyond 8 sides of its root's box");
        assertFalse(FloatBoxes.treeTaken(1e6 + 3, 6), "MeshBvhTest's sphere far from the origin");
        assertFalse(FloatBoxes.treeTaken(0x1p59, 0x1p59), "beyond 2^58");
        assertFalse(FloatBoxes.treeTaken(Double.NaN, 1));
    }

    @Test
    void anEightWideTreeIsWidenedByWOnEverySideAndKeepsItsShape() {
        for (double at : new double[] {1, 1e3, 1e17}) {
            WideBvh plain = tree(at, 8);
            assertFalse(plain.floatBoxes, "the collapse leaves the boxes as they are");
            WideBvh wide = plain.widenedForFloatBoxes();
            assertTrue(wide.floatBoxes);
            assertEquals(plain.coordinateExtent(), wide.floatExtent, "X is measured before the widening");
            assertTrue(wide.order == plain.order && wide.nodeCount() == plain.nodeCount(), "the same nodes and leaves");
            for (int node = 0; node < wide.nodeCount(); node++) {
                for (int c = 0; c < 8; c++) {
                    assertEquals(plain.child(node, c), wide.child(node, c), "the same children");
                }
            }
            double w = FloatBoxes.widening(wide.floatExtent);
            // Every leaf box holds the boxes of its primitives grown by W on every side.
            double[] input = inputBoxes(at);
            int leaves = 0;
            for (int slot = 0; slot < 8 * wide.nodeCount(); slot++) {
                int node = slot / 8, c = slot % 8, child = wide.child(node, c);
                if (child == WideBvh.EMPTY) {
                    assertEquals(Float.POSITIVE_INFINITY, wide.box(node, 0, c), "an empty slot stays empty");
                    continue;
                }
                if (!WideBvh.isLeaf(child)) {
                    continue;
                }
                leaves++;
                for (int k = WideBvh.leafFirst(child), end = k + WideBvh.leafCount(child); k < end; k++) {
                    int p = wide.order[k];
                    for (int axis = 0; axis < 3; axis++) {
                        float lo = wide.box(node, axis, c), hi = wide.box(node, axis + 3, c);
                        assertTrue(lo <= input[6 * p + axis] - w && hi >= input[6 * p + 3 + axis] + w,
                                "leaf slot " + slot + ", primitive " + p + ", axis " + axis + ": not widened by W = " + w);
                    }
                }
            }
            assertTrue(leaves > 0);
            for (int axis = 0; axis < 3; axis++) {
                for (int c = 0; c < 8; c++) {
                    if (wide.child(0, c) != WideBvh.EMPTY) {
                        assertTrue(wide.rootBox[axis] <= wide.box(0, axis, c)
                                && wide.rootBox[3 + axis] >= wide.box(0, 3 + axis, c), "the root's box holds its children's");
                    }
                }
            }
        }
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> tree(1, 8).widenedForFloatBoxes().widenedForFloatBoxes(), "widened twice");
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> tree(1, 4).widenedForFloatBoxes(), "a 4-wide tree");
    }

    private static int[] ids(int n) {
        int[] ids = new int[n];
        for (int i = 0; i < n; i++) {
            ids[i] = i;
        }
        return ids;
    }

    /** A wide tree over the 50 boxes of {@link #inputBoxes}, collapsed from the binary SAH tree. */
    private static WideBvh tree(double at, int width) {
        double[] boxes = inputBoxes(at);
        WideBvh wide = WideBvh.collapse(BvhBuilder.build(boxes, ids(boxes.length / 6)), width);
        int empty = 0;
        for (int node = 0; node < wide.nodeCount(); node++) {
            for (int c = 0; c < width; c++) {
                empty += wide.child(node, c) == WideBvh.EMPTY ? 1 : 0;
            }
        }
        assertTrue(empty > 0, "the tree must have empty slots for the check to mean something");
        return wide;
    }

    /** 50 unit boxes (at least one float step wide) spread around {@code at}, six doubles each. */
    private static double[] inputBoxes(double at) {
        SplittableRandom random = new SplittableRandom(23);
        int n = 50;
        double[] boxes = new double[6 * n];
        for (int i = 0; i < n; i++) {
            for (int axis = 0; axis < 3; axis++) {
                double lo = at + at * 1e-3 * random.nextDouble() + 10 * random.nextDouble();
                boxes[6 * i + axis] = lo;
                boxes[6 * i + 3 + axis] = lo + Math.max(1, Math.ulp((float) lo));
            }
        }
        return boxes;
    }

    /**
     * The heart of the proof: for random origins (rarely floats) within {@code ±4X}, random
     * directions and random planes within {@code ±X}, from planes at the origin itself to planes
     * at {@code ±X}, the float distance to the plane widened by {@code W} (as the tree stores it)
     * is never above the exact distance to the plane itself when the plane is a near one, and
     * never below it when it is a far one. The exact distance is computed in {@link BigDecimal};
     * the float arithmetic is the vector test's, lane by lane.
     */
    @Test
    void theFloatDistancesToTheWidenedPlanesBoundTheExactOnes() {
        SplittableRandom random = new SplittableRandom(21);
        MathContext exact = new MathContext(80);
        for (int k = 0; k < 200_000; k++) {
            double extent = Math.scalb(1 + random.nextDouble(), random.nextInt(-20, 57));
            double o = FloatBoxes.ORIGIN_SCALE * extent * (2 * random.nextDouble() - 1) * (random.nextInt(4) == 0 ? 1e-6 : 1);
            double d = (random.nextBoolean() ? 1 : -1) * Math.scalb(1 + random.nextDouble(), random.nextInt(-39, 39));
            double i = 1 / d;
            float x = switch (random.nextInt(4)) {
                case 0 -> (float) o; // at the origin, up to its rounding
                case 1 -> (random.nextBoolean() ? 1 : -1) * (float) extent; // at the tree's edge
                case 2 -> Math.nextUp((float) o); // the float beside it
                default -> (float) (extent * (2 * random.nextDouble() - 1));
            };
            if (Math.abs(x) > extent) {
                x = Math.nextAfter(x, 0); // within ±X: a float rounding moves less than one step
            }
            if (Math.abs(x) > extent) {
                continue; // (the origin beyond X at case 0 or 2)
            }
            double w = FloatBoxes.widening(extent);
            boolean near = random.nextBoolean();
            // A near plane is a box's low face when d > 0 and its high face when d < 0.
            boolean low = near == d > 0;
            float widened = low ? FloatBoxes.down(x - w) : FloatBoxes.up(x + w);
            float t = (widened - (float) o) * (float) i;
            BigDecimal exactT = new BigDecimal(x).subtract(new BigDecimal(o)).divide(new BigDecimal(d), exact);
            int order = new BigDecimal(t).compareTo(exactT);
            String c = (near ? "near" : "far") + " plane " + x + ", o " + o + ", d " + d + ", X " + extent + ": float " + t
                    + ", exact " + exactT;
            assertTrue(near ? order <= 0 : order >= 0, c);
        }
    }

    /**
     * The same bound for a far origin, moved ({@link FloatBoxes#MOVED}): the ray from {@code o}
     * up to {@code 2²⁰·L} away, the float test from {@code ô = float(fma(t_s, d, o))} within
     * {@code ±L}. Its float distance to the widened plane, against the exact distance from
     * {@code o} less {@code t_s}: never above it for a near plane, never below it for a far one.
     */
    @Test
    void theFloatDistancesFromAMovedOriginBoundTheExactOnesLessTheShift() {
        SplittableRandom random = new SplittableRandom(24);
        MathContext exact = new MathContext(120);
        int checked = 0;
        for (int k = 0; k < 200_000; k++) {
            double extent = Math.scalb(1 + random.nextDouble(), random.nextInt(-20, 57));
            double limit = FloatBoxes.ORIGIN_SCALE * extent;
            double d = (random.nextBoolean() ? 1 : -1) * Math.scalb(1 + random.nextDouble(), random.nextInt(-39, 39));
            double p = limit * (2 * random.nextDouble() - 1); // where the moved origin should come out
            double shift = Math.abs(Math.scalb(limit, random.nextInt(0, 21)) / d) * random.nextDouble();
            double o = p - shift * d; // far away, behind p
            double moved = Math.fma(shift, d, o);
            if (Math.abs(moved) > limit || Math.abs(o) <= limit) {
                continue; // (setUp leaves such a ray to the double walk, or takes it as it is)
            }
            float x = random.nextBoolean() ? (float) (extent * (2 * random.nextDouble() - 1))
                    : (random.nextBoolean() ? 1 : -1) * (float) extent;
            if (Math.abs(x) > extent) {
                x = Math.nextAfter(x, 0);
            }
            double w = FloatBoxes.widening(extent);
            boolean near = random.nextBoolean();
            boolean low = near == d > 0;
            float widened = low ? FloatBoxes.down(x - w) : FloatBoxes.up(x + w);
            float t = (widened - (float) moved) * (float) (1 / d);
            BigDecimal exactT = new BigDecimal(x).subtract(new BigDecimal(o)).divide(new BigDecimal(d), exact)
                    .subtract(new BigDecimal(shift));
            int order = new BigDecimal(t).compareTo(exactT);
            String c = (near ? "near" : "far") + " plane " + x + ", o " + o + ", d " + d + ", t_s " + shift + ", X "
                    + extent + ": float " + t + ", exact " + exactT;
            assertTrue(near ? order <= 0 : order >= 0, c);
            checked++;
        }
        assertTrue(checked > 100_000, "enough cases checked: " + checked);
    }

    /**
     * A component at most {@code 2⁻⁴⁰} of the largest, taken as zero: wherever such a ray meets a
     * slab {@code [lo, hi]} within {@code ±X}, at a point at most {@code X + L} from its origin
     * along the largest component's axis, its float origin lies strictly inside the widened slab,
     * so the infinite inverse leaves that axis unconstrained. The meeting point is exact
     * ({@link BigDecimal}).
     */
    @Test
    void aTinyComponentTakenAsZeroLeavesTheOriginInsideTheWidenedSlabOfEveryBoxTheRayMeets() {
        SplittableRandom random = new SplittableRandom(25);
        int checked = 0;
        for (int k = 0; k < 200_000; k++) {
            double extent = Math.scalb(1 + random.nextDouble(), random.nextInt(-20, 57));
            double limit = FloatBoxes.ORIGIN_SCALE * extent;
            float lo = (float) (extent * (2 * random.nextDouble() - 1)), hi = (float) (extent * (2 * random.nextDouble() - 1));
            if (lo > hi) {
                float swap = lo;
                lo = hi;
                hi = swap;
            }
            if (random.nextInt(4) == 0) {
                hi = lo; // a flat slab
            }
            if (Math.abs(lo) > extent || Math.abs(hi) > extent) {
                continue;
            }
            double dMax = Math.scalb(1 + random.nextDouble(), random.nextInt(-4, 40));
            double da = (random.nextBoolean() ? 1 : -1) * FloatBoxes.PARALLEL * dMax * random.nextDouble();
            // The meeting: a point of the slab, reached after a distance of at most X + L along the largest axis.
            double t = (extent + limit) / dMax * random.nextDouble();
            double meet = random.nextBoolean() ? lo + (hi - (double) lo) * random.nextDouble() : (random.nextBoolean() ? lo : hi);
            double o = meet - da * t;
            if (Math.abs(o) > limit) {
                continue;
            }
            BigDecimal reached = new BigDecimal(o).add(new BigDecimal(da).multiply(new BigDecimal(t)));
            if (reached.compareTo(new BigDecimal(lo)) < 0 || reached.compareTo(new BigDecimal(hi)) > 0) {
                continue; // (o's rounding took the meeting out of the slab: the ray misses it)
            }
            double w = FloatBoxes.widening(extent);
            float wlo = FloatBoxes.down(lo - w), whi = FloatBoxes.up(hi + w), fo = (float) o;
            String c = "slab [" + lo + ", " + hi + "], o " + o + ", d_a " + da + ", |d| " + dMax + ", X " + extent;
            assertTrue(wlo < fo && fo < whi, c);
            float inf = FloatBoxes.inverse(da, 1 / da, dMax);
            assertTrue(Float.isInfinite(inf), c);
            // The near plane gives -inf, the far one +inf: no constraint.
            float near = inf > 0 ? wlo : whi, far = inf > 0 ? whi : wlo;
            assertEquals(Float.NEGATIVE_INFINITY, (near - fo) * inf, c);
            assertEquals(Float.POSITIVE_INFINITY, (far - fo) * inf, c);
            checked++;
        }
        assertTrue(checked > 100_000, "enough cases checked: " + checked);
    }

    @Test
    void aParallelRayInsideASlabIsUnconstrainedByIt() {
        double extent = 10, w = FloatBoxes.widening(extent);
        float lo = FloatBoxes.down(2 - w), hi = FloatBoxes.up(3 + w);
        for (double o : new double[] {2, 3, 2.5, Math.nextUp(2.0), Math.nextDown(3.0)}) {
            float io = (float) o, inf = Float.POSITIVE_INFINITY;
            assertEquals(Float.NEGATIVE_INFINITY, (lo - io) * inf, "o " + o + " on the low face");
            assertEquals(Float.POSITIVE_INFINITY, (hi - io) * inf, "o " + o + " on the high face");
        }
    }

    @Test
    void theWideningIsAFewMillionthsOfTheScene() {
        assertEquals(0x1p-21 * 5 * 52 + 0x1p-100, FloatBoxes.widening(52)); // the lecture scene: 1.2e-4
        assertTrue(FloatBoxes.widening(52) < 2e-6 * 52 * 2);
        assertEquals(0x1p-100, FloatBoxes.widening(0), "a tree at the origin");
    }

    @Test
    void theCullIsTheLeastFloatAtLeastTheBestHitWithItsSlack() {
        SplittableRandom random = new SplittableRandom(22);
        for (int k = 0; k < 100_000; k++) {
            double best = Math.scalb(random.nextDouble(), random.nextInt(-60, 100));
            float cull = FloatBoxes.cull(best);
            assertTrue(cull >= best * BinaryBvh.CULL_SCALE, () -> "best " + best + ": cull " + cull);
            assertTrue(Math.nextDown(cull) < best * BinaryBvh.CULL_SCALE, () -> "best " + best + ": cull " + cull + " not the least");
        }
        assertEquals(Float.POSITIVE_INFINITY, FloatBoxes.cull(Double.POSITIVE_INFINITY));
        assertEquals(Float.POSITIVE_INFINITY, FloatBoxes.cull(1e300), "beyond the floats: no cull");
    }

    @Test
    void theCullFromAMovedOriginIsAtLeastTheBestHitWithItsSlackLessTheShift() {
        SplittableRandom random = new SplittableRandom(26);
        for (int k = 0; k < 100_000; k++) {
            double shift = Math.scalb(random.nextDouble(), random.nextInt(-20, 80));
            double best = shift * (random.nextDouble() * 2) + Math.scalb(random.nextDouble(), random.nextInt(-60, 80));
            float cull = FloatBoxes.cull(best, shift);
            BigDecimal bound = new BigDecimal(best * BinaryBvh.CULL_SCALE).subtract(new BigDecimal(shift));
            assertTrue(new BigDecimal(cull).compareTo(bound) >= 0, () -> "best " + best + ", t_s " + shift + ": cull " + cull);
            float least = FloatBoxes.up(best * BinaryBvh.CULL_SCALE - shift);
            assertTrue(cull == least || cull == Math.nextUp(least), () -> "no more than a step above: " + cull);
        }
        assertEquals(FloatBoxes.cull(3.5), FloatBoxes.cull(3.5, 0), "t_s = 0: the cull as it is");
        assertEquals(Float.POSITIVE_INFINITY, FloatBoxes.cull(Double.POSITIVE_INFINITY, 1e6));
    }

    @Test
    void upIsTheLeastFloatAtOrAboveItsArgument() {
        assertEquals(1f, FloatBoxes.up(1));
        assertEquals(Math.nextUp(1f), FloatBoxes.up(Math.nextUp(1.0)));
        assertEquals(-1f, FloatBoxes.up(-1 - 1e-12));
        assertEquals(Float.POSITIVE_INFINITY, FloatBoxes.up(1e300));
        assertEquals(Float.MIN_VALUE, FloatBoxes.up(1e-300));
    }

    @Test
    void downIsTheGreatestFloatAtOrBelowItsArgument() {
        assertEquals(1f, FloatBoxes.down(1));
        assertEquals(1f, FloatBoxes.down(Math.nextUp(1.0)));
        assertEquals(Math.nextDown(-1f), FloatBoxes.down(-1 - 1e-12));
        assertEquals(Float.NEGATIVE_INFINITY, FloatBoxes.down(-1e300));
        assertEquals(-Float.MIN_VALUE, FloatBoxes.down(-1e-300));
    }
}
