package edu.robotics.framework.runtime.schedule;

import edu.robotics.framework.Clock;

/**
 * The runtime's source of threads and time. {@link ThreadScheduler} gives every strand its own
 * thread on the system clock; {@link ManualScheduler} runs everything on the calling thread against
 * a manual clock, so whole systems can be stepped deterministically in tests.
 */
public interface Scheduler extends AutoCloseable {

    Clock clock();

    /** Creates a serial executor: actions on one strand never run concurrently. */
    Strand strand(String name);

    /** Blocks the calling (worker) thread until the clock reaches {@code nanos}. */
    void sleepUntil(long nanos) throws InterruptedException;

    /** Whether this is a manual, single-threaded scheduler (no watchdog, inline calls). */
    boolean isManual();

    /** Stops every strand. */
    @Override
    void close();
}
