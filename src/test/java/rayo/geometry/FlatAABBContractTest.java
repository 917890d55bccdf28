package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The contract on an {@link AABB} that is flat on Y (a rectangle, as the bounds of an
 * axis-aligned triangle are), in a transformed {@link Group}. A flat box has no outside: its
 * normal is whichever of ±Y faces the ray, and the contract accepts either.
 */
class FlatAABBContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Group(transform, new AABB(new Vector3(-0.8, 0.25, -0.4), new Vector3(0.6, 0.25, 0.9)));
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.aabb(new double[] {-0.8, 0.25, -0.4}, new double[] {0.6, 0.25, 0.9});
    }
}
