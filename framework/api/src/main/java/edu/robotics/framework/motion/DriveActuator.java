package edu.robotics.framework.motion;

/**
 * The mobile base's velocity interface, provided under {@link edu.robotics.framework.Resource#DRIVE}
 * by the base driver (the P3AT) and used by drive tasks. Implementations are thread-safe, clamp
 * commands to {@link #limits()}, and stop the base by themselves when commands stop arriving.
 */
public interface DriveActuator {

    /** Commands translational (mm/s, forward positive) and rotational (rad/s, counter-clockwise positive) velocity. */
    void setVelocity(double velocityMmS, double turnRateRadS);

    /** Commands zero velocity. */
    void stop();

    /** The configured limits commands are clamped to. */
    DriveLimits limits();
}
