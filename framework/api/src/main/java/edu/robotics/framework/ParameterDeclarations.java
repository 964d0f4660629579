package edu.robotics.framework;

import java.util.List;

/**
 * Where a module declares its parameters. A key without a dot is the module's own
 * ({@code lambda_deg} becomes {@code ObjectSensor.lambda_deg}); a key with a dot is used as given,
 * for device parameters that several modules share ({@code p3at.port}). Declaring the same full
 * key twice is allowed only with the same type.
 *
 * <p>A parameter is read once, at configuration, unless it is marked {@link #live()}: then it may also
 * be set while the system runs (the live server's parameters, docs/live.md), with the same validation
 * as the configuration file.
 */
public interface ParameterDeclarations {

    /** A text parameter with a default ({@code null}: optional, no default). */
    ParameterDeclarations string(String key, String defaultValue, String description);

    /** A text parameter the configuration must give. */
    ParameterDeclarations requiredString(String key, String description);

    ParameterDeclarations integer(String key, long defaultValue, long min, long max, String description);

    /** An integer without default: absent unless configured. */
    ParameterDeclarations optionalInteger(String key, long min, long max, String description);

    ParameterDeclarations real(String key, double defaultValue, double min, double max, String description);

    /** A number that must be strictly greater than {@code min}. */
    ParameterDeclarations realAbove(String key, double defaultValue, double min, double max, String description);

    /** A number without default: absent unless configured. */
    ParameterDeclarations optionalReal(String key, double min, double max, String description);

    ParameterDeclarations bool(String key, boolean defaultValue, String description);

    ParameterDeclarations choice(String key, String defaultValue, List<String> choices, String description);

    /**
     * A file or directory ({@link ParameterType#PATH}): a relative value in a configuration file is
     * resolved against that file's directory, an absolute one is kept. A default ({@code null}: optional,
     * no default) is not resolved: it is relative to the working directory. An implementation that does
     * not know paths (a test double written for API 1.0) treats it as {@link #string}.
     *
     * @since API 1.1
     */
    default ParameterDeclarations path(String key, String defaultValue, String description) {
        return string(key, defaultValue, description);
    }

    /**
     * A file or directory the configuration must give (see {@link #path}).
     *
     * @since API 1.1
     */
    default ParameterDeclarations requiredPath(String key, String description) {
        return requiredString(key, description);
    }

    /**
     * Attaches a check of the text to a parameter declared before (its key as declared): the
     * configuration check ({@code --check}) reports a value it refuses with file and line, as it
     * reports a value of the wrong type. For what the type does not say: {@code p.string("port",
     * null, "...").check("port", PortParameters.SYNTAX)}. Implementations that do not validate may
     * ignore it (this default does). Since API 1.1.
     */
    default ParameterDeclarations check(String key, ValueCheck check) {
        return this;
    }

    /**
     * Marks the parameter declared just before as settable while the system runs, e.g.
     * {@code p.realAbove("speed_mm_s", 300, 0, 2000, "cruise speed, mm/s").live()}. Only a module's own
     * keys (without a dot) can be live. A new value is validated like a configuration value, then the
     * module sees it on its own thread: {@link Parameters} returns it from then on and
     * {@link IModule#parametersChanged} is called, so a module that copied a value in
     * {@code configure} copies it again there. Since API 1.1; the default does nothing (the parameter
     * stays configuration-only), for implementations written before.
     */
    default ParameterDeclarations live() {
        return this;
    }
}
