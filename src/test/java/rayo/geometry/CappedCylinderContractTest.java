package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;

/** The contract on a capped {@link Cylinder}. */
class CappedCylinderContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Cylinder(0.7, 1.6, true, transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.cylinder(0.7, 1.6, true);
    }
}
