package edu.robotics.framework.task;

import edu.robotics.framework.Resource;
import java.util.Set;

/**
 * A committed task that has not ended, as the arbiter and telemetry see it. Implementations are
 * snapshots or thread-safe views.
 */
public interface ActiveTask {

    /** Executor-wide id, increasing in commit order. */
    long id();

    Proposal proposal();

    default Task task() {
        return proposal().task();
    }

    default int priority() {
        return proposal().priority();
    }

    default String adviser() {
        return proposal().adviser();
    }

    /** The task's requirements, read once at commit. */
    Set<Resource> requirements();

    /** Clock time of the commit. */
    long committedNanos();

    /** {@link TaskState#COMMITTED} or {@link TaskState#RUNNING}. */
    TaskState state();
}
