package edu.robotics.app.injectable;

import edu.robotics.framework.ISensor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.SensorSchedule;

/**
 * A sensor for the injection client tests: posts a counter under {@code beacon/count} at
 * {@code rate_hz}. It uses the framework API only, so the tests can pack its class file into a
 * module jar that loads in a class loader of its own.
 */
public class BeaconSensor implements ISensor {
    public static final Key<Long> COUNT = Key.of("beacon/count", Long.class);

    private ModuleContext context;
    private long count;

    @Override
    public void declareParameters(ParameterDeclarations p) {
        p.realAbove("rate_hz", 20, 0, 1000, "how often to post, Hz");
    }

    @Override
    public void configure(ModuleContext context) {
        this.context = context;
    }

    @Override
    public SensorSchedule schedule() {
        return SensorSchedule.atRate(context.parameters().real("rate_hz"));
    }

    @Override
    public void sense() {
        context.space().post(COUNT, ++count);
    }
}
