package edu.robotics.framework.task;

/** An outstanding request to an active sensor; thread-safe to poll. */
public interface SensingRequest {

    /** Whether the sensor ran (successfully or not). */
    boolean done();

    /** Whether the sensor ran and threw, or no such active sensor exists. */
    boolean failed();

    /** Why it failed, or {@code ""}. */
    String failure();
}
