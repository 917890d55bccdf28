package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * What is not an OBJ file to read: a directory, a device, a FIFO, a symbolic link loop, a
 * file over the size limit, a stream that does not end. Each is refused at once with an
 * {@link ObjFormatException} naming the file and saying what it is; and messages quote at
 * most a short token of a file's content.
 */
class ObjFileChecksTest {

    @TempDir
    Path dir;

    /** The links the tests make point outside their folders on purpose: removed before JUnit cleans up. */
    @AfterEach
    void removeLinks() {
        SymbolicLinks.remove(dir);
    }

    private static ObjFormatException refused(Path file) {
        ObjFormatException e = assertTimeoutPreemptively(Duration.ofSeconds(5),
                () -> assertThrows(ObjFormatException.class, () -> ObjReader.read(file)));
        assertEquals(file.toString(), e.getFile());
        assertEquals(0, e.getLine());
        assertTrue(e.getMessage().startsWith(file + ": "), e.getMessage());
        return e;
    }

    @Test
    void aDirectoryIsNamed() {
        assertEquals(dir + ": is a directory, not a file", refused(dir).getMessage());
    }

    @Test
    void aLinkToDevZeroIsRefusedAtOnce() throws IOException {
        Path link = Files.createSymbolicLink(dir.resolve("zero.obj"), Path.of("/dev/zero"));
        assertEquals(link + ": is not a regular file (a device, a FIFO or a socket, reached through a symbolic "
                + "link), so it is not read", refused(link).getMessage());
    }

    @Test
    void aFifoIsRefusedWithoutOpeningIt() throws IOException, InterruptedException {
        Path fifo = dir.resolve("pipe.obj");
        assertEquals(0, new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor(), "mkfifo");
        // Opening a FIFO with no writer would block for ever: the check comes first.
        assertTrue(refused(fifo).getProblem().startsWith("is not a regular file"));
    }

    @Test
    void aSymbolicLinkLoopIsNamedAsOne() throws IOException {
        Path a = dir.resolve("a.obj"), b = dir.resolve("b.obj");
        Files.createSymbolicLink(a, b);
        Files.createSymbolicLink(b, a);
        String problem = refused(a).getProblem();
        assertTrue(problem.startsWith("is a symbolic link that does not lead to a file ("), problem);
    }

    @Test
    void aFileOverTheLimitIsRefusedBeforeItIsRead() throws IOException {
        Path big = dir.resolve("big.obj");
        try (RandomAccessFile file = new RandomAccessFile(big.toFile(), "rw")) {
            file.setLength(ObjReader.MAX_FILE_SIZE + 1); // sparse: no disk used
        }
        assertEquals(big + ": is 2147483648 bytes, over the limit of 2147483647 bytes", refused(big).getMessage());
    }

    @Test
    void aStreamThatGoesOnPastTheLimitIsRefused() {
        InputStream endless = new InputStream() {
            private final byte[] line = "# an endless comment line\n".getBytes(StandardCharsets.US_ASCII);
            private long position;

            @Override
            public int read() {
                return line[(int) (position++ % line.length)];
            }
        };
        ObjFormatException e = assertThrows(ObjFormatException.class,
                () -> ObjParser.parse(endless, 0, 5_000_000, "endless.obj", "endless"));
        assertEquals("endless.obj: is over the limit of 5000000 bytes for an OBJ file", e.getMessage());
    }

    @Test
    void aMissingFileIsStillTheUsualNoSuchFileException() {
        Path missing = dir.resolve("missing.obj");
        assertEquals(missing.toString(),
                assertThrows(java.nio.file.NoSuchFileException.class, () -> ObjReader.read(missing)).getMessage());
    }

    @Test
    void pointsAndLinesOnlyAreNoFacesWithTheirCounts() throws IOException {
        Path file = dir.resolve("wire.obj");
        Files.writeString(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\np 1 2\np 3\nl 1 2 3\nl 3 4\n");
        assertEquals(file + ": no faces: the file has no f statement, so there is nothing to load (3 points, 2 lines, "
                + "0 faces; 4 vertices); points (p) and lines (l) are not surfaces", refused(file).getMessage());
    }

    @Test
    void messagesQuoteAtMostTwentyCharactersOfTheFile() throws IOException {
        Path file = dir.resolve("passwd.obj");
        String secret = "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
        Files.writeString(file, secret);
        String message = assertThrows(ObjFormatException.class, () -> ObjReader.read(file)).getMessage();
        assertEquals(file + ":1: unknown statement 'root:x:0:0:root:/roo…'", message.substring(0, message.indexOf("':")
                + 1));
        assertFalse(message.contains("/bin/bash") || message.contains("daemon"), message);
        Files.writeString(file, "v 0 0 0\nv 1 0 0\nv 1234567890123456789012345678901234567890x 0 0\n");
        message = assertThrows(ObjFormatException.class, () -> ObjReader.read(file)).getMessage();
        assertTrue(message.contains("malformed number '12345678901234567890…'"), message);
        // A terminal escape in a token is shown, not sent to the terminal.
        Files.writeString(file, "v 0 0 \u001b[2J\n");
        message = assertThrows(ObjFormatException.class, () -> ObjReader.read(file)).getMessage();
        assertTrue(message.contains("malformed number '\\u001b[2J'"), message);
        assertFalse(message.contains("\u001b"), message);
    }
}
