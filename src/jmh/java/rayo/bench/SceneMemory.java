package rayo.bench;

import java.util.IdentityHashMap;
import java.util.Map;
import org.openjdk.jol.info.GraphLayout;
import rayo.geometry.Mesh;
import rayo.scene.Scene;
import rayo.scene.SceneObject;

/**
 * Measures the memory of the lecture-scale scene's meshes and hierarchies with JOL
 * (OpenJDK's Java Object Layout: it walks the object graph and adds up the real sizes of
 * the objects and arrays reached, headers and padding included, for the running JVM's
 * layout). Prints bytes per triangle for the meshes alone (positions, normals, indices,
 * degenerate flags: a mesh walked within the scene's one tree builds no tree of its own), and
 * for the whole scene: the meshes, the one tree over their triangles (nodes and leaf
 * entries), the tree of objects, the scene objects and their names. The target of issue 9
 * (mesh plus acceleration structure ≤ 64 bytes a triangle) is checked on the whole scene,
 * which is more. Distinct meshes are counted once.
 *
 * <p>Run: {@code java -Djdk.attach.allowAttachSelf=true -Djol.magicFieldOffset=true -cp target/benchmarks.jar rayo.bench.SceneMemory}
 * (the first flag lets JOL read the JVM's layout, the second lets it measure records); add
 * {@code --add-modules jdk.incubator.vector} for the wide trees of the vector walk, and the
 * argument {@code --copy-corners} for a scene built with its corners copied into the leaves
 * ({@link Scene.Builder#copyCornersIntoLeaves}).
 */
public final class SceneMemory {

    private SceneMemory() {
    }

    public static void main(String[] args) {
        Scene scene = LectureFixture.scene();
        if (java.util.Arrays.asList(args).contains("--copy-corners")) {
            scene = scene.toBuilder().copyCornersIntoLeaves(true).build();
        }
        Map<Mesh, Boolean> meshes = new IdentityHashMap<>();
        long triangles = 0;
        for (SceneObject object : scene.getObjects()) {
            if (object.primitive() instanceof Mesh mesh) {
                meshes.put(mesh, true);
                triangles += mesh.getTriangleCount();
            }
        }
        GraphLayout meshLayout = GraphLayout.parseInstance(meshes.keySet().toArray());
        long meshBytes = meshLayout.totalSize();
        long sceneBytes = GraphLayout.parseInstance(scene).totalSize();
        String footprint = meshLayout.toFootprint();
        System.out.println(footprint.substring(footprint.indexOf("footprint:") + "footprint:".length()).strip());
        System.out.printf("%d objects, %d meshes, %,d triangles%n", scene.getObjectCount(), meshes.size(), triangles);
        System.out.printf("walk: %s%s%n", rayo.geometry.Acceleration.describe(),
                scene.copiesCornersIntoLeaves() ? "; corners copied into the leaves" : "");
        System.out.printf("meshes alone (their own hierarchies are built only if queried alone): %,d bytes = %.1f bytes"
                + " per triangle%n", meshBytes, (double) meshBytes / triangles);
        System.out.printf("whole scene (meshes, the one tree over their triangles, the tree of objects, object names):"
                + " %,d bytes = %.1f bytes per triangle%n", sceneBytes, (double) sceneBytes / triangles);
    }
}
