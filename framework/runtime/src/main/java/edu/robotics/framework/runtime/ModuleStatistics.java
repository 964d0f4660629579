package edu.robotics.framework.runtime;

import java.util.concurrent.atomic.AtomicLong;

/**
 * The counters of one module, for the status line, the health posts and module listings: callbacks,
 * sense calls, failures, restarts, the last error and the recent rate. Counted on the module's
 * strand, read from any thread.
 */
final class ModuleStatistics {
    private final AtomicLong callbacks = new AtomicLong();
    private final AtomicLong senses = new AtomicLong();
    private final AtomicLong failures = new AtomicLong();
    private final AtomicLong restarts = new AtomicLong();
    private volatile String lastError = "";
    // the rate window is sampled by the status reporter's strand only
    private long rateWindowStart;
    private long rateWindowSenses;
    private long rateWindowCallbacks;
    private volatile double recentRateHz;
    private volatile double recentCpuPercent = Double.NaN;

    void countCallback() {
        callbacks.incrementAndGet();
    }

    void countSense() {
        senses.incrementAndGet();
    }

    /** Counts a failure in {@code what}; returns the number of failures so far. */
    long countFailure(String what, Throwable t) {
        lastError = what + ": " + t;
        return failures.incrementAndGet();
    }

    void countRestart() {
        restarts.incrementAndGet();
    }

    long callbacks() {
        return callbacks.get();
    }

    long senses() {
        return senses.get();
    }

    long failures() {
        return failures.get();
    }

    long restarts() {
        return restarts.get();
    }

    String lastError() {
        return lastError;
    }

    /**
     * Sense calls (callbacks for a module that has never sensed) per second since the previous call of
     * this method. Each counter is differenced against its own value at the window's start: a sensor
     * whose first sense() falls in this window (the LMS200 once streaming starts) is rated by its sense
     * calls from zero, not by its sense count minus the callback count the window began with, which
     * gave the negative rate of the first status line after streaming started.
     */
    double sampleRate(long now) {
        long s = senses.get();
        long c = callbacks.get();
        if (rateWindowStart != 0 && now > rateWindowStart) {
            long events = s > 0 ? s - rateWindowSenses : c - rateWindowCallbacks;
            recentRateHz = events * 1e9 / (now - rateWindowStart);
        }
        rateWindowStart = now;
        rateWindowSenses = s;
        rateWindowCallbacks = c;
        return recentRateHz;
    }

    /** The module's CPU share (percent of one core) over the last status interval, or NaN (set by the status reporter). */
    void setRecentCpuPercent(double percent) {
        recentCpuPercent = percent;
    }

    /** The CPU share from the last status interval, percent of one core; NaN when not measured. */
    double recentCpuPercent() {
        return recentCpuPercent;
    }

    /** The rate from the last {@link #sampleRate} call. */
    double recentRateHz() {
        return recentRateHz;
    }
}
