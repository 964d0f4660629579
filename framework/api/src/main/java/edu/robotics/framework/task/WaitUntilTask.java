package edu.robotics.framework.task;

import java.util.function.Predicate;

/** Finishes as soon as a condition on the context (usually on the space) holds. */
public final class WaitUntilTask implements Task {
    private final String description;
    private final Predicate<TaskContext> condition;

    public WaitUntilTask(String description, Predicate<TaskContext> condition) {
        this.description = description;
        this.condition = condition;
    }

    @Override
    public boolean finished(TaskContext context) {
        return condition.test(context);
    }

    @Override
    public String name() {
        return "waitUntil(" + description + ")";
    }
}
