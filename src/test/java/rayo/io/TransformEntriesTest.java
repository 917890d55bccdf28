package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static rayo.io.PrimitiveEntriesTest.assertSameTransform;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rayo.geometry.CollisionData;
import rayo.geometry.Group;
import rayo.geometry.Primitive;
import rayo.geometry.Ray;
import rayo.geometry.Sphere;
import rayo.math.EulerAngles;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/** The {@code "transform"} key: Euler angles, quaternions, scales, defaults, and hierarchies. */
class TransformEntriesTest {

    @TempDir
    Path dir;
    SceneFiles files;

    @BeforeEach
    void setUp() {
        files = new SceneFiles(dir);
    }

    private Transform transformOf(String transform) throws IOException {
        return files.readOne("{\"type\": \"sphere\", \"radius\": 1, \"transform\": " + transform + "}").getTransform();
    }

    @Test
    void eulerIsYawAboutZThenPitchAboutYThenRollAboutXInDegrees() throws IOException {
        // Yaw 90°: +X turns to +Y. Pitch 90°: +X turns to −Z. Roll 90°: +Y turns to +Z.
        assertTrue(transformOf("{\"rotation\": {\"euler\": [90, 0, 0]}}").transformDirection(Vector3.UNIT_X)
                .approximatelyEquals(Vector3.UNIT_Y, 1e-15));
        assertTrue(transformOf("{\"rotation\": {\"euler\": [0, 90, 0]}}").transformDirection(Vector3.UNIT_X)
                .approximatelyEquals(Vector3.UNIT_Z.negate(), 1e-15));
        assertTrue(transformOf("{\"rotation\": {\"euler\": [0, 0, 90]}}").transformDirection(Vector3.UNIT_Y)
                .approximatelyEquals(Vector3.UNIT_Z, 1e-15));
        // All three: R = Rz(ψ)·Ry(θ)·Rx(φ), roll applied first.
        Transform t = transformOf("{\"rotation\": {\"euler\": [40, -25, 70]}}");
        Transform expected = Transform.rotation(Quaternion.fromAxisAngle(Vector3.UNIT_Z, Math.toRadians(40)))
                .compose(Transform.rotation(Quaternion.fromAxisAngle(Vector3.UNIT_Y, Math.toRadians(-25))))
                .compose(Transform.rotation(Quaternion.fromAxisAngle(Vector3.UNIT_X, Math.toRadians(70))));
        assertSameTransform(expected, t);
    }

    @Test
    void eulerAndTheEquivalentQuaternionGiveTheSameTransform() throws IOException {
        Quaternion q = EulerAngles.ofDegrees(30, 45, -60).toQuaternion();
        Transform euler = transformOf("{\"translation\": [1, 0, 2], \"rotation\": {\"euler\": [30, 45, -60]}, \"scale\": 2}");
        Transform quaternion = transformOf("{\"translation\": [1, 0, 2], \"rotation\": {\"quaternion\": ["
                + q.w() + ", " + q.x() + ", " + q.y() + ", " + q.z() + "]}, \"scale\": 2}");
        assertSameTransform(euler, quaternion);
        // 90° about Z, w first.
        double h = Math.sqrt(0.5);
        assertSameTransform(transformOf("{\"rotation\": {\"euler\": [90, 0, 0]}}"),
                transformOf("{\"rotation\": {\"quaternion\": [" + h + ", 0, 0, " + h + "]}}"));
    }

    @Test
    void aQuaternionRoundedToFourDigitsIsAcceptedAndNormalised() throws IOException {
        Transform t = transformOf("{\"rotation\": {\"quaternion\": [0.7071, 0, 0, 0.7071]}}");
        assertSameTransform(Transform.rotation(Quaternion.fromAxisAngle(Vector3.UNIT_Z, Math.PI / 2)), t);
        // Unit length kept: a rotation does not scale.
        assertEquals(1, t.transformDirection(Vector3.UNIT_X).magnitude(), 1e-15);
    }

    @Test
    void aScaleNumberIsTheUniformScaleArray() throws IOException {
        assertSameTransform(transformOf("{\"scale\": [2.5, 2.5, 2.5]}"), transformOf("{\"scale\": 2.5}"));
        assertSameTransform(Transform.scale(new Vector3(2.5, 2.5, 2.5)), transformOf("{\"scale\": 2.5}"));
    }

    @Test
    void aNegativeScaleMirrors() throws IOException {
        assertTrue(transformOf("{\"scale\": [-1, 1, 1]}").transformPoint(new Vector3(2, 3, 4))
                .approximatelyEquals(new Vector3(-2, 3, 4), 0));
    }

    @Test
    void everyPartIsOptionalAndIsTRS() throws IOException {
        assertSameTransform(Transform.identity(), transformOf("{}"));
        assertSameTransform(Transform.translation(new Vector3(1, 2, 3)), transformOf("{\"translation\": [1, 2, 3]}"));
        Transform trs = transformOf("{\"scale\": [1, 2, 3], \"translation\": [4, 5, 6], \"rotation\": {\"euler\": [0, 0, 90]}}");
        // Scale first, then rotate, then translate, whatever the order of the keys.
        assertTrue(trs.transformPoint(new Vector3(0, 1, 0)).approximatelyEquals(new Vector3(4, 5, 8), 1e-14),
                trs.transformPoint(new Vector3(0, 1, 0))::toString);
    }

    @Test
    void aChildsWorldTransformIsParentTimesChildAcrossNestedGroups() throws IOException {
        Primitive p = files.readOne("""
                {"type": "group", "transform": {"translation": [10, 0, 0], "rotation": {"euler": [90, 0, 0]}},
                 "children": [
                   {"type": "group", "transform": {"translation": [0, 0, 5], "scale": [2, 1, 1]},
                    "children": [
                      {"type": "sphere", "radius": 1, "transform": {"translation": [3, 0, 0], "scale": [1, 1, 0.5]}}
                    ]}
                 ]}""");
        Group outer = assertInstanceOf(Group.class, p);
        Group inner = assertInstanceOf(Group.class, outer.getChildren().get(0));
        Sphere sphere = assertInstanceOf(Sphere.class, inner.getChildren().get(0));
        Transform world = Transform.trs(new Vector3(10, 0, 0), EulerAngles.ofDegrees(90, 0, 0), new Vector3(1, 1, 1))
                .compose(Transform.trs(new Vector3(0, 0, 5), rayo.math.Quaternion.identity(), new Vector3(2, 1, 1)))
                .compose(Transform.trs(new Vector3(3, 0, 0), rayo.math.Quaternion.identity(), new Vector3(1, 1, 0.5)));
        // The sphere's centre is at parent·child·0, and a ray from above hits its top at parent·child·(0, 0, 1).
        Vector3 centre = world.transformPoint(Vector3.ZERO);
        Vector3 top = world.transformPoint(Vector3.UNIT_Z);
        assertTrue(centre.approximatelyEquals(new Vector3(10, 6, 5), 1e-12), centre::toString);
        CollisionData hit = outer.checkCollision(new Ray(centre.add(new Vector3(0, 0, 10)), new Vector3(0, 0, -1)));
        assertTrue(hit.isHit());
        assertTrue(hit.getPoint().approximatelyEquals(top, 1e-12), hit.getPoint() + " vs " + top);
        assertEquals(sphere, hit.getPrimitive());
    }
}
