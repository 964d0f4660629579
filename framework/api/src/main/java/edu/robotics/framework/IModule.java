package edu.robotics.framework;

/**
 * Every part of a running system is an {@code IModule}; what it may do is fixed by its sub-type
 * ({@link ICollaborationSpace}, {@link ISensor}, {@link IAdviser}, {@link IArbiter},
 * {@link ITaskExecutor}).
 *
 * <p>The runtime calls the lifecycle methods in order, on the module's own framework thread, never
 * two at once: {@link #declareParameters}, {@link #configure}, {@link #activate}, then
 * {@link #deactivate} and {@link #close} at shutdown. A module therefore needs no locks for state
 * that only its callbacks touch. Constructors must be cheap and side-effect free: {@code --check}
 * instantiates modules to read their parameter declarations without configuring them.
 */
public interface IModule {

    /**
     * Declares every configuration parameter this module reads. Called before {@link #configure},
     * also by {@code --check}; unknown or invalid values in the configuration file are reported
     * against these declarations.
     */
    default void declareParameters(ParameterDeclarations parameters) {
    }

    /**
     * Validates parameters and opens resources (devices, files). Throw to refuse: start-up stops
     * before anything is activated and the message is reported with the module's name.
     */
    void configure(ModuleContext context) throws Exception;

    /** Starts work: after this the runtime drives the module. Motors may be enabled from here on. */
    default void activate() throws Exception {
    }

    /** Stops work: actuators this module commands must be stopped when this returns. */
    default void deactivate() throws Exception {
    }

    /**
     * Some of this module's {@linkplain ParameterDeclarations#live() live} parameters were set while
     * the system runs. Called on the module's own thread while it is active, after
     * {@link ModuleContext#parameters()} started returning the new values; a value never changes
     * during another callback. A module that copied a value in {@link #configure} copies it again
     * here. Throwing counts as a failure of the module (the new value stays). Since API 1.1.
     *
     * @param keys the full keys that changed ({@code ObjectSensor.lambda_deg})
     */
    default void parametersChanged(java.util.Set<String> keys) throws Exception {
    }

    /** Releases every resource opened in {@link #configure}. Called once, also after failures. */
    default void close() throws Exception {
    }
}
