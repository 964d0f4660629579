package edu.robotics.framework.task;

/** Runs its tasks one after another; finished when the last one is. */
public final class SequentialTask extends CompositeTask {
    private int current;
    private boolean currentStarted;

    public SequentialTask(Task... tasks) {
        super(tasks);
    }

    @Override
    public void start(TaskContext context) throws Exception {
        current = 0;
        currentStarted = true;
        children.get(0).start(context);
    }

    @Override
    public void step(TaskContext context) throws Exception {
        if (current >= children.size()) {
            return;
        }
        Task t = children.get(current);
        t.step(context);
        if (t.finished(context)) {
            currentStarted = false;
            t.end(context, false);
            current++;
            // As in WPILib's sequential group: the next task starts at once and is stepped next cycle.
            if (current < children.size()) {
                currentStarted = true;
                children.get(current).start(context);
            }
        }
    }

    @Override
    public boolean finished(TaskContext context) {
        return current >= children.size();
    }

    @Override
    public void end(TaskContext context, boolean interrupted) throws Exception {
        if (interrupted && currentStarted && current < children.size()) {
            currentStarted = false;
            children.get(current).end(context, true);
        }
    }

    /** Index of the child that runs now (equals the number of children once finished). */
    public int currentIndex() {
        return current;
    }

    @Override
    public String name() {
        return "sequence(" + childNames(", ") + ")";
    }
}
