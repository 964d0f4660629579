package edu.robotics.framework;

/** A thread-safe, coalescing "new data is there" notification. */
@FunctionalInterface
public interface Signal {
    void raise();
}
