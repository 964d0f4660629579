package edu.robotics.framework.runtime.config;

import java.util.List;

/** A configuration that cannot be run; carries every error found, not just the first. */
public final class InvalidConfigurationException extends Exception {
    private final List<ConfigError> errors;

    public InvalidConfigurationException(List<ConfigError> errors) {
        super(render(errors));
        this.errors = List.copyOf(errors);
    }

    public List<ConfigError> errors() {
        return errors;
    }

    private static String render(List<ConfigError> errors) {
        StringBuilder sb = new StringBuilder();
        for (ConfigError e : errors) {
            if (sb.length() > 0) {
                sb.append('\n');
            }
            sb.append(e);
        }
        return sb.toString();
    }
}
