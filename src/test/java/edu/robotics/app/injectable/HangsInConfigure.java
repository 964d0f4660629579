package edu.robotics.app.injectable;

import edu.robotics.framework.ISensor;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.SensorSchedule;

/**
 * A hostile sensor for the stop-path tests: its configure() logs {@code configure entered} and then
 * never returns, whatever the framework does (it ignores interrupts). Framework API only, so it can
 * be packed into a module jar and injected.
 */
public class HangsInConfigure implements ISensor {

    @Override
    public void configure(ModuleContext context) {
        context.logger().info("configure entered");
        while (true) {
            // an interrupt ends the park: hostile, it clears the flag (or the loop would spin) and parks again
            java.util.concurrent.locks.LockSupport.park();
            Thread.interrupted();
        }
    }

    @Override
    public SensorSchedule schedule() {
        return SensorSchedule.atRate(1);
    }

    @Override
    public void sense() {
        // never configured
    }
}
