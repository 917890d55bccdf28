package rayo.math;

/** Validation shared by the conversions from a matrix to a rotation. Package-private. */
final class Rotations {

    /** How far {@code RᵀR} may be from {@code I}, entry by entry, for R to count as a rotation. */
    static final double ORTHONORMAL_TOLERANCE = 1e-9;

    private Rotations() {
    }

    /**
     * Refuses a matrix whose upper-left 3×3 block is not a rotation: columns orthonormal
     * within {@link #ORTHONORMAL_TOLERANCE} and determinant +1.
     */
    static void requireRotation(Matrix4 m, String operation) {
        double worst = 0;
        for (int i = 0; i < 3; i++) {
            for (int j = i; j < 3; j++) {
                double dot = m.get(0, i) * m.get(0, j) + m.get(1, i) * m.get(1, j) + m.get(2, i) * m.get(2, j);
                worst = Math.max(worst, Math.abs(dot - (i == j ? 1 : 0)));
            }
        }
        if (!(worst <= ORTHONORMAL_TOLERANCE)) {
            throw new IllegalArgumentException(operation + ": the upper-left 3x3 block is not a rotation (its columns"
                    + " are off orthonormal by " + worst + ", more than " + ORTHONORMAL_TOLERANCE + ")");
        }
        double det = m.get(0, 0) * (m.get(1, 1) * m.get(2, 2) - m.get(1, 2) * m.get(2, 1))
                - m.get(0, 1) * (m.get(1, 0) * m.get(2, 2) - m.get(1, 2) * m.get(2, 0))
                + m.get(0, 2) * (m.get(1, 0) * m.get(2, 1) - m.get(1, 1) * m.get(2, 0));
        if (det < 0) {
            throw new IllegalArgumentException(operation + ": the upper-left 3x3 block is a reflection (det = " + det
                    + "), not a rotation");
        }
    }
}
