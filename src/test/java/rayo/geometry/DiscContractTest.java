package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;

/** The contract on {@link Disc}. */
class DiscContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Disc(1.2, transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.disc(1.2);
    }
}
