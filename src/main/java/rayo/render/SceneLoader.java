package rayo.render;

import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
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

    /** The loader of rayo's scene files, {@code Scene.load(Path)} (JSON scenes and OBJ meshes). */
    static SceneLoader standard() {
        return StandardLoader::load;
    }

    /** Calls {@code Scene.load(Path)}, looked up at run time until every build of rayo has it. */
    final class StandardLoader {

        private StandardLoader() {
        }

        static Scene load(Path file) throws IOException {
            Method load;
            try {
                load = Scene.class.getMethod("load", Path.class);
            } catch (NoSuchMethodException e) {
                throw new IOException("cannot read " + file + ": this build of rayo has no scene reader (Scene.load)");
            }
            try {
                return (Scene) load.invoke(null, file);
            } catch (InvocationTargetException e) {
                Throwable cause = e.getCause();
                if (cause instanceof IOException io) {
                    throw io;
                }
                if (cause instanceof RuntimeException r) {
                    throw r;
                }
                if (cause instanceof Error error) {
                    throw error;
                }
                throw new IOException(cause);
            } catch (IllegalAccessException e) {
                throw new IllegalStateException("Scene.load is not public", e);
            }
        }
    }
}
