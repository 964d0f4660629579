package edu.robotics.framework.motion;

import edu.robotics.framework.Resource;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.pose.PoseHistory;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import java.util.Optional;
import java.util.Set;

/**
 * Turns in place to a heading in the robot's fixed frame (the odometry's {@code world}, or {@code map} when a
 * localiser corrects it: {@link PoseHistory#current}); finished
 * within a tolerance. A proportional controller with a minimum turn rate to overcome friction.
 */
public final class TurnToHeadingTask implements Task {
    private static final double GAIN_PER_S = 1.5;
    private static final double MIN_TURN_RAD_S = 0.1;

    private final double headingRad;
    private final double toleranceRad;
    private final double maxTurnRateRadS;
    private boolean arrived;

    /**
     * @param headingRad      target heading, world frame
     * @param toleranceRad    arrival tolerance
     * @param maxTurnRateRadS turn-rate cap (also limited by the drive's own limits)
     */
    public TurnToHeadingTask(double headingRad, double toleranceRad, double maxTurnRateRadS) {
        if (!(toleranceRad > 0) || !(maxTurnRateRadS > 0)) {
            throw new IllegalArgumentException("tolerance and turn rate must be positive");
        }
        this.headingRad = Pose2D.normalizeAngle(headingRad);
        this.toleranceRad = toleranceRad;
        this.maxTurnRateRadS = maxTurnRateRadS;
    }

    @Override
    public Set<Resource> requirements() {
        return Set.of(Resource.DRIVE);
    }

    @Override
    public void start(TaskContext context) {
        arrived = false;
    }

    @Override
    public void step(TaskContext context) {
        DriveActuator drive = context.actuator(Resource.DRIVE, DriveActuator.class);
        Optional<Pose2D> pose = PoseHistory.current(context.space());
        if (pose.isEmpty()) {
            drive.stop();
            return;
        }
        double error = Pose2D.normalizeAngle(headingRad - pose.get().headingRad());
        if (Math.abs(error) <= toleranceRad) {
            arrived = true;
            drive.stop();
            return;
        }
        double w = GAIN_PER_S * error;
        w = Math.copySign(Math.max(MIN_TURN_RAD_S, Math.min(maxTurnRateRadS, Math.abs(w))), error);
        drive.setVelocity(0, w);
    }

    @Override
    public boolean finished(TaskContext context) {
        return arrived;
    }

    @Override
    public void end(TaskContext context, boolean interrupted) {
        context.actuator(Resource.DRIVE, DriveActuator.class).stop();
    }

    @Override
    public String name() {
        return String.format(java.util.Locale.ROOT, "turnTo(%.1f deg)", Math.toDegrees(headingRad));
    }
}
