package rayo.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Architecture: {@code jdk.incubator.vector} is optional, so only the two vector walks may name
 * it, {@code rayo.geometry.accel.VectorWalk} and {@code rayo.geometry.accel.PacketWalk}, which
 * are loaded only after the start-up check found the module (they walk only the trees built
 * when it did). Another class naming it (an import or a qualified name) would fail to load, or
 * load the module's classes, on a JVM started without {@code --add-modules}.
 */
class VectorModuleConfinementTest {

    private static final Path SOURCES = Path.of("src", "main", "java");
    private static final Pattern VECTOR_API = Pattern.compile("\\bjdk\\s*\\.\\s*incubator\\s*\\.\\s*vector\\s*\\.\\s*[A-Z]");

    @Test
    void onlyTheVectorWalksNameTheIncubatorModulesClasses() throws IOException {
        List<Path> naming;
        try (Stream<Path> files = Files.walk(SOURCES)) {
            naming = files.filter(p -> p.toString().endsWith(".java")).filter(VectorModuleConfinementTest::namesVectorApi)
                    .sorted().toList();
        }
        Path accel = SOURCES.resolve(Path.of("rayo", "geometry", "accel"));
        assertEquals(List.of(accel.resolve("PacketWalk.java"), accel.resolve("VectorWalk.java")), naming);
    }

    private static boolean namesVectorApi(Path file) {
        try {
            return VECTOR_API.matcher(Files.readString(file)).find();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
