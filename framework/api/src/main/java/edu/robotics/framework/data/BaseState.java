package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * The mobile base's state from its last status packet: odometric pose, measured velocities,
 * battery and stall flags. Immutable.
 *
 * @param pose          odometric pose (mm, rad)
 * @param velocityMmS   translational velocity, mm/s
 * @param turnRateRadS  rotational velocity, rad/s (counter-clockwise positive)
 * @param batteryVolts  battery voltage, V
 * @param leftStalled   left wheels stalled
 * @param rightStalled  right wheels stalled
 * @param motorsEnabled whether the motors are enabled
 * @param timeNanos     clock time the base measured this state (the P3AT: the SIP's arrival less its wire
 *                      time), for placing other measurements against the odometry
 */
public record BaseState(Pose2D pose, double velocityMmS, double turnRateRadS, double batteryVolts,
                        boolean leftStalled, boolean rightStalled, boolean motorsEnabled, long timeNanos) {

    public static final Key<BaseState> KEY = Key.of("robot/state", BaseState.class);
}
