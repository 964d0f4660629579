package edu.robotics.app.injectable;

import edu.robotics.framework.ISensor;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.SensorSchedule;

/**
 * A hostile sensor for the stop-path tests: its first sense() logs {@code sense entered} and then
 * never returns (it ignores interrupts), so removing it waits on a module stuck in a callback.
 * Framework API only, so it can be packed into a module jar and injected.
 */
public class HangsInSense implements ISensor {
    private ModuleContext context;

    @Override
    public void configure(ModuleContext context) {
        this.context = context;
    }

    @Override
    public SensorSchedule schedule() {
        return SensorSchedule.atRate(10);
    }

    @Override
    public void sense() {
        context.logger().info("sense entered");
        while (true) {
            // an interrupt ends the park: hostile, it clears the flag (or the loop would spin) and parks again
            java.util.concurrent.locks.LockSupport.park();
            Thread.interrupted();
        }
    }
}
