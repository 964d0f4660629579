package edu.robotics.framework.motion;

import edu.robotics.framework.Resource;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import java.util.Set;

/** Stops the base and finishes at once. Holding the drive, it also preempts lower-priority driving. */
public final class StopTask implements Task {

    @Override
    public Set<Resource> requirements() {
        return Set.of(Resource.DRIVE);
    }

    @Override
    public void start(TaskContext context) {
        context.actuator(Resource.DRIVE, DriveActuator.class).stop();
    }

    @Override
    public boolean finished(TaskContext context) {
        return true;
    }

    @Override
    public String name() {
        return "stop";
    }
}
