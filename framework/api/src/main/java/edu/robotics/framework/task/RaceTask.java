package edu.robotics.framework.task;

/**
 * Runs its tasks at the same time; finished as soon as any one of them is, and the others are
 * interrupted. {@code task.withTimeout(d)} is a race of the task with a {@link WaitTask}.
 */
public final class RaceTask extends CompositeTask {
    private final boolean[] running;
    private int winner = -1;

    public RaceTask(Task... tasks) {
        super(tasks);
        running = new boolean[children.size()];
    }

    @Override
    public void start(TaskContext context) throws Exception {
        winner = -1;
        startAll(context, running);
    }

    @Override
    public void step(TaskContext context) throws Exception {
        // as WPILib's race group: every child gets this cycle's step; all that finished end normally
        for (int i = 0; i < children.size(); i++) {
            if (!running[i]) {
                continue;
            }
            Task t = children.get(i);
            t.step(context);
            if (t.finished(context)) {
                if (winner < 0) {
                    winner = i;
                }
                running[i] = false;
                t.end(context, false);
            }
        }
    }

    @Override
    public boolean finished(TaskContext context) {
        return winner >= 0;
    }

    @Override
    public void end(TaskContext context, boolean interrupted) throws Exception {
        interruptRunning(context, running);
    }

    /** Index of the child that finished first, or -1. */
    public int winnerIndex() {
        return winner;
    }

    @Override
    public String name() {
        return "race(" + childNames(", ") + ")";
    }
}
