package edu.robotics.framework.runtime.schedule;

import edu.robotics.framework.Clock;
import java.util.function.BiConsumer;

/**
 * The runtime's source of threads and time. {@link ThreadScheduler} gives every strand its own
 * thread on the system clock; {@link ManualScheduler} runs everything on the calling thread against
 * a manual clock, so whole systems can be stepped deterministically in tests.
 */
public interface Scheduler extends AutoCloseable {

    Clock clock();

    /** Creates a serial executor: actions on one strand never run concurrently. */
    Strand strand(String name);

    /**
     * A strand whose thread (if it has one) belongs to {@code group}, so that threads started by the
     * code it runs join that group too (how the runtime sees a module's own threads).
     */
    default Strand strand(String name, ThreadGroup group) {
        return strand(name);
    }

    /**
     * Who hears of a throwable that escaped an action on a strand of this scheduler (the name of the
     * strand, the throwable): the runtime contains module failures itself, so anything arriving here
     * failed in framework code. Without a handler it is logged. A manual scheduler lets it propagate
     * to the test that runs the actions.
     */
    default void onUncaught(BiConsumer<String, Throwable> handler) {
    }

    /** Blocks the calling (worker) thread until the clock reaches {@code nanos}. */
    void sleepUntil(long nanos) throws InterruptedException;

    /** Whether this is a manual, single-threaded scheduler (no watchdog, inline calls). */
    boolean isManual();

    /** Stops every strand. */
    @Override
    void close();
}
