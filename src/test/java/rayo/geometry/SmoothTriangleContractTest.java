package rayo.geometry;

import rayo.geometry.contract.PrimitiveContract;
import rayo.geometry.contract.ReferenceShape;
import rayo.geometry.contract.ReferenceShapes;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The contract on a {@link Triangle} with vertex normals: the geometric normal is held to the
 * surface, the interpolated shading normal only to unit length.
 */
class SmoothTriangleContractTest extends PrimitiveContract {

    @Override
    protected Primitive create(Transform transform) {
        return new Triangle(new Vector3(-1, -0.5, 0.2), new Vector3(1.2, -0.3, -0.1), new Vector3(0.1, 1, 0.4),
                transform)
                .withNormals(new Vector3(0.3, 0.1, 1), new Vector3(-0.4, 0.2, 1), new Vector3(0.1, -0.5, 1));
    }

    @Override
    protected ReferenceShape reference() {
        return ReferenceShapes.triangle(new double[] {-1, -0.5, 0.2}, new double[] {1.2, -0.3, -0.1},
                new double[] {0.1, 1, 0.4});
    }

    @Override
    protected boolean interpolatesNormals() {
        return true;
    }
}
