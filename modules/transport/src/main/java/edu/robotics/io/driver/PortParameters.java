package edu.robotics.io.driver;

import edu.robotics.framework.Parameters;
import edu.robotics.framework.ValueCheck;
import edu.robotics.io.PortSpec;

/**
 * Port parameters as drivers read them ({@code lms200.port}, {@code hokuyo.port}, {@code p3at.port}):
 * checked with {@link PortSpec} by {@code --check} when declared with {@link #SYNTAX}, and again in
 * {@code configure}, so a malformed one stops start-up with a message naming the parameter and where
 * it was set, before anything is opened.
 */
public final class PortParameters {
    /**
     * The syntax of a port, for {@link edu.robotics.framework.ParameterDeclarations#check}: declare a
     * port parameter with it and {@code --check} reports a malformed one with its file and line.
     */
    public static final ValueCheck SYNTAX = text -> {
        try {
            PortSpec.parse(text);
            return null;
        } catch (IllegalArgumentException e) {
            return e.getMessage();
        }
    };

    private PortParameters() {
    }

    /** The port given by parameter {@code key}. */
    public static PortSpec parse(Parameters p, String key) {
        return parse(p, key, p.string(key));
    }

    /**
     * A port text that came from parameter {@code key}.
     *
     * @throws IllegalArgumentException naming {@code key} and its origin when the text is no port
     */
    public static PortSpec parse(Parameters p, String key, String text) {
        try {
            return PortSpec.parse(text);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(key + " (" + p.origin(key) + "): " + e.getMessage(), e);
        }
    }
}
