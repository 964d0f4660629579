package edu.robotics.framework.task;

import edu.robotics.framework.Resource;
import edu.robotics.framework.Space;
import org.slf4j.Logger;

/**
 * What a running task sees: the space (posting as the adviser that proposed it), the time,
 * the actuators of the resources it declared, and active sensors.
 */
public interface TaskContext {

    /** The space; posts are stamped with the proposing adviser's name. */
    Space space();

    /** Clock time of the current control cycle. */
    long nowNanos();

    /**
     * The actuator for a resource the committed task declared in {@link Task#requirements()}.
     *
     * @throws IllegalStateException if the task did not declare the resource, or no module provides it
     */
    <A> A actuator(Resource resource, Class<A> type);

    /** Asks the active sensor with this module name to take one reading and post it. */
    SensingRequest requestSensing(String sensorName);

    Logger logger();
}
