package edu.robotics.framework.task;

import edu.robotics.framework.Resource;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/** Shared base of the task compositions: holds the children and the union of their requirements. */
abstract class CompositeTask implements Task {
    protected final List<Task> children;
    private final Set<Resource> requirements;

    CompositeTask(Task... children) {
        if (children.length == 0) {
            throw new IllegalArgumentException(getClass().getSimpleName() + " needs at least one task");
        }
        this.children = List.copyOf(Arrays.asList(children));
        Set<Task> distinct = new HashSet<>();
        Set<Resource> union = new HashSet<>();
        for (Task child : this.children) {
            Objects.requireNonNull(child, "child task");
            if (!distinct.add(child)) {
                throw new IllegalArgumentException("the same task instance appears twice in a composition: " + child.name());
            }
            union.addAll(child.requirements());
        }
        this.requirements = Set.copyOf(union);
    }

    @Override
    public Set<Resource> requirements() {
        return requirements;
    }

    /**
     * Starts every child (for the compositions that run their children at the same time) and marks
     * them running in {@code running}.
     */
    protected void startAll(TaskContext context, boolean[] running) throws Exception {
        for (int i = 0; i < children.size(); i++) {
            running[i] = true;
            children.get(i).start(context);
        }
    }

    /**
     * Ends, as interrupted, every child still marked running; every one gets its {@code end} even if
     * an earlier one throws, and the first exception is rethrown afterwards.
     */
    protected void interruptRunning(TaskContext context, boolean[] running) throws Exception {
        Exception first = null;
        for (int i = 0; i < children.size(); i++) {
            if (running[i]) {
                running[i] = false;
                try {
                    children.get(i).end(context, true);
                } catch (Exception e) {
                    if (first == null) {
                        first = e;
                    }
                }
            }
        }
        if (first != null) {
            throw first;
        }
    }

    /** The children, in order. */
    public List<Task> children() {
        return children;
    }

    protected String childNames(String separator) {
        StringBuilder sb = new StringBuilder();
        for (Task t : children) {
            if (sb.length() > 0) {
                sb.append(separator);
            }
            sb.append(t.name());
        }
        return sb.toString();
    }
}
