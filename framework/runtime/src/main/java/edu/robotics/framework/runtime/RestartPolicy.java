package edu.robotics.framework.runtime;

import java.time.Duration;
import java.util.Optional;

/**
 * When a module or a worker that threw is restarted, and when a module is given up: the back-off
 * doubles from 100 ms to 10 s with every failure in a row; after {@code runtime.restart_limit}
 * failures in a row a module is marked FAILED. A failure after a healthy run starts a new series: the
 * run since the restart must have lasted {@link #HEALTHY_RUN_MIN} and {@link #HEALTHY_RUN_BACKOFFS}
 * times the last back-off, whichever is longer, so a thing that fails rarely restarts quickly again
 * and one that fails as soon as it runs keeps backing off. (The run is measured from the end of the
 * last back-off: restarts follow it at once.) One per module or worker, used on one thread only.
 */
final class RestartPolicy {
    static final Duration FIRST_BACKOFF = Duration.ofMillis(100);
    static final Duration MAX_BACKOFF = Duration.ofSeconds(10);
    /** A run at least this long (and {@link #HEALTHY_RUN_BACKOFFS} back-offs) was healthy. */
    static final Duration HEALTHY_RUN_MIN = Duration.ofSeconds(5);
    /** A run at least this many times the last back-off (and {@link #HEALTHY_RUN_MIN}) was healthy. */
    static final int HEALTHY_RUN_BACKOFFS = 4;

    private final int limit;
    private int consecutive;
    private long lastFailureNanos;
    private long lastBackoffNanos;

    /** @param limit restarts after failures in a row before giving up */
    RestartPolicy(int limit) {
        this.limit = limit;
    }

    /**
     * Records a failure at clock time {@code now}.
     *
     * @return how long to wait before the restart, or empty to give the module up
     */
    Optional<Duration> onFailure(long now) {
        if (consecutive > 0 && now - (lastFailureNanos + lastBackoffNanos) >= healthyRunNanos()) {
            consecutive = 0;
        }
        lastFailureNanos = now;
        consecutive++;
        if (consecutive > limit) {
            return Optional.empty();
        }
        long ms = Math.min(MAX_BACKOFF.toMillis(), FIRST_BACKOFF.toMillis() << Math.min(20, consecutive - 1));
        lastBackoffNanos = ms * 1_000_000L;
        return Optional.of(Duration.ofMillis(ms));
    }

    /** How long a run after the last back-off must last to count as healthy. */
    long healthyRunNanos() {
        return Math.max(HEALTHY_RUN_MIN.toNanos(), HEALTHY_RUN_BACKOFFS * lastBackoffNanos);
    }

    /** Failures in the current series. */
    int consecutiveFailures() {
        return consecutive;
    }

    int limit() {
        return limit;
    }
}
