package rayo.render;

/**
 * Told by the {@link Renderer} each time a row of the picture is finished, from the worker
 * thread that finished it: implementations must be thread-safe. Rows finish in no
 * particular order; {@code finished} counts them and reaches {@code total} once.
 */
@FunctionalInterface
public interface ProgressListener {

    /** The listener that ignores everything. */
    ProgressListener NONE = (finished, total) -> { };

    /**
     * @param finished the rows finished so far, 1 to {@code total}
     * @param total the rows of the picture
     */
    void rowsFinished(int finished, int total);
}
