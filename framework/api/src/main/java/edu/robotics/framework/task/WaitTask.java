package edu.robotics.framework.task;

import java.time.Duration;

/** Does nothing for a duration of clock time. */
public final class WaitTask implements Task {
    private final long durationNanos;
    private long startNanos;

    public WaitTask(Duration duration) {
        if (duration.isNegative()) {
            throw new IllegalArgumentException("negative wait: " + duration);
        }
        this.durationNanos = duration.toNanos();
    }

    @Override
    public void start(TaskContext context) {
        startNanos = context.nowNanos();
    }

    @Override
    public boolean finished(TaskContext context) {
        return context.nowNanos() - startNanos >= durationNanos;
    }

    @Override
    public String name() {
        return "wait(" + durationNanos / 1_000_000 + " ms)";
    }
}
