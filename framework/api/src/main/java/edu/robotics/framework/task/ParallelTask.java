package edu.robotics.framework.task;

/** Runs its tasks at the same time; finished when all of them are. */
public final class ParallelTask extends CompositeTask {
    private final boolean[] running;

    public ParallelTask(Task... tasks) {
        super(tasks);
        running = new boolean[children.size()];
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
        for (boolean r : running) {
            if (r) {
                return false;
            }
        }
        return true;
    }

    @Override
    public void end(TaskContext context, boolean interrupted) throws Exception {
        interruptRunning(context, running);
    }

    @Override
    public String name() {
        return "parallel(" + childNames(", ") + ")";
    }
}
