package example.student;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * The README's "Grading a student's primitive" stays true: its test class is
 * {@link StudentSphereTest}, line for line (without the package line and Javadoc), and its
 * pom snippet names this project's version and JUnit version. If you change one, change the
 * other.
 */
class GradingReadmeTest {

    private static String section() throws IOException {
        String readme = Files.readString(Path.of("README.md"));
        int start = readme.indexOf("## Grading a student's primitive");
        assertTrue(start >= 0, "README.md has no section 'Grading a student's primitive'");
        int end = readme.indexOf("\n## ", start + 1);
        return readme.substring(start, end < 0 ? readme.length() : end);
    }

    @Test
    void theReadmeTestClassIsStudentSphereTest() throws IOException {
        Matcher block = Pattern.compile("```java\n(.*?)```", Pattern.DOTALL).matcher(section());
        assertTrue(block.find(), "no Java block in the README's grading section");
        String source = Files.readString(Path.of("src/test/java/example/student/StudentSphereTest.java"));
        String expected = source.substring(source.indexOf("import "))
                .replaceAll("(?m)^/\\*\\*.*\\*/\n", "");
        assertEquals(expected, block.group(1));
    }

    @Test
    void theReadmePomNamesThisVersionAndThisJUnit() throws IOException {
        String pom = Files.readString(Path.of("pom.xml"));
        Matcher version = Pattern.compile("<artifactId>rayo</artifactId>\\s*<version>([^<]+)</version>").matcher(pom);
        Matcher junit = Pattern.compile("<junit.version>([^<]+)</junit.version>").matcher(pom);
        assertTrue(version.find() && junit.find(), "pom.xml names no version or junit.version");
        String section = section();
        assertTrue(section.contains("<version>" + version.group(1) + "</version>\n    <type>test-jar</type>"), section);
        assertTrue(section.contains("rayo-" + version.group(1) + "-tests.jar"), section);
        assertTrue(section.contains("<artifactId>junit-jupiter</artifactId>\n    <version>" + junit.group(1)
                + "</version>"), section);
    }
}
