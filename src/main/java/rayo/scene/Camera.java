package rayo.scene;

import java.util.Objects;
import rayo.geometry.Ray;
import rayo.math.Vector3;

/**
 * A pinhole camera: an eye at {@code position} looking at {@code lookAt}, with {@code up}
 * giving the vertical of the picture and a vertical field of view in degrees.
 *
 * <p>The camera frame is {@code f = normalize(lookAt − position)},
 * {@code r = normalize(f × up)}, {@code u = r × f}. The primary ray through the image point
 * {@code (x, y)} of a {@code width × height} picture (pixels, {@code x} to the right,
 * {@code y} down, pixel centres at {@code +0.5}) has the unit direction
 * <pre>
 * d = normalize(f + s_x·r + s_y·u),   s_x = (2x/width − 1)·h·width/height,
 *                                     s_y = (1 − 2y/height)·h,   h = tan(fov/2)
 * </pre>
 * so {@code t} along it is the distance from the eye. Immutable.
 */
public final class Camera {

    private final Vector3 position;
    private final Vector3 lookAt;
    private final Vector3 up;
    private final double verticalFovDegrees;
    private final Vector3 forward;
    private final Vector3 right;
    private final Vector3 trueUp;
    private final double halfHeight;

    /**
     * @throws IllegalArgumentException if the eye is at {@code lookAt}, {@code up} is zero or
     *     parallel to the view direction, or the field of view is not in {@code (0°, 180°)}
     */
    public Camera(Vector3 position, Vector3 lookAt, Vector3 up, double verticalFovDegrees) {
        this.position = Objects.requireNonNull(position, "position");
        this.lookAt = Objects.requireNonNull(lookAt, "lookAt");
        this.up = Objects.requireNonNull(up, "up");
        if (!(verticalFovDegrees > 0 && verticalFovDegrees < 180)) {
            throw new IllegalArgumentException("a camera's vertical field of view must be between 0 and 180 degrees, "
                    + "not " + verticalFovDegrees);
        }
        Vector3 view = lookAt.subtract(position);
        if (!(view.magnitude() > 0)) {
            throw new IllegalArgumentException("a camera cannot look at its own position " + position);
        }
        this.forward = view.normalize();
        Vector3 side = forward.crossProduct(up);
        if (!(up.magnitude() > 0) || !(side.magnitude() > 1e-9 * up.magnitude())) {
            throw new IllegalArgumentException("a camera's up vector " + up + " must not be zero or parallel to "
                    + "its view direction " + forward);
        }
        this.right = side.normalize();
        this.trueUp = right.crossProduct(forward);
        this.verticalFovDegrees = verticalFovDegrees;
        this.halfHeight = Math.tan(Math.toRadians(verticalFovDegrees) / 2);
    }

    /**
     * The primary ray through image point {@code (x, y)} of a {@code width × height} picture,
     * with a unit direction (see the class comment).
     *
     * @throws IllegalArgumentException if the picture size is not positive
     */
    public Ray ray(double x, double y, int width, int height) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("a picture needs a positive size, not " + width + "×" + height);
        }
        double sx = (2 * x / width - 1) * halfHeight * width / height;
        double sy = (1 - 2 * y / height) * halfHeight;
        Vector3 d = forward.add(right.scale(sx)).add(trueUp.scale(sy)).normalize();
        return new Ray(position, d);
    }

    public Vector3 getPosition() {
        return position;
    }

    public Vector3 getLookAt() {
        return lookAt;
    }

    public Vector3 getUp() {
        return up;
    }

    public double getVerticalFovDegrees() {
        return verticalFovDegrees;
    }

    @Override
    public String toString() {
        return "Camera[position=" + position + ", lookAt=" + lookAt + ", up=" + up + ", fov=" + verticalFovDegrees + "°]";
    }
}
