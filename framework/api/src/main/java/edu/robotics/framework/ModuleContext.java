package edu.robotics.framework;

import org.slf4j.Logger;

/**
 * What a module sees of the framework, given to {@link IModule#configure}: narrow facets (space,
 * clock, parameters, logger, framework-owned threads, shared devices, actuators, control-loop health)
 * rather than the whole runtime. Keep it for the module's lifetime.
 */
public interface ModuleContext {

    /** The module's instance name: its simple class name, with a suffix if the configuration repeats it. */
    String name();

    /** The collaboration space as seen by this module. */
    Space space();

    Clock clock();

    Parameters parameters();

    /** A logger named after the module. */
    Logger logger();

    /**
     * Runs an action on this module's own thread, after any callback in progress. Drivers use it to
     * hand results from a {@link Workers worker} thread to the module without locks.
     */
    void execute(Runnable action);

    /** Framework-owned background threads for blocking I/O. */
    Workers workers();

    /** Devices shared by several modules, opened once and reference-counted. */
    Devices devices();

    /**
     * The signal a passive sensor with {@link SensorSchedule#onSignal()} raises when its source has
     * new data; the runtime then calls {@link ISensor#sense()} on the module's thread. Raising it
     * again before {@code sense()} ran coalesces.
     */
    Signal sensorSignal();

    /** Health of the control loop (advisers, arbiter, executor), for keep-alive decisions. */
    ControlLoopStatus controlLoop();
}
