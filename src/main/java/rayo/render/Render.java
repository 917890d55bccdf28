package rayo.render;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Properties;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.IVersionProvider;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.TypeConversionException;
import rayo.scene.Scene;
import rayo.image.ToneMap;

/**
 * The command line: renders a scene file to a PNG.
 *
 * <pre>
 * render [SCENE] [-o FILE.png] [--width N] [--height N] [--mode shaded|normals|depth|cost] [--threads N]
 *        [--allow-root DIR]… [--copy-corners] …
 * </pre>
 * ({@code mvn -q compile exec:java} runs it with no arguments: {@code scenes/showcase.json}
 * to {@code showcase.png}). It prints the timing line of {@link RenderStats#summary()} on
 * standard output, and a progress bar on standard error when that is a terminal.
 *
 * <p><b>Exit codes.</b> 0 on success (and for {@code --help}, {@code --version}); 2 for a bad
 * command line (unknown option, a value out of range); 1 when the scene cannot be read, the
 * picture cannot be written, or the render fails. Every failure is one line on standard
 * error naming the problem; {@code --debug} adds the stack trace.
 */
@Command(name = "render", mixinStandardHelpOptions = true, versionProvider = Render.Version.class,
        sortOptions = false, usageHelpAutoWidth = true,
        description = "Renders a rayo scene file to a PNG picture.",
        footer = {"", "Exit codes: 0 done, 1 the scene could not be read or the picture written, 2 bad options."})
public final class Render implements Callable<Integer> {

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENE", defaultValue = "scenes/showcase.json",
            description = "The scene file (default: ${DEFAULT-VALUE}).")
    private Path scene;

    @Option(names = {"-o", "--output"}, paramLabel = "FILE.png",
            description = "Where to write the PNG (default: the scene's file name with .png, in the current"
                    + " directory).")
    private Path output;

    @Option(names = "--width", paramLabel = "PIXELS", defaultValue = "800",
            description = "Picture width (default: ${DEFAULT-VALUE}).")
    private int width;

    @Option(names = "--height", paramLabel = "PIXELS", defaultValue = "600",
            description = "Picture height (default: ${DEFAULT-VALUE}).")
    private int height;

    @Option(names = "--mode", paramLabel = "MODE", defaultValue = "shaded", converter = ModeConverter.class,
            description = "shaded (Lambert, hard shadows), normals (outward normal as (n+1)/2), depth (1/distance: near white,"
                    + " far black) or cost (BVH work per ray as a heat map); default: ${DEFAULT-VALUE}.")
    private RenderMode mode;

    @Option(names = "--threads", paramLabel = "N",
            description = "Worker threads (default: one per core, here ${sys:rayo.cores}); the picture does not"
                    + " depend on it.")
    private Integer threads;

    @Option(names = "--exposure", paramLabel = "K", defaultValue = "1",
            description = "Multiplies the radiance before tone mapping (default: ${DEFAULT-VALUE}).")
    private double exposure;

    @Option(names = "--tone-map", paramLabel = "OP", defaultValue = "clamp", converter = ToneMapConverter.class,
            description = "clamp (min(1, L)) or reinhard (L/(1+L)); default: ${DEFAULT-VALUE}.")
    private ToneMap toneMap;

    @Option(names = "--ambient", paramLabel = "A", defaultValue = "0.05",
            description = "Ambient radiance: a point in shadow shows albedo times A (default: ${DEFAULT-VALUE}).")
    private double ambient;

    @Option(names = "--background", paramLabel = "#RRGGBB", defaultValue = "#202834",
            converter = ColourConverter.class,
            description = "Colour where rays miss, in shaded mode (default: ${DEFAULT-VALUE}).")
    private int background;

    @Option(names = "--allow-root", paramLabel = "DIR",
            description = "A folder the scene's mesh files may also be in (repeatable); by default they must be"
                    + " inside the scene file's own folder tree.")
    private List<Path> allowRoots = new ArrayList<>();

    @Option(names = "--copy-corners",
            description = "Copy the meshes' triangle corners into the scene tree's leaves: faster where rays wait on"
                    + " memory, about twice the scene's memory; the picture does not change.")
    private boolean copyCorners;

    @Option(names = "--no-progress", description = "Do not show the progress bar (shown only in a terminal anyway).")
    private boolean noProgress;

    @Option(names = "--debug", description = "Print the stack trace of a failure.")
    private boolean debug;

    @Spec
    private CommandSpec spec;

    private final SceneLoader loader;

    /** The command with rayo's own scene reader, {@link SceneLoader#standard()}. */
    public Render() {
        this(SceneLoader.standard());
    }

    /** The command reading scenes with {@code loader}. */
    public Render(SceneLoader loader) {
        this.loader = loader;
    }

    /** Runs the command and exits with its code (only when it is not 0, so that {@code exec:java} ends cleanly). */
    public static void main(String[] args) {
        int code = execute(SceneLoader.standard(), new PrintWriter(System.out, true), new PrintWriter(System.err, true),
                args);
        if (code != 0) {
            System.exit(code);
        }
    }

    /**
     * Runs the command on {@code args}, reading scenes with {@code loader} and printing to
     * {@code out} and {@code err}, and returns the exit code (see the class comment).
     */
    public static int execute(SceneLoader loader, PrintWriter out, PrintWriter err, String... args) {
        System.setProperty("rayo.cores", Integer.toString(Runtime.getRuntime().availableProcessors()));
        Render command = new Render(loader);
        CommandLine cli = new CommandLine(command);
        cli.setOut(out);
        cli.setErr(err);
        cli.setParameterExceptionHandler((e, arguments) -> {
            e.getCommandLine().getErr().println("render: " + e.getMessage() + " (see render --help)");
            return e.getCommandLine().getCommandSpec().exitCodeOnInvalidInput();
        });
        cli.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            PrintWriter errors = commandLine.getErr();
            errors.println("render: " + (e instanceof Failure ? e.getMessage() : describe(e)));
            if (command.debug) {
                e.printStackTrace(errors);
            }
            errors.flush();
            return commandLine.getCommandSpec().exitCodeOnExecutionException();
        });
        int code = cli.execute(args);
        out.flush();
        err.flush();
        return code;
    }

    @Override
    public Integer call() throws IOException {
        RenderOptions options = options();
        Path target = output != null ? output : defaultOutput(scene);
        if (!target.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            throw new ParameterException(spec.commandLine(), "--output must name a .png file, not " + target);
        }
        checkWritable(target);
        Scene read = load(scene);
        Scene loaded = copyCorners ? read.toBuilder().copyCornersIntoLeaves(true).build() : read;

        Rendering rendering;
        if (!noProgress && System.console() != null) {
            try (ConsoleProgress progress = new ConsoleProgress(options.height())) {
                rendering = new Renderer(options).render(loaded, progress);
            }
        } else {
            rendering = new Renderer(options).render(loaded);
        }
        try {
            rendering.picture().writePng(target);
        } catch (IOException e) {
            throw new Failure("cannot write " + target + ": " + reason(e));
        }
        PrintWriter out = spec.commandLine().getOut();
        out.println(rendering.stats().summary() + " -> " + target);
        if (rendering.stats().hasCost()) {
            out.println(rendering.stats().costSummary());
        }
        return 0;
    }

    /** The options as given, each checked with a message naming the option. */
    private RenderOptions options() {
        requireAtLeast("--width", width, 1);
        requireAtLeast("--height", height, 1);
        if ((long) width * height > RenderOptions.MAX_PIXELS) {
            throw invalid("--width x --height must be at most " + RenderOptions.MAX_PIXELS + " pixels (16384x16384), not "
                    + width + "x" + height);
        }
        int workers = threads != null ? threads : Runtime.getRuntime().availableProcessors();
        requireAtLeast("--threads", workers, 1);
        if (!(exposure > 0 && exposure < Double.POSITIVE_INFINITY)) {
            throw invalid("--exposure must be a finite number > 0, not " + exposure);
        }
        if (!(ambient >= 0 && ambient < Double.POSITIVE_INFINITY)) {
            throw invalid("--ambient must be a finite number >= 0, not " + ambient);
        }
        for (Path root : allowRoots) {
            if (!Files.isDirectory(root)) {
                throw invalid("--allow-root must name a directory, not " + root);
            }
        }
        return new RenderOptions(width, height, mode, workers, exposure, toneMap, ambient, background);
    }

    private void requireAtLeast(String option, int value, int min) {
        if (value < min) {
            throw invalid(option + " must be at least " + min + ", not " + value);
        }
    }

    private ParameterException invalid(String message) {
        return new ParameterException(spec.commandLine(), message);
    }

    /** {@code scenes/showcase.json} → {@code showcase.png}, in the current directory. */
    static Path defaultOutput(Path sceneFile) {
        String name = sceneFile.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return Path.of((dot > 0 ? name.substring(0, dot) : name) + ".png");
    }

    /** Fails before rendering, not after, when the picture could not be written. */
    private static void checkWritable(Path target) {
        if (Files.isDirectory(target)) {
            throw new Failure("cannot write " + target + ": it is a directory");
        }
        Path parent = target.toAbsolutePath().getParent();
        if (parent != null && !Files.isDirectory(parent)) {
            throw new Failure("cannot write " + target + ": no such directory " + parent);
        }
        if (parent != null && !Files.isWritable(parent) || Files.exists(target) && !Files.isWritable(target)) {
            throw new Failure("cannot write " + target + ": permission denied");
        }
    }

    private Scene load(Path file) {
        if (!Files.exists(file)) {
            throw new Failure("scene file not found: " + file);
        }
        if (Files.isDirectory(file)) {
            throw new Failure("the scene " + file + " is a directory, not a file");
        }
        try {
            return (allowRoots.isEmpty() ? loader : loader.allowingRoots(allowRoots)).load(file);
        } catch (IOException | UncheckedIOException | IllegalArgumentException e) {
            String message = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
            // The readers' messages name the file and line already; add the file only where they do not.
            throw new Failure(message.contains(file.toString()) ? message : "cannot read scene " + file + ": " + message);
        }
    }

    private static String reason(IOException e) {
        if (e instanceof NoSuchFileException) {
            return "no such directory";
        }
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof FileSystemException fs && fs.getReason() != null) {
            return fs.getReason();
        }
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }

    /** A failure we did not foresee, still on one line. */
    private static String describe(Exception e) {
        return "unexpected " + e.getClass().getSimpleName() + (e.getMessage() == null ? "" : ": " + e.getMessage())
                + " (run with --debug for the stack trace)";
    }

    /** A failure the command foresaw, whose message is all the user needs. */
    private static final class Failure extends RuntimeException {

        private static final long serialVersionUID = 1L;

        Failure(String message) {
            super(message, null, false, false);
        }
    }

    /** {@code --mode}: the label of a {@link RenderMode}, any case. */
    static final class ModeConverter implements ITypeConverter<RenderMode> {
        @Override
        public RenderMode convert(String value) {
            try {
                return RenderMode.fromLabel(value);
            } catch (IllegalArgumentException e) {
                throw new TypeConversionException(e.getMessage());
            }
        }
    }

    /** {@code --tone-map}: the label of a {@link ToneMap}, any case. */
    static final class ToneMapConverter implements ITypeConverter<ToneMap> {
        @Override
        public ToneMap convert(String value) {
            try {
                return ToneMap.fromLabel(value);
            } catch (IllegalArgumentException e) {
                throw new TypeConversionException(e.getMessage());
            }
        }
    }

    /** {@code --background}: {@code #RRGGBB} or {@code RRGGBB}, hexadecimal. */
    static final class ColourConverter implements ITypeConverter<Integer> {
        @Override
        public Integer convert(String value) {
            String hex = value.startsWith("#") ? value.substring(1) : value;
            if (!hex.matches("[0-9a-fA-F]{6}")) {
                throw new TypeConversionException("a colour is #RRGGBB in hexadecimal, such as #202834, not '" + value
                        + "'");
            }
            return Integer.parseInt(hex, 16);
        }
    }

    /** {@code --version}: rayo's version, from the build. */
    static final class Version implements IVersionProvider {
        @Override
        public String[] getVersion() throws IOException {
            Properties properties = new Properties();
            try (InputStream in = Render.class.getResourceAsStream("version.properties")) {
                if (in != null) {
                    properties.load(in);
                }
            }
            return new String[] {"rayo render " + properties.getProperty("version", "(unknown version)"),
                    "Java " + System.getProperty("java.version") + " (" + System.getProperty("java.vendor") + ")"};
        }
    }
}
