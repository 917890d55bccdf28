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
import rayo.geometry.accel.TriangleBvh;
import rayo.geometry.accel.WideBvh;
import rayo.scene.Scene;

/**
 * Writes a loaded scene's one tree over its triangles (the 4-wide tree, its leaf order, the
 * packed vertex indices, the meshes' positions and the leaves' copy of the corners) to a flat
 * little-endian file, for {@code tools/walk-twin/walk4.cpp}: the same tree and the same walk
 * compiled by a C++ compiler, timed beside Embree, to tell what the design costs from what the
 * JIT costs (docs/benchmarks.md, stop 21). A measurement tool: it reads the tree's private
 * fields by reflection and refuses a scene whose objects are not all meshes in that one tree.
 *
 * <pre>
 * java --add-modules jdk.incubator.vector -cp target/benchmarks.jar rayo.bench.TreeExport [--width 8] SCENE.obj OUT.tree
 * </pre>
 *
 * {@code --width 8} writes the same binary SAH tree collapsed 8 wide instead (what an AVX-512
 * machine walks), with its own leaf order.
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
        int width = 4;
        if (args.length == 4 && args[0].equals("--width")) {
            width = Integer.parseInt(args[1]);
            args = new String[] {args[2], args[3]};
        }
        if (args.length != 2 || (width != 4 && width != 8)) {
            throw new IllegalArgumentException("usage: TreeExport [--width 8] SCENE.obj OUT.tree");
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
        if (wide == null || wide.width != 4 || field(meshesCopied, "wide") != wide) {
            throw new IllegalStateException("the scene has no 4-wide tree shared by both layouts (run with"
                    + " --add-modules jdk.incubator.vector on an AVX2 machine)");
        }
        int[] order = (int[]) field(meshes, "order");
        long[] vertices = (long[]) field(meshes, "vertices");
        double[] corners = (double[]) field(meshesCopied, "corners");
        double[][] positions = (double[][]) field(meshes, "positions");
        int[][] triangles = (int[][]) field(meshes, "triangles");
        int shift = (int) field(meshes, "shift");
        if (width == 8) {
            long total = 0;
            long[][] none = new long[triangles.length][];
            for (int part = 0; part < triangles.length; part++) {
                total += triangles[part].length / 3;
                none[part] = new long[(triangles[part].length / 3 + 63) / 64];
            }
            if (total != order.length) {
                throw new IllegalArgumentException(args[0] + ": has degenerate triangles, which --width 8 does not leave out");
            }
            wide = WideBvh.collapse(TriangleBvh.binaryTree(positions, triangles, none), 8);
            order = wide.order;
            int mask = (1 << shift) - 1;
            vertices = new long[order.length];
            corners = new double[9 * order.length];
            for (int k = 0; k < order.length; k++) {
                int[] tri = triangles[order[k] >>> shift];
                double[] p = positions[order[k] >>> shift];
                int i = 3 * (order[k] & mask);
                vertices[k] = tri[i] | (long) tri[i + 1] << 21 | (long) tri[i + 2] << 42;
                for (int corner = 0; corner < 3; corner++) {
                    System.arraycopy(p, 3 * tri[i + corner], corners, 9 * k + 3 * corner, 3);
                }
            }
        }
        int[] meshObjects = (int[]) field(aggregate, "meshObjects");
        try (OutputStream file = Files.newOutputStream(Path.of(args[1]));
                DataOutputStream out = new DataOutputStream(new BufferedOutputStream(file, 1 << 20))) {
            out.writeBytes("RAYOTRE1");
            writeInt(out, wide.width);
            writeInt(out, wide.nodeCount());
            ByteBuffer b = little(4 * wide.boxes.length);
            b.asFloatBuffer().put(wide.boxes);
            out.write(b.array());
            writeInts(out, wide.children);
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
