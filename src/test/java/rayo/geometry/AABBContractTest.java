package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The contract on {@link AABB}, which has no transform of its own: it is placed as the only
 * child of a transformed {@link Group}.
 */
class AABBContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Group(transform, new AABB(new Vector3(-0.5, 0.2, -1), new Vector3(1, 0.9, 0.3)));
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.aabb(new double[] {-0.5, 0.2, -1}, new double[] {1, 0.9, 0.3});
    }
}
