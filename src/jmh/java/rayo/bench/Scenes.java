package rayo.bench;

import rayo.geometry.AABB;
import rayo.geometry.Box;
import rayo.geometry.Cylinder;
import rayo.geometry.Disc;
import rayo.geometry.Group;
import rayo.geometry.Mesh;
import rayo.geometry.Plane;
import rayo.geometry.Primitive;
import rayo.geometry.Rectangle;
import rayo.geometry.Sphere;
import rayo.geometry.Triangle;
import rayo.math.Quaternion;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * The primitives the intersection benchmarks time, each in its local form and placed by
 * {@link #TRS}, and the small mesh and group among them.
 */
final class Scenes {

    /**
     * The placement of the "trs" benchmarks: rotation by 0.7 rad about (1, 2, 3),
     * non-uniform scale (1.5, 0.8, 1.2), translation (2, −1, 3).
     */
    static final Transform TRS = Transform.trs(new Vector3(2, -1, 3),
            Quaternion.fromAxisAngle(new Vector3(1, 2, 3), 0.7), new Vector3(1.5, 0.8, 1.2));

    /** The translation of the JOML comparison's "translated" placement (no rotation, no scale). */
    static final Vector3 OFFSET = new Vector3(2, -1, 3);

    static final Vector3 BOX_SIZE = new Vector3(2, 1, 1.5);
    static final Vector3 TRIANGLE_P0 = new Vector3(-1, -0.8, 0.1);
    static final Vector3 TRIANGLE_P1 = new Vector3(1, -0.6, -0.2);
    static final Vector3 TRIANGLE_P2 = new Vector3(0.1, 1, 0.3);

    /** Latitude bands and longitude slices of {@link #uvSphere}: 2·8 + 2·8·4 = 80 triangles. */
    private static final int STACKS = 6;
    private static final int SLICES = 8;

    private Scenes() {
    }

    /**
     * Shape {@code name} placed by {@code transform}. An {@link AABB} has no transform: for a
     * non-identity one it is the world bounds of the {@link Box} so placed.
     */
    static Primitive shape(String name, Transform transform) {
        switch (name) {
            case "plane": return new Plane(Vector3.UNIT_Z, transform);
            case "sphere": return new Sphere(1, transform);
            case "disc": return new Disc(1, transform);
            case "rectangle": return new Rectangle(2, 1, transform);
            case "cylinder": return new Cylinder(0.5, 2, true, transform);
            case "triangle": return new Triangle(TRIANGLE_P0, TRIANGLE_P1, TRIANGLE_P2, transform);
            case "box": return new Box(BOX_SIZE, transform);
            case "aabb":
                return transform.equals(Transform.identity())
                        ? new AABB(BOX_SIZE.scale(-0.5), BOX_SIZE.scale(0.5))
                        : new Box(BOX_SIZE, transform).getWorldBounds();
            case "mesh": return uvSphere(transform);
            case "group": return group(transform);
            default: throw new IllegalArgumentException("unknown shape " + name);
        }
    }

    /** The transform to carry candidate rays from the shape's local space to the world. */
    static Transform placementOf(Primitive p) {
        return p instanceof AABB ? Transform.identity() : p.getTransform();
    }

    /** The local bounds candidate rays aim at; null for the infinite plane. */
    static AABB aimOf(Primitive p) {
        AABB b = p.getLocalBounds();
        return b.isBounded() ? b : null;
    }

    /** A closed unit sphere of {@code 80} flat triangles (latitude–longitude). */
    static Mesh uvSphere(Transform transform) {
        int rings = STACKS - 1; // vertex rings between the poles
        double[] p = new double[3 * (2 + rings * SLICES)];
        p[2] = 1; // north pole at index 0
        int v = 1;
        for (int i = 1; i <= rings; i++) {
            double theta = Math.PI * i / STACKS;
            for (int j = 0; j < SLICES; j++, v++) {
                double phi = 2 * Math.PI * j / SLICES;
                p[3 * v] = Math.sin(theta) * Math.cos(phi);
                p[3 * v + 1] = Math.sin(theta) * Math.sin(phi);
                p[3 * v + 2] = Math.cos(theta);
            }
        }
        int south = v;
        p[3 * south + 2] = -1;
        int[] t = new int[3 * (2 * SLICES + 2 * SLICES * (rings - 1))];
        int k = 0;
        for (int j = 0; j < SLICES; j++) {
            int a = 1 + j;
            int b = 1 + (j + 1) % SLICES;
            t[k++] = 0; t[k++] = a; t[k++] = b;
            int c = 1 + (rings - 1) * SLICES + j;
            int d = 1 + (rings - 1) * SLICES + (j + 1) % SLICES;
            t[k++] = south; t[k++] = d; t[k++] = c;
        }
        for (int i = 0; i < rings - 1; i++) {
            for (int j = 0; j < SLICES; j++) {
                int a = 1 + i * SLICES + j;
                int b = 1 + i * SLICES + (j + 1) % SLICES;
                int c = a + SLICES;
                int d = b + SLICES;
                t[k++] = a; t[k++] = c; t[k++] = d;
                t[k++] = a; t[k++] = d; t[k++] = b;
            }
        }
        return new Mesh(p, t, null, null, transform);
    }

    /** Four children, each with its own transform, in a group placed by {@code transform}. */
    static Group group(Transform transform) {
        Quaternion tilt = Quaternion.fromAxisAngle(new Vector3(1, 0, 0), 0.5);
        return new Group(transform,
                new Sphere(0.5, Transform.translation(new Vector3(-1, 0, 0))),
                new Box(new Vector3(0.8, 0.8, 0.8), Transform.trs(new Vector3(1, 0, 0), tilt, new Vector3(1, 1, 1))),
                new Cylinder(0.3, 1, true, Transform.translation(new Vector3(0, 1, 0))),
                new Disc(0.5, Transform.trs(new Vector3(0, -1, 0), tilt, new Vector3(1, 1, 1))));
    }
}
