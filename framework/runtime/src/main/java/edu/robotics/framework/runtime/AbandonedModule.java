package edu.robotics.framework.runtime;

/**
 * A module the framework gave up on because a call into it did not return within its bound (its
 * constructor, configure, activate or deactivate): it is no part of the system any more, but its
 * thread is still stuck in that call. Listed until the call returns, so an operator sees what is
 * left behind (a thread, perhaps a device handle) and can decide to restart the process.
 *
 * @param name       the instance name it would have had (or had)
 * @param className  its implementation class
 * @param origin     where it came from ({@code injected from 10.0.0.5:40012}, {@code robot.conf:7})
 * @param activity   what it is stuck in: {@code constructor}, {@code configure}, {@code activate}, {@code deactivate}
 * @param stuckForMs how long ago it was abandoned, ms
 */
public record AbandonedModule(String name, String className, String origin, String activity, long stuckForMs) {
}
