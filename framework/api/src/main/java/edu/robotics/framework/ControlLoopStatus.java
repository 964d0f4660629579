package edu.robotics.framework;

import java.time.Duration;

/** Health of the control loop, read by drivers to tie their keep-alive to it. Thread-safe. */
public interface ControlLoopStatus {

    /** Clock time at which the last control cycle completed, or {@link Long#MIN_VALUE} before the first. */
    long lastCycleNanos();

    /** Number of completed cycles. */
    long cycles();

    /** Whether the loop is running and completed a cycle within {@code maxAge} of {@code nowNanos}. */
    default boolean healthy(long nowNanos, Duration maxAge) {
        long last = lastCycleNanos();
        return last != Long.MIN_VALUE && nowNanos - last <= maxAge.toNanos();
    }
}
