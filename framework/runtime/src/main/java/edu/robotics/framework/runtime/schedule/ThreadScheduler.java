package edu.robotics.framework.runtime.schedule;

import edu.robotics.framework.Clock;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BiConsumer;

/** Production scheduler: a dedicated thread per strand, timed by the system clock. */
public final class ThreadScheduler implements Scheduler {
    private final Clock clock = Clock.system();
    /** Longest {@link #close()} waits, in all, for strand threads to end. */
    private static final Duration CLOSE_WAIT = Duration.ofMillis(200);

    private final List<ThreadStrand> strands = new CopyOnWriteArrayList<>();
    private volatile BiConsumer<String, Throwable> uncaught;

    @Override
    public Clock clock() {
        return clock;
    }

    @Override
    public Strand strand(String name) {
        return strand(name, null);
    }

    @Override
    public Strand strand(String name, ThreadGroup group) {
        ThreadStrand s = new ThreadStrand(name, clock, group, this::uncaught);
        strands.add(s);
        return s;
    }

    @Override
    public void onUncaught(BiConsumer<String, Throwable> handler) {
        uncaught = handler;
    }

    private void uncaught(String strand, Throwable t) {
        BiConsumer<String, Throwable> h = uncaught;
        if (h != null) {
            h.accept(strand, t);
        }
    }

    @Override
    public void sleepUntil(long nanos) throws InterruptedException {
        long remaining;
        while ((remaining = nanos - clock.nanos()) > 0) {
            LockSupport.parkNanos(this, remaining);
            if (Thread.interrupted()) {
                throw new InterruptedException();
            }
        }
    }

    @Override
    public boolean isManual() {
        return false;
    }

    /** Stops every strand, waiting {@link #CLOSE_WAIT} in all (not each) for their threads: a blocked one is left. */
    @Override
    public void close() {
        for (ThreadStrand s : strands) {
            s.requestShutdown();
        }
        long deadline = System.nanoTime() + CLOSE_WAIT.toNanos();
        for (ThreadStrand s : strands) {
            s.awaitEnd(deadline);
        }
        strands.clear();
    }
}
