package edu.robotics.framework.runtime.schedule;

import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * One call into code the framework cannot trust to return (a module's constructor, a device's
 * {@code systemStopping()} or {@code close()}), made on a fresh daemon thread of its own while the
 * caller waits at most a bound. On timeout the caller carries on and the thread is abandoned: it is
 * interrupted once and left to finish, or not, by itself; nothing else ever runs on it, so a call
 * that never returns costs one parked thread and holds no lock of the framework's.
 *
 * @param <T> the call's result
 */
public final class DisposableCall<T> {
    private final Thread thread;
    private final CompletableFuture<T> result = new CompletableFuture<>();

    private DisposableCall(String threadName, ThreadGroup group, Callable<T> task) {
        // a plain class, not a lambda: the stop path's first use links nothing at run time
        this.thread = new Thread(group, new Body<>(task, result), threadName);
        thread.setDaemon(true);
    }

    /** What the thread runs: the call, its outcome into the future. */
    private static final class Body<T> implements Runnable {
        private final Callable<T> task;
        private final CompletableFuture<T> result;

        Body(Callable<T> task, CompletableFuture<T> result) {
            this.task = task;
            this.result = result;
        }

        @Override
        public void run() {
            try {
                result.complete(task.call());
            } catch (Throwable t) {
                result.completeExceptionally(t);
            }
        }
    }

    /**
     * Starts {@code task} on a new daemon thread named {@code threadName}.
     *
     * @param group the thread's group (threads the task starts join it), or null for the caller's
     */
    public static <T> DisposableCall<T> start(String threadName, ThreadGroup group, Callable<T> task) {
        DisposableCall<T> c = new DisposableCall<>(threadName, group, task);
        c.thread.start();
        return c;
    }

    /** Runs {@code task} on a thread of its own and waits for it at most {@code bound}; see {@link #await}. */
    public static <T> T call(String threadName, Duration bound, Callable<T> task) throws Exception {
        return start(threadName, null, task).await(bound);
    }

    /**
     * Waits at most {@code bound} for the result.
     *
     * @throws CallAbandonedException if the call did not return in time (its thread is interrupted
     *                                once and abandoned), or the waiting thread was interrupted
     * @throws Exception              what the call threw; an {@link Error} it threw is rethrown as is
     */
    public T await(Duration bound) throws Exception {
        try {
            return result.get(Math.max(0, bound.toNanos()), TimeUnit.NANOSECONDS);
        } catch (TimeoutException e) {
            thread.interrupt();
            throw new CallAbandonedException(thread.getName() + " did not return within " + bound.toMillis() + " ms",
                    thread);
        } catch (InterruptedException e) {
            thread.interrupt();
            Thread.currentThread().interrupt();
            throw new CallAbandonedException(thread.getName() + ": the wait for it was interrupted", thread);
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

    /** Whether the call has returned (or thrown). */
    public boolean isDone() {
        return result.isDone();
    }

    /** The thread the call runs on. */
    public Thread thread() {
        return thread;
    }

    /** A call that did not return within its bound; its thread is left running. */
    public static final class CallAbandonedException extends Exception {
        private final transient Thread thread;

        CallAbandonedException(String message, Thread thread) {
            super(message);
            this.thread = thread;
        }

        /** The abandoned thread (alive while the call has not returned). */
        public Thread thread() {
            return thread;
        }
    }
}
