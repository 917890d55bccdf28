package rayo.geometry;

import rayo.math.Vector3;

/** Argument checks and small helpers shared by the primitives. Package-private. */
final class Shapes {

    private Shapes() {
    }

    /** {@code value} if it is positive and finite; otherwise an exception naming {@code what}. */
    static double requirePositive(String what, double value) {
        if (!(value > 0 && value < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException(what + " must be positive and finite, but is " + value);
        }
        return value;
    }

    /** {@code v} if every component is positive; otherwise an exception naming {@code what}. */
    static Vector3 requirePositive(String what, Vector3 v) {
        if (!(v.x() > 0 && v.y() > 0 && v.z() > 0)) {
            throw new IllegalArgumentException(what + " must be positive on every axis, but is " + v);
        }
        return v;
    }
}
