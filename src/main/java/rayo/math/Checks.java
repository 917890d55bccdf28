package rayo.math;

/**
 * Finiteness checks shared by the value types. Package-private: the public contract is
 * stated on each type.
 *
 * <p>The checks use {@code v - v}, which is {@code +0.0} for every finite {@code v} and NaN
 * for NaN and ±∞; NaN then propagates through the sum. One comparison tests several
 * components, so the check costs a few additions on the hot path, and the slow path that
 * builds the message is kept out of line so that the constructors stay small enough to
 * inline.
 */
final class Checks {

    private Checks() {
    }

    static boolean finite(double a) {
        return a - a == 0.0;
    }

    static boolean finite(double a, double b, double c) {
        return (a - a) + (b - b) + (c - c) == 0.0;
    }

    static boolean finite(double a, double b, double c, double d) {
        return (a - a) + (b - b) + (c - c) + (d - d) == 0.0;
    }

    /** Builds "Vector3 component y is NaN" style messages for the names given. */
    static IllegalArgumentException nonFinite(String type, String[] names, double... values) {
        StringBuilder message = new StringBuilder(type).append(" must have finite components, but");
        String sep = " ";
        for (int i = 0; i < values.length; i++) {
            if (!finite(values[i])) {
                message.append(sep).append(names[i]).append(" = ").append(values[i]);
                sep = ", ";
            }
        }
        return new IllegalArgumentException(message.toString());
    }

    static double requireFinite(double value, String what) {
        if (!finite(value)) {
            throw new IllegalArgumentException(what + " must be finite, but is " + value);
        }
        return value;
    }
}
