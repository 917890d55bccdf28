package rayo.bench;

import java.io.BufferedOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.lang.reflect.Field;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import rayo.geometry.accel.WideBvh;
import rayo.scene.Scene;

/**
 * Writes a loaded scene's one tree over its triangles (the wide tree the scene walks, its leaf
 * order, the packed vertex indices, the meshes' positions and the leaves' copy of the corners)
 * to a flat little-endian file, for {@code tools/walk-twin/twin.cpp}: the same tree and the same
 * walk compiled by a C++ compiler, timed beside Embree, to tell what the design costs from what
 * the JIT costs (docs/benchmarks.md, stops 21 and 22). A measurement tool: it reads the tree's private
 * fields by reflection and refuses a scene whose objects are not all meshes in that one tree.
 *
 * <pre>
 * java --add-modules jdk.incubator.vector [-Drayo.vector.width=8] -cp target/benchmarks.jar rayo.bench.TreeExport SCENE.obj OUT.tree
 * </pre>
 *
 * It writes the tree the scene walks on this machine; {@code -Drayo.vector.width=8} makes that
 * the 8-wide one (an AVX-512 machine's) on any machine.
 *
 * Layout (int32 and float64 little-endian unless said): magic {@code "RAYOTRE1"}; width; node
 * count {@code n}; {@code 6·w·n} float32 boxes; {@code w·n} children; leaf entries {@code m};
 * {@code m} entries; {@code m} int64 packed corners; {@code 9·m} float64 corners; shift; part
 * count {@code P}; then per part its object index, its vertex count {@code v} and {@code 3·v}
 * float64 positions.
 */
public final class TreeExport {

    private TreeExport() {
    }

    /** Exports; see the class comment for the arguments. */
    public static void main(String[] args) throws Exception {
        if (args.length != 2) {
            throw new IllegalArgumentException("usage: TreeExport SCENE.obj OUT.tree");
        }
        Scene compact = Scene.load(Path.of(args[0]));
        Scene copied = compact.toBuilder().copyCornersIntoLeaves(true).build();
        Object aggregate = field(compact, "aggregate");
        if (field(aggregate, "bvh") != null || ((int[]) field(aggregate, "unbounded")).length != 0) {
            throw new IllegalArgumentException(args[0] + ": not every object is a mesh in the one tree over the triangles");
        }
        Object meshes = field(aggregate, "meshes");
        Object meshesCopied = field(field(copied, "aggregate"), "meshes");
        WideBvh wide = (WideBvh) field(meshes, "wide");
        WideBvh wideCopied = (WideBvh) field(meshesCopied, "wide");
        if (wide == null || wideCopied == null || !Arrays.equals(wide.entryOrder(), wideCopied.entryOrder())) {
            throw new IllegalStateException("the scene has no wide tree shared by both layouts (run with"
                    + " --add-modules jdk.incubator.vector)");
        }
        if (!(boolean) field(meshes, "packed")) {
            throw new IllegalArgumentException(args[0] + ": a mesh has more than 2^21 vertices, so its leaves hold no packed indices");
        }
        // The twin reads the fixed layout: the leaf entries in an order of their own (the tree's
        // entryOrder), each leaf a code into it, and the packed indices beside.
        int[] order = wide.entryOrder();
        long[] vertices = new long[order.length];
        double[] corners = (double[]) field(meshesCopied, "corners");
        double[][] positions = (double[][]) field(meshes, "positions");
        int shift = (int) field(meshes, "shift");
        int[] meshObjects = (int[]) field(aggregate, "meshObjects");
        try (OutputStream file = Files.newOutputStream(Path.of(args[1]));
                DataOutputStream out = new DataOutputStream(new BufferedOutputStream(file, 1 << 20))) {
            out.writeBytes("RAYOTRE1");
            writeInt(out, wide.width);
            writeInt(out, wide.nodeCount());
            // The file keeps the layout the twin reads: all boxes, then all children.
            int w = wide.width, n = wide.nodeCount();
            float[] boxes = new float[6 * w * n];
            int[] children = new int[w * n];
            int k = 0;
            for (int node = 0; node < n; node++) {
                System.arraycopy(wide.nodes, wide.base(node), boxes, 6 * w * node, 6 * w);
                for (int c = 0; c < w; c++) {
                    int child = wide.child(node, c);
                    if (child < 0 && child != WideBvh.EMPTY) {
                        int count = WideBvh.leafCount(child);
                        for (int i = 0; i < count; i++) {
                            vertices[k + i] = wide.leafPayload(child, i);
                        }
                        child = WideBvh.leafCode(k, count);
                        k += count;
                    }
                    children[w * node + c] = child;
                }
            }
            ByteBuffer b = little(4 * boxes.length);
            b.asFloatBuffer().put(boxes);
            out.write(b.array());
            writeInts(out, children);
            writeInt(out, order.length);
            writeInts(out, order);
            b = little(8 * vertices.length);
            b.asLongBuffer().put(vertices);
            out.write(b.array());
            writeDoubles(out, corners);
            writeInt(out, shift);
            writeInt(out, positions.length);
            for (int part = 0; part < positions.length; part++) {
                writeInt(out, meshObjects[part]);
                writeInt(out, positions[part].length / 3);
                writeDoubles(out, positions[part]);
            }
        }
        System.out.printf("%s: %d nodes, %d leaf entries, %d parts -> %s%n", args[0], wide.nodeCount(), order.length,
                positions.length, args[1]);
    }

    private static Object field(Object owner, String name) throws ReflectiveOperationException {
        Field f = owner.getClass().getDeclaredField(name);
        f.setAccessible(true);
        return f.get(owner);
    }

    private static ByteBuffer little(int bytes) {
        return ByteBuffer.allocate(bytes).order(ByteOrder.LITTLE_ENDIAN);
    }

    private static void writeInt(DataOutputStream out, int v) throws IOException {
        out.write(little(4).putInt(v).array());
    }

    private static void writeInts(DataOutputStream out, int[] v) throws IOException {
        ByteBuffer b = little(4 * v.length);
        b.asIntBuffer().put(v);
        out.write(b.array());
    }

    private static void writeDoubles(DataOutputStream out, double[] v) throws IOException {
        ByteBuffer b = little(8 * v.length);
        b.asDoubleBuffer().put(v);
        out.write(b.array());
    }
}
