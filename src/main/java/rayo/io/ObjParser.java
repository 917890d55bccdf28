package rayo.io;

import java.nio.charset.StandardCharsets;
import java.util.Set;

/**
 * The lexical and syntactic half of the OBJ reader: bytes in, {@link ObjData} out, or an
 * {@link ObjFormatException} naming the file and line. It works on the raw bytes, one pass,
 * no {@code String} per line or per number (names are the only strings built), which is what
 * makes a 30 MB file take a fraction of a second.
 *
 * <p>Lines end at {@code \n}; {@code \r} counts as a blank, so CRLF files read as LF ones. A
 * backslash right before the end of a line joins the next line to it. {@code #} starts a
 * comment, at the start of a line or after a blank, that runs to the end of its physical line
 * (a backslash there does not continue it: commented-out Windows paths end in backslashes).
 */
final class ObjParser {

    /**
     * Statements of the OBJ specification that are accepted and skipped: the material library
     * (materials are not read), smoothing groups, points, lines, free-form curves and surfaces
     * with their parameters, and the display and rendering attributes.
     */
    static final Set<String> IGNORED = Set.of(
            "mtllib", "s", "p", "l", "vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm",
            "trim", "hole", "scrv", "sp", "end", "con", "mg", "bevel", "c_interp", "d_interp", "lod",
            "usemap", "maplib", "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh");

    private static final String[] V_NAMES = {"x", "y", "z", "value 4 (w or red)", "value 5 (green)",
        "value 6 (blue)", "value 7"};
    private static final String[] VT_NAMES = {"u", "v", "w"};
    private static final String[] VN_NAMES = {"x", "y", "z"};

    /** Index forms of a face corner. */
    private static final int V = 0, V_VT = 1, V_VN = 2, V_VT_VN = 3;
    private static final String[] FORMS = {"v", "v/vt", "v//vn", "v/vt/vn"};

    private final byte[] b;
    private final int end;
    private final String file;
    private final String defaultName;
    private final ObjData data = new ObjData();

    private int pos;
    private int line = 1;
    /** The current token is {@code b[tokenStart, tokenEnd)}, set by {@link #nextToken()}. */
    private int tokenStart;
    private int tokenEnd;
    /** Set by {@link #readIndex}: the index read, saturated to ±(2^31) so that overflow stays out of range. */
    private long indexValue;

    private String objectName;
    private String objectMaterial;
    private int objectFirstFace;
    private String activeMaterial;

    private ObjParser(byte[] bytes, String file, String defaultName) {
        this.b = bytes;
        this.end = bytes.length;
        this.file = file;
        this.defaultName = defaultName;
    }

    /**
     * Parses a whole file.
     *
     * @param bytes the file's content
     * @param file the file's name, for messages
     * @param defaultName the name of the object holding faces before any {@code o} or {@code g}
     */
    static ObjData parse(byte[] bytes, String file, String defaultName) throws ObjFormatException {
        return new ObjParser(bytes, file, defaultName).run();
    }

    private ObjData run() throws ObjFormatException {
        if (end >= 3 && b[0] == (byte) 0xEF && b[1] == (byte) 0xBB && b[2] == (byte) 0xBF) {
            pos = 3; // UTF-8 byte order mark
        }
        objectName = defaultName;
        while (true) {
            skipBlanks();
            if (pos >= end) {
                break;
            }
            byte c = b[pos];
            if (c == '\n') {
                pos++;
                line++;
            } else if (c == '#') {
                skipComment();
            } else {
                tokenStart = pos;
                scanToken();
                statement();
            }
        }
        closeObject();
        if (data.faceCount == 0) {
            throw new ObjFormatException(file, 0, "no faces: the file has no f statement, so there is nothing to load");
        }
        return data;
    }

    private void statement() throws ObjFormatException {
        int start = tokenStart, length = tokenEnd - tokenStart;
        byte k = b[start];
        if (length == 1 && k == 'v') {
            vertex();
            return;
        }
        if (length == 1 && k == 'f') {
            face();
            return;
        }
        if (length == 2 && k == 'v' && b[start + 1] == 'n') {
            normal();
            return;
        }
        if (length == 2 && k == 'v' && b[start + 1] == 't') {
            texcoord();
            return;
        }
        String keyword = new String(b, start, length, StandardCharsets.UTF_8);
        switch (keyword) {
            case "o", "g" -> object();
            case "usemtl" -> usemtl();
            default -> {
                if (!IGNORED.contains(keyword)) {
                    throw error("unknown statement '" + shorten(keyword) + "': rayo reads v, vt, vn, f, o, g "
                            + "and usemtl, and skips mtllib, s, l, p, vp and the free-form statements");
                }
                while (nextToken()) {
                    // skipped, continuation lines included
                }
            }
        }
    }

    // ------------------------------------------------------------------ vertex data

    private void vertex() throws ObjFormatException {
        double x = required("v", 0, V_NAMES, "x, y and z");
        double y = required("v", 1, V_NAMES, "x, y and z");
        double z = required("v", 2, V_NAMES, "x, y and z");
        for (int i = 3; nextToken(); i++) {
            if (i == V_NAMES.length) {
                throw error("v has more than 7 values: expected x y z, x y z w or x y z r g b");
            }
            value("v", i, V_NAMES); // w and vertex colours are checked but not kept
        }
        data.addPosition(x, y, z);
    }

    private void texcoord() throws ObjFormatException {
        double u = required("vt", 0, VT_NAMES, "at least u");
        double v = 0;
        if (nextToken()) {
            v = value("vt", 1, VT_NAMES);
            if (nextToken()) {
                value("vt", 2, VT_NAMES); // w is checked but not kept
                if (nextToken()) {
                    throw error("vt has more than 3 values: expected u, u v or u v w");
                }
            }
        }
        data.addTexcoord(u, v);
    }

    private void normal() throws ObjFormatException {
        double x = required("vn", 0, VN_NAMES, "x, y and z");
        double y = required("vn", 1, VN_NAMES, "x, y and z");
        double z = required("vn", 2, VN_NAMES, "x, y and z");
        if (nextToken()) {
            throw error("vn has more than 3 values: expected x y z");
        }
        data.addNormal(x, y, z);
    }

    private double required(String statement, int index, String[] names, String needs) throws ObjFormatException {
        if (!nextToken()) {
            throw error(statement + " has " + index + (index == 1 ? " value" : " values") + ", but needs " + needs);
        }
        return value(statement, index, names);
    }

    /** The current token as a finite number. */
    private double value(String statement, int index, String[] names) throws ObjFormatException {
        double value;
        try {
            value = DecimalParser.parse(b, tokenStart, tokenEnd);
        } catch (NumberFormatException e) {
            throw error("malformed number '" + token() + "' as " + names[index] + " of " + statement);
        }
        if (Double.isNaN(value)) {
            throw error(names[index] + " of " + statement + " is NaN ('" + token() + "')");
        }
        if (Double.isInfinite(value)) {
            throw error(names[index] + " of " + statement + " is infinite ('" + token() + "')");
        }
        return value;
    }

    // ------------------------------------------------------------------ faces

    private void face() throws ObjFormatException {
        int form = -1;
        int count = 0;
        while (nextToken()) {
            int cornerForm = corner();
            if (form < 0) {
                form = cornerForm;
            } else if (cornerForm != form) {
                throw error("face mixes index forms: vertex 1 is " + FORMS[form] + " but vertex " + (count + 1)
                        + " ('" + token() + "') is " + FORMS[cornerForm]);
            }
            count++;
        }
        if (count < 3) {
            throw error("f has " + count + (count == 1 ? " vertex" : " vertices") + ", but a face needs at least 3");
        }
        data.endFace();
        if (objectMaterial == null) {
            objectMaterial = activeMaterial;
        }
    }

    /** Reads the current token as one face corner, adds it, and returns its index form. */
    private int corner() throws ObjFormatException {
        int e = tokenEnd;
        int p = readIndex(tokenStart, e);
        if (p < 0) {
            throw malformedCorner();
        }
        int v = resolve(data.positionCount, "vertex", "v");
        int vt = ObjData.NONE, vn = ObjData.NONE, form = V;
        if (p < e) {
            if (b[p] != '/') {
                throw malformedCorner();
            }
            p++;
            if (p < e && b[p] == '/') {
                p = readIndex(p + 1, e);
                if (p < 0) {
                    throw malformedCorner();
                }
                vn = resolve(data.normalCount, "normal", "vn");
                form = V_VN;
            } else {
                p = readIndex(p, e);
                if (p < 0) {
                    throw malformedCorner();
                }
                vt = resolve(data.texcoordCount, "texture", "vt");
                form = V_VT;
                if (p < e) {
                    if (b[p] != '/') {
                        throw malformedCorner();
                    }
                    p = readIndex(p + 1, e);
                    if (p < 0) {
                        throw malformedCorner();
                    }
                    vn = resolve(data.normalCount, "normal", "vn");
                    form = V_VT_VN;
                }
            }
            if (p != e) {
                throw malformedCorner();
            }
        }
        data.addCorner(v, vt, vn);
        return form;
    }

    /**
     * Reads {@code [-]digits} from {@code b[i, e)} into {@link #indexValue}, returning the position
     * after it, or −1 if there is no digit.
     */
    private int readIndex(int i, int e) {
        boolean negative = i < e && b[i] == '-';
        if (negative) {
            i++;
        }
        int first = i;
        long value = 0;
        for (; i < e && b[i] >= '0' && b[i] <= '9'; i++) {
            value = Math.min(1L << 31, 10 * value + (b[i] - '0'));
        }
        if (i == first) {
            return -1;
        }
        indexValue = negative ? -value : value;
        return i;
    }

    /** {@link #indexValue} as a 0-based index into the {@code count} elements defined so far. */
    private int resolve(int count, String what, String statement) throws ObjFormatException {
        long index = indexValue;
        if (index > 0 && index <= count) {
            return (int) (index - 1);
        }
        if (index < 0 && -index <= count) {
            return (int) (count + index);
        }
        if (index == 0) {
            throw error("index 0 in face vertex '" + token() + "': OBJ indices start at 1, and negative ones count "
                    + "back from the last " + statement);
        }
        String shown = Math.abs(index) >= 1L << 31 ? (index < 0 ? "-" : "") + "2147483648 or beyond" : "" + index;
        if (count == 0) {
            throw error(what + " index " + shown + " in face vertex '" + token() + "' is out of range: no "
                    + statement + " is defined before this line");
        }
        throw error(what + " index " + shown + " in face vertex '" + token() + "' is out of range: " + count + " "
                + statement + " defined before this line, so the valid indices are 1.." + count + " and -" + count
                + "..-1");
    }

    private ObjFormatException malformedCorner() {
        return error("malformed face vertex '" + token() + "': expected v, v/vt, v//vn or v/vt/vn with integer "
                + "indices");
    }

    // ------------------------------------------------------------------ objects and materials

    private void object() throws ObjFormatException {
        String name = restOfStatement();
        if (name.isEmpty()) {
            name = defaultName;
        }
        if (data.faceCount > objectFirstFace) {
            closeObject();
            objectFirstFace = data.faceCount;
            objectMaterial = null;
        }
        // An o or g before any face of the pending object only renames it.
        objectName = name;
    }

    private void usemtl() throws ObjFormatException {
        String name = restOfStatement();
        if (name.isEmpty()) {
            throw error("usemtl needs a material name");
        }
        activeMaterial = name;
    }

    private void closeObject() {
        if (data.faceCount > objectFirstFace) {
            data.objects.add(new ObjData.ObjectRange(objectName, objectMaterial, objectFirstFace, data.faceCount));
        }
    }

    /** The remaining tokens of the statement, joined by single spaces. */
    private String restOfStatement() {
        StringBuilder text = new StringBuilder();
        while (nextToken()) {
            if (text.length() > 0) {
                text.append(' ');
            }
            text.append(new String(b, tokenStart, tokenEnd - tokenStart, StandardCharsets.UTF_8));
        }
        return text.toString();
    }

    // ------------------------------------------------------------------ tokens

    /**
     * Moves to the next token of the current statement and returns true, or returns false at the
     * end of the statement (the {@code \n} is left for the main loop), skipping a trailing comment.
     */
    private boolean nextToken() {
        skipBlanks();
        if (pos >= end || b[pos] == '\n') {
            return false;
        }
        if (b[pos] == '#') {
            skipComment();
            return false;
        }
        tokenStart = pos;
        scanToken();
        return true;
    }

    /** Advances {@link #pos} to the end of the token starting there and sets {@link #tokenEnd}. */
    private void scanToken() {
        int i = pos;
        while (i < end) {
            byte c = b[i];
            // Every delimiter is at most ' ' or a backslash: one comparison for the usual byte.
            if ((c <= ' ' && (c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == 0x0B))
                    || (c == '\\' && continuation(i) > 0)) {
                break;
            }
            i++;
        }
        pos = i;
        tokenEnd = i;
    }

    /** Skips blanks and line continuations. */
    private void skipBlanks() {
        while (pos < end) {
            byte c = b[pos];
            if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == 0x0B) {
                pos++;
            } else if (c == '\\' && continuation(pos) > 0) {
                pos += continuation(pos);
                line++;
            } else {
                return;
            }
        }
    }

    /** The length of the line continuation at {@code i} ({@code \} then LF, CRLF or the end of the file), or 0. */
    private int continuation(int i) {
        if (i + 1 == end) {
            return 1;
        }
        if (b[i + 1] == '\n') {
            return 2;
        }
        if (b[i + 1] == '\r' && i + 2 < end && b[i + 2] == '\n') {
            return 3;
        }
        return 0;
    }

    /** Skips to the end of the physical line, leaving the {@code \n}. */
    private void skipComment() {
        while (pos < end && b[pos] != '\n') {
            pos++;
        }
    }

    private String token() {
        return shorten(new String(b, tokenStart, tokenEnd - tokenStart, StandardCharsets.UTF_8));
    }

    private static String shorten(String text) {
        return text.length() <= 60 ? text : text.substring(0, 57) + "...";
    }

    private ObjFormatException error(String problem) {
        return new ObjFormatException(file, line, problem);
    }
}
