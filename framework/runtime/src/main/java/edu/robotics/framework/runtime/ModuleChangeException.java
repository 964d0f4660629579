package edu.robotics.framework.runtime;

/**
 * A module could not be injected, removed or replaced in the running system. The system is left
 * exactly as it was before the attempt; the message says why.
 */
public final class ModuleChangeException extends Exception {

    public ModuleChangeException(String message) {
        super(message);
    }

    public ModuleChangeException(String message, Throwable cause) {
        super(message, cause);
    }
}
