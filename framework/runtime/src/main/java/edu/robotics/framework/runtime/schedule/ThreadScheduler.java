package edu.robotics.framework.runtime.schedule;

import edu.robotics.framework.Clock;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.locks.LockSupport;

/** Production scheduler: a dedicated thread per strand, timed by the system clock. */
public final class ThreadScheduler implements Scheduler {
    private final Clock clock = Clock.system();
    private final List<ThreadStrand> strands = new CopyOnWriteArrayList<>();

    @Override
    public Clock clock() {
        return clock;
    }

    @Override
    public Strand strand(String name) {
        ThreadStrand s = new ThreadStrand(name, clock);
        strands.add(s);
        return s;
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

    @Override
    public void close() {
        for (ThreadStrand s : strands) {
            s.shutdown(Duration.ofMillis(200));
        }
        strands.clear();
    }
}
