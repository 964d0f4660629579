package edu.robotics.framework.motion;

import edu.robotics.framework.Resource;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import java.time.Duration;
import java.util.Set;

/** Drives at fixed translational and rotational velocity for a duration, then stops. */
public final class DriveForTask implements Task {
    private final double velocityMmS;
    private final double turnRateRadS;
    private final long durationNanos;
    private long startNanos;

    public DriveForTask(double velocityMmS, double turnRateRadS, Duration duration) {
        if (!Double.isFinite(velocityMmS) || !Double.isFinite(turnRateRadS) || duration.isNegative()) {
            throw new IllegalArgumentException("finite velocities and a non-negative duration needed");
        }
        this.velocityMmS = velocityMmS;
        this.turnRateRadS = turnRateRadS;
        this.durationNanos = duration.toNanos();
    }

    @Override
    public Set<Resource> requirements() {
        return Set.of(Resource.DRIVE);
    }

    @Override
    public void start(TaskContext context) {
        startNanos = context.nowNanos();
    }

    @Override
    public void step(TaskContext context) {
        // re-sent every cycle: the drive's command timeout stops the base if the loop stalls
        context.actuator(Resource.DRIVE, DriveActuator.class).setVelocity(velocityMmS, turnRateRadS);
    }

    @Override
    public boolean finished(TaskContext context) {
        return context.nowNanos() - startNanos >= durationNanos;
    }

    @Override
    public void end(TaskContext context, boolean interrupted) {
        context.actuator(Resource.DRIVE, DriveActuator.class).stop();
    }

    @Override
    public String name() {
        return String.format(java.util.Locale.ROOT, "driveFor(%.0f mm/s, %.2f rad/s, %d ms)",
                velocityMmS, turnRateRadS, durationNanos / 1_000_000);
    }
}
