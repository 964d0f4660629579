package edu.robotics.framework.runtime.schedule;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ManualClock;
import java.time.Duration;
import java.util.PriorityQueue;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicLong;

/**
 * A deterministic scheduler for tests: time is a {@link ManualClock}, and nothing runs until the
 * test calls {@link #advance} or {@link #runUntilIdle}, which run every queued action and due timer
 * in order on the calling thread. Strands stay serial trivially. Actions may be queued from other
 * threads (driver workers); they run at the next advance.
 */
public final class ManualScheduler implements Scheduler {
    private final ManualClock clock;
    private final ConcurrentLinkedQueue<Runnable> queue = new ConcurrentLinkedQueue<>();
    private final PriorityQueue<TimedAction> timers = new PriorityQueue<>();
    private final AtomicLong sequence = new AtomicLong();
    private final Object timeMonitor = new Object();
    private volatile boolean closed;
    private int depth;
    private final Object activity = new Object();
    private long activityVersion;

    public ManualScheduler() {
        this(new ManualClock());
    }

    public ManualScheduler(ManualClock clock) {
        this.clock = clock;
    }

    @Override
    public Clock clock() {
        return clock;
    }

    public ManualClock manualClock() {
        return clock;
    }

    @Override
    public Strand strand(String name) {
        return new ManualStrand(name);
    }

    /** Runs queued actions until none is left (time does not move). */
    public void runUntilIdle() {
        depth++;
        try {
            Runnable r;
            int guard = 0;
            while ((r = queue.poll()) != null) {
                r.run();
                if (++guard > 10_000_000) {
                    throw new IllegalStateException("actions keep queueing more actions: livelock in the system under test");
                }
            }
        } finally {
            depth--;
        }
    }

    /** Moves time forward by {@code d}, running every action and timer that falls due, in time order. */
    public void advance(Duration d) {
        advanceTo(clock.nanos() + d.toNanos());
    }

    /** Moves time forward to {@code target}, running everything due on the way. */
    public void advanceTo(long target) {
        if (depth > 0) {
            throw new IllegalStateException("advance() called from inside a scheduled action");
        }
        runUntilIdle();
        while (true) {
            TimedAction next;
            synchronized (timers) {
                next = timers.peek();
                if (next == null || next.at > target) {
                    break;
                }
                timers.poll();
            }
            if (next.at > clock.nanos()) {
                setTime(next.at);
            }
            if (!next.cancelled) {
                depth++;
                try {
                    next.action.run();
                } finally {
                    depth--;
                }
            }
            runUntilIdle();
        }
        if (target > clock.nanos()) {
            setTime(target);
        }
        runUntilIdle();
    }

    /**
     * A counter that moves whenever an action or timer is queued, or {@link #noteActivity()} is
     * called: tests that wait for another thread (a driver's worker on a real link) read it, run
     * what is queued, check their condition and then {@link #awaitActivity wait for it to move}.
     */
    public long activityVersion() {
        synchronized (activity) {
            return activityVersion;
        }
    }

    /** Announces activity from outside the scheduler (the test kit calls it on every post to the space). */
    public void noteActivity() {
        synchronized (activity) {
            activityVersion++;
            activity.notifyAll();
        }
    }

    /**
     * Waits until the activity counter moves past {@code seen} or the system time reaches
     * {@code deadlineNanos} ({@link System#nanoTime()}); returns whether it moved. This is real
     * time: it is for the worker threads of real links, the manual clock does not move.
     */
    public boolean awaitActivity(long seen, long deadlineNanos) throws InterruptedException {
        synchronized (activity) {
            while (activityVersion == seen) {
                long left = deadlineNanos - System.nanoTime();
                if (left <= 0) {
                    return false;
                }
                java.util.concurrent.TimeUnit.NANOSECONDS.timedWait(activity, left);
            }
            return true;
        }
    }

    /** Clock time of the earliest pending timer, or {@link Long#MAX_VALUE}. */
    public long nextTimerNanos() {
        synchronized (timers) {
            TimedAction t = timers.peek();
            return t == null ? Long.MAX_VALUE : t.at;
        }
    }

    private void setTime(long nanos) {
        clock.setNanos(nanos);
        synchronized (timeMonitor) {
            timeMonitor.notifyAll();
        }
    }

    @Override
    public void sleepUntil(long nanos) throws InterruptedException {
        synchronized (timeMonitor) {
            while (clock.nanos() < nanos && !closed) {
                timeMonitor.wait(100);
            }
        }
    }

    @Override
    public boolean isManual() {
        return true;
    }

    @Override
    public void close() {
        closed = true;
        synchronized (timeMonitor) {
            timeMonitor.notifyAll();
        }
    }

    private final class ManualStrand implements Strand {
        private final String name;
        private volatile boolean running = true;

        ManualStrand(String name) {
            this.name = name;
        }

        @Override
        public String name() {
            return name;
        }

        @Override
        public void execute(Runnable action) {
            if (running) {
                queue.add(() -> {
                    if (running) {
                        action.run();
                    }
                });
                noteActivity();
            }
        }

        @Override
        public Cancellable schedule(long atNanos, Runnable action) {
            TimedAction t = new TimedAction(atNanos, sequence.incrementAndGet(), () -> {
                if (running) {
                    action.run();
                }
            });
            synchronized (timers) {
                timers.add(t);
            }
            return t;
        }

        @Override
        public <T> T call(Callable<T> task, Duration bound) throws Exception {
            // single-threaded: the caller is the only thread running actions, so call inline
            return task.call();
        }

        @Override
        public <T> CompletableFuture<T> submit(Callable<T> task) {
            CompletableFuture<T> result = new CompletableFuture<>();
            try {
                result.complete(task.call());
            } catch (Throwable e) {
                result.completeExceptionally(e);
            }
            return result;
        }

        @Override
        public long busySinceNanos() {
            return Long.MIN_VALUE;
        }

        @Override
        public void shutdown(Duration timeout) {
            running = false;
        }
    }
}
