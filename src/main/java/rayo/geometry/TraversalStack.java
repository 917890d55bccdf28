package rayo.geometry;

/**
 * The per-thread stacks of the BVH traversals (a node and the distance at which the ray
 * enters its box, so that a node popped after a nearer hit is dropped untested), so that a query allocates nothing: one for
 * the walk over a scene's objects ({@link Aggregate}) and one for the walk inside a
 * {@link Mesh}. Two are enough because the walks nest only that way: a mesh's leaves are
 * triangles, and an aggregate is not a primitive, so neither walk can start again inside
 * itself (a query made from inside a walk over objects, by a primitive of one's own, is
 * detected and given its own stack). Package-private.
 *
 * <p>{@value #SIZE} slots always suffice: {@link BvhBuilder} bounds a tree's depth by
 * {@code MAX_SAH_DEPTH + ⌈log₂ n⌉ ≤ 48 + 31}, and a walk pushes at most one node per level.
 */
final class TraversalStack {

    static final int SIZE = 128;

    private static final ThreadLocal<TraversalStack> STACKS = ThreadLocal.withInitial(TraversalStack::new);

    /**
     * Set while a walk over objects uses {@link #objects}: a primitive of a scene could itself
     * query a scene (nothing of rayo's does), and that inner walk must not reuse the stack.
     */
    boolean objectsInUse;

    final int[] objects = new int[SIZE];
    final double[] objectEntries = new double[SIZE];
    final int[] triangles = new int[SIZE];
    final double[] triangleEntries = new double[SIZE];

    private TraversalStack() {
    }

    /** This thread's stacks. */
    static TraversalStack get() {
        return STACKS.get();
    }
}
