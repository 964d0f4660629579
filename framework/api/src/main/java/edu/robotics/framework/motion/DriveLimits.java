package edu.robotics.framework.motion;

/**
 * Velocity limits of a drive.
 *
 * @param maxVelocityMmS  largest translational speed, mm/s
 * @param maxTurnRateRadS largest rotational speed, rad/s
 */
public record DriveLimits(double maxVelocityMmS, double maxTurnRateRadS) {

    public DriveLimits {
        if (!(maxVelocityMmS > 0) || !(maxTurnRateRadS > 0)) {
            throw new IllegalArgumentException("limits must be positive");
        }
    }

    public double clampVelocity(double v) {
        return Math.max(-maxVelocityMmS, Math.min(maxVelocityMmS, v));
    }

    public double clampTurnRate(double w) {
        return Math.max(-maxTurnRateRadS, Math.min(maxTurnRateRadS, w));
    }
}
