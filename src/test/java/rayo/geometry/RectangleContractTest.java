package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;

/** The contract on {@link Rectangle}. */
class RectangleContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Rectangle(2, 0.8, transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.rectangle(2, 0.8);
    }
}
