package rayo.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

/**
 * Test helper: removes the symbolic links a test made in its temporary folders, so that
 * JUnit's clean-up of {@code @TempDir} does not warn ("Deleting symbolic link … to location
 * outside of temp dir") in a newcomer's {@code mvn test} log about links the test made on
 * purpose.
 */
final class SymbolicLinks {

    private SymbolicLinks() {
    }

    /** Deletes every symbolic link below {@code folders} (the links, never their targets). */
    static void remove(Path... folders) {
        for (Path folder : folders) {
            if (folder == null || !Files.isDirectory(folder)) {
                continue;
            }
            List<Path> links;
            try (Stream<Path> walk = Files.walk(folder)) { // (walk does not follow links)
                links = walk.filter(Files::isSymbolicLink).toList();
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            for (Path link : links) {
                try {
                    Files.deleteIfExists(link);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            }
        }
    }
}
