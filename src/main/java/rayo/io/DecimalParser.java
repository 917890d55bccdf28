package rayo.io;

import java.nio.charset.StandardCharsets;

/**
 * Correctly rounded parsing of a decimal number straight from bytes, without a {@code String}
 * on the common path.
 *
 * <p>Accepted syntax (what OBJ writers print): {@code [+|-] digits [. [digits]] [(e|E) [+|-] digits]}
 * or {@code [+|-] . digits [exponent]}, plus the words {@code nan}, {@code inf} and
 * {@code infinity} in any case (C's {@code printf} writes them; the reader then reports the
 * non-finite value instead of a syntax error). Nothing else: no hexadecimal, no {@code d}/{@code f}
 * suffix, no spaces.
 *
 * <p>Fast path (Clinger, 1990): the significant digits are read into a {@code long}
 * mantissa {@code m} and a decimal exponent {@code e}, so the value is {@code m·10^e}. When
 * {@code m ≤ 2^53} and {@code |e| ≤ 22}, both {@code m} and {@code 10^|e|} are exact doubles,
 * so one IEEE multiplication or division, which is correctly rounded, gives the correctly
 * rounded result. Every other number (more than 18 significant digits, a larger mantissa or
 * exponent) goes to {@link Double#parseDouble} on the same, already validated characters, so
 * the result is always the double nearest the decimal value, bit for bit what
 * {@code Double.parseDouble} returns.
 */
final class DecimalParser {

    /** 10^0 .. 10^22: every one is exactly representable as a double. */
    private static final double[] POWERS_OF_TEN = {
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

    /** 18 decimal digits always fit a long (10^18 − 1 < 2^63). */
    private static final int MAX_DIGITS = 18;

    private static final long TWO_TO_53 = 1L << 53;

    private DecimalParser() {
    }

    /**
     * The double nearest the decimal number in {@code bytes[from, to)}.
     *
     * @throws NumberFormatException if the bytes are not exactly one number of the syntax above
     */
    static double parse(byte[] bytes, int from, int to) {
        int i = from;
        boolean negative = false;
        if (i < to && (bytes[i] == '-' || bytes[i] == '+')) {
            negative = bytes[i] == '-';
            i++;
        }
        if (i < to && isLetter(bytes[i])) {
            return word(bytes, from, i, to, negative);
        }
        long mantissa = 0;
        int digits = 0;        // significant digits in the mantissa (leading zeros excluded)
        int exponent = 0;      // so that value = mantissa · 10^exponent
        boolean exact = true;  // false once a significant digit did not fit the mantissa
        boolean anyDigit = false;
        for (; i < to && isDigit(bytes[i]); i++) {
            anyDigit = true;
            if (digits < MAX_DIGITS) {
                mantissa = 10 * mantissa + (bytes[i] - '0');
                if (mantissa != 0) {
                    digits++;
                }
            } else {
                exact = false;
            }
        }
        if (i < to && bytes[i] == '.') {
            for (i++; i < to && isDigit(bytes[i]); i++) {
                anyDigit = true;
                if (digits < MAX_DIGITS) {
                    mantissa = 10 * mantissa + (bytes[i] - '0');
                    exponent--;
                    if (mantissa != 0) {
                        digits++;
                    }
                } else {
                    exact = false;
                }
            }
        }
        if (!anyDigit) {
            throw malformed(bytes, from, to);
        }
        if (i < to && (bytes[i] == 'e' || bytes[i] == 'E')) {
            i++;
            boolean negativeExponent = false;
            if (i < to && (bytes[i] == '-' || bytes[i] == '+')) {
                negativeExponent = bytes[i] == '-';
                i++;
            }
            if (i >= to || !isDigit(bytes[i])) {
                throw malformed(bytes, from, to);
            }
            int written = 0;
            for (; i < to && isDigit(bytes[i]); i++) {
                // Saturate: beyond 10^±99999 every double is 0 or infinite anyway (the slow path decides).
                written = Math.min(99_999, 10 * written + (bytes[i] - '0'));
            }
            exponent += negativeExponent ? -written : written;
        }
        if (i != to) {
            throw malformed(bytes, from, to);
        }
        if (exact) {
            if (mantissa == 0) {
                return negative ? -0.0 : 0.0;
            }
            if (mantissa <= TWO_TO_53 && exponent >= -22 && exponent <= 22) {
                double m = mantissa;
                double value = exponent >= 0 ? m * POWERS_OF_TEN[exponent] : m / POWERS_OF_TEN[-exponent];
                return negative ? -value : value;
            }
        }
        // Rare: long mantissas or large exponents. The syntax is validated, so this cannot throw.
        return Double.parseDouble(new String(bytes, from, to - from, StandardCharsets.ISO_8859_1));
    }

    private static double word(byte[] bytes, int from, int i, int to, boolean negative) {
        String w = new String(bytes, i, to - i, StandardCharsets.ISO_8859_1);
        if (w.equalsIgnoreCase("nan")) {
            return Double.NaN;
        }
        if (w.equalsIgnoreCase("inf") || w.equalsIgnoreCase("infinity")) {
            return negative ? Double.NEGATIVE_INFINITY : Double.POSITIVE_INFINITY;
        }
        throw malformed(bytes, from, to);
    }

    private static boolean isDigit(byte c) {
        return c >= '0' && c <= '9';
    }

    private static boolean isLetter(byte c) {
        return (c | 0x20) >= 'a' && (c | 0x20) <= 'z';
    }

    private static NumberFormatException malformed(byte[] bytes, int from, int to) {
        return new NumberFormatException("not a decimal number: '"
                + new String(bytes, from, to - from, StandardCharsets.UTF_8) + "'");
    }
}
