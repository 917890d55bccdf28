package rayo.geometry;

import java.util.List;
import rayo.math.Transform;

/**
 * A node of a hierarchy: a transform and children, "en caso de que los objetos tengan
 * jerarquía, estas transformaciones se componen". A child's transform places it in the
 * group's space, and the group's places that in its parent's, so a child's world transform
 * is {@code parent · child} ({@link #worldTransformOf}).
 *
 * <p>No composed matrix is ever stored: {@link #checkCollision(Ray)} moves the ray into
 * the group's space with the group's inverse and asks every child, each of which moves it
 * on into its own space; the same {@code t} holds at every level because no level
 * renormalises the direction. The closest hit among the children wins, and its
 * {@link CollisionData#getPrimitive()} is the leaf hit, not the group. Its normal is
 * carried back level by level through each inverse transpose.
 *
 * <p>A group tests every child in turn; a scene of many objects wants a bounding volume
 * hierarchy instead. Immutable: the child list is copied.
 */
public final class Group extends Primitive {

    private final Primitive[] children;
    private final AABB bounds;

    /** A group of the children, without transform. */
    public Group(Primitive... children) {
        this(Transform.identity(), List.of(children));
    }

    /** A group of the children, placed by {@code transform}. */
    public Group(Transform transform, Primitive... children) {
        this(transform, List.of(children));
    }

    /**
     * A group of the children, placed by {@code transform}.
     *
     * @throws IllegalArgumentException if there is no child
     * @throws NullPointerException if a child is null
     */
    public Group(Transform transform, List<? extends Primitive> children) {
        super(transform);
        if (children.isEmpty()) {
            throw new IllegalArgumentException("a Group needs at least one child");
        }
        this.children = children.toArray(new Primitive[0]);
        AABB b = this.children[0].getWorldBounds();
        for (Primitive child : this.children) {
            b = b.union(child.getWorldBounds());
        }
        this.bounds = b;
    }

    /** The children, in order. */
    public List<Primitive> getChildren() {
        return List.of(children);
    }

    /**
     * The world transform of one of this group's children, when this group is at the top:
     * {@code this.getTransform().compose(child.getTransform())}, the matrix {@code P·C}.
     */
    public Transform worldTransformOf(Primitive child) {
        return getTransform().compose(child.getTransform());
    }

    @Override
    protected CollisionData localCheckCollision(Ray localRay) {
        CollisionData best = CollisionData.noCollision();
        Ray ray = localRay;
        for (Primitive child : children) {
            CollisionData hit = child.checkCollision(ray);
            if (hit.getT() < best.getT()) {
                best = hit;
                ray = localRay.withMaxDistance(hit.getT());
            }
        }
        return best;
    }

    @Override
    protected double localHitDistance(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        double best = maxDistance;
        boolean hit = false;
        for (Primitive child : children) {
            double t = child.hitDistance(ox, oy, oz, dx, dy, dz, best);
            if (t != Double.POSITIVE_INFINITY) { // a child reports only hits within best
                best = t;
                hit = true;
            }
        }
        return hit ? best : Double.POSITIVE_INFINITY;
    }

    @Override
    protected boolean localIntersects(double ox, double oy, double oz, double dx, double dy, double dz,
            double maxDistance) {
        for (Primitive child : children) {
            if (child.intersects(ox, oy, oz, dx, dy, dz, maxDistance)) {
                return true;
            }
        }
        return false;
    }

    /** The union of the children's bounds, in the group's space. */
    @Override
    public AABB getLocalBounds() {
        return bounds;
    }

    @Override
    public String toString() {
        return "Group[" + children.length + " children, " + getTransform() + "]";
    }
}
