/**
 * Simulated worlds for tests and benchmarks that need a moving robot with a known truth: a laser that
 * scans while the robot moves ({@link edu.robotics.framework.testkit.world.MovingLaserSimulator}) and a
 * driven tour with a wheel odometry that errs in known ways ({@link edu.robotics.framework.testkit.world.DrivenRun}).
 */
package edu.robotics.framework.testkit.world;
