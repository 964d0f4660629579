package edu.robotics.framework.task;

/**
 * Runs a deadline task together with others; finished when the deadline task is, interrupting the
 * others that are still running. The others may finish earlier.
 */
public final class DeadlineTask extends CompositeTask {
    private final boolean[] running;

    public DeadlineTask(Task deadline, Task... others) {
        super(prepend(deadline, others));
        running = new boolean[children.size()];
    }

    private static Task[] prepend(Task first, Task[] rest) {
        Task[] all = new Task[rest.length + 1];
        all[0] = first;
        System.arraycopy(rest, 0, all, 1, rest.length);
        return all;
    }

    @Override
    public void start(TaskContext context) throws Exception {
        startAll(context, running);
    }

    @Override
    public void step(TaskContext context) throws Exception {
        for (int i = 0; i < children.size(); i++) {
            if (!running[i]) {
                continue;
            }
            Task t = children.get(i);
            t.step(context);
            if (t.finished(context)) {
                running[i] = false;
                t.end(context, false);
            }
        }
    }

    @Override
    public boolean finished(TaskContext context) {
        return !running[0];
    }

    @Override
    public void end(TaskContext context, boolean interrupted) throws Exception {
        interruptRunning(context, running);
    }

    @Override
    public String name() {
        return "deadline(" + childNames(", ") + ")";
    }
}
