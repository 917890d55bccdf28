package rayo.render;

import java.io.IOException;
import java.nio.file.Path;
import rayo.scene.Scene;

/**
 * How the command line turns a file into a {@link Scene}: the seam that lets its tests hand
 * it scenes built in code. {@link #standard()} reads the file formats rayo knows.
 */
@FunctionalInterface
public interface SceneLoader {

    /**
     * The scene in {@code file}.
     *
     * @throws IOException if the file cannot be read or is not a valid scene; the message
     *     should name the file and, where there is one, the line or place of the problem
     */
    Scene load(Path file) throws IOException;

    /** rayo's loader of JSON scene files and OBJ files, {@link Scene#load(Path)}. */
    static SceneLoader standard() {
        return Scene::load;
    }
}
