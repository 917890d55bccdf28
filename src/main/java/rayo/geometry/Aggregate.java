package rayo.geometry;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import rayo.geometry.accel.TraversalStack;
import rayo.geometry.accel.BinaryBvh;
import rayo.geometry.accel.BvhBuilder;
import rayo.geometry.accel.RayPacket;
import rayo.geometry.accel.TriangleBvh;

/**
 * Many primitives in world space behind bounding volume hierarchies (Sunflow's and pbrt's
 * "aggregate"):
 * <ul>
 * <li><b>one tree over the triangles of every {@link Mesh} placed as it is</b> (identity
 *     transform: local space is world space, as every object of an OBJ file), as Embree
 *     builds one tree over the triangles of all its geometries: a ray walks the triangles
 *     directly, with no tree of objects above them and no per-object set-up;</li>
 * <li><b>a tree of the other bounded primitives</b> (instances placed by a transform,
 *     spheres, groups…) by their world boxes ({@link Primitive#getWorldBounds()}): a ray that
 *     reaches one moves into that primitive's local space, where an instanced mesh walks its
 *     own hierarchy, which all its instances share;</li>
 * <li>the unbounded primitives (planes), which would make every box infinite: they are
 *     tested one by one on every ray.</li>
 * </ul>
 * Both trees are walked with the same kernel, so a mesh gives the same {@code t} in either.
 *
 * <p>Queries: the closest hit with the index of the primitive hit ({@link #intersect}),
 * its distance alone ({@link #hitDistance}), and the any-hit query for shadow rays
 * ({@link #intersects}), which stops at the first blocker. Nothing is allocated per node or
 * per primitive tested (the stacks are per thread, {@link TraversalStack}); only {@code intersect} builds a
 * {@link CollisionData}, for the winner. Immutable and safe to share between threads.
 */
public final class Aggregate {

    private final Primitive[] primitives;
    private final int[] unbounded;
    private final BinaryBvh bvh;
    /** The one tree over the triangles of the meshes placed as they are, or null. */
    private final TriangleBvh meshes;
    /** The object index of each part of {@link #meshes}. */
    private final int[] meshObjects;

    /**
     * The aggregate of {@code primitives}, indexed in list order. An empty list makes an
     * aggregate that nothing hits. The list is copied; the hierarchy over the bounded
     * primitives' world boxes is built here, once.
     *
     * @param primitives the primitives, each placed in world space by its own transform; a
     *     primitive's position in the list is the object index its hits report
     * @throws NullPointerException if the list or an element is null (the message names the
     *     element's index)
     */
    public Aggregate(List<? extends Primitive> primitives) {
        this(primitives, false);
    }

    /**
     * The aggregate of {@code primitives}, as {@link #Aggregate(List)} makes it, with the corners
     * of the one tree's triangles copied into its leaves when {@code copyCornersIntoLeaves}: 72
     * bytes more a triangle of the meshes placed as they are, for faster walks where rays wait
     * on memory, and the same answers bit for bit ({@link rayo.scene.Scene.Builder#copyCornersIntoLeaves}).
     *
     * @param primitives the primitives, each placed in world space by its own transform; a
     *     primitive's position in the list is the object index its hits report
     * @param copyCornersIntoLeaves whether the one tree over the meshes holds its own copy of
     *     their triangles' corners, in leaf order
     * @throws NullPointerException if the list or an element is null (the message names the
     *     element's index)
     * @throws IllegalArgumentException if the meshes have too many triangles for one copy of
     *     their corners (more than {@code (2^31 − 1)/9})
     */
    public Aggregate(List<? extends Primitive> primitives, boolean copyCornersIntoLeaves) {
        this.primitives = primitives.toArray(new Primitive[0]);
        List<Integer> planes = new ArrayList<>();
        int n = this.primitives.length;
        double[] boxes = new double[6 * n];
        int[] ids = new int[n];
        int bounded = 0;
        List<Mesh> asIs = new ArrayList<>();
        List<Integer> asIsObjects = new ArrayList<>();
        int largest = 0;
        long total = 0;
        for (int i = 0; i < n; i++) {
            Primitive primitive = Objects.requireNonNull(this.primitives[i], "primitive " + i);
            AABB b = primitive.getWorldBounds();
            if (!b.isBounded()) {
                planes.add(i);
                continue;
            }
            if (primitive instanceof Mesh mesh && mesh.placedAsIs()) {
                int count = mesh.getTriangleCount();
                if (TriangleBvh.fits(asIs.size() + 1, Math.max(largest, count), total + count)) {
                    asIs.add(mesh);
                    asIsObjects.add(i);
                    largest = Math.max(largest, count);
                    total += count;
                    continue;
                }
                // Beyond what one tree's leaf entries can name: this mesh goes in the tree of objects.
            }
            ids[bounded++] = i;
            boxes[6 * i] = b.minX;
            boxes[6 * i + 1] = b.minY;
            boxes[6 * i + 2] = b.minZ;
            boxes[6 * i + 3] = b.maxX;
            boxes[6 * i + 4] = b.maxY;
            boxes[6 * i + 5] = b.maxZ;
        }
        this.unbounded = planes.stream().mapToInt(Integer::intValue).toArray();
        this.bvh = bounded == 0 ? null : BvhBuilder.build(boxes, java.util.Arrays.copyOf(ids, bounded));
        this.meshObjects = asIsObjects.stream().mapToInt(Integer::intValue).toArray();
        this.meshes = asIs.isEmpty() ? null : TriangleBvh.build(
                asIs.stream().map(Mesh::positionArray).toArray(double[][]::new),
                asIs.stream().map(Mesh::triangleArray).toArray(int[][]::new),
                asIs.stream().map(Mesh::degenerateFlags).toArray(long[][]::new), copyCornersIntoLeaves);
    }

    /** {@code source} with {@code meshes} in place of its one tree over the meshes; everything else shared. */
    private Aggregate(Aggregate source, TriangleBvh meshes) {
        this.primitives = source.primitives;
        this.unbounded = source.unbounded;
        this.bvh = source.bvh;
        this.meshObjects = source.meshObjects;
        this.meshes = meshes;
    }

    /**
     * This aggregate with the corners of its one tree's triangles copied into the leaves, or
     * not ({@link #Aggregate(List, boolean)}), without building anything again: the hierarchies
     * are shared, only the leaves' copy of the corners (or, without it, their packed vertex
     * indices) is made. On the lecture scene (465k triangles) that takes 12 ms where a new
     * aggregate takes 463 ms (docs/benchmarks.md, stop 20).
     *
     * @param copyCornersIntoLeaves whether the one tree over the meshes holds its own copy of
     *     their triangles' corners, in leaf order
     * @return an aggregate with the same primitives and the same answers bit for bit; this one
     *     when it already has that setting (or has no meshes placed as they are)
     * @throws IllegalArgumentException if the meshes have too many triangles for one copy of
     *     their corners (more than {@code (2^31 − 1)/9})
     */
    public Aggregate withCornersCopiedIntoLeaves(boolean copyCornersIntoLeaves) {
        TriangleBvh changed = meshes == null ? null : meshes.withCornersCopied(copyCornersIntoLeaves);
        return changed == meshes ? this : new Aggregate(this, changed);
    }

    /**
     * Whether the one tree over the meshes placed as they are holds a copy of their triangles'
     * corners in its leaves ({@link #Aggregate(List, boolean)}).
     *
     * @return true when there is such a tree and it copies the corners
     */
    public boolean copiesCornersIntoLeaves() {
        return meshes != null && meshes.copiesCorners();
    }

    /**
     * The number of primitives, bounded and unbounded.
     *
     * @return the length of the list given to the constructor
     */
    public int size() {
        return primitives.length;
    }

    /**
     * A primitive by its object index, in the order given.
     *
     * @param index the object index, {@code 0..size() − 1}, as {@link CollisionData#getObjectIndex()}
     *     reports it
     * @return the primitive at that position of the constructor's list
     * @throws IndexOutOfBoundsException if {@code index} is out of range
     */
    public Primitive get(int index) {
        return primitives[index];
    }

    /**
     * The closest hit of {@code ray} ({@code 0 < t ≤ t_max}) in world space, labelled with
     * the index of the primitive hit ({@link CollisionData#getObjectIndex()}), or
     * {@link CollisionData#noCollision()}. The hierarchy finds the winner by distance alone;
     * a mesh leaves its winning triangle and barycentrics in the walk's record, from which
     * the result is built without a second walk; any other winner is asked for its own
     * {@link CollisionData}. Either way the surface (point, normals, UV) is computed on first
     * access, so the query itself allocates one small object.
     *
     * @param ray the ray in world space; its maximum distance {@code t_max} bounds the hits
     *     that count
     * @return the nearest hit with its object index, or {@link CollisionData#noCollision()}
     * @throws NullPointerException if {@code ray} is null
     */
    public CollisionData intersect(Ray ray) {
        TraversalStack stacks = TraversalStack.get();
        double t = traverse(ray, false, null, stacks);
        if (t == Double.POSITIVE_INFINITY) {
            return CollisionData.noCollision();
        }
        int winner = stacks.hitObject;
        Primitive hit = primitives[winner];
        if (hit instanceof Mesh mesh && mesh.recordedHit(stacks, t)) {
            // The surface is computed only if asked for: the query allocates this one small object.
            return CollisionData.deferred(mesh, ray, t, stacks.hitTriangle, stacks.hitBary[0], stacks.hitBary[1], winner);
        }
        // Any other primitive (or a mesh whose record a nested query overwrote) is asked for its
        // hit only when the surface is wanted.
        return CollisionData.deferred(hit, ray, t, winner);
    }

    /**
     * The closest hits of every ray of {@code batch}, written into it
     * ({@link RayBatch#getT(int)}, {@link RayBatch#getObjectIndex(int)} and the rest): the same
     * answers as {@link #hitDistance} ray by ray, allocation-free. Each 64 rays that make a
     * compact bundle go through the tree of meshes as one packet ({@link TriangleBvh#walkPacket}),
     * the others one by one.
     *
     * @param batch the rays, world space, each bounded by its own maximum distance; for each
     *     of its {@link RayBatch#size()} rays the answers are overwritten (a miss sets
     *     {@code t = +∞} and object index −1)
     * @throws NullPointerException if {@code batch} is null
     */
    public void intersect(RayBatch batch) {
        TraversalStack stacks = TraversalStack.get();
        for (int from = 0, n = batch.size(); from < n; from += RayPacket.SIZE) {
            int count = Math.min(RayPacket.SIZE, n - from);
            if (walkPacket(batch, from, count, false, stacks)) {
                RayPacket packet = stacks.packet();
                for (int r = 0; r < count; r++) {
                    int i = from + r;
                    double meshT = packet.t[r];
                    int meshWinner = meshT == Double.POSITIVE_INFINITY ? -1 : meshObjects[packet.part[r]];
                    double t = meshWinner >= 0 ? afterMeshes(batch, i, meshT, meshWinner, false, stacks)
                            : afterMeshes(batch, i, packet.limit[r], packet.limitObject[r], false, stacks);
                    if (t == Double.POSITIVE_INFINITY) {
                        batch.setMiss(i);
                    } else if (meshWinner >= 0 && stacks.hitObject == meshWinner) {
                        batch.setHit(i, t, meshWinner, packet.triangle[r], packet.b1[r], packet.b2[r]);
                    } else {
                        record(batch, i, t, stacks);
                    }
                }
                continue;
            }
            for (int i = from; i < from + count; i++) {
                double t = traverse(batch.ox[i], batch.oy[i], batch.oz[i], batch.dx[i], batch.dy[i], batch.dz[i],
                        batch.ix[i], batch.iy[i], batch.iz[i], batch.maxDistance[i], false, null, stacks);
                if (t == Double.POSITIVE_INFINITY) {
                    batch.setMiss(i);
                } else {
                    record(batch, i, t, stacks);
                }
            }
        }
    }

    /** Writes the hit at {@code t} of the winner in {@code stacks} as ray {@code i}'s answer, with its triangle when a mesh left its record. */
    private void record(RayBatch batch, int i, double t, TraversalStack stacks) {
        int winner = stacks.hitObject;
        if (primitives[winner] instanceof Mesh mesh && mesh.recordedHit(stacks, t)) {
            batch.setHit(i, t, winner, stacks.hitTriangle, stacks.hitBary[0], stacks.hitBary[1]);
        } else {
            batch.setHit(i, t, winner, -1, 0, 0);
        }
    }

    /**
     * Whether rays {@code from .. from + count − 1} of {@code batch} were walked through the one
     * tree over the meshes as one packet ({@link TriangleBvh#walkPacket}: their answers from it
     * are in {@code stacks.packet()}). First, as {@link #walk} does, each ray is tested against
     * the unbounded primitives, one by one: the packet's rays are then bounded by what those hit
     * ({@link RayPacket#limit}, the object in {@link RayPacket#limitObject}, −1 for none; an any-hit
     * ray that one blocks is blocked, with limit 0). Not inside another query (a primitive of
     * one's own that asks a scene).
     */
    private boolean walkPacket(RayBatch batch, int from, int count, boolean anyHit, TraversalStack stacks) {
        if (meshes == null || !meshes.takesPackets() || stacks.objectsInUse) {
            return false;
        }
        RayPacket packet = stacks.packet();
        for (int r = 0; r < count; r++) {
            int i = from + r, object = -1;
            double best = batch.maxDistance[i];
            for (int u : unbounded) {
                double t = primitives[u].hitDistance(batch.ox[i], batch.oy[i], batch.oz[i], batch.dx[i], batch.dy[i],
                        batch.dz[i], best);
                if (t != Double.POSITIVE_INFINITY) {
                    best = anyHit ? 0 : t;
                    object = u;
                    if (anyHit) {
                        break;
                    }
                }
            }
            packet.limit[r] = best;
            packet.limitObject[r] = object;
        }
        return meshes.walkPacket(batch.ox, batch.oy, batch.oz, batch.dx, batch.dy, batch.dz, batch.ix, batch.iy,
                batch.iz, from, count, anyHit, packet);
    }

    /**
     * The rest of {@link #walk} for ray {@code i} of {@code batch} after the one tree over the
     * meshes gave {@code best} (its hit, or the ray's maximum distance) and {@code bestIndex}
     * (the object hit, or −1): the tree over the other objects.
     */
    private double afterMeshes(RayBatch batch, int i, double best, int bestIndex, boolean anyHit,
            TraversalStack stacks) {
        if (bvh == null) {
            stacks.hitObject = bestIndex;
            return bestIndex < 0 ? Double.POSITIVE_INFINITY : best;
        }
        stacks.objectsInUse = true;
        try {
            return objects(batch.ox[i], batch.oy[i], batch.oz[i], batch.dx[i], batch.dy[i], batch.dz[i], batch.ix[i],
                    batch.iy[i], batch.iz[i], best, bestIndex, anyHit, null, stacks.objects, stacks.objectEntries,
                    stacks);
        } finally {
            stacks.objectsInUse = false;
        }
    }

    /**
     * For every ray of {@code batch}, whether anything lies on it at {@code 0 < t ≤ t_max}
     * ({@link RayBatch#isHit(int)}): the any-hit query, stopping at the first blocker of each
     * ray. A blocked ray gets {@code t = 0} and object index 0 (any hit does not say what
     * blocks it), a clear one {@code t = +∞} and −1. Allocation-free.
     *
     * @param batch the rays, world space, each bounded by its own maximum distance (for a
     *     shadow ray, the distance to the light); its answers are overwritten
     * @throws NullPointerException if {@code batch} is null
     */
    public void intersects(RayBatch batch) {
        TraversalStack stacks = TraversalStack.get();
        for (int from = 0, n = batch.size(); from < n; from += RayPacket.SIZE) {
            int count = Math.min(RayPacket.SIZE, n - from);
            if (walkPacket(batch, from, count, true, stacks)) {
                RayPacket packet = stacks.packet();
                for (int r = 0; r < count; r++) {
                    int i = from + r;
                    if (packet.limitObject[r] >= 0 || packet.t[r] != Double.POSITIVE_INFINITY
                            || afterMeshes(batch, i, batch.maxDistance[i], -1, true, stacks) != Double.POSITIVE_INFINITY) {
                        batch.setOccluded(i);
                    } else {
                        batch.setMiss(i);
                    }
                }
                continue;
            }
            for (int i = from; i < from + count; i++) {
                if (traverse(batch.ox[i], batch.oy[i], batch.oz[i], batch.dx[i], batch.dy[i], batch.dz[i],
                        batch.ix[i], batch.iy[i], batch.iz[i], batch.maxDistance[i], true, null, stacks)
                        == Double.POSITIVE_INFINITY) {
                    batch.setMiss(i);
                } else {
                    batch.setOccluded(i);
                }
            }
        }
    }

    /**
     * The full {@link CollisionData} of ray {@code i} of {@code batch} after
     * {@link #intersect(RayBatch)}: built from the triangle and barycentrics the walk found
     * for a mesh, asked of the primitive otherwise; {@link CollisionData#noCollision()} for a
     * miss.
     *
     * @param batch a batch last passed to {@link #intersect(RayBatch)} of this aggregate (after
     *     the any-hit query its answers name no primitive hit)
     * @param i the ray's index in the batch, {@code 0..batch.size() − 1}
     * @return the ray's hit in world space with its object index, or
     *     {@link CollisionData#noCollision()}
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     * @throws NullPointerException if {@code batch} is null
     */
    public CollisionData collisionData(RayBatch batch, int i) {
        if (!batch.isHit(i)) {
            return CollisionData.noCollision();
        }
        Ray ray = batch.getRay(i);
        int winner = batch.getObjectIndex(i);
        double t = batch.getT(i);
        Primitive hit = primitives[winner];
        if (hit instanceof Mesh mesh && batch.getTriangleIndex(i) >= 0) {
            return CollisionData.deferred(mesh, ray, t, batch.getTriangleIndex(i), batch.getB1(i), batch.getB2(i), winner);
        }
        return CollisionData.deferred(hit, ray, t, winner);
    }

    /**
     * The {@code t} of the closest hit of {@code ray}: the same answer as
     * {@code intersect(ray).getT()}, without building the result. Allocates nothing for
     * rayo's primitives.
     *
     * @param ray the ray in world space; only hits with {@code 0 < t ≤ t_max} (its maximum
     *     distance) count
     * @return the nearest hit's {@code t}, in units of the ray's direction, or
     *     {@link Double#POSITIVE_INFINITY} for a miss
     * @throws NullPointerException if {@code ray} is null
     */
    public double hitDistance(Ray ray) {
        return traverse(ray, false, null, TraversalStack.get());
    }

    /**
     * Whether anything lies on {@code ray} at {@code 0 < t ≤ t_max}: the shadow-ray query,
     * which stops at the first primitive hit instead of searching for the nearest.
     *
     * @param ray the ray in world space; its maximum distance {@code t_max} (for a shadow ray,
     *     the distance to the light) bounds the segment tested
     * @return true when some primitive is hit on the segment
     * @throws NullPointerException if {@code ray} is null
     */
    public boolean intersects(Ray ray) {
        return traverse(ray, true, null, TraversalStack.get()) != Double.POSITIVE_INFINITY;
    }

    /**
     * The work of the closest-hit query of {@code ray}: boxes of this hierarchy tested, plus,
     * for each primitive tested, the boxes and triangles of its own hierarchy for a
     * {@link Mesh} and 1 for any other primitive. The renderer's cost heat map shows it.
     *
     * @param ray the ray in world space; its maximum distance bounds the walk as it bounds the
     *     hit
     * @return the work count, 0 for an empty aggregate
     * @throws NullPointerException if {@code ray} is null
     */
    public int traversalCost(Ray ray) {
        int[] cost = new int[1];
        traverse(ray, false, cost, TraversalStack.get());
        return cost[0];
    }

    /**
     * The work of the any-hit query of {@code ray} ({@link #intersects}), counted as
     * {@link #traversalCost} counts it: the same on a ray that hits nothing (both walks enter
     * every box it meets), usually less on one that is blocked, where the walk stops at the
     * first hit it finds.
     *
     * @param ray the ray in world space; its maximum distance bounds the segment
     * @return the work count, 0 for an empty aggregate
     * @throws NullPointerException if {@code ray} is null
     */
    public int occlusionCost(Ray ray) {
        int[] cost = new int[1];
        traverse(ray, true, cost, TraversalStack.get());
        return cost[0];
    }

    /**
     * The nearest {@code t ≤ maxDistance} along {@code ray} (or, with {@code anyHit}, the
     * first found), front to back through the hierarchy, then the unbounded primitives; the
     * index of the primitive hit is left in {@code stacks.hitObject}. {@code cost[0]} counts
     * the work when {@code cost} is not null.
     */
    private double traverse(Ray ray, boolean anyHit, int[] cost, TraversalStack stacks) {
        return traverse(ray.ox, ray.oy, ray.oz, ray.dx, ray.dy, ray.dz, ray.invDx, ray.invDy, ray.invDz, ray.maxDistance,
                anyHit, cost, stacks);
    }

    private double traverse(double ox, double oy, double oz, double dx, double dy, double dz, double ix, double iy,
            double iz, double maxDistance, boolean anyHit, int[] cost, TraversalStack stacks) {
        if (stacks.objectsInUse) {
            // A query from inside a query (a student's primitive that asks a scene): its own stack.
            return walk(ox, oy, oz, dx, dy, dz, ix, iy, iz, maxDistance, anyHit, cost, new int[TraversalStack.SIZE],
                    new double[TraversalStack.SIZE], stacks);
        }
        stacks.objectsInUse = true;
        try {
            return walk(ox, oy, oz, dx, dy, dz, ix, iy, iz, maxDistance, anyHit, cost, stacks.objects,
                    stacks.objectEntries, stacks);
        } finally {
            stacks.objectsInUse = false;
        }
    }

    private double walk(double ox, double oy, double oz, double dx, double dy, double dz, double ix, double iy,
            double iz, double maxDistance, boolean anyHit, int[] cost, int[] stack, double[] entries,
            TraversalStack stacks) {
        double best = maxDistance;
        int bestIndex = -1;
        for (int i : unbounded) {
            if (cost != null) {
                cost[0]++;
            }
            double t = primitives[i].hitDistance(ox, oy, oz, dx, dy, dz, best);
            if (t != Double.POSITIVE_INFINITY) {
                best = t;
                bestIndex = i;
                if (anyHit) {
                    return t;
                }
            }
        }
        if (meshes != null) {
            double t = meshes.walk(ox, oy, oz, dx, dy, dz, ix, iy, iz, best, anyHit, cost, stacks);
            if (t != Double.POSITIVE_INFINITY) {
                if (anyHit) {
                    return t;
                }
                best = t;
                bestIndex = meshObjects[stacks.hitPart];
            }
        }
        return objects(ox, oy, oz, dx, dy, dz, ix, iy, iz, best, bestIndex, anyHit, cost, stack, entries, stacks);
    }

    /**
     * The end of {@link #walk}: the tree over the objects that are not in the one tree over the
     * meshes, searched for a hit nearer than {@code best} (any hit: any hit before it), where
     * {@code bestIndex} is the object hit so far or −1; leaves the winner in
     * {@code stacks.hitObject}.
     */
    private double objects(double ox, double oy, double oz, double dx, double dy, double dz, double ix, double iy,
            double iz, double best, int bestIndex, boolean anyHit, int[] cost, int[] stack, double[] entries,
            TraversalStack stacks) {
        BinaryBvh tree = bvh;
        if (tree != null) {
            int negative = BinaryBvh.negativeMask(ix, iy, iz);
            float[] box = tree.bounds;
            int[] links = tree.links;
            int[] order = tree.order;
            int top = 0;
            int node = BinaryBvh.entry(box, 0, ox, oy, oz, ix, iy, iz, negative, best) == Double.POSITIVE_INFINITY ? -1 : 0;
            count(cost, 1);
            while (node >= 0) {
                int meta = links[2 * node + 1];
                if (meta < 0) {
                    // Both children's boxes: go on into the nearer, keep the farther for later. (The same
                    // descent as TriangleBvh.walkBinary, kept inline in both walks: each is one hot loop.)
                    int first = node + 1, second = links[2 * node];
                    double t1 = BinaryBvh.entry(box, first, ox, oy, oz, ix, iy, iz, negative, best);
                    double t2 = BinaryBvh.entry(box, second, ox, oy, oz, ix, iy, iz, negative, best);
                    count(cost, 2);
                    if (t1 <= t2) {
                        if (t1 != Double.POSITIVE_INFINITY) { // (both +∞ means both missed)
                            node = first;
                            if (t2 != Double.POSITIVE_INFINITY) {
                                stack[top] = second;
                                entries[top++] = t2;
                            }
                            continue;
                        }
                    } else {
                        node = second;
                        if (t1 != Double.POSITIVE_INFINITY) {
                            stack[top] = first;
                            entries[top++] = t1;
                        }
                        continue;
                    }
                } else {
                    for (int k = links[2 * node], end = k + meta; k < end; k++) {
                        int i = order[k];
                        Primitive primitive = primitives[i];
                        if (cost != null) {
                            cost[0] += primitive instanceof Mesh mesh
                                    ? mesh.traversalCost(new Ray(ox, oy, oz, dx, dy, dz, best)) : 1;
                        }
                        if (anyHit) {
                            if (primitive.intersects(ox, oy, oz, dx, dy, dz, best)) {
                                return 0; // any value but +∞
                            }
                            continue;
                        }
                        double t = primitive.hitDistance(ox, oy, oz, dx, dy, dz, best);
                        if (t != Double.POSITIVE_INFINITY) {
                            best = t;
                            bestIndex = i;
                        }
                    }
                }
                // Pop the nearest pending node that the ray still reaches before the best hit.
                node = -1;
                while (top > 0) {
                    top--;
                    if (entries[top] <= best * BinaryBvh.CULL_SCALE) {
                        node = stack[top];
                        break;
                    }
                }
            }
        }
        if (bestIndex < 0) {
            return Double.POSITIVE_INFINITY;
        }
        stacks.hitObject = bestIndex;
        return best;
    }

    private static void count(int[] cost, int work) {
        if (cost != null) {
            cost[0] += work;
        }
    }

    @Override
    public String toString() {
        return "Aggregate[" + primitives.length + " primitives, " + meshObjects.length + " meshes in one tree"
                + (meshes != null && meshes.copiesCorners() ? " (corners copied into its leaves), " : ", ")
                + unbounded.length + " unbounded" + (bvh == null ? "" : ", " + bvh.nodeCount() + " nodes over objects")
                + "]";
    }
}
