package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;

/** The contract on an open {@link Cylinder}, the tube alone: rays enter through its open ends. */
class OpenCylinderContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Cylinder(0.9, 1.2, false, transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.cylinder(0.9, 1.2, false);
    }
}
