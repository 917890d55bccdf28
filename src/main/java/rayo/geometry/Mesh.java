package rayo.geometry;

import java.util.Arrays;
import rayo.geometry.accel.BvhBuilder;
import rayo.geometry.accel.TraversalStack;
import rayo.geometry.accel.BinaryBvh;
import rayo.geometry.accel.TriangleBvh;
import rayo.math.Transform;
import rayo.math.Vector3;

/**
 * A triangle mesh, "un conjunto de triángulos", stored flat as the fast path wants: shared
 * arrays of vertex positions ({@code x, y, z} per vertex), optional vertex normals
 * ({@code x, y, z} per vertex, kept in single precision: they only shade) and UVs
 * ({@code u, v} per vertex), and a triangle array of
 * three vertex indices per triangle. No {@link Triangle} object is built per triangle.
 *
 * <p>"Para acelerar el cálculo de la intersección" the triangles are kept in a bounding
 * volume hierarchy ({@code BinaryBvh}, built once by {@code BvhBuilder} with the binned surface
 * area heuristic, in the mesh's local space). A ray walks it front to back and tests, by the
 * watertight test of Woop, Benthin and Wald ({@code Watertight}: no ray slips through a shared
 * edge or vertex), only the triangles of the leaves it reaches before the nearest hit so far;
 * nothing is allocated per node or per triangle. {@link #withTransform} makes instances that
 * share the arrays and the hierarchy. A hit reports the triangle's index in the array
 * ({@link CollisionData#getTriangleIndex()}) and its barycentrics.
 *
 * <p>Shading: with normals, the interpolated vertex normal; without, the flat geometric
 * normal of the triangle ({@code e₁ × e₂}, counter-clockwise outward). UV: interpolated from
 * the vertex UVs; <b>without UVs, {@code (u, v) = (b₁, b₂)}</b>, the barycentrics of the
 * triangle hit. Tangent: {@code ∂p/∂u} of the triangle's UV layout, or its first edge.
 *
 * <p>Degenerate triangles (collinear vertices, repeated indices), which real files contain,
 * are accepted and never hit (they are left out of the hierarchy); {@link #isDegenerate(int)}
 * tells which they are.
 */
public final class Mesh extends Primitive {

    /** The most triangles one mesh holds, {@code 2²⁷ − 1 = 134,217,727}: its hierarchy's limit ({@link BvhBuilder#MAX_PRIMITIVES}). */
    public static final int MAX_TRIANGLES = BvhBuilder.MAX_PRIMITIVES;

    private final double[] positions;
    private final int[] triangles;
    /** Unit vertex normals in single precision: shading needs no more, and they are 12 bytes a vertex, not 24. */
    private final float[] normals;
    private final double[] uvs;
    private final long[] degenerate;
    private final int degenerateCount;
    private final AABB bounds;
    /** The hierarchy over the non-degenerate triangles, built on first use, shared with instances. */
    private final LazyHierarchy hierarchy;

    /**
     * A mesh of positions and triangles only, without transform (local space is world space):
     * flat geometric normals and barycentric UVs {@code (u, v) = (b₁, b₂)}. The arrays are
     * copied.
     *
     * @param positions {@code x, y, z} per vertex, finite, at least one vertex
     * @param triangles three vertex indices per triangle, each in {@code 0..vertexCount − 1},
     *     counter-clockwise seen from outside (that order gives the outward normal)
     * @throws IllegalArgumentException if {@code positions} is empty or not a multiple of 3
     *     long, {@code triangles} is empty or not a multiple of 3 long or holds more than
     *     {@link #MAX_TRIANGLES} triangles, an index is out of range, or a position is not finite
     * @throws NullPointerException if either array is null
     */
    public Mesh(double[] positions, int[] triangles) {
        this(positions, triangles, null, null, Transform.identity());
    }

    /**
     * A mesh from flat arrays, copied here; {@code normals} and {@code uvs} may be null.
     *
     * @param positions {@code x, y, z} per vertex
     * @param triangles three vertex indices per triangle, counter-clockwise seen from outside
     * @param normals {@code x, y, z} per vertex (normalised here), or null
     * @param uvs {@code u, v} per vertex, or null
     * @param transform local to world
     * @throws IllegalArgumentException if an array's length does not fit (positions and
     *     normals a multiple of 3, UVs two per vertex, triangles a non-zero multiple of 3, at
     *     most {@link #MAX_TRIANGLES} triangles), an index is out of range, a value is not
     *     finite or a normal is zero, or if the placed mesh reaches beyond
     *     {@code ±}{@link Limits#MAX_COORDINATE}
     */
    public Mesh(double[] positions, int[] triangles, double[] normals, double[] uvs, Transform transform) {
        super(transform);
        if (positions.length == 0 || positions.length % 3 != 0) {
            throw new IllegalArgumentException("Mesh positions need x, y, z per vertex and at least one vertex, "
                    + "but the array has " + positions.length + " values");
        }
        if (triangles.length == 0 || triangles.length % 3 != 0) {
            throw new IllegalArgumentException("Mesh triangles need three indices each and at least one triangle, "
                    + "but the array has " + triangles.length + " indices");
        }
        requireTriangleCount(triangles.length / 3);
        int vertexCount = positions.length / 3;
        requireFinite("position", positions, 3);
        if (normals != null && normals.length != positions.length) {
            throw new IllegalArgumentException("Mesh normals need x, y, z per vertex: " + positions.length
                    + " values for " + vertexCount + " vertices, but the array has " + normals.length);
        }
        if (uvs != null && uvs.length != 2 * vertexCount) {
            throw new IllegalArgumentException("Mesh UVs need u, v per vertex: " + 2 * vertexCount + " values for "
                    + vertexCount + " vertices, but the array has " + uvs.length);
        }
        for (int i = 0; i < triangles.length; i++) {
            if (triangles[i] < 0 || triangles[i] >= vertexCount) {
                throw new IllegalArgumentException("Mesh triangle " + i / 3 + " refers to vertex " + triangles[i]
                        + ", but the vertices are 0.." + (vertexCount - 1));
            }
        }
        this.positions = positions.clone();
        this.triangles = triangles.clone();
        this.normals = normals == null ? null : unitNormals(normals);
        if (uvs != null) {
            requireFinite("UV", uvs, 2);
        }
        this.uvs = uvs == null ? null : uvs.clone();
        int count = triangles.length / 3;
        this.degenerate = new long[(count + 63) / 64];
        int found = 0;
        for (int tri = 0; tri < count; tri++) {
            int a = 3 * this.triangles[3 * tri], b = 3 * this.triangles[3 * tri + 1], c = 3 * this.triangles[3 * tri + 2];
            double[] p = this.positions;
            if (Triangles.isDegenerate(p[a], p[a + 1], p[a + 2], p[b], p[b + 1], p[b + 2], p[c], p[c + 1], p[c + 2])) {
                degenerate[tri >>> 6] |= 1L << tri;
                found++;
            }
        }
        this.degenerateCount = found;
        double x0 = Double.POSITIVE_INFINITY, y0 = x0, z0 = x0, x1 = -x0, y1 = -x0, z1 = -x0;
        for (int index : this.triangles) {
            int v = 3 * index;
            x0 = BvhBuilder.min(x0, positions[v]); y0 = BvhBuilder.min(y0, positions[v + 1]); z0 = BvhBuilder.min(z0, positions[v + 2]);
            x1 = BvhBuilder.max(x1, positions[v]); y1 = BvhBuilder.max(y1, positions[v + 1]); z1 = BvhBuilder.max(z1, positions[v + 2]);
        }
        this.bounds = new AABB(x0, y0, z0, x1, y1, z1);
        this.hierarchy = new LazyHierarchy();
        Limits.requireWithinWorld(this);
    }

    /**
     * Refuses more triangles than a mesh holds ({@link #MAX_TRIANGLES}), with the count and the
     * remedy named: beyond it the hierarchy's arrays would overflow their int sizes.
     */
    static void requireTriangleCount(long count) {
        if (count > MAX_TRIANGLES) {
            throw new IllegalArgumentException("Mesh has " + count + " triangles, more than the " + MAX_TRIANGLES
                    + " one mesh can hold (Mesh.MAX_TRIANGLES); split it into several meshes");
        }
    }

    /**
     * The hierarchy, built when first needed: a mesh queried on its own builds it on its first
     * query, a mesh a scene walks within its one tree over many meshes never does. Instances
     * made by {@link #withTransform} share it.
     */
    private static final class LazyHierarchy {
        volatile TriangleBvh bvh;
    }

    /** The hierarchy over the triangles that can be hit (the scalar or the wide one, {@link Acceleration}). */
    TriangleBvh hierarchy() {
        TriangleBvh bvh = hierarchy.bvh;
        if (bvh == null) {
            synchronized (hierarchy) {
                bvh = hierarchy.bvh;
                if (bvh == null) {
                    bvh = TriangleBvh.build(new double[][] {positions}, new int[][] {triangles}, new long[][] {degenerate});
                    hierarchy.bvh = bvh; // (after the build: another thread sees it whole, or null)
                }
            }
        }
        return bvh;
    }

    /** Whether this mesh's own hierarchy has been built (for tests). */
    boolean hierarchyBuilt() {
        return hierarchy.bvh != null;
    }

    /** A fresh binary SAH tree over the triangles that can be hit (null if none); for the invariant tests. */
    BinaryBvh buildTree() {
        return TriangleBvh.binaryTree(new double[][] {positions}, new int[][] {triangles}, new long[][] {degenerate});
    }

    /** The arrays a scene's one tree over many meshes walks: positions, triangles, degenerate flags. */
    double[] positionArray() {
        return positions;
    }

    int[] triangleArray() {
        return triangles;
    }

    long[] degenerateFlags() {
        return degenerate;
    }

    private Mesh(Mesh shared, Transform transform) {
        super(transform);
        this.positions = shared.positions;
        this.triangles = shared.triangles;
        this.normals = shared.normals;
        this.uvs = shared.uvs;
        this.degenerate = shared.degenerate;
        this.degenerateCount = shared.degenerateCount;
        this.bounds = shared.bounds;
        this.hierarchy = shared.hierarchy;
        Limits.requireWithinWorld(this);
    }

    /**
     * An instance of this mesh placed by {@code transform} (local to world) instead of this
     * mesh's own transform. The instance shares this mesh's arrays and acceleration
     * structure, so many instances of one mesh cost one mesh's memory.
     *
     * @param transform the new local-to-world transform; it replaces this mesh's own, it is not
     *     composed with it
     * @return a new mesh sharing this one's geometry, placed by {@code transform}
     * @throws NullPointerException if {@code transform} is null
     */
    public Mesh withTransform(Transform transform) {
        return new Mesh(this, transform);
    }

    /**
     * Whether {@code other} shares this mesh's triangles: it is this mesh, an instance made by
     * {@link #withTransform}, or another instance of the same mesh. Identity of the shared
     * arrays, not equality of their contents: two meshes loaded from the same file apart do
     * not share.
     *
     * @param other the mesh to compare with
     * @return true when both use the very same triangle array
     * @throws NullPointerException if {@code other} is null
     */
    public boolean sharesGeometryWith(Mesh other) {
        return other.triangles == triangles;
    }

    /**
     * The triangle hierarchy this mesh walks, a {@link BinaryBvh} or a {@code WideBvh} (null
     * when every triangle is degenerate); for tests in this package.
     */
    Object tree() {
        return hierarchy().nodes();
    }

    /**
     * The number of triangles, degenerate ones included.
     *
     * @return the triangle count, at least 1 and at most {@link #MAX_TRIANGLES}
     */
    public int getTriangleCount() {
        return triangles.length / 3;
    }

    /**
     * The number of vertices, those no triangle uses included.
     *
     * @return the vertex count, at least 1
     */
    public int getVertexCount() {
        return positions.length / 3;
    }

    /**
     * How many triangles are degenerate (collinear vertices or repeated indices), left out of
     * the hierarchy and never hit.
     *
     * @return the count, from 0 to {@link #getTriangleCount()}
     */
    public int getDegenerateCount() {
        return degenerateCount;
    }

    /**
     * Whether a triangle is degenerate: collinear vertices (repeated indices included), so it
     * has no normal and is never hit.
     *
     * @param triangle the triangle's index in the triangle array (its order in the file),
     *     {@code 0..getTriangleCount() − 1}
     * @return true when the triangle is degenerate
     * @throws IndexOutOfBoundsException if {@code triangle} is out of range
     */
    public boolean isDegenerate(int triangle) {
        checkTriangle(triangle);
        return (degenerate[triangle >>> 6] & (1L << triangle)) != 0;
    }

    /**
     * A vertex position of the mesh, in local space (not carried by the transform).
     *
     * @param index the vertex index, {@code 0..getVertexCount() − 1}
     * @return the position {@code (x, y, z)} of that vertex, a new vector
     * @throws IndexOutOfBoundsException if {@code index} is out of range
     */
    public Vector3 getVertex(int index) {
        if (index < 0 || index >= getVertexCount()) {
            throw new IndexOutOfBoundsException("vertex " + index + " of 0.." + (getVertexCount() - 1));
        }
        return new Vector3(positions[3 * index], positions[3 * index + 1], positions[3 * index + 2]);
    }

    /**
     * The vertex index at one corner of a triangle; corners 0, 1, 2 run counter-clockwise seen
     * from outside.
     *
     * @param triangle the triangle's index, {@code 0..getTriangleCount() − 1}
     * @param corner the corner, 0, 1 or 2
     * @return the index of that corner's vertex, for {@link #getVertex(int)}
     * @throws IndexOutOfBoundsException if {@code triangle} or {@code corner} is out of range
     */
    public int getTriangleVertex(int triangle, int corner) {
        checkTriangle(triangle);
        if (corner < 0 || corner > 2) {
            throw new IndexOutOfBoundsException("a triangle has corners 0, 1 and 2, not " + corner);
        }
        return triangles[3 * triangle + corner];
    }

    /**
     * Whether vertex normals were given; without them a hit's shading normal is the flat
     * geometric normal.
     *
     * @return true when the mesh interpolates vertex normals
     */
    public boolean hasNormals() {
        return normals != null;
    }

    /**
     * Whether vertex UVs were given; without them a hit's {@code (u, v)} are its barycentrics
     * {@code (b₁, b₂)}.
     *
     * @return true when the mesh interpolates vertex UVs
     */
    public boolean hasUVs() {
        return uvs != null;
    }

    @Override
    protected double localHitDistance(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        return traverse(ox, oy, oz, dx, dy, dz, maxDistance, false, null);
    }

    @Override
    protected boolean localIntersects(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        return traverse(ox, oy, oz, dx, dy, dz, maxDistance, true, null) != Double.POSITIVE_INFINITY;
    }

    /**
     * The work of the closest-hit query of {@code worldRay}: boxes tested plus triangles
     * tested, as the renderer's cost heat map counts it. Allocates one counter.
     *
     * @param worldRay the ray in world space, moved into the mesh's local space first; its
     *     maximum distance bounds the walk as it bounds the hit
     * @return the number of bounding boxes plus triangles tested, at least 1 (the root's box)
     *     when some triangle is not degenerate, 0 otherwise
     * @throws NullPointerException if {@code worldRay} is null
     */
    public int traversalCost(Ray worldRay) {
        Ray local = toLocal(worldRay);
        int[] cost = new int[1];
        traverse(local.ox, local.oy, local.oz, local.dx, local.dy, local.dz, local.maxDistance, false, cost);
        return cost[0];
    }

    /**
     * Walks the mesh's hierarchy ({@link TriangleBvh}) for the ray {@code o + t·d} (local
     * space), front to back, testing with the watertight kernel only the triangles of the
     * leaves it reaches before the nearest hit so far. Returns the nearest
     * {@code t ≤ maxDistance} or {@code +∞}; with {@code anyHit}, the first hit found. A
     * closest hit is left in this thread's winner record ({@link TraversalStack#hitTriangle}
     * and the rest). When {@code cost} is not null, {@code cost[0]} counts boxes and
     * triangles tested. Allocates nothing.
     */
    private double traverse(double ox, double oy, double oz, double dx, double dy, double dz, double maxDistance,
            boolean anyHit, int[] cost) {
        return hierarchy().walk(ox, oy, oz, dx, dy, dz, 1 / dx, 1 / dy, 1 / dz, maxDistance, anyHit, cost,
                TraversalStack.get());
    }

    /**
     * Whether this thread's winner record ({@link TraversalStack}) holds this mesh's (or an
     * instance's) closest hit at {@code t}: the last mesh walk on this thread found it.
     */
    boolean recordedHit(TraversalStack stacks, double t) {
        return stacks.hitGeometry == triangles && stacks.hitT == t;
    }

    @Override
    protected CollisionData localCheckCollision(Ray ray) {
        double t = traverse(ray.ox, ray.oy, ray.oz, ray.dx, ray.dy, ray.dz, ray.maxDistance, false, null);
        if (t == Double.POSITIVE_INFINITY) {
            return CollisionData.noCollision();
        }
        TraversalStack stacks = TraversalStack.get();
        return localHit(t, stacks.hitTriangle, stacks.hitBary[0], stacks.hitBary[1]);
    }

    /** The world hit of {@code worldRay} on triangle {@code triangle} (file index) at {@code t}, barycentrics {@code b₁, b₂}. */
    CollisionData worldHit(Ray worldRay, double t, int triangle, double b1, double b2) {
        return toWorld(localHit(t, triangle, b1, b2), worldRay, null);
    }

    /** The local hit of triangle {@code triangle} (file index) at {@code t} with barycentrics {@code b₁, b₂}. */
    CollisionData localHit(double t, int triangle, double b1, double b2) {
        double b0 = 1 - b1 - b2;
        int ia = triangles[3 * triangle], ib = triangles[3 * triangle + 1], ic = triangles[3 * triangle + 2];
        Vector3 p0 = getVertex(ia);
        Vector3 e1 = getVertex(ib).subtract(p0);
        Vector3 e2 = getVertex(ic).subtract(p0);
        Vector3 geometric = Triangles.unitNormal(e1, e2);
        Vector3 normal = geometric;
        if (normals != null) {
            float[] n = normals;
            normal = Triangles.interpolatedNormal(b0, b1, b2, n[3 * ia], n[3 * ia + 1], n[3 * ia + 2],
                    n[3 * ib], n[3 * ib + 1], n[3 * ib + 2], n[3 * ic], n[3 * ic + 1], n[3 * ic + 2], geometric);
        }
        double u = b1, v = b2;
        Vector3 tangent = e1;
        if (uvs != null) {
            u = b0 * uvs[2 * ia] + b1 * uvs[2 * ib] + b2 * uvs[2 * ic];
            v = b0 * uvs[2 * ia + 1] + b1 * uvs[2 * ib + 1] + b2 * uvs[2 * ic + 1];
            tangent = Triangles.uTangent(e1, e2, uvs[2 * ib] - uvs[2 * ia], uvs[2 * ib + 1] - uvs[2 * ia + 1],
                    uvs[2 * ic] - uvs[2 * ia], uvs[2 * ic + 1] - uvs[2 * ia + 1]);
        }
        // The point by barycentric interpolation, bounded by γ₇·Σ|bᵢ·pᵢ| (pbrt-v4).
        double[] p = positions;
        int a = 3 * ia, b = 3 * ib, c = 3 * ic;
        return new CollisionData(this, t, false, normal, geometric, tangent, u, v, true, triangle, b1, b2,
                b0 * p[a] + b1 * p[b] + b2 * p[c], b0 * p[a + 1] + b1 * p[b + 1] + b2 * p[c + 1],
                b0 * p[a + 2] + b1 * p[b + 2] + b2 * p[c + 2],
                ErrorBounds.barycentricError(b0, b1, b2, p[a], p[b], p[c]),
                ErrorBounds.barycentricError(b0, b1, b2, p[a + 1], p[b + 1], p[c + 1]),
                ErrorBounds.barycentricError(b0, b1, b2, p[a + 2], p[b + 2], p[c + 2]));
    }

    /** The box around the triangles' vertices (vertices no triangle uses are left out). */
    @Override
    public AABB getLocalBounds() {
        return bounds;
    }

    private void checkTriangle(int triangle) {
        if (triangle < 0 || triangle >= getTriangleCount()) {
            throw new IndexOutOfBoundsException("triangle " + triangle + " of 0.." + (getTriangleCount() - 1));
        }
    }

    private static void requireFinite(String what, double[] values, int perVertex) {
        for (int i = 0; i < values.length; i++) {
            if (!Double.isFinite(values[i])) {
                throw new IllegalArgumentException("Mesh " + what + " of vertex " + i / perVertex + " is not finite: "
                        + Arrays.toString(Arrays.copyOfRange(values, i - i % perVertex, i - i % perVertex + perVertex)));
            }
        }
    }

    private static float[] unitNormals(double[] normals) {
        requireFinite("normal", normals, 3);
        float[] unit = new float[normals.length];
        for (int i = 0; i < normals.length; i += 3) {
            double x = normals[i], y = normals[i + 1], z = normals[i + 2];
            double len = Math.sqrt(x * x + y * y + z * z);
            if (!(len > 0)) {
                throw new IllegalArgumentException("Mesh normal of vertex " + i / 3 + " is the zero vector");
            }
            unit[i] = (float) (x / len);
            unit[i + 1] = (float) (y / len);
            unit[i + 2] = (float) (z / len);
        }
        return unit;
    }

    @Override
    public String toString() {
        return "Mesh[" + getTriangleCount() + " triangles, " + getVertexCount() + " vertices, " + getTransform() + "]";
    }
}
