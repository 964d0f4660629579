package edu.robotics.framework;

import edu.robotics.framework.task.ActiveTask;
import edu.robotics.framework.task.ExecutionEnvironment;
import edu.robotics.framework.task.Proposal;
import java.util.List;

/**
 * Executes the tasks the arbiter committed, and their subtasks: starts them, steps them every
 * control cycle in commit order, ends them when finished, interrupts them when the arbiter commits
 * something else, and enforces timeouts. Runs on its own thread, driven by the control loop.
 */
public interface ITaskExecutor extends IModule {

    /** Binds the executor to the runtime's task environment; called once, before the first cycle. */
    void bind(ExecutionEnvironment environment);

    /** Accepts a committed proposal; it starts on the next {@link #step}. */
    void commit(Proposal proposal);

    /** Interrupts a running (or just committed) task: its {@code end(interrupted=true)} runs on the next step. */
    void interrupt(ActiveTask task, String reason);

    /** One control cycle: start, step, finish, time out and interrupt tasks. */
    void step(long nowNanos);

    /** The committed tasks that have not ended yet, oldest first. */
    List<ActiveTask> running();

    /** Interrupts everything (shutdown); their {@code end(true)} runs before this returns. */
    void interruptAll(String reason);
}
