package rayo.geometry.contract;

import java.util.Arrays;
import java.util.List;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.DynamicContainer;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import rayo.geometry.Primitive;
import rayo.math.Transform;

/**
 * The contract every {@link Primitive} must keep, as a reusable JUnit 5 test: extend it,
 * say how to make the primitive and what shape it is, and JUnit runs the whole contract.
 *
 * <pre>
 * class MySphereTest extends PrimitiveContract {
 *     &#64;Override
 *     protected Primitive create(Transform transform) {
 *         return new MySphere(1.0, transform);
 *     }
 *
 *     &#64;Override
 *     protected ReferenceShape reference() {
 *         return ReferenceShapes.sphere(1.0);
 *     }
 * }
 * </pre>
 *
 * <p>Under each of the {@link Placement#standard() eight placements} (identity, translation,
 * rotation, non-uniform scale, mirror, full TRS, a composed shearing transform, and a child
 * of a transformed group), {@link ContractCheck} casts {@value ContractCheck#DEFAULT_RAYS}
 * deterministic rays with non-unit directions and checks on every ray the reference can
 * judge: that hit or miss agrees with an independent sphere tracing of the reference's
 * distance function; that the point lies on the surface; that {@code 0 < t ≤ maxDistance},
 * that {@code t} gives the point and agrees with the reference; that the normal is unit,
 * perpendicular to the surface and outward, the facing normal faces the ray and the tangent
 * is unit and perpendicular to the normal; that {@code hitDistance} agrees with
 * {@code checkCollision}; that the world bounds hold the hit; and that nearly every ray was
 * judged. Each (placement, check) pair is one test in the report; a failure names the ray
 * (as {@code new Ray(...)} to paste into a test) and the wrong values. The tolerances, and
 * why, are in {@link ContractCheck}.
 *
 * <p>The contract needs nothing but JUnit 5 and rayo.
 */
public abstract class PrimitiveContract {

    /** The primitive under test, placed by {@code transform} (local to world). */
    protected abstract Primitive create(Transform transform);

    /** An independent description of the primitive's canonical local shape, usually from {@link ReferenceShapes}. */
    protected abstract ReferenceShape reference();

    /**
     * Whether {@code getNormal()} is an interpolated shading normal (vertex normals); then only
     * {@code getGeometricNormal()} is held to the surface. False by default.
     */
    protected boolean interpolatesNormals() {
        return false;
    }

    /** The name of the primitive in reports: the test class's simple name by default. */
    protected String subject() {
        return getClass().getSimpleName();
    }

    /** The placements to check under: {@link Placement#standard()} by default. */
    protected List<Placement> placements() {
        return Placement.standard();
    }

    /** The check this contract runs, for use outside JUnit or with other placements. */
    public final ContractCheck contractCheck() {
        return ContractCheck.of(subject(), this::create, reference()).withInterpolatedNormals(interpolatesNormals());
    }

    /**
     * The contract: per placement, one test per {@link Check}. The rays of a placement are
     * cast once, by its first test, and every test of the placement reads that report.
     */
    @TestFactory
    @DisplayName("primitive contract")
    public final Stream<DynamicContainer> primitiveContract() {
        ContractCheck check = contractCheck();
        return placements().stream().map(placement -> {
            Supplier<ContractReport> report = memoize(() -> check.run(placement));
            return DynamicContainer.dynamicContainer("under " + placement.name(), Arrays.stream(Check.values())
                    .map(c -> DynamicTest.dynamicTest(c.description(), () -> report.get().assertPassed(c))));
        });
    }

    private static <T> Supplier<T> memoize(Supplier<T> supplier) {
        return new Supplier<>() {
            private T value;

            @Override
            public synchronized T get() {
                if (value == null) {
                    value = supplier.get();
                }
                return value;
            }
        };
    }
}
