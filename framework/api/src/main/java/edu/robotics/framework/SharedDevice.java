package edu.robotics.framework;

/**
 * A device that the runtime manages on behalf of the modules that share it. The runtime calls
 * {@link #systemActive()} once every module is active (motors may be enabled), then
 * {@link #systemStopping()} first thing at shutdown (stop the motors), then {@link #close()}.
 */
public interface SharedDevice extends AutoCloseable {

    /** The whole system is active. Default: nothing. */
    default void systemActive() throws Exception {
    }

    /** Shutdown has begun; stop all motion now. Must not block for long. Default: nothing. */
    default void systemStopping() throws Exception {
    }

    @Override
    void close() throws Exception;
}
