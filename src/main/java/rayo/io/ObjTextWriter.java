package rayo.io;

import java.io.IOException;
import java.io.OutputStream;

/**
 * Fast, deterministic writing of OBJ text: ASCII strings, integers and fixed-point decimals
 * into a large byte buffer, without {@code String.format} (which would take seconds for 30 MB).
 *
 * <p>{@link #decimal(double, int)} prints {@code Math.round(x · 10^d)} with the decimal point
 * put back and trailing zeros removed ({@code 0.5}, not {@code 0.5000}; {@code 2}, not
 * {@code 2.0000}); a value that rounds to zero prints as {@code 0}, never {@code -0}. Only
 * IEEE multiplication and rounding are involved, so the same doubles give the same bytes on
 * every JVM. Counts the bytes written.
 */
final class ObjTextWriter implements AutoCloseable {

    private static final long[] POWERS = {1, 10, 100, 1000, 10_000, 100_000, 1_000_000, 10_000_000};

    private final OutputStream out;
    private final byte[] buffer = new byte[1 << 16];
    private int used;
    private long written;
    private final byte[] digits = new byte[20];

    ObjTextWriter(OutputStream out) {
        this.out = out;
    }

    /** Bytes written so far (flushed or not). */
    long bytes() {
        return written + used;
    }

    ObjTextWriter ascii(String text) throws IOException {
        for (int i = 0; i < text.length(); i++) {
            put((byte) text.charAt(i));
        }
        return this;
    }

    ObjTextWriter put(char c) throws IOException {
        put((byte) c);
        return this;
    }

    ObjTextWriter integer(long value) throws IOException {
        if (value < 0) {
            put((byte) '-');
            value = -value;
        }
        int n = 0;
        do {
            digits[n++] = (byte) ('0' + value % 10);
            value /= 10;
        } while (value != 0);
        while (n > 0) {
            put(digits[--n]);
        }
        return this;
    }

    /** {@code value} rounded to {@code decimals} (0..7) places; |value| must stay below 10^11. */
    ObjTextWriter decimal(double value, int decimals) throws IOException {
        long scaled = Math.round(value * POWERS[decimals]);
        if (scaled == 0) {
            put((byte) '0');
            return this;
        }
        if (scaled < 0) {
            put((byte) '-');
            scaled = -scaled;
        }
        long whole = scaled / POWERS[decimals];
        long fraction = scaled % POWERS[decimals];
        integer(whole);
        if (fraction != 0) {
            int places = decimals;
            while (fraction % 10 == 0) {
                fraction /= 10;
                places--;
            }
            put((byte) '.');
            for (int p = places - 1; p >= 0; p--) {
                put((byte) ('0' + (fraction / POWERS[p]) % 10));
            }
        }
        return this;
    }

    private void put(byte b) throws IOException {
        if (used == buffer.length) {
            flush();
        }
        buffer[used++] = b;
    }

    void flush() throws IOException {
        out.write(buffer, 0, used);
        written += used;
        used = 0;
    }

    @Override
    public void close() throws IOException {
        flush();
        out.close();
    }
}
