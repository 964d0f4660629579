package edu.robotics.framework.task;

import edu.robotics.framework.Resource;
import java.time.Duration;
import java.util.Set;

/**
 * A unit of robot behaviour, run by the task executor on the control loop's cycle: {@link #start}
 * once, then {@link #step} every cycle until {@link #finished} is true or the task is interrupted,
 * then {@link #end} exactly once. All calls happen on the executor's thread, one at a time.
 *
 * <p>A task instance may be committed again after it ended: {@code start} must reset its state. A
 * task declares the {@link Resource resources} it needs exclusively; the arbiter resolves conflicts
 * by them, and {@link TaskContext#actuator} hands out only declared ones.
 */
public interface Task {

    /** The resources this task (and any subtask) uses exclusively. Must not change while it runs. */
    default Set<Resource> requirements() {
        return Set.of();
    }

    /** Called once when the task begins. */
    default void start(TaskContext context) throws Exception {
    }

    /** Called every control cycle while the task runs, starting with the cycle that started it. */
    default void step(TaskContext context) throws Exception {
    }

    /** Whether the task is done; checked after every {@link #step}. */
    boolean finished(TaskContext context) throws Exception;

    /**
     * Called exactly once when the task ends: {@code interrupted} is false when it finished by
     * itself, true when it was interrupted, timed out or failed. Stop actuators here.
     */
    default void end(TaskContext context, boolean interrupted) throws Exception {
    }

    /** A short name for logs and status lines. */
    default String name() {
        String simple = getClass().getSimpleName();
        return simple.isEmpty() ? "task" : simple;
    }

    /** This task, ended (not failed) when {@code timeout} elapses first: a race with a {@link WaitTask}. */
    default Task withTimeout(Duration timeout) {
        return new RaceTask(this, new WaitTask(timeout));
    }

    /** This task, then the given ones, in order. */
    default Task andThen(Task... next) {
        Task[] all = new Task[next.length + 1];
        all[0] = this;
        System.arraycopy(next, 0, all, 1, next.length);
        return new SequentialTask(all);
    }

    /** This task and the given ones at the same time, finished when all are. */
    default Task alongWith(Task... others) {
        Task[] all = new Task[others.length + 1];
        all[0] = this;
        System.arraycopy(others, 0, all, 1, others.length);
        return new ParallelTask(all);
    }

    /** This task and the given ones at the same time, finished when the first is. */
    default Task raceWith(Task... others) {
        Task[] all = new Task[others.length + 1];
        all[0] = this;
        System.arraycopy(others, 0, all, 1, others.length);
        return new RaceTask(all);
    }
}
