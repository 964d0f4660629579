package edu.robotics.framework.motion;

import edu.robotics.framework.Resource;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.pose.PoseHistory;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import java.util.Optional;
import java.util.Set;

/**
 * Drives to a point in the robot's fixed frame: the odometry's ({@link Pose2D#ROBOT_POSE}, {@code world}),
 * or the {@code map} frame when a localiser corrects it ({@link PoseHistory#current}): turns in place while the
 * target is far off the heading, otherwise drives with a speed that ramps down near the goal and a
 * proportional heading correction. Finished when within the arrival tolerance; stops the base when
 * it ends. Without a pose it holds still.
 */
public final class DriveToPointTask implements Task {
    private static final double HEADING_GAIN_PER_S = 1.5;
    private static final double TURN_IN_PLACE_RAD = Math.toRadians(35);
    private static final double SLOWDOWN_MM = 600;
    private static final double MIN_SPEED_MM_S = 60;

    private final double xMm;
    private final double yMm;
    private final double toleranceMm;
    private final double speedMmS;
    private boolean arrived;

    /**
     * @param xMm         target x, world, mm
     * @param yMm         target y, world, mm
     * @param toleranceMm arrival tolerance, mm
     * @param speedMmS    cruise speed, mm/s (also limited by the drive's own limits)
     */
    public DriveToPointTask(double xMm, double yMm, double toleranceMm, double speedMmS) {
        if (!Double.isFinite(xMm) || !Double.isFinite(yMm) || !(toleranceMm > 0) || !(speedMmS > 0)) {
            throw new IllegalArgumentException("finite target, positive tolerance and speed needed");
        }
        this.xMm = xMm;
        this.yMm = yMm;
        this.toleranceMm = toleranceMm;
        this.speedMmS = speedMmS;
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
        Optional<Pose2D> maybePose = PoseHistory.current(context.space());
        if (maybePose.isEmpty()) {
            drive.stop();
            return;
        }
        Pose2D pose = maybePose.get();
        double dx = xMm - pose.xMm();
        double dy = yMm - pose.yMm();
        double distance = Math.hypot(dx, dy);
        if (distance <= toleranceMm) {
            arrived = true;
            drive.stop();
            return;
        }
        double error = Pose2D.normalizeAngle(Math.atan2(dy, dx) - pose.headingRad());
        DriveLimits limits = drive.limits();
        double w = limits.clampTurnRate(HEADING_GAIN_PER_S * error);
        if (Math.abs(error) > TURN_IN_PLACE_RAD) {
            drive.setVelocity(0, w);
            return;
        }
        double cruise = Math.min(speedMmS, limits.maxVelocityMmS());
        double v = Math.max(MIN_SPEED_MM_S, cruise * Math.min(1.0, distance / SLOWDOWN_MM));
        // slow down while the heading error is still large, so the path does not overshoot sideways
        v *= Math.cos(error);
        drive.setVelocity(Math.min(v, cruise), w);
    }

    @Override
    public boolean finished(TaskContext context) {
        return arrived;
    }

    @Override
    public void end(TaskContext context, boolean interrupted) {
        context.actuator(Resource.DRIVE, DriveActuator.class).stop();
    }

    public double targetXMm() {
        return xMm;
    }

    public double targetYMm() {
        return yMm;
    }

    @Override
    public String name() {
        return String.format(java.util.Locale.ROOT, "driveTo(%.0f, %.0f mm)", xMm, yMm);
    }
}
