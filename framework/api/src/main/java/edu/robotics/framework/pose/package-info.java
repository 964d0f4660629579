/**
 * Where the robot was when something was measured: {@link edu.robotics.framework.pose.PoseHistory}
 * (odometry interpolated at a time, corrected into the map frame when a
 * {@link edu.robotics.framework.pose.Localiser} runs).
 */
package edu.robotics.framework.pose;
