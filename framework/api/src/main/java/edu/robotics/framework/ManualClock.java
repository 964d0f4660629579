package edu.robotics.framework;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicLong;

/**
 * A clock that moves only when told to: tests advance it explicitly and get the same result on any
 * machine. Thread-safe.
 */
public final class ManualClock implements Clock {
    private final AtomicLong now;
    private final long epochOffset;

    /** A clock at 0 ns whose epoch is 2008-07-13T00:00:00Z (the AAAI 2008 conference). */
    public ManualClock() {
        this(0L, 1_215_907_200_000_000_000L);
    }

    public ManualClock(long startNanos, long epochOffsetNanos) {
        this.now = new AtomicLong(startNanos);
        this.epochOffset = epochOffsetNanos;
    }

    @Override
    public long nanos() {
        return now.get();
    }

    @Override
    public long epochOffsetNanos() {
        return epochOffset;
    }

    /** Moves time forward; negative durations are refused because the clock is monotonic. */
    public void advance(Duration d) {
        advanceNanos(d.toNanos());
    }

    public void advanceNanos(long nanos) {
        if (nanos < 0) {
            throw new IllegalArgumentException("a monotonic clock cannot go back: " + nanos + " ns");
        }
        now.addAndGet(nanos);
    }

    /** Sets the time, which must not be earlier than now. */
    public void setNanos(long nanos) {
        long prev = now.getAndUpdate(p -> Math.max(p, nanos));
        if (nanos < prev) {
            throw new IllegalArgumentException("a monotonic clock cannot go back from " + prev + " to " + nanos);
        }
    }

    @Override
    public String toString() {
        return "manual clock at " + nanos() + " ns";
    }
}
