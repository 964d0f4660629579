package edu.robotics.framework.runtime;

/** The system could not start: a module failed to configure or activate. Nothing is left running. */
public final class StartupException extends Exception {

    public StartupException(String message, Throwable cause) {
        super(message, cause);
    }
}
