package edu.robotics.framework.runtime.schedule;

/**
 * An action due at a clock time, ordered by time and then by the order it was scheduled in (so two
 * actions due at the same instant run first come, first served). Cancelling only marks it; the
 * scheduler skips it when it falls due.
 */
final class TimedAction implements Comparable<TimedAction>, Strand.Cancellable {
    final long at;
    final long seq;
    final Runnable action;
    volatile boolean cancelled;

    TimedAction(long at, long seq, Runnable action) {
        this.at = at;
        this.seq = seq;
        this.action = action;
    }

    @Override
    public int compareTo(TimedAction o) {
        int c = Long.compare(at, o.at);
        return c != 0 ? c : Long.compare(seq, o.seq);
    }

    @Override
    public void cancel() {
        cancelled = true;
    }
}
