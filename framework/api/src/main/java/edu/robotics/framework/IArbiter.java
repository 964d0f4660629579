package edu.robotics.framework;

import edu.robotics.framework.task.ActiveTask;
import edu.robotics.framework.task.Decision;
import edu.robotics.framework.task.Proposal;
import java.util.List;

/**
 * Receives every task the advisers emitted in a control cycle and decides what is committed into
 * action, and which running tasks that displaces. It may read the space. Runs on its own thread.
 */
public interface IArbiter extends IModule {

    /**
     * Decides on this cycle's proposals.
     *
     * @param proposals every proposal of this cycle, in adviser order (configuration order)
     * @param running   the committed tasks that have not ended, oldest first
     * @param space     the collaboration space, read-only use expected
     * @return what to commit, reject and interrupt; every proposal should appear as committed or rejected
     */
    Decision arbitrate(List<Proposal> proposals, List<ActiveTask> running, Space space) throws Exception;
}
