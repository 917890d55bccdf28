package rayo.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The agreement rule ({@link EmbreeAgreement}, compare_results.py's) on hand-made answers:
 * each way a ray can be bad, the edge of the t tolerance and each of its three terms, ties,
 * occlusion mode and the 0.01 % threshold; and the raybench file readers on malformed files.
 */
class EmbreeAgreementRuleTest {

    /** One ray from {@code (ox, 0, 0)} along +z, unbounded. */
    private static double[] oneRay(double ox) {
        return new double[] {ox, 0, 0, 0, 0, 1, Double.POSITIVE_INFINITY};
    }

    private static RayAnswers hit(double t, int object, int triangle) {
        RayAnswers answers = RayAnswers.misses(1);
        answers.setHit(0, t, object, triangle);
        return answers;
    }

    private static EmbreeAgreement.Tally compare(RayAnswers ref, RayAnswers cand, double ox) {
        return EmbreeAgreement.compare(ref, cand, oneRay(ox), false);
    }

    @Test
    void bothMissingIsAgreement() {
        EmbreeAgreement.Tally tally = compare(RayAnswers.misses(1), RayAnswers.misses(1), 0);
        assertEquals(1, tally.bothMiss(), tally.toString());
        assertEquals(0, tally.bad(), tally.toString());
    }

    @Test
    void aHitAgainstAMissIsBadEitherWay() {
        EmbreeAgreement.Tally lost = compare(hit(2, 0, 5), RayAnswers.misses(1), 0);
        assertEquals(1, lost.refOnly(), lost.toString());
        assertEquals(1, lost.bad(), lost.toString());
        assertTrue(lost.toString().contains("ray 0: Embree (t=2.0 obj=0 tri=5), rayo miss"), lost.toString());
        EmbreeAgreement.Tally invented = compare(RayAnswers.misses(1), hit(2, 0, 5), 0);
        assertEquals(1, invented.candOnly(), invented.toString());
        assertEquals(1, invented.bad(), invented.toString());
    }

    @Test
    void theDistanceToleranceIsAbsolutePlusRelative() {
        // at t = 1, origin (0,0,0): tol = 1e-6 + 1e-4·max(t_ref, t_cand)
        EmbreeAgreement.Tally inside = compare(hit(1, 0, 0), hit(1 + 1.00e-4, 0, 0), 0);
        assertEquals(1, inside.same(), inside.toString());
        EmbreeAgreement.Tally outside = compare(hit(1, 0, 0), hit(1 + 1.02e-4, 0, 0), 0);
        assertEquals(1, outside.tDiffers(), outside.toString());
        assertFalse(outside.agrees(), outside.toString());
        // the absolute term alone, at t = 0
        assertEquals(0, compare(hit(0, 0, 0), hit(0.99e-6, 0, 0), 0).bad());
        assertEquals(1, compare(hit(0, 0, 0), hit(1.01e-6, 0, 0), 0).bad());
        // the relative term uses the larger of the two t
        assertEquals(0, compare(hit(1e4, 0, 0), hit(1e4 * (1 + 0.99e-4), 0, 0), 0).bad());
        assertEquals(1, compare(hit(1e4, 0, 0), hit(1e4 * (1 + 1.01e-4), 0, 0), 0).bad());
    }

    @Test
    void anOriginFarFromZeroWidensTheTolerance() {
        // at t = 1, Δt = 1.02e-4 is bad from the origin, fine from (−10, 0, 0): tol += 1e-5·10
        assertEquals(1, compare(hit(1, 0, 0), hit(1 + 1.02e-4, 0, 0), 0).bad());
        assertEquals(0, compare(hit(1, 0, 0), hit(1 + 1.02e-4, 0, 0), -10).bad());
        assertEquals(1, compare(hit(1, 0, 0), hit(1 + 2.1e-4, 0, 0), -10).bad());
    }

    @Test
    void anotherTriangleOrObjectAtTheSameDistanceIsATie() {
        EmbreeAgreement.Tally otherTriangle = compare(hit(3, 1, 7), hit(3, 1, 8), 0);
        assertEquals(1, otherTriangle.tie(), otherTriangle.toString());
        assertEquals(0, otherTriangle.bad(), otherTriangle.toString());
        EmbreeAgreement.Tally otherObject = compare(hit(3, 1, 7), hit(3, 2, 7), 0);
        assertEquals(1, otherObject.tie(), otherObject.toString());
        EmbreeAgreement.Tally farther = compare(hit(3, 1, 7), hit(3.1, 1, 8), 0);
        assertEquals(1, farther.tDiffers(), "another triangle further away is no tie: " + farther);
    }

    @Test
    void aNaNDistanceOnAHitIsBad() {
        assertEquals(1, compare(hit(3, 0, 0), hit(Double.NaN, 0, 0), 0).tDiffers());
    }

    @Test
    void occlusionModeComparesHitOrMissOnly() {
        RayAnswers blocked = RayAnswers.misses(1);
        blocked.setBlocked(0);
        EmbreeAgreement.Tally same = EmbreeAgreement.compare(hit(3, 2, 7), blocked, oneRay(0), true);
        assertEquals(1, same.same(), same.toString());
        assertEquals(0, same.bad(), same.toString());
        EmbreeAgreement.Tally flip = EmbreeAgreement.compare(hit(3, 2, 7), RayAnswers.misses(1), oneRay(0), true);
        assertEquals(1, flip.refOnly(), flip.toString());
        EmbreeAgreement.Tally invented = EmbreeAgreement.compare(RayAnswers.misses(1), blocked, oneRay(0), true);
        assertEquals(1, invented.candOnly(), invented.toString());
        assertTrue(invented.toString().contains("rayo blocked"), invented.toString());
    }

    @Test
    void aSetAgreesWithAtMostOneBadRayInTenThousand() {
        for (int n : new int[] {9_999, 10_000, 20_000, 29_999}) {
            double[] rays = new double[7 * n];
            for (int i = 0; i < n; i++) {
                System.arraycopy(oneRay(0), 0, rays, 7 * i, 7);
            }
            int allowed = n / 10_000;
            RayAnswers ref = RayAnswers.misses(n);
            for (int bad = allowed; bad <= allowed + 1; bad++) {
                RayAnswers cand = RayAnswers.misses(n);
                for (int i = 0; i < bad; i++) {
                    cand.setHit(i, 1, 0, 0);
                }
                EmbreeAgreement.Tally tally = EmbreeAgreement.compare(ref, cand, rays, false);
                assertEquals(allowed, tally.allowedBad(), tally.toString());
                assertEquals(bad <= allowed, tally.agrees(), n + " rays, " + bad + " bad: " + tally);
            }
        }
    }

    @Test
    void answersAndRaysMustMatchInCount() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> EmbreeAgreement.compare(RayAnswers.misses(2), RayAnswers.misses(3), new double[14], false));
        assertTrue(e.getMessage().contains("2 reference answers with 3 candidate answers for 2 rays"), e.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> EmbreeAgreement.compare(RayAnswers.misses(2), RayAnswers.misses(2), new double[7], false));
        assertThrows(IllegalArgumentException.class, () -> new RayAnswers(new double[2], new int[2], new int[1]));
    }

    @Test
    void truncatedFilesAreRefusedNamingTheFile(@TempDir Path dir) throws IOException {
        Path rays = Files.write(dir.resolve("cut.rays"), new byte[57]);
        IOException e = assertThrows(IOException.class, () -> RaybenchFiles.readRays(rays));
        assertTrue(e.getMessage().contains("cut.rays") && e.getMessage().contains("57 bytes"), e.getMessage());
        Path answers = Files.write(dir.resolve("cut.embree.result"), new byte[17]);
        e = assertThrows(IOException.class, () -> RaybenchFiles.readAnswers(answers));
        assertTrue(e.getMessage().contains("cut.embree.result") && e.getMessage().contains("17 bytes"), e.getMessage());
    }

    @Test
    void aFileNotInTheChecksumListIsRefused(@TempDir Path dir) throws IOException {
        Path stray = Files.write(dir.resolve("stray.rays"), new byte[56]);
        AssertionError e = assertThrows(AssertionError.class, () -> RaybenchFiles.verify(stray));
        assertTrue(e.getMessage().contains("stray.rays is not listed in"), e.getMessage());
    }

    @Test
    void theReadersDecodeLittleEndianRecords(@TempDir Path dir) throws IOException {
        java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(16).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        b.putDouble(2.5).putInt(3).putInt(-1);
        Path file = Files.write(dir.resolve("one.result"), b.array());
        RayAnswers answers = RaybenchFiles.readAnswers(file);
        assertEquals(1, answers.size());
        assertEquals(2.5, answers.t()[0]);
        assertEquals(3, answers.object()[0]);
        assertEquals(-1, answers.triangle()[0]);
    }
}
