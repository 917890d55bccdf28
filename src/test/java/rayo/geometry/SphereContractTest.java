package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;

/** The contract on {@link Sphere}. */
class SphereContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Sphere(1.3, transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.sphere(1.3);
    }
}
