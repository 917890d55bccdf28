package rayo.geometry.contract;

import java.util.List;
import java.util.Objects;
import java.util.function.Function;
import rayo.geometry.Group;
import rayo.geometry.Primitive;
import rayo.math.EulerAngles;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * Where the contract puts the primitive under test: a transform handed to its factory, and
 * optionally a parent {@link Group} around it. {@link #standard()} lists the eight placements
 * every primitive is checked under.
 *
 * <p>The world matrix the reference uses is the product of the transforms' matrices, taken
 * here ({@link Affine#times}), not {@link Transform#compose}'s, so a wrong composition is
 * caught too.
 */
public final class Placement {

    /** No transform at all. */
    public static final Placement IDENTITY = new Placement("identity", Transform.identity(), null);

    /** A translation. */
    public static final Placement TRANSLATION = new Placement("translation (1.5, -2, 0.75)",
            Transform.translation(new Vector3(1.5, -2, 0.75)), null);

    /** A rotation about an oblique axis. */
    public static final Placement ROTATION = new Placement("rotation by 50 degrees about (1, 2, 3)",
            Transform.rotation(Quaternion.fromAxisAngle(new Vector3(1, 2, 3), Math.toRadians(50))), null);

    /** A scale that differs per axis: normals must go through the inverse transpose. */
    public static final Placement NON_UNIFORM_SCALE = new Placement("non-uniform scale (2, 0.5, 1.25)",
            Transform.scale(new Vector3(2, 0.5, 1.25)), null);

    /** A reflection (one negative scale) with a translation: outward must stay outward. */
    public static final Placement MIRROR = new Placement("mirror: scale (1.2, -0.8, 1), translation (0, 1, -0.5)",
            Transform.trs(new Vector3(0, 1, -0.5), Quaternion.identity(), new Vector3(1.2, -0.8, 1)), null);

    /** Translation, rotation and non-uniform scale together. */
    public static final Placement TRS = new Placement(
            "TRS: translation (-1, 0.5, 3), Euler angles (30, -40, 75) degrees, scale (0.6, 1.8, 1.1)",
            Transform.trs(new Vector3(-1, 0.5, 3), EulerAngles.ofDegrees(30, -40, 75), new Vector3(0.6, 1.8, 1.1)),
            null);

    private static final Transform PARENT = Transform.trs(new Vector3(2, 0, -1),
            Quaternion.fromAxisAngle(new Vector3(0, 1, 1), Math.toRadians(120)), new Vector3(1.5, 0.7, 1));
    private static final Transform CHILD = Transform.trs(new Vector3(0.3, -0.2, 0.5),
            Quaternion.fromAxisAngle(Vector3.UNIT_X, Math.toRadians(35)), new Vector3(0.8, 1.3, 2));

    /**
     * One transform that is the composition {@code P.compose(C)} of two TRS transforms with
     * non-uniform scales: a general affine matrix that shears, no longer TRS.
     */
    public static final Placement COMPOSED = new Placement("composed transform P.compose(C) (shears)",
            PARENT.compose(CHILD), null, Affine.of(PARENT).times(Affine.of(CHILD)));

    /** The primitive, placed by {@code C}, as the child of a {@link Group} placed by {@code P}. */
    public static final Placement HIERARCHY = new Placement(
            "hierarchy: new Group(P, primitive placed by C)", CHILD, PARENT);

    private static final List<Placement> STANDARD =
            List.of(IDENTITY, TRANSLATION, ROTATION, NON_UNIFORM_SCALE, MIRROR, TRS, COMPOSED, HIERARCHY);

    private final String name;
    private final Transform transform;
    private final Transform parent;
    private final Affine world;

    private Placement(String name, Transform transform, Transform parent) {
        this(name, transform, parent,
                parent == null ? Affine.of(transform) : Affine.of(parent).times(Affine.of(transform)));
    }

    private Placement(String name, Transform transform, Transform parent, Affine world) {
        this.name = name;
        this.transform = transform;
        this.parent = parent;
        this.world = world;
    }

    /**
     * A placement of your own: the primitive is made with {@code transform}, and put in a
     * {@code new Group(parent, primitive)} when {@code parent} is not null.
     */
    public static Placement of(String name, Transform transform, Transform parent) {
        return new Placement(Objects.requireNonNull(name, "name"), Objects.requireNonNull(transform, "transform"),
                parent);
    }

    /**
     * The eight placements of the contract: identity, translation, rotation, non-uniform
     * scale, mirror, full TRS, a composed (shearing) transform, and a hierarchy.
     */
    public static List<Placement> standard() {
        return STANDARD;
    }

    /** The name shown in test reports. */
    public String name() {
        return name;
    }

    /** The primitive made by {@code factory} and placed here. */
    public Primitive place(Function<Transform, ? extends Primitive> factory) {
        Primitive primitive = Objects.requireNonNull(factory.apply(transform), "the factory returned null");
        return parent == null ? primitive : new Group(parent, primitive);
    }

    /** The local-to-world map of the placed primitive, multiplied out independently. */
    Affine world() {
        return world;
    }

    @Override
    public String toString() {
        return name;
    }
}
