package edu.robotics.live;

import java.time.Duration;
import java.util.function.BooleanSupplier;

/**
 * Waiting in tests for what other threads and processes do (viewers, the server's event loop),
 * re-checking every 10 ms: these announce nothing to {@code Eventually}. The deadline only turns a
 * broken test into a failure with a message.
 */
final class Wait {
    private Wait() {
    }

    static void until(BooleanSupplier condition, Duration timeout, String what) throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() - deadline > 0) {
                throw new AssertionError("timed out after " + timeout.toSeconds() + " s waiting for " + what);
            }
            Thread.sleep(10);
        }
    }
}
