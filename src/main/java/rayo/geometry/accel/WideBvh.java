package rayo.geometry.accel;


/**
 * A wide bounding volume hierarchy ({@code w} = 4 or 8 children per node, Embree's "BVH4" and
 * "BVH8") in flat arrays, collapsed from a binary SAH tree ({@link BinaryBvh}): every node
 * holds the boxes of up to {@code w} children side by side, so one visit tests {@code w}
 * boxes at once and a ray walks far fewer nodes than in the binary tree.
 *
 * <p>Node {@code n} takes the {@code 8w} floats ({@code 32w} bytes) of
 * {@code nodes[8wn .. 8wn+8w−1]}, at {@link #base(int)}:
 * <ul>
 * <li>{@code 6w} floats, the children's boxes "structure of arrays":
 *     {@code minX[0..w−1], minY[..], minZ[..], maxX[..], maxY[..], maxZ[..]}, rounded outward
 *     as {@link BvhBuilder} rounds them ({@code 24w} bytes);</li>
 * <li>{@code w} children ({@link #child(int, int)}), stored as the float of the same bits
 *     ({@link Float#intBitsToFloat}): {@code c ≥ 0} is an inner node, {@code c < 0} a leaf of
 *     {@link #leafCount(int) count} primitives at {@link #leafFirst(int) first} in the leaf
 *     order; an empty slot is {@link #EMPTY}, with an empty box that no ray meets
 *     ({@code min = +∞}, {@code max = −∞}) ({@code 4w} bytes);</li>
 * <li>{@code w} floats of zeros, which make the node's size a power of two.</li>
 * </ul>
 * The children sit in the node's own cache lines: a walk reads a child's index right after its
 * node's boxes, and from an array of their own that was a second wait on memory, one that could
 * start only once the box test had picked the child (stop 24: the 8-wide float walk 1.04–1.2× as
 * fast on camera rays, incoherent rays and shadow segments in one JVM, docs/benchmarks.md).
 * The padding keeps each 8-wide node on the four lines its boxes span anyway (an array this
 * large starts 16 bytes into a line: at a 224-byte stride every other node would span five).
 * {@code order[first .. first+count−1]} are the primitive ids of a leaf. The root is node 0;
 * a tree of a single leaf is a root with that leaf in slot 0.
 *
 * <p><b>The entries inline</b> ({@link #withEntriesInline}, the layout {@link TriangleBvh}'s walks
 * read): each node's {@code 7w} floats are followed by the entries of its leaf children, three
 * floats each (the primitive id and a 64-bit payload, the triangle's packed vertex indices),
 * padded to 64 bytes; a child is then stored as its start ÷ 16 and a leaf by where its entries
 * are. A walk that enters a leaf finds its entries in the lines after the node it has just read,
 * not behind a load from an array of their own (stop 28: 1.06–1.20× on incoherent rays,
 * 1.07–1.25× on shadow segments in one JVM, on JDK 17 and 25, for the same memory).
 *
 * <p><b>Collapsing</b>: the optimal collapse of Ylitie, Karras and Laine ("Efficient
 * Incoherent Ray Traversal on GPUs Through Compressed Wide BVHs", HPG 2017). Each subtree of
 * the binary tree becomes, in the slots of its wide parent, a leaf, a wide node of its own,
 * or opened into several slots shared by its two children, whichever is cheapest in the
 * surface-area model, computed bottom up for every subtree and every number of slots
 * {@code 1..w} (binary node {@code n}, box area {@code A(n)}, {@code t(n)} triangles below it):
 * <pre>
 * C(n, 1) = min(A(n)·c_tri·t(n) if t(n) ≤ MAX_LEAF,  A(n)·c_node + S(n, w))
 * C(n, i) = min(C(n, i − 1), S(n, i))                     for i ≥ 2
 * S(n, j) = min over 0 &lt; k &lt; j of C(left, k) + C(right, j − k)
 * </pre>
 * with {@code c_node = 1} per node visit and {@code c_tri = 0.3} per triangle (a visit costs
 * about three triangle tests here, mostly in waiting for the node's lines). On the lecture
 * scene this filled 6.6 of 8 slots (the greedy collapse it replaced, opening the child of
 * largest area, left 4.1, and 41 % of the nodes with two children), needed 24,507 nodes
 * instead of 45,921, and walked 1.02–1.05 / 1.10–1.13 / 1.16–1.17× as fast on camera,
 * incoherent and shadow rays, measured in one JVM (docs/benchmarks.md, stop 11); over stop
 * 12's three-axis SAH tree it fills 6.74 of 8 slots with 23,725 nodes. A node's slots are
 * ordered by box area, largest first: the closest-hit walk sorts the children it enters by
 * their entry distance, but the any-hit walk pushes them in slot order and so pops the
 * smallest box first, which on shadow segments tested 6 % fewer boxes and triangles and ran
 * 1.19× as fast as the binary tree's left-to-right order (docs/benchmarks.md, stop 13).
 * The inner children of a node get consecutive nodes (then each is filled in turn, depth
 * first), so the siblings a ray enters lie side by side in memory: 1.04–1.07× on incoherent
 * and shadow rays (stop 10).
 *
 * <p><b>The box test</b> of child {@code c} for the ray {@code o + t·d}, {@code i = 1/d}:
 * <pre>
 * t₀ = max over axes of (near_a − o_a)·i_a,   t₁ = min over axes of (far_a − o_a)·i_a
 * hit when t₀ ≤ t₁·(1 + 2γ₃), t₀ ≤ t_best·(1 + 2⁻³⁰) and t₁ ≥ 0
 * </pre>
 * where the near face of axis {@code a} is the minimum when {@code d_a ≥ 0}: the offsets
 * {@link #nearX}, {@link #nearY}, {@link #nearZ} pick it once per ray. {@code (1 + 2γ₃)} is
 * pbrt's allowance for the rounding of the exit distance, so a ray that touches a box never
 * misses it; the cull slack is {@link BinaryBvh#CULL_SCALE}'s. A NaN ({@code 0·∞} for a ray in
 * a face plane) is a miss on x and no constraint on y and z, as in {@link BinaryBvh#entry};
 * the boxes are strictly wider than what they hold, so that loses no hit.
 */
public final class WideBvh {

    /** The widest node: {@link TraversalStack} is sized for it. */
    public static final int MAX_WIDTH = 8;
    /** The floats of a leaf entry when the entries are inline ({@link #withEntriesInline}): the id and a long's two halves. */
    public static final int ENTRY_FLOATS = 3;
    /** With the entries inline, every node starts at a multiple of this many floats (64 bytes). */
    public static final int NODE_ALIGN = 16;
    /** An empty child slot: a leaf of no primitives behind an empty box. */
    public static final int EMPTY = -1;
    /** The most primitives a tree can hold: leaf starts are stored in 27 bits. */
    public static final int MAX_PRIMITIVES = (1 << 27) - 1;
    /** The collapse's cost of a node visit, {@code c_node} (see the class comment). */
    public static final double NODE_COST = 1;
    /**
     * The collapse's cost of a triangle test, {@code c_tri}: 0.3 measured against 0.12, 0.2,
     * 0.5 and 1 in one JVM, the best or within 2 % of it on all three of raybench's sets.
     */
    public static final double TRIANGLE_COST = 0.3;
    /** The exit-distance widening of the box test, {@code 1 + 2γ₃}. */
    public static final double EXIT_SCALE = BinaryBvh.EXIT_SCALE;
    /** The slack of the comparison of a box entry with the best hit so far. */
    public static final double CULL_SCALE = BinaryBvh.CULL_SCALE;

    /** The children per node, {@code w}: 4 or 8. */
    public final int width;
    /** The nodes, {@code 8w} floats each: their children's boxes, the children, padding (see the class comment). */
    public final float[] nodes;
    /** The primitive ids in leaf order; null when {@link #entriesInline} (the entries are then in {@link #nodes}). */
    public final int[] order;
    /**
     * Whether each node's leaf entries follow it in {@link #nodes} ({@link #withEntriesInline}),
     * rather than being positions in {@link #order}.
     */
    public final boolean entriesInline;
    /** When {@link #entriesInline}: where each node starts in {@link #nodes}, in node order; else null. */
    private final int[] starts;
    /** The most nodes a walk can keep pending: {@code w − 1} per level, plus the {@code w} of the last node. */
    public final int stackNeed;
    /**
     * Whether this tree's boxes are tested in floats ({@link VectorWalk#walk8Float}): an 8-wide
     * tree made by {@link #widenedForFloatBoxes}, each box widened on every side by
     * {@link FloatBoxes#widening}, which is what makes the float test conservative at no cost a
     * visit. False for the trees {@link #collapse} makes, whose boxes are the binary tree's.
     */
    public final boolean floatBoxes;
    /**
     * {@code X}, the largest magnitude of a box coordinate before the widening (the empty
     * slots' infinite boxes aside); 0 unless {@link #floatBoxes}.
     */
    public final double floatExtent;
    /**
     * The root's box, the union of its children's (widened) boxes, six floats as
     * {@link BinaryBvh#bounds} holds them ({@code minX, minY, minZ, maxX, maxY, maxZ}): the
     * test that sends a ray from far away straight to a miss, or moves its float origin
     * ({@link FloatBoxes#MISS}, {@link FloatBoxes#MOVED}). Null unless {@link #floatBoxes}.
     */
    final float[] rootBox;

    private WideBvh(int width, float[] nodes, int[] order, int stackNeed) {
        this(width, nodes, order, null, stackNeed, false, 0, null);
    }

    private WideBvh(int width, float[] nodes, int[] order, int[] starts, int stackNeed, boolean floatBoxes,
            double floatExtent, float[] rootBox) {
        this.width = width;
        this.nodes = nodes;
        this.order = order;
        this.entriesInline = starts != null;
        this.starts = starts;
        this.stackNeed = stackNeed;
        this.floatBoxes = floatBoxes;
        this.floatExtent = floatExtent;
        this.rootBox = rootBox;
    }

    /**
     * {@code X}, the largest magnitude of a coordinate of this tree's boxes (the empty slots'
     * infinite boxes aside: no ray meets them, in floats or doubles).
     */
    public double coordinateExtent() {
        double extent = 0;
        for (int node = 0; node < nodeCount(); node++) {
            for (int c = 0; c < width; c++) {
                if (child(node, c) != EMPTY) {
                    for (int face = 0; face < 6; face++) {
                        extent = Math.max(extent, Math.abs(box(node, face, c)));
                    }
                }
            }
        }
        return extent;
    }

    /**
     * This 8-wide tree with its boxes widened for the float test, a copy: each box of a child
     * grown by {@code W = }{@link FloatBoxes#widening}{@code (X)} on every side, rounded outward
     * to floats. The same nodes, slots and leaves; the double walks, which may meet the same
     * boxes, lose nothing by it (a few millionths of the scene's size).
     *
     * @throws IllegalArgumentException if this tree is not 8 wide, or is already widened
     */
    public WideBvh widenedForFloatBoxes() {
        if (width != MAX_WIDTH || floatBoxes || entriesInline) {
            throw new IllegalArgumentException("only an 8-wide tree not yet widened, its entries not yet inline,"
                    + " is widened for float boxes");
        }
        double extent = coordinateExtent();
        double w = FloatBoxes.widening(extent);
        float[] widened = nodes.clone();
        for (int node = 0; node < nodeCount(); node++) {
            for (int c = 0; c < width; c++) {
                if (child(node, c) != EMPTY) {
                    for (int axis = 0; axis < 3; axis++) {
                        int lo = base(node) + axis * width + c, hi = lo + 3 * width;
                        widened[lo] = FloatBoxes.down(widened[lo] - w);
                        widened[hi] = FloatBoxes.up(widened[hi] + w);
                    }
                }
            }
        }
        return new WideBvh(width, widened, order, null, stackNeed, true, extent, rootUnion(widened));
    }

    /** The union of the root's children's boxes in {@code nodes} (laid out as {@link #nodes}), six floats. */
    private float[] rootUnion(float[] nodes) {
        float[] root = {Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY,
            Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY};
        for (int c = 0; c < width; c++) {
            if (Float.floatToRawIntBits(nodes[childAt(width, 0, c)]) != EMPTY) {
                for (int axis = 0; axis < 3; axis++) {
                    root[axis] = Math.min(root[axis], nodes[axis * width + c]);
                    root[3 + axis] = Math.max(root[3 + axis], nodes[(3 + axis) * width + c]);
                }
            }
        }
        return root;
    }

    /** The binary tree {@code binary} collapsed into one {@code width} wide (4 or 8), sharing its leaf order. */
    public static WideBvh collapse(BinaryBvh binary, int width) {
        if (width != 4 && width != MAX_WIDTH) {
            throw new IllegalArgumentException("a wide tree has 4 or 8 children per node, not " + width);
        }
        int binaryNodes = binary.nodeCount();
        // A wide node absorbs at least one binary inner node; a tree of one leaf still gets a root.
        int capacity = Math.max(1, binaryNodes / 2 + 1);
        Collapser c = new Collapser(binary, width, capacity);
        c.plan();
        if (binary.links[1] >= 0) { // the root is a leaf
            int root = c.newNode();
            c.setChild(root, 0, 0);
        } else {
            c.fill(c.newNode(), 0, 0);
        }
        return new WideBvh(width, c.nodes(), binary.order, (width - 1) * (c.depth + 1) + width);
    }

    /**
     * This tree with each node's leaf entries laid out right after it in {@link #nodes}, a copy
     * (the same boxes, children and leaves): node by node, the node's {@code 7w} floats (boxes,
     * then children) and then, for each leaf child in slot order, its entries, each
     * {@value #ENTRY_FLOATS} floats of raw bits ({@link Float#intBitsToFloat}): the primitive
     * id, then the low and high halves of {@code payload[k]}, {@code k} the entry's position in
     * {@link #order}; the whole padded with zeros to a multiple of {@value #NODE_ALIGN} floats,
     * so that every node starts where the nodes of the fixed layout do, 16 bytes into a cache
     * line. An inner child is then stored as its start ÷ {@value #NODE_ALIGN} ({@link #base}
     * multiplies back), a leaf as {@code leafCode(start of its entries, count)}.
     *
     * <p>Why: a walk that reaches a leaf reads its entries right after its parent's boxes, in
     * the lines that follow the ones it has just read, instead of from an array of their own,
     * which was a wait on memory before the wait on the triangles' corners (stop 28: 1.06–1.20×
     * on incoherent rays and 1.07–1.25× on shadow segments in one JVM, no change on camera rays;
     * docs/benchmarks.md). It takes what {@link #order} and a separate array of payloads took,
     * and the padding.
     *
     * @param payload a long per entry of {@link #order}: for a triangle tree its packed vertex
     *     indices, or its position in the corners' copy
     * @throws IllegalArgumentException if this tree's entries are already inline, or the nodes
     *     and entries would not fit one array with leaf codes of 27 bits
     */
    public WideBvh withEntriesInline(long[] payload) {
        if (entriesInline || payload.length != order.length) {
            throw new IllegalArgumentException(entriesInline ? "the entries are already inline"
                    : payload.length + " payloads for " + order.length + " leaf entries");
        }
        int n = nodeCount();
        int[] start = new int[n];
        long size = 0;
        for (int node = 0; node < n; node++) {
            start[node] = (int) size;
            long len = 7L * width;
            for (int c = 0; c < width; c++) {
                int child = child(node, c);
                if (child != EMPTY && child < 0) {
                    len += ENTRY_FLOATS * leafCount(child);
                }
            }
            size += (len + NODE_ALIGN - 1) / NODE_ALIGN * NODE_ALIGN;
            if (size > MAX_PRIMITIVES) {
                throw new IllegalArgumentException("the nodes and their leaf entries would take more than "
                        + MAX_PRIMITIVES + " floats");
            }
        }
        float[] out = new float[(int) size];
        for (int node = 0; node < n; node++) {
            int b = start[node], at = b + 7 * width;
            System.arraycopy(nodes, base(node), out, b, 6 * width);
            for (int c = 0; c < width; c++) {
                int child = child(node, c), code;
                if (child == EMPTY) {
                    code = EMPTY;
                } else if (child >= 0) {
                    code = start[child] / NODE_ALIGN;
                } else {
                    int first = leafFirst(child), count = leafCount(child);
                    code = leafCode(at, count);
                    for (int k = first; k < first + count; k++, at += ENTRY_FLOATS) {
                        out[at] = Float.intBitsToFloat(order[k]);
                        putPayload(out, at, payload[k]);
                    }
                }
                out[b + 6 * width + c] = Float.intBitsToFloat(code);
            }
        }
        return new WideBvh(width, out, null, start, stackNeed, floatBoxes, floatExtent, rootBox);
    }

    /**
     * The same tree, its entries inline, with new payloads: {@code payload[k]} for the
     * {@code k}-th entry of {@link #entryOrder()}, a copy.
     *
     * @throws IllegalArgumentException if the entries are not inline, or {@code payload} is not
     *     one long per entry
     */
    public WideBvh withPayloads(long[] payload) {
        if (!entriesInline || payload.length != entryCount()) {
            throw new IllegalArgumentException(!entriesInline ? "the entries are not inline"
                    : payload.length + " payloads for " + entryCount() + " leaf entries");
        }
        float[] out = nodes.clone();
        int k = 0;
        for (int node = 0; node < nodeCount(); node++) {
            for (int c = 0; c < width; c++) {
                int child = storedChild(node, c);
                for (int i = 0, at = leafFirst(child); child < 0 && i < leafCount(child); i++, at += ENTRY_FLOATS) {
                    putPayload(out, at, payload[k++]);
                }
            }
        }
        return new WideBvh(width, out, null, starts, stackNeed, floatBoxes, floatExtent, rootBox);
    }

    /** Writes {@code payload} into the inline entry at {@code at}: the two floats after its id, low half first ({@link #payloadAt}). */
    private static void putPayload(float[] nodes, int at, long payload) {
        nodes[at + 1] = Float.intBitsToFloat((int) payload);
        nodes[at + 2] = Float.intBitsToFloat((int) (payload >>> 32));
    }

    /** The number of leaf entries: the primitives the leaves hold, in either layout. */
    private int entryCount() {
        int count = 0;
        for (int node = 0; node < nodeCount(); node++) {
            for (int c = 0; c < width; c++) {
                int child = storedChild(node, c);
                count += child < 0 ? leafCount(child) : 0; // (an empty slot counts 0)
            }
        }
        return count;
    }

    /** Child {@code c} of node {@code node} as {@link #nodes} stores it (an inner child inline: its start ÷ 16). */
    private int storedChild(int node, int c) {
        return Float.floatToRawIntBits(nodes[base(node) + 6 * width + c]);
    }

    /**
     * The leaf entries in the order the nodes hold them (node by node, the leaf children in slot
     * order): {@link #order} itself when the entries are not inline.
     */
    public int[] entryOrder() {
        if (!entriesInline) {
            return order;
        }
        int[] ids = new int[entryCount()];
        int k = 0;
        for (int node = 0; node < nodeCount(); node++) {
            for (int c = 0; c < width; c++) {
                int child = storedChild(node, c);
                for (int i = 0; child < 0 && i < leafCount(child); i++) {
                    ids[k++] = leafEntry(child, i);
                }
            }
        }
        return ids;
    }

    /** The primitive id of entry {@code i} of leaf {@code child}, in either layout. */
    public int leafEntry(int child, int i) {
        return entriesInline ? Float.floatToRawIntBits(nodes[leafFirst(child) + ENTRY_FLOATS * i])
                : order[leafFirst(child) + i];
    }

    /** The payload of entry {@code i} of leaf {@code child} ({@link #withEntriesInline}); the entries must be inline. */
    public long leafPayload(int child, int i) {
        if (!entriesInline) {
            throw new IllegalStateException("the entries are not inline: a leaf entry has no payload");
        }
        return payloadAt(nodes, leafFirst(child) + ENTRY_FLOATS * i);
    }

    /** The payload of the inline entry at {@code at} in {@code nodes}: the two floats after its id, low half first. */
    static long payloadAt(float[] nodes, int at) {
        return Float.floatToRawIntBits(nodes[at + 1]) & 0xffffffffL | (long) Float.floatToRawIntBits(nodes[at + 2]) << 32;
    }

    /** The number of nodes. */
    public int nodeCount() {
        return entriesInline ? starts.length : nodes.length / stride(width);
    }

    /** The floats of a node of a {@code width}-wide tree: {@code 8w} (see the class comment). */
    static int stride(int width) {
        return 8 * width;
    }

    /**
     * Where child {@code c} of node {@code node} is stored in the nodes of a {@code width}-wide
     * tree in the fixed layout: after the node's {@code 6w} box floats. (The walks read the
     * entries-inline layout: {@code 16·code + 48 + c} and {@code 16·code + 24 + c}.)
     */
    static int childAt(int width, int node, int c) {
        return stride(width) * node + 6 * width + c;
    }

    /**
     * Where node {@code node} (its index in node order) starts in {@link #nodes}: {@code 8w·node},
     * or with the entries inline where {@link #withEntriesInline} put it; its boxes' faces are
     * {@code w} floats apart, its children after them.
     */
    public int base(int node) {
        return entriesInline ? starts[node] : stride(width) * node;
    }

    /**
     * Child {@code c} of node {@code node}: an inner node's index, a leaf's code, or
     * {@link #EMPTY}. (With the entries inline, {@link #nodes} holds an inner child as its
     * start ÷ {@value #NODE_ALIGN}, which the walks multiply back; this gives its index.)
     */
    public int child(int node, int c) {
        int child = storedChild(node, c);
        return entriesInline && child >= 0 ? java.util.Arrays.binarySearch(starts, NODE_ALIGN * child) : child;
    }

    /**
     * Face {@code face} of child {@code c}'s box in node {@code node}: {@code minX, minY, minZ,
     * maxX, maxY, maxZ} for {@code face = 0 .. 5}.
     */
    public float box(int node, int face, int c) {
        return nodes[base(node) + face * width + c];
    }

    /** The children of node {@code node} that are not empty slots: the boxes a visit of it tests. */
    public int childCount(int node) {
        int n = 0;
        for (int c = 0; c < width; c++) {
            n += child(node, c) == EMPTY ? 0 : 1;
        }
        return n;
    }

    /** The children that are not empty slots among the {@code width} stored at {@code first} in {@code nodes} (a walk's count of box tests). */
    static int childrenAt(float[] nodes, int first, int width) {
        int n = 0;
        for (int c = 0; c < width; c++) {
            n += Float.floatToRawIntBits(nodes[first + c]) == EMPTY ? 0 : 1;
        }
        return n;
    }

    /** Whether a child code is a leaf (or an empty slot). */
    public static boolean isLeaf(int child) {
        return child < 0;
    }

    /** The first leaf-order position of leaf {@code child}; with the entries inline, where its first entry is in {@link #nodes}. */
    public static int leafFirst(int child) {
        return ~child >>> 4;
    }

    /** The number of primitives of leaf {@code child} (0 for {@link #EMPTY}). */
    public static int leafCount(int child) {
        return ~child & 15;
    }

    /** The code of a leaf of {@code count} primitives (at most 15) at {@code first}: {@code ~(first << 4 | count)}. */
    public static int leafCode(int first, int count) {
        return ~(first << 4 | count);
    }

    /** Offset of the near x face within a node's {@code 6w} floats: {@code minX} (0) or, when {@code d_x < 0}, {@code maxX} ({@code 3w}). */
    public int nearX(double invDx) {
        return invDx < 0 ? 3 * width : 0;
    }

    /** Offset of the near y face: {@code minY} ({@code w}) or, when {@code d_y < 0}, {@code maxY} ({@code 4w}). */
    public int nearY(double invDy) {
        return invDy < 0 ? 4 * width : width;
    }

    /** Offset of the near z face: {@code minZ} ({@code 2w}) or, when {@code d_z < 0}, {@code maxZ} ({@code 5w}). */
    public int nearZ(double invDz) {
        return invDz < 0 ? 5 * width : 2 * width;
    }

    /** The far face of the axis whose near face is at offset {@code near}: the other of its min and max. */
    public int far(int near) {
        return near < 3 * width ? near + 3 * width : near - 3 * width; // (no remainder: 1.3 % of an incoherent walk's samples)
    }

    /**
     * Sorts the {@code n} nodes just pushed, {@code stack[top − n .. top − 1]}, so that the
     * nearest entry is on top (last): insertion sort, for the few ({@code n < 8}) a visit pushes.
     */
    public static void sortPushed(int[] stack, double[] entries, int top, int n) {
        for (int i = top - n + 1; i < top; i++) {
            double e = entries[i];
            int s = stack[i];
            int j = i - 1;
            while (j >= top - n && entries[j] < e) {
                entries[j + 1] = entries[j];
                stack[j + 1] = stack[j];
                j--;
            }
            entries[j + 1] = e;
            stack[j + 1] = s;
        }
    }

    /** Builds the wide nodes from the binary tree by the optimal collapse: a node's inner children side by side, then each in turn. */
    private static final class Collapser {
        final BinaryBvh bin;
        final int w;
        float[] boxes;
        int[] children;
        int count;
        int depth;
        /** Per binary node: its cheapest cost with 1..w slots of its parent ({@code w + 1} per node, slot 0 unused). */
        double[] cost;
        /** Per binary node and slot count i: for i = 1, 0 (a leaf) or 1 (a node of its own); for i ≥ 2, the slots of its first child, or 0 (as with i − 1). */
        byte[] split;
        /** Per binary node: the triangles below it and where they start in the leaf order. */
        int[] below, start;

        Collapser(BinaryBvh bin, int width, int capacity) {
            this.bin = bin;
            this.w = width;
            this.boxes = new float[6 * width * capacity];
            this.children = new int[width * capacity];
        }

        /**
         * The nodes packed as {@link WideBvh#nodes} holds them. The children go in as the
         * floats of the same bits, read back to check them: Java lets a processor change a
         * signalling NaN's bits on the way through a float (none of HotSpot's 64-bit ones does).
         */
        float[] nodes() {
            int stride = stride(w);
            float[] nodes = new float[stride * count];
            for (int node = 0; node < count; node++) {
                System.arraycopy(boxes, 6 * w * node, nodes, stride * node, 6 * w);
                for (int c = 0; c < w; c++) {
                    int code = children[w * node + c], at = childAt(w, node, c);
                    nodes[at] = Float.intBitsToFloat(code);
                    if (Float.floatToRawIntBits(nodes[at]) != code) {
                        throw new IllegalStateException("this JVM changes the bits of the float NaN " + Integer.toHexString(code)
                                + ", which the tree's nodes store their children in");
                    }
                }
            }
            return nodes;
        }

        int newNode() {
            if (count * w == children.length) {
                children = java.util.Arrays.copyOf(children, 2 * children.length);
                boxes = java.util.Arrays.copyOf(boxes, 2 * boxes.length);
            }
            int node = count++;
            for (int c = 0; c < w; c++) {
                children[w * node + c] = EMPTY;
                int b = 6 * w * node + c;
                boxes[b] = boxes[b + w] = boxes[b + 2 * w] = Float.POSITIVE_INFINITY;
                boxes[b + 3 * w] = boxes[b + 4 * w] = boxes[b + 5 * w] = Float.NEGATIVE_INFINITY;
            }
            return node;
        }

        /**
         * Puts binary node {@code binaryNode} in slot {@code slot} of {@code node}: its box, and
         * its leaf code if the plan makes it a leaf ({@link #EMPTY} until an inner child's own
         * wide node exists, see {@link #fill}).
         */
        void setChild(int node, int slot, int binaryNode) {
            int b = 6 * w * node + slot, s = 6 * binaryNode;
            for (int k = 0; k < 6; k++) {
                boxes[b + k * w] = bin.bounds[s + k];
            }
            children[w * node + slot] = asLeaf(binaryNode) ? leafCode(start[binaryNode], below[binaryNode]) : EMPTY;
        }

        /**
         * The optimal collapse's costs (Ylitie, Karras and Laine 2017), children before
         * parents (the binary tree is in depth-first order): a subtree takes one slot of its
         * parent as a leaf ({@code A·c_tri·n}, at most {@link BvhBuilder#MAX_LEAF} triangles)
         * or as a node of its own ({@code A·c_node} plus its children's best over {@code w}
         * slots), or is opened into {@code i ≥ 2} slots, shared between its two children.
         */
        void plan() {
            int n = bin.nodeCount(), stride = w + 1;
            cost = new double[n * stride];
            split = new byte[n * stride];
            below = new int[n];
            start = new int[n];
            double[] spread = new double[stride];
            byte[] at = new byte[stride];
            for (int node = n - 1; node >= 0; node--) {
                int meta = bin.links[2 * node + 1], base = node * stride;
                double a = area(node);
                if (meta >= 0) {
                    below[node] = meta;
                    start[node] = bin.links[2 * node];
                    java.util.Arrays.fill(cost, base + 1, base + stride, a * TRIANGLE_COST * meta);
                    continue;
                }
                int left = node + 1, right = bin.links[2 * node], lb = left * stride, rb = right * stride;
                below[node] = below[left] + below[right];
                start[node] = start[left];
                for (int j = 2; j <= w; j++) {
                    double best = Double.POSITIVE_INFINITY;
                    for (int k = 1; k < j; k++) {
                        double c = cost[lb + k] + cost[rb + j - k];
                        if (c < best) {
                            best = c;
                            at[j] = (byte) k;
                        }
                    }
                    spread[j] = best;
                }
                double leaf = below[node] <= BvhBuilder.MAX_LEAF ? a * TRIANGLE_COST * below[node]
                        : Double.POSITIVE_INFINITY;
                double inner = spread[w] + a * NODE_COST;
                cost[base + 1] = Math.min(leaf, inner);
                split[base + 1] = (byte) (leaf <= inner ? 0 : 1);
                for (int i = 2; i <= w; i++) {
                    if (spread[i] < cost[base + i - 1]) {
                        cost[base + i] = spread[i];
                        split[base + i] = at[i];
                    } else {
                        cost[base + i] = cost[base + i - 1];
                    }
                }
            }
        }

        /** Appends to {@code slots} the subtrees that binary node {@code node} becomes in {@code j} slots. */
        int gather(int node, int j, int[] slots, int n) {
            int base = node * (w + 1);
            while (j > 1 && split[base + j] == 0) {
                j--;
            }
            if (j == 1) {
                slots[n] = node;
                return n + 1;
            }
            int k = split[base + j];
            n = gather(node + 1, k, slots, n);
            return gather(bin.links[2 * node], j - k, slots, n);
        }

        /** Whether binary node {@code node}, as one slot, is a leaf (else a wide node of its own). */
        boolean asLeaf(int node) {
            return split[node * (w + 1) + 1] == 0;
        }

        /**
         * Fills wide node {@code node} (already allocated) for binary inner node
         * {@code binaryNode}: its slots by the plan, then a node for each inner child, all side
         * by side, then each of those in turn.
         */
        void fill(int node, int binaryNode, int level) {
            depth = Math.max(depth, level);
            int[] slots = new int[w];
            int n = gather(binaryNode, w, slots, 0);
            largestFirst(slots, n);
            for (int i = 0; i < n; i++) {
                setChild(node, i, slots[i]);
            }
            for (int i = 0; i < n; i++) {
                if (!asLeaf(slots[i])) {
                    int child = newNode(); // (first: it may replace the children array)
                    children[w * node + i] = child;
                }
            }
            for (int i = 0; i < n; i++) {
                if (!asLeaf(slots[i])) {
                    fill(children[w * node + i], slots[i], level + 1);
                }
            }
        }

        /**
         * Orders a node's slots by box area, largest first (a stable insertion sort), so that
         * the any-hit walk, which pops the children it enters last slot first without sorting
         * them, tries the smallest box first (see the class comment).
         */
        void largestFirst(int[] slots, int n) {
            for (int i = 1; i < n; i++) {
                int s = slots[i];
                double a = area(s);
                int j = i - 1;
                while (j >= 0 && area(slots[j]) < a) {
                    slots[j + 1] = slots[j];
                    j--;
                }
                slots[j + 1] = s;
            }
        }

        double area(int binaryNode) {
            return BinaryBvh.halfArea(bin.bounds, binaryNode);
        }
    }
}
