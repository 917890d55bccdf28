package rayo.scene;

import java.util.Objects;
import rayo.math.Vector3;

/**
 * A point light for the renderer: a position and an RGB intensity {@code I} (power per unit
 * solid angle). The irradiance it gives a surface point {@code x} with normal {@code n} is
 * {@code E = I·max(0, n·l)/r²}, with {@code l} the unit vector to the light and {@code r}
 * its distance, when {@code V(x, light) = 1}. Immutable.
 */
public final class PointLight {

    private final Vector3 position;
    private final Vector3 intensity;

    /**
     * @throws IllegalArgumentException if a component of the intensity is negative
     */
    public PointLight(Vector3 position, Vector3 intensity) {
        this.position = Objects.requireNonNull(position, "position");
        this.intensity = Objects.requireNonNull(intensity, "intensity");
        if (intensity.x() < 0 || intensity.y() < 0 || intensity.z() < 0) {
            throw new IllegalArgumentException("a light's intensity must not be negative, but is " + intensity);
        }
    }

    public Vector3 getPosition() {
        return position;
    }

    public Vector3 getIntensity() {
        return intensity;
    }

    @Override
    public String toString() {
        return "PointLight[position=" + position + ", intensity=" + intensity + "]";
    }
}
