package edu.robotics.framework;

import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskState;
import java.util.List;

/** What an adviser sees during {@link IAdviser#advise}: the space, the time, and its own tasks. */
public interface AdviserContext {

    Space space();

    long nowNanos();

    /** This adviser's tasks that are committed and have not ended yet, oldest first. */
    List<Task> activeTasks();

    /**
     * The state of the most recent proposal of this task instance by this adviser, or
     * {@link TaskState#UNKNOWN} if it was never proposed (or was forgotten: only the last 64 outcomes are kept).
     */
    TaskState stateOf(Task task);
}
