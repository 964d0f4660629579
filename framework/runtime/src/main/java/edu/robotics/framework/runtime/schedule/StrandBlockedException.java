package edu.robotics.framework.runtime.schedule;

/** A strand did not complete a call within its bound: the module on it is blocked or too slow. */
public final class StrandBlockedException extends Exception {

    public StrandBlockedException(String message) {
        super(message);
    }
}
