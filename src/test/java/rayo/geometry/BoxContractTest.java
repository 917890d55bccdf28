package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;
import rayo.math.Vector3;

/** The contract on {@link Box}. */
class BoxContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Box(new Vector3(1.4, 0.6, 1), transform);
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.box(1.4, 0.6, 1);
    }
}
