package edu.robotics.framework.task;

import java.time.Duration;
import java.util.Objects;

/**
 * A task an adviser asks to have committed: with a priority (higher wins conflicts) and an
 * optional executor-enforced timeout after which it is ended as {@link TaskState#TIMED_OUT}.
 *
 * @param task     the task
 * @param priority conflict priority; higher wins
 * @param timeout  maximum running time, or {@code null} for none
 * @param adviser  name of the proposing adviser (filled in by the runtime)
 */
public record Proposal(Task task, int priority, Duration timeout, String adviser) {

    public Proposal {
        Objects.requireNonNull(task, "task");
        if (timeout != null && (timeout.isNegative() || timeout.isZero())) {
            throw new IllegalArgumentException("timeout must be positive: " + timeout);
        }
        adviser = adviser == null ? "" : adviser;
    }

    /** The same proposal, attributed to an adviser. */
    public Proposal from(String adviserName) {
        return new Proposal(task, priority, timeout, adviserName);
    }

    @Override
    public String toString() {
        return task.name() + "@" + priority + (adviser.isEmpty() ? "" : " from " + adviser)
                + (timeout == null ? "" : " timeout " + timeout.toMillis() + " ms");
    }
}
