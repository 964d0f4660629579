package edu.robotics.framework;

/**
 * A conduit from a real or virtual sensor into the collaboration space. The framework drives it
 * according to {@link #schedule()}: passive sensors post all the time, active ones only when a task
 * asks. {@link #sense()} runs on the module's own thread, never concurrently with its other callbacks.
 */
public interface ISensor extends IModule {

    /** How the framework drives this sensor; read once, after {@link #configure}. */
    SensorSchedule schedule();

    /** Reads the source (or the space) and posts what it found. */
    void sense() throws Exception;
}
