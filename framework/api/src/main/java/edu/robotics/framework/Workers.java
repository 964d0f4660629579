package edu.robotics.framework;

import java.time.Duration;

/**
 * Framework-owned background threads for work that blocks (reading a serial port). A worker runs
 * until it returns or its owner closes; when it throws, the failure is reported with the owner's
 * name and the worker is started again after a back-off that doubles up to a bound. A worker runs
 * concurrently with its module's callbacks: hand results over with {@link ModuleContext#execute}
 * or immutable values.
 */
public interface Workers {

    /** Starts a named worker thread. */
    WorkerHandle start(String name, Worker worker);

    /** The code a worker thread runs. */
    @FunctionalInterface
    interface Worker {
        void run(WorkerControl control) throws Exception;
    }

    /** What a running worker can ask of the runtime. */
    interface WorkerControl {
        /** True once the owner is closing: return promptly. Also reflected by thread interruption. */
        boolean stopRequested();

        /** Waits up to {@code d} (on the clock), returning early when a stop is requested. */
        void pause(Duration d) throws InterruptedException;
    }

    /** A started worker. */
    interface WorkerHandle {
        /** Requests a stop, interrupts the thread and waits up to {@code timeout} for it to end. */
        boolean stop(Duration timeout);

        /** Number of times the worker failed and was restarted. */
        long restarts();

        boolean isRunning();
    }
}
