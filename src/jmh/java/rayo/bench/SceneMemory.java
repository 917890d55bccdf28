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
 * layout). Prints bytes per triangle for the meshes (positions, normals, indices,
 * degenerate flags, BVH nodes and leaf order), and for the whole scene (plus the top-level
 * hierarchy and the scene objects). Distinct meshes are counted once.
 *
 * <p>Run: {@code java -cp target/benchmarks.jar rayo.bench.SceneMemory}.
 */
public final class SceneMemory {

    private SceneMemory() {
    }

    public static void main(String[] args) {
        Scene scene = LectureFixture.scene();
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
        System.out.println(meshLayout.toFootprint());
        System.out.printf("%d objects, %d meshes, %,d triangles%n", scene.getObjectCount(), meshes.size(), triangles);
        System.out.printf("meshes + their BVHs: %,d bytes = %.1f bytes per triangle%n", meshBytes,
                (double) meshBytes / triangles);
        System.out.printf("whole scene (with the top-level BVH, objects, names): %,d bytes = %.1f bytes per triangle%n",
                sceneBytes, (double) sceneBytes / triangles);
    }
}
