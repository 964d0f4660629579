package edu.robotics.framework.testkit;

import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;

/**
 * A drive for tests: it keeps the commanded velocity and turn rate (clamped to its limits) and moves
 * its pose by them when the test calls {@link #move} (a differential drive, turning first, then
 * driving along the new heading; no slip). Give it to a {@link TestSystem} as the drive actuator and
 * post its pose as the robot's.
 */
public final class SimulatedDrive implements DriveActuator {
    private final DriveLimits limits;
    private volatile Pose2D pose = Pose2D.ORIGIN;
    private volatile double v;
    private volatile double w;

    /** A drive with these limits, at the origin, standing still. */
    public SimulatedDrive(DriveLimits limits) {
        this.limits = limits;
    }

    @Override
    public void setVelocity(double velocityMmS, double turnRateRadS) {
        v = limits.clampVelocity(velocityMmS);
        w = limits.clampTurnRate(turnRateRadS);
    }

    @Override
    public void stop() {
        v = 0;
        w = 0;
    }

    @Override
    public DriveLimits limits() {
        return limits;
    }

    /** Moves the pose by the commanded velocities over {@code dt} seconds; returns the new pose. */
    public Pose2D move(double dt) {
        double h = pose.headingRad() + w * dt;
        pose = new Pose2D(pose.xMm() + v * Math.cos(h) * dt, pose.yMm() + v * Math.sin(h) * dt, h);
        return pose;
    }

    public Pose2D pose() {
        return pose;
    }

    /** The commanded velocity, mm/s. */
    public double velocity() {
        return v;
    }

    /** The commanded turn rate, rad/s. */
    public double turnRate() {
        return w;
    }
}
