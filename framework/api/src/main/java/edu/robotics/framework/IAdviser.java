package edu.robotics.framework;

import edu.robotics.framework.task.Plan;
import java.util.Set;

/**
 * Reads the collaboration space and emits a plan: tasks composed from the framework's built-in task
 * types or written fresh. Called by the control loop every cycle and, in addition, soon after any
 * of {@link #watchedKeys()} is posted. Runs on the adviser's own thread.
 */
public interface IAdviser extends IModule {

    /** Keys whose posts should trigger an extra control cycle (event-react). Read after configure. */
    default Set<Key<?>> watchedKeys() {
        return Set.of();
    }

    /**
     * Returns the tasks this adviser proposes now, or {@link Plan#none()}. Proposing a task instance
     * that is already committed and running is a no-op; use {@link AdviserContext#activeTasks()} to
     * see what of yours is running.
     */
    Plan advise(AdviserContext context) throws Exception;
}
