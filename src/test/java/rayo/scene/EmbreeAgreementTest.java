package rayo.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import rayo.geometry.CollisionData;
import rayo.geometry.Ray;
import rayo.math.Vector3;

/**
 * rayo against Embree 3 without Embree: a small raybench comparison (camera, incoherent and
 * shadow rays on the torus knot and on a multi-object OBJ) against Embree's answers committed
 * in {@code src/test/resources/raybench} (its README says how they were made), with
 * compare_results.py's rule ({@link EmbreeAgreement}): at least 99.99 % of the rays of every
 * set agree. The closest-hit answers ({@code intersect}) are compared in full (t, object,
 * triangle); the shadow sets also through the any-hit query ({@code intersects}), hit or miss
 * only. On every ray, the any-hit and closest-hit queries agree on hit or miss. And the rule
 * itself is shown to flag wrong answers, on the same data.
 */
class EmbreeAgreementTest {

    /** A committed ray set: the scene it belongs to, and its kind (primary, random, shadow). */
    record RaySet(String scene, Path obj, String kind) {

        String name() {
            return scene + "." + kind;
        }

        Path rays() {
            return RaybenchFiles.DIR.resolve(name() + ".rays");
        }

        Path embreeAnswers() {
            return RaybenchFiles.DIR.resolve(name() + ".embree.result");
        }

        boolean isShadow() {
            return kind.equals("shadow");
        }

        @Override
        public String toString() {
            return name();
        }
    }

    private static final Path KNOT = Path.of("scenes/meshes/knot.obj");
    private static final Path MULTI = RaybenchFiles.DIR.resolve("multi.obj");
    /** The largest share of ties among hits both sides found; the committed sets have at most 1.1 %. */
    private static final double MAX_TIE_FRACTION = 0.05;
    private static final Map<Path, Scene> SCENES = new ConcurrentHashMap<>();

    static Stream<RaySet> sets() {
        List<RaySet> sets = new ArrayList<>();
        for (String kind : List.of("primary", "random", "shadow")) {
            sets.add(new RaySet("knot", KNOT, kind));
            sets.add(new RaySet("multi", MULTI, kind));
        }
        return sets.stream();
    }

    static Stream<RaySet> shadowSets() {
        return sets().filter(RaySet::isShadow);
    }

    static Stream<RaySet> primarySets() {
        return sets().filter(set -> set.kind().equals("primary"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("sets")
    void closestHitsAgreeWithEmbree(RaySet set) throws IOException {
        double[] rays = rays(set);
        RayAnswers embree = embree(set);
        assertTrue(embree.hitCount() > embree.size() / 10 && embree.hitCount() < embree.size(),
                set + ": Embree hit " + embree.hitCount() + " of " + embree.size() + " rays; a set of "
                        + "(almost) only hits or only misses would test little");
        EmbreeAgreement.Tally tally = EmbreeAgreement.compare(embree, castClosest(scene(set), rays), rays, false);
        assertTrue(tally.agrees(), set + ", intersect against Embree's rtcIntersect1: " + tally);
        // The rule accepts another (object, triangle) at the same t; that is right only at shared
        // edges and coincident surfaces, which few rays meet. A wrong numbering of objects or
        // triangles would pass as ties on almost every hit, so ties must stay rare.
        int commonHits = tally.same() + tally.tie();
        assertTrue(tally.tie() <= MAX_TIE_FRACTION * commonHits, set + ": " + tally.tie() + " of " + commonHits
                + " common hits are ties (more than " + MAX_TIE_FRACTION * 100 + " %): are objects and triangles "
                + "numbered as raybench's README says? " + tally);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("shadowSets")
    void anyHitsAgreeWithEmbree(RaySet set) throws IOException {
        double[] rays = rays(set);
        EmbreeAgreement.Tally tally = EmbreeAgreement.compare(embree(set), castAny(scene(set), rays), rays, true);
        assertTrue(tally.agrees(), set + ", intersects against Embree's hit or miss: " + tally);
    }

    /**
     * The same scene built with its triangles' corners copied into the leaves
     * ({@link Scene.Builder#copyCornersIntoLeaves}) gives every ray the same answer, bit for bit
     * (t, object, triangle; blocked or not), so it agrees with Embree exactly as the compact
     * scene does.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("sets")
    void withTheCornersInTheLeavesEveryAnswerIsTheSame(RaySet set) throws IOException {
        Scene compact = scene(set);
        Scene copied = compact.toBuilder().copyCornersIntoLeaves(true).build();
        assertTrue(copied.copiesCornersIntoLeaves() && !compact.copiesCornersIntoLeaves());
        double[] rays = rays(set);
        RayAnswers expected = castClosest(compact, rays), got = castClosest(copied, rays);
        for (int i = 0; i < expected.size(); i++) {
            int k = i;
            assertEquals(Double.doubleToRawLongBits(expected.t()[i]), Double.doubleToRawLongBits(got.t()[i]),
                    () -> set + ", ray " + k + ": t " + got.t()[k] + " against " + expected.t()[k]);
            assertEquals(expected.object()[i], got.object()[i], () -> set + ", ray " + k + ": object");
            assertEquals(expected.triangle()[i], got.triangle()[i], () -> set + ", ray " + k + ": triangle");
        }
        RayAnswers expectedAny = castAny(compact, rays), gotAny = castAny(copied, rays);
        for (int i = 0; i < expectedAny.size(); i++) {
            assertEquals(expectedAny.t()[i], gotAny.t()[i], set + ", ray " + i + ": blocked or not");
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("sets")
    void anyHitAndClosestHitAgreeOnEveryRay(RaySet set) throws IOException {
        Scene scene = scene(set);
        double[] rays = rays(set);
        int n = rays.length / 7;
        int disagreements = 0;
        List<String> first = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            Ray ray = ray(rays, i);
            CollisionData hit = scene.intersect(ray);
            boolean any = scene.intersects(ray);
            double distance = scene.hitDistance(ray);
            boolean ok = any == hit.isHit() && Double.compare(distance, hit.getT()) == 0
                    && (hit.isHit() ? distance <= ray.getMaxDistance() : distance == Double.POSITIVE_INFINITY);
            if (!ok) {
                disagreements++;
                if (first.size() < EmbreeAgreement.SHOWN) {
                    first.add("ray " + i + ": intersect " + (hit.isHit() ? "t=" + hit.getT() : "miss")
                            + ", hitDistance " + distance + ", intersects " + any);
                }
            }
        }
        assertEquals(0, disagreements, set + ": " + disagreements + " of " + n + " rays where intersects, "
                + "intersect and hitDistance disagree on hit or miss (or hitDistance ≠ intersect().getT()): " + first);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("sets")
    void theRuleFlagsDistancesOffByOnePartInAThousand(RaySet set) throws IOException {
        double[] rays = rays(set);
        RayAnswers embree = embree(set);
        RayAnswers shifted = castClosest(scene(set), rays).copy();
        int commonHits = 0;
        for (int i = 0; i < shifted.size(); i++) {
            shifted.t()[i] *= 1 + 1e-3;
            commonHits += shifted.isHit(i) && embree.isHit(i) ? 1 : 0;
        }
        EmbreeAgreement.Tally tally = EmbreeAgreement.compare(embree, shifted, rays, false);
        assertFalse(tally.agrees(), set + ": t shifted by 1e-3 relative still passes: " + tally);
        // The tolerance at t is below 1e-3·t unless t < ~0.011·max|origin|: a near-origin hit of
        // an incoherent ray far from (0,0,0) may pass; most cannot.
        assertTrue(tally.tDiffers() > commonHits / 2, set + ": only " + tally.tDiffers() + " of " + commonHits
                + " shifted hits flagged: " + tally);
        assertEquals(0, tally.same() + tally.tie() - (commonHits - tally.tDiffers()), set + ": " + tally);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("primarySets")
    void theRuleFlagsEveryShiftedCameraHit(RaySet set) throws IOException {
        double[] rays = rays(set);
        RayAnswers embree = embree(set);
        RayAnswers shifted = castClosest(scene(set), rays).copy();
        for (int i = 0; i < shifted.size(); i++) {
            shifted.t()[i] *= 1 + 1e-3;
        }
        EmbreeAgreement.Tally tally = EmbreeAgreement.compare(embree, shifted, rays, false);
        // Camera rays start at the eye, far outside the scene, so t is never small against the origin.
        assertEquals(tally.rays() - tally.bothMiss() - tally.refOnly() - tally.candOnly(), tally.tDiffers(),
                set + ": " + tally);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("sets")
    void theRuleCountsFlipsAndTiesExactly(RaySet set) throws IOException {
        double[] rays = rays(set);
        RayAnswers embree = embree(set);
        RayAnswers rayo = castClosest(scene(set), rays);
        EmbreeAgreement.Tally before = EmbreeAgreement.compare(embree, rayo, rays, false);
        int hit = firstIndex(embree, rayo, true);
        int miss = firstIndex(embree, rayo, false);
        RayAnswers perturbed = rayo.copy();
        perturbed.setMiss(hit);                                     // a lost hit
        perturbed.setHit(miss, 1.0, 0, 0);                          // an invented one
        EmbreeAgreement.Tally flipped = EmbreeAgreement.compare(embree, perturbed, rays, false);
        assertEquals(before.refOnly() + 1, flipped.refOnly(), set + ": " + flipped);
        assertEquals(before.candOnly() + 1, flipped.candOnly(), set + ": " + flipped);
        assertEquals(before.bad() + 2, flipped.bad(), set + ": " + flipped);
        EmbreeAgreement.Tally flippedAny = EmbreeAgreement.compare(embree, perturbed, rays, true);
        assertEquals(before.refOnly() + 1, flippedAny.refOnly(), set + " (hit or miss only): " + flippedAny);
        assertEquals(before.candOnly() + 1, flippedAny.candOnly(), set + " (hit or miss only): " + flippedAny);

        RayAnswers otherTriangle = rayo.copy();
        otherTriangle.triangle()[hit] += 1;                         // same t, another triangle: a tie
        EmbreeAgreement.Tally tied = EmbreeAgreement.compare(embree, otherTriangle, rays, false);
        assertEquals(before.bad(), tied.bad(), set + ": " + tied);
        assertEquals(before.same() + before.tie(), tied.same() + tied.tie(), set + ": " + tied);
    }

    @Test
    void theMultiObjectSceneNumbersObjectsAsEmbreeDoes() throws IOException {
        Scene scene = Scene.load(MULTI);
        RaybenchFiles.verify(MULTI);
        // multi.obj has 10 `o` lines; the first ("empty") has no face, so both readers drop it.
        assertEquals(9, scene.getObjectCount(), "objects of " + MULTI);
        assertEquals(408, scene.getTriangleCount(), "triangles of " + MULTI + " after fan triangulation");
        boolean[] seen = new boolean[scene.getObjectCount()];
        for (RaySet set : sets().filter(s -> s.scene().equals("multi")).toList()) {
            RayAnswers embree = embree(set);
            for (int i = 0; i < embree.size(); i++) {
                if (embree.isHit(i)) {
                    seen[embree.object()[i]] = true;
                }
            }
        }
        for (int k = 0; k < seen.length; k++) {
            assertTrue(seen[k], "no ray of the multi sets hits object " + k + " (" + scene.getObject(k)
                    + "), so its index is not checked against Embree's");
        }
    }

    @Test
    void everyCommittedFileIsListedAndIntact() throws IOException {
        Map<String, String> sums = RaybenchFiles.checksums();
        try (Stream<Path> files = Files.list(RaybenchFiles.DIR)) {
            for (Path file : files.filter(f -> f.toString().matches(".*\\.(rays|result|obj)")).toList()) {
                assertTrue(sums.containsKey(file.toString().replace('\\', '/')), file + " is missing from " + RaybenchFiles.SUMS);
            }
        }
        assertTrue(sums.containsKey(KNOT.toString()), KNOT + " is missing from " + RaybenchFiles.SUMS);
        for (String file : sums.keySet()) {
            RaybenchFiles.verify(Path.of(file));
        }
    }

    /** The first ray that both Embree and rayo answer with a hit ({@code hit}) or a miss ({@code !hit}). */
    private static int firstIndex(RayAnswers embree, RayAnswers rayo, boolean hit) {
        for (int i = 0; i < embree.size(); i++) {
            if (embree.isHit(i) == hit && rayo.isHit(i) == hit) {
                return i;
            }
        }
        throw new AssertionError("no ray that both " + (hit ? "hit" : "miss"));
    }

    private static Scene scene(RaySet set) {
        return SCENES.computeIfAbsent(set.obj(), obj -> {
            try {
                RaybenchFiles.verify(obj);
                return Scene.load(obj);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        });
    }

    private static double[] rays(RaySet set) throws IOException {
        RaybenchFiles.verify(set.rays());
        return RaybenchFiles.readRays(set.rays());
    }

    private static RayAnswers embree(RaySet set) throws IOException {
        RaybenchFiles.verify(set.embreeAnswers());
        return RaybenchFiles.readAnswers(set.embreeAnswers());
    }

    /** Ray {@code i} of a flat ray array ({@code ox oy oz dx dy dz tmax}; tmax may be +∞). */
    static Ray ray(double[] rays, int i) {
        int k = 7 * i;
        return new Ray(new Vector3(rays[k], rays[k + 1], rays[k + 2]),
                new Vector3(rays[k + 3], rays[k + 4], rays[k + 5]), rays[k + 6]);
    }

    /** rayo's closest hits: {@code Scene.intersect}, labelled with object and triangle index. */
    static RayAnswers castClosest(Scene scene, double[] rays) {
        RayAnswers answers = RayAnswers.misses(rays.length / 7);
        for (int i = 0; i < answers.size(); i++) {
            CollisionData hit = scene.intersect(ray(rays, i));
            if (hit.isHit()) {
                answers.setHit(i, hit.getT(), hit.getObjectIndex(), hit.getTriangleIndex());
            }
        }
        return answers;
    }

    /** rayo's any-hit answers: {@code Scene.intersects}, blocked or not. */
    static RayAnswers castAny(Scene scene, double[] rays) {
        RayAnswers answers = RayAnswers.misses(rays.length / 7);
        for (int i = 0; i < answers.size(); i++) {
            if (scene.intersects(ray(rays, i))) {
                answers.setBlocked(i);
            }
        }
        return answers;
    }
}
