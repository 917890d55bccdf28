package rayo.geometry.accel;

/**
 * The per-thread stacks of the BVH walks (a node and the distance at which the ray enters
 * its box, so that a node popped after a nearer hit is dropped untested), so that a query
 * allocates nothing: one for the walk over a scene's objects and one for the walk inside a
 * mesh. Two are enough because the walks nest only that way: a mesh's leaves are triangles,
 * and the walk over objects is not a primitive, so neither walk can start again inside itself
 * (a query made from inside a walk over objects, by a primitive of one's own, is detected and
 * given its own stack).
 *
 * <p>It also carries the <b>winner record</b> of the last mesh walk on this thread: which mesh
 * geometry, which triangle (file index), its {@code t} and barycentrics, so that the closest
 * hit of a scene can be turned into a {@code CollisionData} without walking the winner's tree
 * a second time.
 *
 * <p>The sizes always suffice: {@link BvhBuilder} bounds the depth at
 * {@code MAX_SAH_DEPTH + ⌈log₂ n⌉ ≤ 48 + 27 = 75}; a binary walk keeps at most one node
 * pending per level ({@value #SIZE}), a {@code w}-wide walk ({@link WideBvh}, no deeper than
 * the binary tree it collapses) at most {@code w − 1} per level plus the {@code w} of its last
 * node ({@value #WIDE_SIZE} for {@code w = 8}).
 */
public final class TraversalStack {

    /** Slots of the stack of the walk over objects (always binary). */
    public static final int SIZE = 128;
    /** Slots of the stack of a walk over triangles, binary or wide: {@code 7·76 + 8 = 540} at most. */
    public static final int WIDE_SIZE = 544;

    private static final ThreadLocal<TraversalStack> STACKS = ThreadLocal.withInitial(TraversalStack::new);

    /**
     * Set while a walk over objects uses {@link #objects}: a primitive of a scene could itself
     * query a scene (nothing of rayo's does), and that inner walk must not reuse the stack.
     */
    public boolean objectsInUse;

    /** The walk over objects: pending nodes. */
    public final int[] objects = new int[SIZE];
    /** The walk over objects: their entry distances. */
    public final double[] objectEntries = new double[SIZE];
    /** The walk inside a mesh: pending nodes ({@link #WIDE_SIZE}: room for an 8-wide walk). */
    public final int[] triangles = new int[WIDE_SIZE];
    /** The walk inside a mesh: their entry distances. */
    public final double[] triangleEntries = new double[WIDE_SIZE];

    /** Scratch for the entry distances of one visit of {@link VectorWalk#walk8}. */
    public final double[] lanes = new double[WideBvh.MAX_WIDTH];
    /** Scratch for the entry distances of one visit of {@link VectorWalk#walk8Float}. */
    public final float[] floatLanes = new float[WideBvh.MAX_WIDTH];
    /**
     * The ray as {@link VectorWalk#walk8Float} tests it, set up by {@link FloatBoxes#setUp}:
     * the float origin {@code ô} and inverse direction {@code î} (three each), then the least
     * exit {@code t₁} a box must reach, all relative to the point at {@link #floatShift}.
     */
    public final float[] floatRay = new float[7];
    /** Where on the ray {@link #floatRay}'s origin lies, {@code t_s}: 0 unless the origin is far ({@link FloatBoxes#MOVED}). */
    public double floatShift;

    /** The winner record of the last walk over objects: the index of the object hit. */
    public int hitObject;
    /** The winner record: the part (of a {@link TriangleBvh} over several meshes) of the last hit found. */
    public int hitPart;
    /** The winner record: the geometry (a mesh's shared triangle array) of the last hit found, or null. */
    public Object hitGeometry;
    /** The winner record: the triangle (file index) of that hit. */
    public int hitTriangle;
    /** The winner record: the {@code t} of that hit. */
    public double hitT;
    /** The winner record: its barycentrics {@code b₁, b₂}. */
    public final double[] hitBary = new double[2];
    /** Scratch: the barycentrics of the last triangle a closest-hit walk found hit (the winner's are kept). */
    public final double[] foundBary = new double[2];

    /** The packet walks' scratch, made on this thread's first packet ({@link #packet()}). */
    private RayPacket packet;

    private TraversalStack() {
    }

    /** This thread's packet scratch ({@link TriangleBvh#walkPacket}), made on first use: single rays never pay for it. */
    public RayPacket packet() {
        RayPacket p = packet;
        return p != null ? p : (packet = new RayPacket());
    }

    /** This thread's stacks. */
    public static TraversalStack get() {
        return STACKS.get();
    }
}
