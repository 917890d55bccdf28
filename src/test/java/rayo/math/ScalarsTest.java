package rayo.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

/** The lecture's scalar helpers, their edge conventions, and their refusal of NaN. */
class ScalarsTest {

    @Test
    @DisplayName("clamp restricts to [min, max], the bounds included")
    void clamp() {
        assertEquals(0.5, Scalars.clamp(0.5, 0, 1));
        assertEquals(0, Scalars.clamp(-3, 0, 1));
        assertEquals(1, Scalars.clamp(7, 0, 1));
        assertEquals(2, Scalars.clamp(2, 2, 2));
        assertEquals(-1, Scalars.clamp(Double.NEGATIVE_INFINITY, -1, 1));
    }

    @Test
    @DisplayName("lerp(a, b, t) = (1 − t)·a + t·b, exact at both ends")
    void lerp() {
        assertEquals(0.1, Scalars.lerp(0.1, 0.7, 0));
        assertEquals(0.7, Scalars.lerp(0.1, 0.7, 1));
        assertEquals(5, Scalars.lerp(0, 10, 0.5));
        assertEquals(15, Scalars.lerp(0, 10, 1.5));
    }

    @Test
    @DisplayName("step(x, μ) is 0 below the threshold and 1 from it on")
    void step() {
        assertEquals(0, Scalars.step(0.49, 0.5));
        assertEquals(1, Scalars.step(0.5, 0.5));
        assertEquals(1, Scalars.step(0.51, 0.5));
    }

    @Test
    @DisplayName("smoothstep = 3t² − 2t³ and smootherstep = 6t⁵ − 15t⁴ + 10t³, clamped to [0, 1]")
    void smoothSteps() {
        for (double t = 0; t <= 1; t += 1.0 / 64) {
            assertEquals(3 * t * t - 2 * t * t * t, Scalars.smoothstep(t), 1e-15);
            assertEquals(6 * Math.pow(t, 5) - 15 * Math.pow(t, 4) + 10 * Math.pow(t, 3), Scalars.smootherstep(t), 1e-15);
        }
        assertEquals(0, Scalars.smoothstep(-1));
        assertEquals(1, Scalars.smoothstep(2));
        assertEquals(0, Scalars.smootherstep(-1));
        assertEquals(1, Scalars.smootherstep(2));
        assertEquals(0.5, Scalars.smoothstep(0.5));
        assertEquals(0.5, Scalars.smootherstep(0.5));
        // GLSL's three-argument forms: the edges map to 0 and 1.
        assertEquals(0, Scalars.smoothstep(2, 4, 2));
        assertEquals(0.5, Scalars.smoothstep(2, 4, 3));
        assertEquals(1, Scalars.smoothstep(2, 4, 9));
        assertEquals(0.5, Scalars.smootherstep(2, 4, 3));
        // Zero slope at both ends: a tiny step away changes the value only quadratically.
        assertEquals(0, Scalars.smoothstep(1e-8), 1e-15);
        assertEquals(1, Scalars.smootherstep(1 - 1e-5), 1e-14);
    }

    @Test
    @DisplayName("NaN and reversed ranges are refused, never passed through")
    void badInput() {
        assertThrows(IllegalArgumentException.class, () -> Scalars.clamp(Double.NaN, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> Scalars.clamp(0.5, 1, 0));
        assertThrows(IllegalArgumentException.class, () -> Scalars.clamp(0.5, Double.NaN, 1));
        assertThrows(IllegalArgumentException.class, () -> Scalars.lerp(0, 1, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> Scalars.lerp(Double.POSITIVE_INFINITY, 1, 0.5));
        assertThrows(IllegalArgumentException.class, () -> Scalars.step(Double.NaN, 0));
        assertThrows(IllegalArgumentException.class, () -> Scalars.smoothstep(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> Scalars.smoothstep(1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> Scalars.smootherstep(3, 2, 1));
        assertThrows(IllegalArgumentException.class, () -> Scalars.smootherstep(0, 1, Double.NaN));
    }
}
