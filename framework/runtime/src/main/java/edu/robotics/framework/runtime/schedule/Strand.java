package edu.robotics.framework.runtime.schedule;

import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;

/**
 * A serial executor: every action given to one strand runs alone, in order. Each module runs on
 * its own strand, which is how module authors get away without locks.
 */
public interface Strand {

    String name();

    /** Queues an action (FIFO). Thread-safe. */
    void execute(Runnable action);

    /** Runs an action once the clock reaches {@code atNanos}. Thread-safe. */
    Cancellable schedule(long atNanos, Runnable action);

    /**
     * Runs {@code task} on this strand and waits for its result at most {@code bound}. On the strand's
     * own thread it runs directly.
     *
     * @throws StrandBlockedException if the strand did not finish within the bound (the task may still run
     *                                later), or is shut down
     * @throws Exception              whatever the task threw
     */
    <T> T call(Callable<T> task, Duration bound) throws Exception;

    /**
     * Queues {@code task} and returns at once with its future result: the caller decides how long to
     * wait, and can tell later whether the call is still in flight. On the strand's own thread (and
     * on a manual scheduler) it runs directly.
     */
    <T> CompletableFuture<T> submit(Callable<T> task);

    /** Whether {@code t} is this strand's own thread (a manual strand has none). */
    default boolean runsOn(Thread t) {
        return false;
    }

    /** Clock time at which the action now running began, or {@link Long#MIN_VALUE} when idle. */
    long busySinceNanos();

    /**
     * The id of the thread that runs this strand's actions ({@link Thread#getId()}), for CPU-time
     * accounting; negative when the strand has no thread of its own (a manual scheduler).
     */
    default long threadId() {
        return -1;
    }

    /** Stops accepting actions and ends the thread, waiting at most {@code timeout}. */
    void shutdown(Duration timeout);

    /** A scheduled action that can be cancelled. */
    interface Cancellable {
        void cancel();
    }
}
