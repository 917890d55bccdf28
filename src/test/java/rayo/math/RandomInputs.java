package rayo.math;

import java.util.SplittableRandom;

/** Deterministic random inputs shared by the math tests: same seed, same values, every run. */
final class RandomInputs {

    private final SplittableRandom random;

    RandomInputs(long seed) {
        this.random = new SplittableRandom(seed);
    }

    double uniform(double min, double max) {
        return min + (max - min) * random.nextDouble();
    }

    Vector3 vector(double range) {
        return new Vector3(uniform(-range, range), uniform(-range, range), uniform(-range, range));
    }

    /** A uniformly distributed unit vector (rejection sampling in the unit ball). */
    Vector3 unitVector() {
        while (true) {
            Vector3 v = vector(1);
            double m2 = v.magnitudeSquared();
            if (m2 > 1e-4 && m2 <= 1) {
                return v.normalize();
            }
        }
    }

    /** A uniformly distributed rotation (a random unit quaternion). */
    Quaternion rotation() {
        return Quaternion.fromAxisAngle(unitVector(), uniform(-Math.PI, Math.PI));
    }

    /** A scale whose components have random signs and magnitudes between 0.1 and 10. */
    Vector3 scale() {
        return new Vector3(scaleComponent(), scaleComponent(), scaleComponent());
    }

    private double scaleComponent() {
        double magnitude = Math.pow(10, uniform(-1, 1));
        return random.nextBoolean() ? magnitude : -magnitude;
    }

    Transform trs() {
        return Transform.trs(vector(10), rotation(), scale());
    }

    /**
     * A well-conditioned general (non-affine) matrix: a random rotation-and-scale block with
     * a random projective bottom row, scaled and rotated again. Condition numbers stay below
     * about 1e3, so an inverse is accurate to about 1e-13.
     */
    Matrix4 wellConditionedMatrix() {
        Matrix4 a = trs().matrix();
        Matrix4 p = Matrix4.of(1, 0, 0, 0,
                               0, 1, 0, 0,
                               0, 0, 1, 0,
                               uniform(-0.3, 0.3), uniform(-0.3, 0.3), uniform(-0.3, 0.3), 1);
        return trs().matrix().multiply(p).multiply(a);
    }
}
