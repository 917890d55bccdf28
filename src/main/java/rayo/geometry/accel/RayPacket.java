package rayo.geometry.accel;

import java.util.Arrays;

/**
 * Up to {@value #SIZE} rays walked through a {@link TriangleBvh} together
 * ({@link TriangleBvh#walkPacket}), with their answers: one thread's reusable scratch
 * ({@link TraversalStack#packet()}), allocated once, so a packet walk allocates nothing.
 *
 * <p>Each ray is held as both walks of the tree need it: for its own box tests, the float
 * origin {@code ô} and inverse direction {@code î} of {@link FloatBoxes#setUp} and its float
 * cull; for its triangle tests, its watertight frame ({@link Watertight}: the permuted axes,
 * the origin along them, the shear); and its best hit so far. The rays' slots beyond the
 * packet's size, up to the next multiple of 8 (a vector of floats), are padded with rays that
 * enter nothing (cull {@code −∞}).
 */
public final class RayPacket {

    /** The most rays of one packet. */
    public static final int SIZE = 64;

    /** The float origin and inverse direction of each ray's box tests. */
    final float[] ox = new float[SIZE], oy = new float[SIZE], oz = new float[SIZE];
    final float[] ix = new float[SIZE], iy = new float[SIZE], iz = new float[SIZE];
    /** The six arrays above, in that order. */
    final float[][] boxRay = {ox, oy, oz, ix, iy, iz};
    /** Each ray's float cull: {@link FloatBoxes#cull(double)} of its best so far; {@code −∞} once it needs nothing more. */
    final float[] cull = new float[SIZE];
    /** Each ray's watertight frame. */
    final int[] kx = new int[SIZE], ky = new int[SIZE], kz = new int[SIZE];
    final double[] okx = new double[SIZE], oky = new double[SIZE], okz = new double[SIZE];
    final double[] sx = new double[SIZE], sy = new double[SIZE], sz = new double[SIZE];
    /** Each ray's slopes along the packet's axis {@code k} ({@link #setUp}). */
    final double[] slopeU = new double[SIZE], slopeV = new double[SIZE];
    /** Each ray's best {@code t} so far (its maximum distance at first) and the leaf entry hit there, or −1. */
    final double[] best = new double[SIZE];
    final int[] bestEntry = new int[SIZE];
    /** Scratch: one node's children's entries ({@code +∞}: not entered). */
    final float[] childLanes = new float[WideBvh.MAX_WIDTH];
    /** The packet's pending nodes, their least entries over the packet, and where their boxes are in the tree's nodes. */
    final int[] stack = new int[TraversalStack.WIDE_SIZE];
    final float[] entries = new float[TraversalStack.WIDE_SIZE];
    final int[] boxes = new int[TraversalStack.WIDE_SIZE];
    /**
     * The packet's bounds, per axis: the least float origin (x, y, z), the largest, the least
     * float inverse direction, the largest.
     */
    final float[] range = new float[12];
    /**
     * Where in {@link #range} each axis's near face takes its origin bound (the largest origin
     * for a positive direction, the least for a negative one), and where its far face does.
     */
    final int[] nearOrigin = new int[3], farOrigin = new int[3];
    /** The rays of the packet. */
    int size;
    /** The rays of the packet still walking: an any-hit ray stops at its first hit. */
    int active;
    /** The rays whose cull is {@code +∞} (no hit yet, no maximum distance): while there is one, so is the packet's. */
    int unbounded;
    /** Scratch: one leaf's triangles (at most 15), as the walk reads them: leaf entry, vertex array, corner offsets. */
    final int[] leafEntry = new int[15];
    final double[][] leafVertices = new double[15][];
    final int[] leafCorners = new int[45];
    /**
     * Scratch: a quad's four lanes of one triangle's test ({@link PacketWalk#quad}): its edge
     * functions and vertices' {@code p'_z} (four lanes each), then each ray's {@code t} (or
     * {@code +∞}, a miss; {@code NaN}, left to the scalar kernel) and its barycentrics.
     */
    final double[] quadLanes = new double[24];
    final double[] quadT = new double[4], quadB1 = new double[4], quadB2 = new double[4];
    /** Scratch: the lanes of the vectors of least and largest values that {@link PacketWalk#bound} reduces. */
    final float[] reduced = new float[96];
    final double[] reducedSlopes = new double[16];
    /** Scratch for the kernel's barycentrics. */
    final double[] found = new double[2];

    /**
     * The caller's input, per ray: the largest {@code t} a hit may have (its maximum distance,
     * or a hit already found before the tree), and a record of its own (the object that hit, say).
     */
    public final double[] limit = new double[SIZE];
    public final int[] limitObject = new int[SIZE];

    /** The answers, per ray: {@code t} ({@code +∞} for a miss), the part and triangle hit, the barycentrics {@code b₁, b₂}. */
    public final double[] t = new double[SIZE];
    public final int[] part = new int[SIZE];
    public final int[] triangle = new int[SIZE];
    public final double[] b1 = new double[SIZE];
    public final double[] b2 = new double[SIZE];

    RayPacket() {
    }

    /**
     * Sets up slot {@code r} for the ray {@code o + t·d} ({@code i = 1/d}, maximum distance
     * {@code tMax}) of a tree whose float boxes take origins within {@code ±4X} for
     * {@code X = extent}, in a packet seen along axis {@code k} (the first ray's largest
     * direction component): returns the signs of its float inverse direction's components as
     * three bits (x, y, z; set for negative), or −1 when the packet walk cannot take it (the
     * float test would not take it as it is, or would take a component as zero). Also keeps
     * its slopes along {@code k}, {@code d_u·(1/|d_k|)} and {@code d_v·(1/|d_k|)}, for
     * {@link TriangleBvh#compact}; where {@code k} is the ray's own frame axis {@code k_z}, as
     * for nearly every ray of a packet, its frame's {@code S_z = 1/d_kz} is that same division,
     * signed.
     */
    int setUp(int r, double ox, double oy, double oz, double dx, double dy, double dz, double ix, double iy,
            double iz, double tMax, double extent, int k) {
        double dMax = Math.max(Math.abs(dx), Math.max(Math.abs(dy), Math.abs(dz)));
        float fx = FloatBoxes.inverse(dx, ix, dMax), fy = FloatBoxes.inverse(dy, iy, dMax);
        float fz = FloatBoxes.inverse(dz, iz, dMax);
        // (Float.isFinite is false for NaN too: a ray the float test cannot take.)
        if (!Float.isFinite(fx) || !Float.isFinite(fy) || !Float.isFinite(fz)
                || !FloatBoxes.originTaken(ox, oy, oz, extent)) {
            return -1;
        }
        this.ox[r] = (float) ox;
        this.oy[r] = (float) oy;
        this.oz[r] = (float) oz;
        this.ix[r] = fx;
        this.iy[r] = fy;
        this.iz[r] = fz;
        double dk = k == 0 ? dx : k == 1 ? dy : dz, along = 1 / Math.abs(dk);
        slopeU[r] = (k == 0 ? dy : dx) * along;
        slopeV[r] = (k == 2 ? dy : dz) * along;
        // The watertight frame, as Watertight.intersect sets it up for a plain ray (1/(−a) is −(1/a) exactly).
        int kz = Watertight.axisZ(dx, dy, dz);
        double sz = kz == k ? Math.copySign(along, dk) : 1 / (kz == 0 ? dx : kz == 1 ? dy : dz);
        switch (kz) {
            case 0 -> frame(r, 1, 2, 0, oy, oz, ox, dy, dz, sz);
            case 1 -> frame(r, 2, 0, 1, oz, ox, oy, dz, dx, sz);
            default -> frame(r, 0, 1, 2, ox, oy, oz, dx, dy, sz);
        }
        best[r] = tMax;
        bestEntry[r] = -1;
        cull[r] = FloatBoxes.cull(tMax);
        return (fx < 0 ? 1 : 0) | (fy < 0 ? 2 : 0) | (fz < 0 ? 4 : 0);
    }

    /** Slot {@code r}'s watertight frame: the permuted axes, the origin along them, the shear of {@code S_z = s}. */
    private void frame(int r, int kx, int ky, int kz, double okx, double oky, double okz, double dkx, double dky,
            double s) {
        this.kx[r] = kx;
        this.ky[r] = ky;
        this.kz[r] = kz;
        this.okx[r] = okx;
        this.oky[r] = oky;
        this.okz[r] = okz;
        sx[r] = -dkx * s;
        sy[r] = -dky * s;
        sz[r] = s;
    }

    /**
     * Closes the packet at {@code n} rays, whose bounds are in {@link #range}
     * ({@link PacketWalk#bound}): sets the faces' origin bounds by the directions' signs, and
     * pads the slots after the rays ({@link #pad}).
     */
    void close(int n) {
        size = n;
        faces(0, ix[0] > 0);
        faces(1, iy[0] > 0);
        faces(2, iz[0] > 0);
        pad(n);
    }

    /** {@link #nearOrigin} and {@link #farOrigin} of axis {@code a}, whose direction components are positive or not. */
    private void faces(int a, boolean positive) {
        nearOrigin[a] = positive ? 3 + a : a;
        farOrigin[a] = positive ? a : 3 + a;
    }

    /** Pads slots {@code n} to the next multiple of 8 with rays that enter no box. */
    private void pad(int n) {
        int end = Math.min(SIZE, (n + 7) & ~7);
        Arrays.fill(ox, n, end, 0f);
        Arrays.fill(oy, n, end, 0f);
        Arrays.fill(oz, n, end, 0f);
        Arrays.fill(ix, n, end, 1f);
        Arrays.fill(iy, n, end, 1f);
        Arrays.fill(iz, n, end, 1f);
        Arrays.fill(cull, n, end, Float.NEGATIVE_INFINITY);
    }
}
