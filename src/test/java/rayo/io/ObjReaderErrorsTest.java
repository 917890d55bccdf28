package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Every problem is an exception whose message names the file, the line and what is wrong. */
class ObjReaderErrorsTest {

    @TempDir
    Path dir;

    private static final String TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"; // lines 1-3

    /** Reads {@code content} from bad.obj and returns the exception, checking file, line and message parts. */
    private ObjFormatException refused(String content, int line, String... expected) throws IOException {
        Path file = dir.resolve("bad.obj");
        Files.writeString(file, content, StandardCharsets.UTF_8);
        ObjFormatException e = assertThrows(ObjFormatException.class, () -> ObjReader.read(file));
        String message = e.getMessage();
        assertTrue(message.startsWith(file + (line > 0 ? ":" + line + ": " : ": ")),
                () -> "should start with the file and line " + line + ": " + message);
        assertEquals(file.toString(), e.getFile());
        assertEquals(line, e.getLine());
        for (String part : expected) {
            assertTrue(message.contains(part), () -> "should contain '" + part + "': " + message);
        }
        return e;
    }

    @Test
    void unknownStatements() throws IOException {
        refused(TRIANGLE + "vv 1 2 3\nf 1 2 3\n", 4, "unknown statement 'vv'");
        refused(TRIANGLE + "f 1 2 3\nv1 2 3\n", 5, "unknown statement 'v1'");
        refused("\n\nfoo\n", 3, "unknown statement 'foo'", "mtllib");
    }

    @Test
    void malformedNumbers() throws IOException {
        refused("v 0 0 0\nv 1 0,5 0\n", 2, "malformed number '0,5'", "y of v");
        refused("v 1.2.3 0 0\n", 1, "malformed number '1.2.3'", "x of v");
        refused(TRIANGLE + "vt 0.5 x\n", 4, "malformed number 'x'", "v of vt");
        refused(TRIANGLE + "vn 0 0 1e\n", 4, "malformed number '1e'", "z of vn");
        refused("v 0 0 0 abc\n", 1, "malformed number 'abc'", "value 4");
    }

    @Test
    void tooFewOrTooManyValues() throws IOException {
        refused("v 1 2\n", 1, "v has 2 values, but needs x, y and z");
        refused("v\n", 1, "v has 0 values");
        refused(TRIANGLE + "vn 0 1\n", 4, "vn has 2 values");
        refused(TRIANGLE + "vt\n", 4, "vt has 0 values, but needs at least u");
        refused(TRIANGLE + "vn 0 0 1 0\n", 4, "vn has more than 3 values");
        refused(TRIANGLE + "vt 0 0 0 0\n", 4, "vt has more than 3 values");
        refused("v 1 2 3 4 5 6 7 8\n", 1, "v has more than 7 values");
    }

    @Test
    void nonFiniteValues() throws IOException {
        refused("v 0 nan 0\n", 1, "y of v is NaN");
        refused("v 0 0 -inf\n", 1, "z of v is infinite");
        refused("v 1e400 0 0\n", 1, "x of v is infinite ('1e400')");
        refused(TRIANGLE + "vn NaN 0 1\n", 4, "x of vn is NaN");
        refused(TRIANGLE + "vt 0 Infinity\n", 4, "v of vt is infinite");
    }

    @Test
    void indexZeroAndIndicesOutOfRange() throws IOException {
        refused(TRIANGLE + "f 1 0 3\n", 4, "index 0 in face vertex '0'", "start at 1");
        refused(TRIANGLE + "f 1 2 4\n", 4, "vertex index 4 in face vertex '4' is out of range",
                "3 v defined before this line", "valid indices are 1..3 and -3..-1");
        refused(TRIANGLE + "f -1 -2 -4\n", 4, "vertex index -4", "1..3 and -3..-1");
        refused(TRIANGLE + "f 1 2 99999999999\n", 4, "vertex index 2147483648 or beyond");
        refused(TRIANGLE + "vt 0 0\nf 1/1 2/2 3/1\n", 5, "texture index 2 in face vertex '2/2'", "1..1 and -1..-1");
        refused(TRIANGLE + "f 1//1 2//1 3//1\n", 4, "normal index 1", "no vn is defined before this line");
        // An index must refer to an element above it, even if the file defines it later.
        refused("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", 3, "vertex index 3", "2 v defined before this line");
    }

    @Test
    void facesWithTooFewVertices() throws IOException {
        refused(TRIANGLE + "f 1 2\n", 4, "f has 2 vertices, but a face needs at least 3");
        refused(TRIANGLE + "f\n", 4, "f has 0 vertices");
        refused(TRIANGLE + "f 1 # 2 3\n", 4, "f has 1 vertex");
    }

    @Test
    void malformedAndInconsistentIndexForms() throws IOException {
        String data = TRIANGLE + "vt 0 0\nvn 0 0 1\n"; // lines 1-5
        for (String corner : new String[] {"1/", "1//", "/1", "1/1/1/1", "a", "1/a", "1//1/1", "1/1/", "+1", "1x",
            "//1", "1///1", "--1"}) {
            refused(data + "f 1/1/1 2/1/1 " + corner + "\n", 6, "malformed face vertex '" + corner + "'",
                    "v, v/vt, v//vn or v/vt/vn");
        }
        refused(data + "f 1/1/1 2//1 3/1/1\n", 6, "face mixes index forms", "vertex 1 is v/vt/vn",
                "vertex 2 ('2//1') is v//vn");
        refused(data + "f 1 2 3/1\n", 6, "vertex 1 is v but vertex 3 ('3/1') is v/vt");
    }

    @Test
    void aFileWithoutFaces() throws IOException {
        refused("", 0, "no faces");
        refused(TRIANGLE + "vn 0 0 1\n# nothing else\n", 0, "no faces", "no f statement");
        refused("\uFEFF\r\n", 0, "no faces");
    }

    @Test
    void usemtlWithoutAName() throws IOException {
        refused(TRIANGLE + "usemtl\nf 1 2 3\n", 4, "usemtl needs a material name");
    }

    @Test
    void lineNumbersCountPhysicalLinesThroughContinuationsCommentsAndCrlf() throws IOException {
        refused("# one\r\nv 0 0 \\\r\n0\r\n\r\nv 1 x 0\r\n", 5, "malformed number 'x'");
        refused("v 0 \\\n 0 \\\n 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n 9\n", 7, "vertex index 9");
        // Without a final newline the last line still has its number.
        refused(TRIANGLE + "f 1 2 3\nf 1 2 5", 5, "vertex index 5");
    }

    @Test
    void aMissingFileIsNamed() {
        Path missing = dir.resolve("missing.obj");
        NoSuchFileException e = assertThrows(NoSuchFileException.class, () -> ObjReader.read(missing));
        assertTrue(e.getMessage().contains("missing.obj"), e.getMessage());
    }

    @Test
    void inMemoryContentIsNamedAsGiven() {
        ObjFormatException e = assertThrows(ObjFormatException.class,
                () -> ObjReader.read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n".getBytes(StandardCharsets.UTF_8),
                        "models/teapot.obj", ObjReader.Normals.SMOOTH));
        assertEquals("models/teapot.obj:4: vertex index 4 in face vertex '4' is out of range: 3 v defined before "
                + "this line, so the valid indices are 1..3 and -3..-1", e.getMessage());
        assertEquals("vertex index 4 in face vertex '4' is out of range: 3 v defined before this line, so the valid "
                + "indices are 1..3 and -3..-1", e.getProblem());
    }
}
