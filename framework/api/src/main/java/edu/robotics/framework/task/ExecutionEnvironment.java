package edu.robotics.framework.task;

/**
 * What the runtime gives the task executor: contexts for the tasks it runs, and a place to report
 * what happened to them (advisers' {@code stateOf}, telemetry, the flight recorder).
 */
public interface ExecutionEnvironment {

    /** A context for a committed task: posts as its adviser, actuators of its requirements only. */
    TaskContext contextFor(ActiveTask task);

    /** Clock time of the current control cycle. */
    long nowNanos();

    /** Reports a state change of a committed task ({@code RUNNING} and every final state). */
    void stateChanged(ActiveTask task, TaskState state, String detail);
}
