package edu.robotics.framework.runtime.config;

/**
 * One problem in a configuration file, printed as {@code FILE:LINE: message}.
 *
 * @param file    the file as the user named it
 * @param line    1-based line number, or 0 for the file as a whole
 * @param message what is wrong and what would be valid
 */
public record ConfigError(String file, int line, String message) {

    @Override
    public String toString() {
        return line > 0 ? file + ":" + line + ": " + message : file + ": " + message;
    }
}
