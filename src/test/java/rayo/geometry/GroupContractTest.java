package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The contract on a {@link Group} of two overlapping primitives, a sphere and a box, each
 * translated: a ray hits the nearer surface of either, even one inside the other.
 */
class GroupContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Group(transform, new Sphere(0.8, Transform.translation(new Vector3(-0.6, 0, 0))),
                new Box(new Vector3(1, 1.2, 0.9), Transform.translation(new Vector3(0.5, 0.1, 0))));
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.union(ReferenceShapes.translated(ReferenceShapes.sphere(0.8), -0.6, 0, 0),
                ReferenceShapes.translated(ReferenceShapes.box(1, 1.2, 0.9), 0.5, 0.1, 0));
    }
}
