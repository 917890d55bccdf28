package rayo.scene;

import java.util.Objects;
import rayo.geometry.Ray;
import rayo.geometry.RayBatch;
import rayo.math.Vector3;

/**
 * A pinhole camera: an eye at {@code position} looking at {@code lookAt}, with {@code up}
 * giving the vertical of the picture and a vertical field of view in <b>radians</b>, like
 * every angle of the Java API ({@code Math.toRadians(40)} for 40°; only scene files write
 * the field of view in degrees).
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
    private final double verticalFov;
    private final Vector3 forward;
    private final Vector3 right;
    private final Vector3 trueUp;
    private final double halfHeight;

    /**
     * A pinhole camera.
     *
     * @param position the eye
     * @param lookAt the point seen at the centre of the picture
     * @param up the direction that is up in the picture (need not be perpendicular to the
     *     view direction)
     * @param verticalFov the vertical field of view in radians, in {@code (0, π)}
     * @throws IllegalArgumentException if the eye is at {@code lookAt}, {@code up} is zero or
     *     parallel to the view direction, or the field of view is not in {@code (0, π)} (the
     *     message suggests {@code Math.toRadians} when the value looks like degrees)
     */
    public Camera(Vector3 position, Vector3 lookAt, Vector3 up, double verticalFov) {
        this.position = Objects.requireNonNull(position, "position");
        this.lookAt = Objects.requireNonNull(lookAt, "lookAt");
        this.up = Objects.requireNonNull(up, "up");
        if (!(verticalFov > 0 && verticalFov < Math.PI)) {
            throw new IllegalArgumentException("a camera's vertical field of view is in radians and must be in "
                    + "(0, π), not " + verticalFov + (verticalFov >= Math.PI && verticalFov < 180
                    ? "; for " + verticalFov + " degrees pass Math.toRadians(" + verticalFov + ")" : ""));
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
        this.verticalFov = verticalFov;
        this.halfHeight = Math.tan(verticalFov / 2);
    }

    /**
     * The primary ray through image point {@code (x, y)} of a {@code width × height} picture,
     * with a unit direction (see the class comment).
     *
     * @param x the horizontal image coordinate, in pixels from the left edge
     * @param y the vertical image coordinate, in pixels from the top edge
     * @param width the picture's width in pixels
     * @param height the picture's height in pixels
     * @return the ray from the eye, its direction unit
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

    /**
     * Adds the primary ray through image point {@code (x, y)} to {@code batch}, as its numbers:
     * the ray {@link #ray} gives, bit for bit, with no {@link Ray} made (so a renderer that fills
     * its tiles this way allocates nothing per pixel).
     *
     * @param batch the batch to add it to
     * @param x the horizontal image coordinate, in pixels from the left edge
     * @param y the vertical image coordinate, in pixels from the top edge
     * @param width the picture's width in pixels
     * @param height the picture's height in pixels
     * @return its index in the batch
     * @throws IllegalArgumentException if the picture size is not positive
     * @throws IllegalStateException if the batch is full
     * @throws NullPointerException if {@code batch} is null
     */
    public int addRay(RayBatch batch, double x, double y, int width, int height) {
        Objects.requireNonNull(batch, "batch");
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("a picture needs a positive size, not " + width + "×" + height);
        }
        double sx = (2 * x / width - 1) * halfHeight * width / height;
        double sy = (1 - 2 * y / height) * halfHeight;
        // forward + sx·right + sy·up, normalised, in Vector3's operations and order.
        double dx = forward.x() + sx * right.x() + sy * trueUp.x();
        double dy = forward.y() + sx * right.y() + sy * trueUp.y();
        double dz = forward.z() + sx * right.z() + sy * trueUp.z();
        double m2 = dx * dx + dy * dy + dz * dz;
        if (!(m2 >= 0x1p-1000 && m2 <= 0x1p1000)) {
            return batch.add(ray(x, y, width, height)); // (Vector3's rescaled path, or its overflow message)
        }
        double inv = 1.0 / Math.sqrt(m2);
        return batch.add(position.x(), position.y(), position.z(), dx * inv, dy * inv, dz * inv,
                Double.POSITIVE_INFINITY);
    }

    /**
     * The eye.
     *
     * @return the position every primary ray starts from
     */
    public Vector3 getPosition() {
        return position;
    }

    /**
     * The point the camera looks at.
     *
     * @return the point seen at the centre of the picture
     */
    public Vector3 getLookAt() {
        return lookAt;
    }

    /**
     * The up vector as given.
     *
     * @return the {@code up} of the constructor (not made perpendicular to the view)
     */
    public Vector3 getUp() {
        return up;
    }

    /**
     * The vertical field of view.
     *
     * @return the angle in radians, in {@code (0, π)}
     */
    public double getVerticalFov() {
        return verticalFov;
    }

    /**
     * The vertical field of view in degrees, as a scene file writes it.
     *
     * @return {@code Math.toDegrees(getVerticalFov())}
     */
    public double getVerticalFovDegrees() {
        return Math.toDegrees(verticalFov);
    }

    @Override
    public String toString() {
        return "Camera[position=" + position + ", lookAt=" + lookAt + ", up=" + up + ", fov=" + getVerticalFovDegrees() + "°]";
    }
}
