package edu.robotics.framework.task;

/** The life of a proposed task, as advisers and telemetry see it. */
public enum TaskState {
    /** Never proposed by this adviser, or forgotten. */
    UNKNOWN,
    /** Emitted in a plan; the arbiter has not decided yet. */
    PROPOSED,
    /** The arbiter declined it (a conflicting task of higher priority holds a resource). */
    REJECTED,
    /** The arbiter committed it; it starts on the executor's next step. */
    COMMITTED,
    /** Started and being stepped. */
    RUNNING,
    /** Ended by itself ({@code finished()} returned true). */
    FINISHED,
    /** Ended because the arbiter committed a conflicting task, or at shutdown. */
    INTERRUPTED,
    /** Ended because its proposal's timeout elapsed. */
    TIMED_OUT,
    /** Ended because one of its methods threw. */
    FAILED;

    /** Whether this is a final state. */
    public boolean isEnded() {
        return this == REJECTED || this == FINISHED || this == INTERRUPTED || this == TIMED_OUT || this == FAILED;
    }
}
