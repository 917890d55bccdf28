package rayo.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The core stays free of the renderer's dependencies: no source file outside
 * {@code rayo/render} imports picocli or progressbar (nor the AWT and ImageIO of
 * {@code java.desktop}), and inside it only the command line does.
 */
class ArchitectureTest {

    private static final Path SOURCES = Path.of("src/main/java");
    private static final Pattern TOOL_IMPORT =
            Pattern.compile("^\\s*import\\s+(static\\s+)?(picocli|me\\.tongfei)\\.", Pattern.MULTILINE);
    private static final Pattern DESKTOP_IMPORT =
            Pattern.compile("^\\s*import\\s+(static\\s+)?(java\\.awt|javax\\.imageio|javax\\.swing)\\.", Pattern.MULTILINE);

    @Test
    void onlyTheCommandLineUsesPicocliAndProgressbar() throws IOException {
        List<String> offenders = new ArrayList<>();
        List<String> tools = new ArrayList<>();
        for (Path file : javaFiles()) {
            String text = Files.readString(file);
            String name = SOURCES.relativize(file).toString().replace('\\', '/');
            boolean render = name.startsWith("rayo/render/");
            if (TOOL_IMPORT.matcher(text).find()) {
                if (!render) {
                    offenders.add(name);
                } else {
                    tools.add(name);
                }
            }
            if (!render && DESKTOP_IMPORT.matcher(text).find()) {
                offenders.add(name + " (java.desktop)");
            }
        }
        assertEquals(List.of(), offenders, "the core packages must need nothing but java.base");
        tools.sort(null);
        assertEquals(List.of("rayo/render/ConsoleProgress.java", "rayo/render/Render.java"), tools,
                "the renderer's core needs only the JDK; the command line alone uses the tools");
    }

    @Test
    void thePatternSeesAnImport() {
        // Guards the guard: a regex typo would make the test above pass on anything.
        assertTrue(TOOL_IMPORT.matcher("package x;\nimport picocli.CommandLine;\n").find());
        assertTrue(TOOL_IMPORT.matcher("import static me.tongfei.progressbar.X.y;").find());
        assertTrue(DESKTOP_IMPORT.matcher("import java.awt.image.BufferedImage;").find());
    }

    private static List<Path> javaFiles() throws IOException {
        assertTrue(Files.isDirectory(SOURCES.resolve("rayo/math")), "run from the project directory");
        try (Stream<Path> files = Files.walk(SOURCES)) {
            return files.filter(f -> f.toString().endsWith(".java")).toList();
        }
    }
}
