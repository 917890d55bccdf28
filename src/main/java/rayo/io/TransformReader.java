package rayo.io;

import java.util.List;
import java.util.Optional;
import rayo.math.EulerAngles;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The {@code "transform"} of an object: a TRS placement {@code M = T·R·S} (scale first, then
 * rotate, then translate), every part optional.
 * <pre>
 * "transform": {"translation": [x, y, z],
 *               "rotation": {"euler": [yaw, pitch, roll]}  or  {"quaternion": [w, x, y, z]},
 *               "scale": s  or  [sx, sy, sz]}
 * </pre>
 * Euler angles are in degrees, {@code R = R_z(yaw)·R_y(pitch)·R_x(roll)} as
 * {@link EulerAngles} defines them. A quaternion must be a unit quaternion up to
 * {@value #QUATERNION_TOLERANCE} (so that components rounded to a few digits are accepted)
 * and is then normalised; one further from unit is refused, since it is almost always a
 * mistake (an axis–angle pair, or the components in {@code x, y, z, w} order). A scale
 * component may be negative (a mirror) but not zero.
 */
final class TransformReader {

    /** How far {@code |q|} may be from 1 for a quaternion to count as a unit one. */
    static final double QUATERNION_TOLERANCE = 1e-3;

    private static final List<String> KEYS = List.of("translation", "rotation", "scale");
    private static final List<String> ROTATION_KEYS = List.of("euler", "quaternion");
    private static final Vector3 ONE = new Vector3(1, 1, 1);

    private TransformReader() {
    }

    /** The transform at key {@code "transform"} of {@code owner}, or the identity if it has none. */
    static Transform read(JsonValue owner) throws SceneFormatException {
        Optional<JsonValue> transform = owner.find("transform");
        return transform.isEmpty() ? Transform.identity() : parse(transform.get());
    }

    private static Transform parse(JsonValue value) throws SceneFormatException {
        value.object("a transform", KEYS);
        Vector3 translation = value.has("translation") ? value.get("translation").vector3() : Vector3.ZERO;
        Quaternion rotation = value.has("rotation") ? rotation(value.get("rotation")) : Quaternion.identity();
        Vector3 scale = ONE;
        if (value.has("scale")) {
            JsonValue s = value.get("scale");
            scale = s.vector3OrNumber();
            if (scale.x() == 0 || scale.y() == 0 || scale.z() == 0) {
                throw s.error("a scale must not be zero (it would flatten the object), but is " + format(scale));
            }
        }
        try {
            return Transform.trs(translation, rotation, scale);
        } catch (IllegalArgumentException | ArithmeticException e) {
            // A scale so small that its inverse overflows.
            throw value.error(e.getMessage(), e);
        }
    }

    private static Quaternion rotation(JsonValue value) throws SceneFormatException {
        value.object("a rotation", ROTATION_KEYS);
        if (value.has("euler") == value.has("quaternion")) {
            throw value.error("a rotation needs exactly one of the keys \"euler\" ([yaw, pitch, roll] in degrees) "
                    + "and \"quaternion\" ([w, x, y, z])");
        }
        if (value.has("euler")) {
            Vector3 angles = value.get("euler").vector3();
            return EulerAngles.ofDegrees(angles.x(), angles.y(), angles.z()).toQuaternion();
        }
        JsonValue q = value.get("quaternion");
        double[] wxyz = q.numbers(4);
        Quaternion quaternion = new Quaternion(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
        double norm = quaternion.norm();
        if (norm == 0) {
            throw q.error("the zero quaternion is no rotation");
        }
        if (Math.abs(norm - 1) > QUATERNION_TOLERANCE) {
            throw q.error("expected a unit quaternion [w, x, y, z], but its norm is " + norm
                    + " (a norm within " + QUATERNION_TOLERANCE + " of 1 is accepted and normalised)");
        }
        return quaternion.normalize();
    }

    private static String format(Vector3 v) {
        return "[" + JsonValue.format(v.x()) + ", " + JsonValue.format(v.y()) + ", " + JsonValue.format(v.z()) + "]";
    }
}
