package edu.robotics.framework;

import java.nio.file.Path;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.OptionalLong;

/**
 * A module's validated parameter values (configuration file value, else the declared default).
 * Keys follow {@link ParameterDeclarations}: without a dot they are the module's own. Asking for an
 * undeclared key, or with the wrong type, is a programming error and throws
 * {@link IllegalArgumentException}.
 */
public interface Parameters {

    String string(String key);

    Optional<String> optionalString(String key);

    long integer(String key);

    OptionalLong optionalInteger(String key);

    double real(String key);

    OptionalDouble optionalReal(String key);

    boolean bool(String key);

    /**
     * A {@link ParameterType#PATH} parameter: as configured (a relative value in a configuration file
     * already resolved against the file's directory), else the default.
     *
     * @since API 1.1
     */
    default Path path(String key) {
        return Path.of(string(key));
    }

    /**
     * A {@link ParameterType#PATH} parameter without default: absent unless configured.
     *
     * @since API 1.1
     */
    default Optional<Path> optionalPath(String key) {
        return optionalString(key).map(Path::of);
    }

    /** Whether the configuration file set this key explicitly (rather than leaving the default). */
    boolean isSet(String key);

    /** Where the value came from, for error messages: {@code "robot.conf:12"} or {@code "default"}. */
    String origin(String key);
}
