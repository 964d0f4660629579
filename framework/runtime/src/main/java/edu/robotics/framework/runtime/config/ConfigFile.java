package edu.robotics.framework.runtime.config;

import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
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

    /** Reads and parses a file (UTF-8). A file that cannot be read becomes a single error. */
    public static ConfigFile read(Path path) {
        String display = path.toString();
        Path dir = path.toAbsolutePath().getParent();
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(path);
        } catch (IOException e) {
            return new ConfigFile(display, dir, List.of(), List.of(),
                    List.of(new ConfigError(display, 0, "cannot read the configuration file: " + e)));
        }
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(java.nio.ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            return new ConfigFile(display, dir, List.of(), List.of(),
                    List.of(new ConfigError(display, 0, "not UTF-8 text: is this really a configuration file?")));
        }
        return parse(display, dir, text);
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
