package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import rayo.geometry.accel.WideBvh;
import rayo.geometry.accel.BinaryBvh;

/**
 * The start-up check runs the walk the build asked for: surefire's default execution has no
 * {@code jdk.incubator.vector} (the scalar binary walk), its {@code vector-walk} execution
 * adds the module ({@code rayo.expectVector=true}), so every test of that execution goes
 * through the vector walk, and asks for the 8-wide tree ({@code rayo.expectWidth=8}, emulated
 * where the machine has no 512-bit vectors), and {@code vector-walk-4} for the 4-wide one
 * ({@code rayo.expectWidth=4}). Without this test a broken check would silently run the same
 * walk twice.
 */
class AccelerationTest {

    @Test
    void theWalkIsTheOneThisRunAskedFor() {
        String expected = System.getProperty("rayo.expectVector");
        if (expected == null) {
            // Run outside Maven (an IDE): the check must still agree with the module's presence.
            expected = String.valueOf(ModuleLayer.boot().findModule("jdk.incubator.vector").isPresent()
                    && !"false".equals(System.getProperty("rayo.vector")));
        }
        assertEquals(Boolean.parseBoolean(expected), Acceleration.usesVectorApi(), Acceleration.describe());
        String width = System.getProperty("rayo.expectWidth");
        if (width != null) {
            assertEquals(Integer.parseInt(width), rayo.geometry.accel.VectorSupport.WIDTH, Acceleration.describe());
        }
        String floats = System.getProperty("rayo.vector.floatBoxes");
        if (floats != null) {
            assertEquals(Boolean.parseBoolean(floats), rayo.geometry.accel.VectorSupport.FLOAT_BOXES, Acceleration.describe());
        } else if (rayo.geometry.accel.VectorSupport.WIDTH == 8) {
            // The default on every machine, AVX-512 too (stop 29: faster than the double test there).
            assertTrue(rayo.geometry.accel.VectorSupport.FLOAT_BOXES, Acceleration.describe());
        }
    }

    @Test
    void withFloatBoxTestsAMeshNearItsOriginIsEightWideAndWidenedAndOneFarFromItFourWide() {
        if (!rayo.geometry.accel.VectorSupport.FLOAT_BOXES) {
            return; // (the test asserts only what a run with float box tests builds; the other runs check their trees above)
        }
        WideBvh near = (WideBvh) TestMeshes.sphere(12, 24, 1).tree();
        assertTrue(near.width == 8 && near.floatBoxes, "a sphere at the origin: 8 wide, boxes widened");
        WideBvh far = (WideBvh) MeshBvhTest.offset(TestMeshes.sphere(12, 24, 3), 1e6).tree();
        assertTrue(far.width == 4 && !far.floatBoxes, "a sphere a million radii away: 4 wide, double box tests");
    }

    @Test
    void meshesBuildTheTreeOfTheWalkInUse() {
        Mesh mesh = TestMeshes.sphere(12, 24, 1);
        Object tree = mesh.tree();
        assertTrue(Acceleration.usesVectorApi() ? tree instanceof WideBvh : tree instanceof BinaryBvh,
                () -> "tree " + tree.getClass().getSimpleName() + " for " + Acceleration.describe());
    }

    @Test
    void theDescriptionNamesTheWalkAndTheFlagWhenItIsMissing() {
        String d = Acceleration.describe();
        if (Acceleration.usesVectorApi()) {
            assertTrue(d.contains(rayo.geometry.accel.VectorSupport.WIDTH + "-wide") && d.contains("Vector API"), d);
        } else {
            assertTrue(d.contains("binary") && d.contains("scalar"), d);
            if (ModuleLayer.boot().findModule("jdk.incubator.vector").isEmpty()) {
                assertTrue(d.contains("--add-modules jdk.incubator.vector"), d);
            }
        }
    }
}
