package edu.robotics.framework.runtime.config;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * A configuration file, parsed line by line (not with {@link java.util.Properties}, which would
 * drop the repeated {@code ISensor=} lines the paper's format relies on).
 *
 * <p>Grammar: blank lines and lines whose first non-blank character is {@code #} are ignored; every
 * other line is {@code key=value}, blanks around both trimmed. A key without a dot names a module
 * type ({@code ISensor=edu.robotics.P3ATSonar}); a key with a dot is a parameter
 * ({@code ObjectSensor.lambda_deg=10}, {@code lms200.port=/dev/ttyUSB0}). Only syntax is checked
 * here; what the keys mean is checked by the assembler.
 */
public final class ConfigFile {

    /** A module line, {@code Type=ClassName}. */
    public record ModuleLine(int line, String type, String className) {
    }

    /** A parameter line, {@code name.key=value}. */
    public record ParameterLine(int line, String key, String value) {
    }

    private final String name;
    private final Path directory;
    private final List<ModuleLine> modules;
    private final List<ParameterLine> parameters;
    private final List<ConfigError> errors;

    private ConfigFile(String name, Path directory, List<ModuleLine> modules, List<ParameterLine> parameters,
                       List<ConfigError> errors) {
        this.name = name;
        this.directory = directory;
        this.modules = List.copyOf(modules);
        this.parameters = List.copyOf(parameters);
        this.errors = List.copyOf(errors);
    }

    /**
     * Reads and parses a file (UTF-8). A file that cannot be read becomes a single error: a directory
     * says so; a file that is not UTF-8 text names the line and column of its first bad byte.
     */
    public static ConfigFile read(Path path) {
        String display = path.toString();
        Path dir = path.toAbsolutePath().getParent();
        if (Files.isDirectory(path)) {
            return failed(display, dir, new ConfigError(display, 0, "is a directory, not a configuration file (name"
                    + " the file in it, e.g. " + path.resolve("robot.conf") + ")"));
        }
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(path);
        } catch (NoSuchFileException e) {
            return failed(display, dir, new ConfigError(display, 0, "no such file"));
        } catch (AccessDeniedException e) {
            return failed(display, dir, new ConfigError(display, 0, "permission denied: this user cannot read it"));
        } catch (IOException e) {
            return failed(display, dir, new ConfigError(display, 0, "cannot read the configuration file: " + e));
        }
        ConfigError notText = firstNonText(display, bytes);
        if (notText != null) {
            return failed(display, dir, notText);
        }
        return parse(display, dir, new String(bytes, StandardCharsets.UTF_8));
    }

    private static ConfigFile failed(String display, Path dir, ConfigError error) {
        return new ConfigFile(display, dir, List.of(), List.of(), List.of(error));
    }

    /**
     * The first byte that keeps the file from being a text file, as an error at its line and column:
     * a byte that is not UTF-8 (a Latin-1 or Windows-1252 file, a binary one) or a control character
     * other than tab and the line ends (NUL in a binary file). Null when the file is UTF-8 text.
     */
    private static ConfigError firstNonText(String display, byte[] bytes) {
        CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length + 1);
        CoderResult r = decoder.decode(in, out, true);
        if (r.isError()) {
            int at = in.position();
            return new ConfigError(display, lineAt(bytes, at), String.format("column %d: byte %02Xh is not UTF-8:"
                    + " a configuration file is UTF-8 text (a Latin-1 or Windows-1252 file? save it as UTF-8;"
                    + " a binary file? name the configuration file)", columnAt(bytes, at), bytes[at] & 0xFF));
        }
        for (int i = 0; i < bytes.length; i++) {
            int b = bytes[i] & 0xFF;
            if ((b < 0x20 && b != '\t' && b != '\n' && b != '\r') || b == 0x7F) {
                return new ConfigError(display, lineAt(bytes, i), String.format("column %d: byte %02Xh is a control"
                        + " character, not text: is this really a configuration file?", columnAt(bytes, i), b));
            }
        }
        return null;
    }

    /** 1-based line of byte {@code at}, counting LF, CRLF and a lone CR as line ends (as {@link #parse} does). */
    private static int lineAt(byte[] bytes, int at) {
        int line = 1;
        for (int i = 0; i < at; i++) {
            if (bytes[i] == '\n' || (bytes[i] == '\r' && (i + 1 >= bytes.length || bytes[i + 1] != '\n'))) {
                line++;
            }
        }
        return line;
    }

    /** 1-based column of byte {@code at} in characters (a UTF-8 sequence counts once). */
    private static int columnAt(byte[] bytes, int at) {
        int start = at;
        while (start > 0 && bytes[start - 1] != '\n' && bytes[start - 1] != '\r') {
            start--;
        }
        int column = 1;
        for (int i = start; i < at; i++) {
            if ((bytes[i] & 0xC0) != 0x80) {
                column++;
            }
        }
        return column;
    }

    /** Parses text; {@code name} is used in error messages, {@code directory} resolves relative paths. */
    public static ConfigFile parse(String name, Path directory, String text) {
        List<ModuleLine> modules = new ArrayList<>();
        List<ParameterLine> parameters = new ArrayList<>();
        List<ConfigError> errors = new ArrayList<>();
        if (text.startsWith("\uFEFF")) {
            text = text.substring(1);
        }
        String[] lines = text.split("\r\n|\n|\r", -1);
        for (int i = 0; i < lines.length; i++) {
            int number = i + 1;
            String line = lines[i].strip();
            if (line.isEmpty() || line.startsWith("#")) {
                continue;
            }
            int eq = line.indexOf('=');
            if (eq < 0) {
                errors.add(new ConfigError(name, number, "'" + abbreviate(line)
                        + "' is not a setting: expected Type=fully.qualified.ClassName (e.g. ISensor=edu.robotics.P3ATSonar)"
                        + " or name.key=value (e.g. lms200.port=/dev/ttyUSB0)"));
                continue;
            }
            String key = line.substring(0, eq).strip();
            String value = line.substring(eq + 1).strip();
            if (key.isEmpty()) {
                errors.add(new ConfigError(name, number, "missing key before '=': expected Type=ClassName or name.key=value"));
                continue;
            }
            if (key.chars().anyMatch(Character::isWhitespace)) {
                errors.add(new ConfigError(name, number, "key '" + key + "' contains blanks: keys are single words"));
                continue;
            }
            if (key.indexOf('.') < 0) {
                if (value.isEmpty()) {
                    errors.add(new ConfigError(name, number, key + "= names no class: expected " + key
                            + "=fully.qualified.ClassName"));
                    continue;
                }
                modules.add(new ModuleLine(number, key, value));
            } else {
                if (key.startsWith(".") || key.endsWith(".")) {
                    errors.add(new ConfigError(name, number, "parameter key '" + key + "' is malformed: expected name.key=value"));
                    continue;
                }
                parameters.add(new ParameterLine(number, key, value));
            }
        }
        return new ConfigFile(name, directory, modules, parameters, errors);
    }

    private static String abbreviate(String s) {
        return s.length() <= 60 ? s : s.substring(0, 57) + "...";
    }

    /** The file name as given, for messages. */
    public String name() {
        return name;
    }

    /** The directory relative paths in the file are resolved against. */
    public Path directory() {
        return directory;
    }

    public List<ModuleLine> modules() {
        return modules;
    }

    public List<ParameterLine> parameters() {
        return parameters;
    }

    /** Syntax errors found while parsing. */
    public List<ConfigError> errors() {
        return errors;
    }
}
