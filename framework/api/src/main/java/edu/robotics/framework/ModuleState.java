package edu.robotics.framework;

/**
 * Where a module is in its life, as the runtime tracks it. Transitions follow the managed-node idea
 * of ROS 2: {@code LOADED -> CONFIGURED -> ACTIVE -> INACTIVE -> CLOSED}, with {@code FAILED}
 * reachable from any state.
 */
public enum ModuleState {
    /** Instantiated from its class; parameters not yet applied, no resources held. */
    LOADED,
    /** {@link IModule#configure} succeeded: parameters validated, devices opened, nothing running. */
    CONFIGURED,
    /** {@link IModule#activate} succeeded: the runtime drives the module (rates, listeners, control loop). */
    ACTIVE,
    /** A callback threw and the runtime is waiting out a back-off before restarting the module. */
    RESTARTING,
    /** {@link IModule#deactivate} ran: callbacks stopped, actuators stopped; may be activated again. */
    INACTIVE,
    /** {@link IModule#close} ran: every resource released; the module will not run again. */
    CLOSED,
    /**
     * The module gave up: configure or activate threw, or it exhausted its restarts. It receives no
     * more callbacks; the rest of the system runs on.
     */
    FAILED
}
