package rayo.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.charset.StandardCharsets;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The number parser against {@link Double#parseDouble}, bit for bit. */
class DecimalParserTest {

    private static double parse(String text) {
        byte[] bytes = ("  " + text + "  ").getBytes(StandardCharsets.ISO_8859_1);
        return DecimalParser.parse(bytes, 2, 2 + text.length());
    }

    private static void assertSameAsJdk(String text) {
        double expected = Double.parseDouble(text);
        double actual = parse(text);
        assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(actual),
                () -> text + ": expected " + expected + " but parsed " + actual);
    }

    @Test
    void edgeCasesMatchTheJdk() {
        String[] cases = {
            "0", "-0", "+0", "0.0", "-0.0", ".5", "5.", "-.5", "+.5", "+5.", "1e-5", "1E5", "1e+5", "-1e-5",
            "1.5e0", "0001.2500", "123456789012345678", "1234567890123456789", "12345678901234567890123",
            "9007199254740992", "9007199254740993", "9007199254740991", "0.1", "0.2", "0.3", "1.7976931348623157e308",
            "1.7976931348623159e308", "1e308", "1e309", "2.2250738585072014E-308", "4.9e-324", "2e-324", "1e-400",
            "1e22", "1e23", "1e-22", "1e-23", "3.14159265358979323846264338327950288", "0.000000000000000000000000001",
            "123.456e-300", "8.41e21", "9007199254740993e22", "5e-1", "0.30000000000000004", "2.5e-5",
            "-12.345678", "1e99999999", "0e99999999", "-0e-5", "7.0e-10", "100000000000000000000000",
            "0.000001", "1.00000000000000011102230246251565404236316680908203125",
            "1.00000000000000011102230246251565404236316680908203124", "2.47032822920623272e-324"};
        for (String text : cases) {
            assertSameAsJdk(text);
        }
    }

    @Test
    void randomDecimalsMatchTheJdk() {
        SplittableRandom random = new SplittableRandom(20260315);
        for (int i = 0; i < 200_000; i++) {
            StringBuilder text = new StringBuilder();
            int sign = random.nextInt(3);
            text.append(sign == 0 ? "" : sign == 1 ? "-" : "+");
            int whole = random.nextInt(12), fraction = random.nextInt(i % 3 == 0 ? 25 : 12);
            if (whole == 0 && fraction == 0) {
                whole = 1;
            }
            for (int d = 0; d < whole; d++) {
                text.append((char) ('0' + random.nextInt(10)));
            }
            if (fraction > 0 || random.nextBoolean()) {
                text.append('.');
            }
            for (int d = 0; d < fraction; d++) {
                text.append((char) ('0' + random.nextInt(10)));
            }
            if (random.nextInt(3) == 0) {
                text.append(random.nextBoolean() ? 'e' : 'E');
                int e = random.nextInt(-340, 340);
                text.append(e >= 0 && random.nextBoolean() ? "+" : "").append(e);
            }
            assertSameAsJdk(text.toString());
        }
    }

    @Test
    void printedDoublesRoundTrip() {
        SplittableRandom random = new SplittableRandom(7);
        for (int i = 0; i < 100_000; i++) {
            double x = Double.longBitsToDouble(random.nextLong());
            if (!Double.isFinite(x)) {
                continue;
            }
            String text = Double.toString(x);
            assertEquals(x, parse(text), text);
            String fixed = String.format(java.util.Locale.ROOT, "%.6f", random.nextDouble(-100, 100));
            assertSameAsJdk(fixed);
        }
    }

    @Test
    void wordsForNonFiniteValuesAreRecognised() {
        assertEquals(Double.NaN, parse("nan"));
        assertEquals(Double.NaN, parse("-NaN"));
        assertEquals(Double.POSITIVE_INFINITY, parse("inf"));
        assertEquals(Double.NEGATIVE_INFINITY, parse("-Infinity"));
    }

    @Test
    void anythingElseIsRefused() {
        for (String bad : new String[] {"", "-", "+", ".", "-.", "e5", ".e5", "1e", "1e+", "1.2.3", "1,5", "0x10",
            "1f", "1d", "12a", "--1", "+-1", "1e5.5", "1.#INF", "nanx", "in", "1 2", "١"}) {
            assertThrows(NumberFormatException.class, () -> parse(bad), bad);
        }
    }
}
