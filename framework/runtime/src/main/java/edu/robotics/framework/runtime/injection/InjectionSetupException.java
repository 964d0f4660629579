package edu.robotics.framework.runtime.injection;

/**
 * The injection server cannot run as configured (no token file, an empty or unreadable token, an
 * address it cannot bind). The message names the parameter; the system refuses to start.
 */
public final class InjectionSetupException extends Exception {

    public InjectionSetupException(String message) {
        super(message);
    }

    public InjectionSetupException(String message, Throwable cause) {
        super(message, cause);
    }
}
