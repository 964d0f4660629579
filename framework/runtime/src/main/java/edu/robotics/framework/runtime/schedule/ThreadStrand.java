package edu.robotics.framework.runtime.schedule;

import edu.robotics.framework.Clock;
import java.time.Duration;
import java.util.PriorityQueue;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BiConsumer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A strand with its own thread. The thread parks until the next timer is due or an action is
 * queued, which keeps periodic callbacks within tens of microseconds of their deadline on an idle
 * machine (no shared pool to queue behind).
 */
final class ThreadStrand implements Strand {
    private static final Logger LOG = LoggerFactory.getLogger(ThreadStrand.class);
    private static final AtomicLong TIMER_SEQUENCE = new AtomicLong();

    private final String name;
    private final Clock clock;
    private final ConcurrentLinkedQueue<Runnable> queue = new ConcurrentLinkedQueue<>();
    private final PriorityQueue<TimedAction> timers = new PriorityQueue<>();
    private final Thread thread;
    private final BiConsumer<String, Throwable> uncaught;
    private volatile boolean running = true;
    private volatile long busySince = Long.MIN_VALUE;

    /**
     * @param group    the thread's group, or null for the creating thread's
     * @param uncaught told of a throwable that escaped an action (after it is logged)
     */
    ThreadStrand(String name, Clock clock, ThreadGroup group, BiConsumer<String, Throwable> uncaught) {
        this.name = name;
        this.clock = clock;
        this.uncaught = uncaught;
        this.thread = new Thread(group, this::loop, name);
        thread.setDaemon(true);
        thread.start();
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public void execute(Runnable action) {
        if (!running) {
            return;
        }
        queue.add(action);
        LockSupport.unpark(thread);
    }

    @Override
    public Cancellable schedule(long atNanos, Runnable action) {
        TimedAction t = new TimedAction(atNanos, TIMER_SEQUENCE.incrementAndGet(), action);
        synchronized (timers) {
            timers.add(t);
        }
        LockSupport.unpark(thread);
        return t;
    }

    @Override
    public <T> CompletableFuture<T> submit(Callable<T> task) {
        CompletableFuture<T> result = new CompletableFuture<>();
        Runnable r = () -> {
            try {
                result.complete(task.call());
            } catch (Throwable e) {
                result.completeExceptionally(e);
            }
        };
        if (Thread.currentThread() == thread) {
            r.run();
        } else {
            execute(r);
        }
        return result;
    }

    @Override
    public boolean runsOn(Thread t) {
        return t == thread;
    }

    @Override
    public <T> T call(Callable<T> task, Duration bound) throws Exception {
        if (Thread.currentThread() == thread) {
            return task.call();
        }
        if (!running) {
            throw new StrandBlockedException(name + " is shut down");
        }
        CompletableFuture<T> result = submit(task);
        try {
            return result.get(bound.toNanos(), TimeUnit.NANOSECONDS);
        } catch (TimeoutException e) {
            throw new StrandBlockedException(name + " did not respond within " + bound.toMillis() + " ms");
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof Exception ex) {
                throw ex;
            }
            if (cause instanceof Error err) {
                throw err;
            }
            throw e;
        }
    }

    @Override
    public long threadId() {
        return thread.getId();
    }

    @Override
    public long busySinceNanos() {
        return busySince;
    }

    @Override
    public void shutdown(Duration timeout) {
        requestShutdown();
        awaitEnd(System.nanoTime() + timeout.toNanos());
    }

    /** Stops accepting actions and tells the thread to end after the action now running; returns at once. */
    void requestShutdown() {
        running = false;
        LockSupport.unpark(thread);
    }

    /** Waits until the thread ended or the deadline ({@link System#nanoTime()}) passed; interrupts it if not. */
    void awaitEnd(long deadlineNanos) {
        if (Thread.currentThread() == thread) {
            return;
        }
        try {
            thread.join(Math.max(1, (deadlineNanos - System.nanoTime()) / 1_000_000));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        if (thread.isAlive()) {
            thread.interrupt();
        }
    }

    private void loop() {
        while (running) {
            Runnable r;
            while (running && (r = queue.poll()) != null) {
                run(r);
            }
            if (!running) {
                break;
            }
            long now = clock.nanos();
            TimedAction due = null;
            long wait;
            synchronized (timers) {
                TimedAction next = timers.peek();
                if (next != null && next.at <= now) {
                    due = timers.poll();
                    wait = 0;
                } else {
                    wait = next == null ? TimeUnit.MILLISECONDS.toNanos(100) : Math.min(next.at - now,
                            TimeUnit.MILLISECONDS.toNanos(100));
                }
            }
            if (due != null) {
                if (!due.cancelled) {
                    run(due.action);
                }
                continue;
            }
            if (queue.isEmpty()) {
                LockSupport.parkNanos(this, wait);
            }
        }
    }

    private void run(Runnable r) {
        busySince = clock.nanos();
        try {
            r.run();
        } catch (Throwable e) {
            // the runtime contains module callbacks itself: anything arriving here failed in framework code
            LOG.error("uncaught {} on strand {}", e, name, e);
            if (uncaught != null) {
                uncaught.accept(name, e);
            }
        } finally {
            busySince = Long.MIN_VALUE;
            if (Thread.interrupted() && running) {
                LOG.debug("strand {}: cleared interrupt left by an action", name);
            }
        }
    }
}
