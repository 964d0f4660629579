package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * A change in the life of a proposed task, posted by the runtime under {@code runtime/tasks} so
 * telemetry and the flight recorder see what was committed, finished or interrupted. Immutable.
 *
 * @param taskId    executor-wide id (0 for rejected proposals, which never got one)
 * @param adviser   the proposing adviser
 * @param task      the task's name
 * @param priority  the proposal's priority
 * @param state     the new state ({@code COMMITTED}, {@code RUNNING}, {@code FINISHED}, ...)
 * @param detail    why (rejection or interruption reason, exception message) or {@code ""}
 * @param timeNanos clock time of the change
 */
public record TaskEvent(long taskId, String adviser, String task, int priority, String state, String detail,
                        long timeNanos) {

    public static final Key<TaskEvent> KEY = Key.of("runtime/tasks", TaskEvent.class);
}
