package rayo.render;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import javax.imageio.ImageIO;

/**
 * A rendered picture: {@code width × height} pixels of 8-bit RGB, packed {@code 0xRRGGBB},
 * row by row from the top left ({@code y} down, as the camera counts). Immutable: the
 * renderer fills the array before it hands the picture out.
 */
public final class Picture {

    private final int width;
    private final int height;
    private final int[] rgb;

    /** The picture of {@code rgb}, which it takes over (the caller must not change it). */
    Picture(int width, int height, int[] rgb) {
        if (rgb.length != (long) width * height) {
            throw new IllegalArgumentException(width + "×" + height + " pixels, but " + rgb.length + " values");
        }
        this.width = width;
        this.height = height;
        this.rgb = rgb;
    }

    public int getWidth() {
        return width;
    }

    public int getHeight() {
        return height;
    }

    /**
     * The packed {@code 0xRRGGBB} colour of pixel {@code (x, y)}.
     *
     * @throws IndexOutOfBoundsException outside the picture
     */
    public int getRgb(int x, int y) {
        if (x < 0 || x >= width || y < 0 || y >= height) {
            throw new IndexOutOfBoundsException("pixel (" + x + ", " + y + ") of a " + width + "×" + height
                    + " picture");
        }
        return rgb[y * width + x];
    }

    /** A copy of every pixel, row by row. */
    public int[] toArray() {
        return rgb.clone();
    }

    /** The picture as a {@code TYPE_INT_RGB} image (a copy). */
    public BufferedImage toBufferedImage() {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, width, height, rgb, 0, width);
        return image;
    }

    /**
     * Writes the picture to {@code file} as a PNG, replacing any file there.
     *
     * @throws IOException if the file cannot be written
     */
    public void writePng(Path file) throws IOException {
        try (OutputStream out = Files.newOutputStream(file)) {
            if (!ImageIO.write(toBufferedImage(), "png", out)) {
                throw new IOException("this Java runtime has no PNG writer");
            }
        }
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Picture p && p.width == width && p.height == height && Arrays.equals(p.rgb, rgb);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * width + height) + Arrays.hashCode(rgb);
    }

    @Override
    public String toString() {
        return "Picture[" + width + "×" + height + "]";
    }
}
