package rayo.render;

import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

/**
 * The terminal progress bar of the command line (progressbar, on standard error), advanced
 * one step per finished row. The command shows it only when it runs in a terminal: written
 * to a file or a pipe, the bar's carriage returns would pile up into one long garbled line.
 * Thread-safe, as progressbar's state is.
 */
final class ConsoleProgress implements ProgressListener, AutoCloseable {

    private final ProgressBar bar;

    ConsoleProgress(int rows) {
        // ASCII style: the Unicode blocks come out as '?' in a terminal that is not UTF-8.
        this.bar = new ProgressBarBuilder()
                .setTaskName("rendering")
                .setInitialMax(rows)
                .setUnit(" rows", 1)
                .setStyle(ProgressBarStyle.ASCII)
                .setUpdateIntervalMillis(100)
                .build();
    }

    @Override
    public void rowsFinished(int finished, int total) {
        bar.step(); // rows finish out of order across threads: count steps, never stepTo(finished)
    }

    @Override
    public void close() {
        bar.close();
    }
}
