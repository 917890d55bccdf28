package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;
import rayo.math.Vector3;

/** The contract on {@link Plane}, with an oblique normal. */
class PlaneContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Plane(new Vector3(0.3, -0.5, 0.8), transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.plane(0.3, -0.5, 0.8);
    }
}
