package edu.robotics.framework.task;

import edu.robotics.framework.Resource;
import java.util.Set;

/** Runs an action once, in the cycle it starts, and is finished immediately. */
public final class InstantTask implements Task {

    /** The action; may throw, which fails the task. */
    @FunctionalInterface
    public interface Action {
        void run(TaskContext context) throws Exception;
    }

    private final String name;
    private final Action action;
    private final Set<Resource> requirements;

    public InstantTask(String name, Action action, Resource... requirements) {
        this.name = name;
        this.action = action;
        this.requirements = Set.of(requirements);
    }

    @Override
    public Set<Resource> requirements() {
        return requirements;
    }

    @Override
    public void start(TaskContext context) throws Exception {
        action.run(context);
    }

    @Override
    public boolean finished(TaskContext context) {
        return true;
    }

    @Override
    public String name() {
        return name;
    }
}
