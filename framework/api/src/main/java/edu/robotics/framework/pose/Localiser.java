package edu.robotics.framework.pose;

import edu.robotics.framework.ISensor;

/**
 * A sensor that corrects the odometry and posts {@link edu.robotics.framework.data.LocalisedPose}s: a
 * system with one has a {@code map} frame above the odometry's ({@code map -> odom -> base_link}).
 * Tools that name frames (the flight recorder) ask the configuration for such a module before the
 * first post arrives; nothing else depends on it.
 */
public interface Localiser extends ISensor {
}
