package edu.robotics.framework;

import java.time.Duration;

/**
 * All timing in the framework goes through a clock: the system clock in production, a
 * {@link ManualClock} in tests, so tests advance time instead of sleeping.
 */
public interface Clock {

    /** Monotonic time in nanoseconds from an arbitrary origin. */
    long nanos();

    /** Wall-clock time of {@link #nanos()} = 0, in nanoseconds since the Unix epoch (for recordings). */
    long epochOffsetNanos();

    /** Wall-clock time now, nanoseconds since the Unix epoch. */
    default long epochNanos() {
        return epochOffsetNanos() + nanos();
    }

    /** Nanoseconds elapsed since an earlier {@link #nanos()} reading. */
    default Duration since(long earlierNanos) {
        return Duration.ofNanos(nanos() - earlierNanos);
    }

    /** The system clock: {@link System#nanoTime()}, anchored to the wall clock at class load. */
    static Clock system() {
        return SystemClock.INSTANCE;
    }
}
