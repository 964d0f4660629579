package edu.robotics.framework.task;

/** Asks an active sensor for one reading and finishes when the sensor has posted it. */
public final class SenseTask implements Task {
    private final String sensorName;
    private SensingRequest request;

    public SenseTask(String sensorName) {
        this.sensorName = sensorName;
    }

    @Override
    public void start(TaskContext context) {
        request = context.requestSensing(sensorName);
    }

    @Override
    public boolean finished(TaskContext context) {
        if (request.done() && request.failed()) {
            throw new IllegalStateException("active sensor " + sensorName + " failed: " + request.failure());
        }
        return request.done();
    }

    @Override
    public String name() {
        return "sense(" + sensorName + ")";
    }
}
