package edu.robotics.framework.runtime;

import edu.robotics.framework.Clock;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.runtime.schedule.Strand;
import edu.robotics.framework.runtime.schedule.StrandBlockedException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One running module: its strand (own thread), lifecycle state, subscriptions and workers. All module
 * callbacks go through {@link #invoke} or {@link #call}, which contain what they throw: an exception
 * is logged with the module's name, the module is deactivated and, as its {@link RestartPolicy}
 * says, reactivated after a back-off or marked {@link ModuleState#FAILED}; an {@link Error} (out of
 * memory, a stack overflow, a failed assertion) marks it FAILED at once. The rest runs on. A call
 * the control loop is still waiting for makes the next ones skip the module without waiting. Its
 * {@link SensorTrigger} drives {@code sense()}, its {@link ModuleStatistics} count what happened, and
 * its {@link HostedModuleContext} is what the module sees of the framework. Its strand and workers
 * run in the module's own thread group, so threads the module starts are seen ({@link #ownThreads}).
 */
final class ModuleHost {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    /** A module callback. */
    @FunctionalInterface
    interface Callback {
        void run() throws Exception;
    }

    private final ModuleSpec spec;
    private final Strand strand;
    private final Clock clock;
    private final RestartPolicy restartPolicy;
    private final Logger moduleLog;
    private final List<Subscription> subscriptions = new CopyOnWriteArrayList<>();
    private final ModuleStatistics stats = new ModuleStatistics();
    private final SensorTrigger trigger = new SensorTrigger(this);
    final WorkerSet workers;
    private final ThreadGroup threads;
    private final AtomicBoolean closeCalled = new AtomicBoolean();
    private HostedModuleContext context;
    /** A control-loop call that outlived its bound and has not returned yet, or null. */
    private volatile CompletableFuture<?> inFlight;
    /** What the module was doing when the framework gave up on it, or null. */
    private volatile String abandonedIn;
    private volatile boolean abandonedCallReturned;
    /** Run once the call the module was abandoned in returns (on the thread that ran it). */
    private final AtomicReference<Runnable> afterAbandonedCall = new AtomicReference<>();

    private volatile ModuleState state = ModuleState.LOADED;
    private volatile String activity;
    /** Advanced on every restart, failure and disarm: callbacks scheduled for an older one are dropped. */
    private volatile int generation;
    private volatile boolean blockedReported;

    /** @param threads the module's thread group (its strand and workers run in it), or null */
    ModuleHost(ModuleSpec spec, Strand strand, Clock clock, int restartLimit, WorkerSet workers, ThreadGroup threads) {
        this.spec = spec;
        this.strand = strand;
        this.clock = clock;
        this.restartPolicy = new RestartPolicy(restartLimit);
        this.workers = workers;
        this.threads = threads;
        this.moduleLog = LoggerFactory.getLogger("module." + spec.name());
    }

    /** Gives the host the context its module is configured with (once, right after construction). */
    void attach(HostedModuleContext c) {
        if (context != null) {
            throw new IllegalStateException("module " + name() + " has a context already");
        }
        context = c;
    }

    HostedModuleContext context() {
        return context;
    }

    ModuleSpec spec() {
        return spec;
    }

    String name() {
        return spec.name();
    }

    IModule module() {
        return spec.instance();
    }

    ModuleType type() {
        return spec.type();
    }

    Strand strand() {
        return strand;
    }

    /** The module's threads now: its strand's and its workers' (for CPU-time accounting). */
    long[] threadIds() {
        long[] w = workers.threadIds();
        long[] ids = java.util.Arrays.copyOf(w, w.length + 1);
        ids[w.length] = strand.threadId();
        return ids;
    }

    Clock clock() {
        return clock;
    }

    ModuleState state() {
        return state;
    }

    void setState(ModuleState s) {
        state = s;
    }

    Logger moduleLog() {
        return moduleLog;
    }

    String activity() {
        return activity;
    }

    ModuleStatistics stats() {
        return stats;
    }

    SensorTrigger trigger() {
        return trigger;
    }

    int generation() {
        return generation;
    }

    void track(Subscription s) {
        subscriptions.add(s);
    }

    boolean blockedReported() {
        return blockedReported;
    }

    void setBlockedReported(boolean b) {
        blockedReported = b;
    }

    /**
     * Runs a lifecycle method on the module's strand within a bound.
     *
     * @throws StrandBlockedException when it did not return in time (it may still run, or be running)
     */
    void lifecycle(String what, Callback cb, Duration bound) throws Exception {
        try {
            strand.call(() -> {
                activity = what;
                try {
                    cb.run();
                } finally {
                    activity = null;
                    afterCallback();
                }
                return null;
            }, bound);
        } catch (StrandBlockedException e) {
            throw new StrandBlockedException(what + "() did not return within " + bound.toMillis() + " ms");
        }
    }

    /**
     * Runs a callback if the module is active, containing any failure. Must be called on the
     * module's strand.
     */
    void invoke(String what, Callback cb) {
        if (state != ModuleState.ACTIVE) {
            return;
        }
        activity = what;
        stats.countCallback();
        try {
            cb.run();
        } catch (Throwable t) {
            contain(what, t);
        } finally {
            activity = null;
            afterCallback();
        }
    }

    /**
     * Calls into the module on its strand and waits at most {@code bound}: empty when the module is not
     * active, threw (the failure is handled), or is blocked (reported once in the log). A module that
     * has a call in flight (one that outlived its bound), or whose strand has been busy with another
     * callback for longer than the bound, is skipped at once: nothing is queued behind it, and the
     * caller does not wait.
     */
    <T> Optional<T> call(String what, Callable<T> task, Duration bound) {
        if (state != ModuleState.ACTIVE) {
            return Optional.empty();
        }
        CompletableFuture<?> previous = inFlight;
        if (previous != null) {
            if (!previous.isDone()) {
                return Optional.empty();
            }
            inFlight = null;
        }
        long busy = strand.busySinceNanos();
        if (busy != Long.MIN_VALUE && clock.nanos() - busy > bound.toNanos()) {
            String doing = activity;
            reportBlocked(doing == null ? "a callback" : doing, bound);
            return Optional.empty();
        }
        CompletableFuture<T> result = strand.submit(() -> {
            if (state != ModuleState.ACTIVE) {
                return null;
            }
            activity = what;
            stats.countCallback();
            try {
                return task.call();
            } catch (Throwable t) {
                contain(what, t);
                return null;
            } finally {
                activity = null;
                afterCallback();
            }
        });
        try {
            return Optional.ofNullable(result.get(bound.toNanos(), TimeUnit.NANOSECONDS));
        } catch (TimeoutException e) {
            inFlight = result;
            reportBlocked(what, bound);
            return Optional.empty();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return Optional.empty();
        } catch (ExecutionException e) {
            LOG.error("runtime error calling {} of {}", what, name(), e.getCause());
            return Optional.empty();
        }
    }

    private void reportBlocked(String what, Duration bound) {
        if (!blockedReported) {
            blockedReported = true;
            LOG.warn("module {} did not finish {} within {} ms; skipping it until it returns", name(), what,
                    bound.toMillis());
        }
    }

    /**
     * Handles what a callback threw: an {@link Error} marks the module FAILED at once (its state can
     * no longer be trusted, and a retry could only repeat it); an exception is a fault under the
     * restart policy.
     */
    private void contain(String what, Throwable t) {
        if (t instanceof Error e) {
            stats.countFailure(what, e);
            LOG.error("module {} threw {} in {}: marking it FAILED (an Error is not retried); the rest of the system"
                    + " runs on", name(), e, what, e);
            markFailed();
        } else {
            fault(what, t);
        }
    }

    /**
     * Runs an action handed over with {@link ModuleContext#execute}: contained like a callback while
     * active; before activation or while restarting it still runs (a driver may deliver data early),
     * a failure then is only logged. Dropped once the module failed or closed. Runs on the strand.
     */
    void runAction(Runnable action) {
        ModuleState s = state;
        if (s == ModuleState.ACTIVE) {
            invoke("execute", action::run);
        } else if (s == ModuleState.CONFIGURED || s == ModuleState.INACTIVE || s == ModuleState.RESTARTING) {
            try {
                action.run();
            } catch (Error e) {
                contain("execute (while " + s + ")", e);
            } catch (RuntimeException e) {
                LOG.warn("module {}: action failed while {}: {}", name(), s, e.toString());
            }
        }
    }

    /** Dispatches a post to a listener on this module's strand. */
    void deliver(String what, PostListener listener, Post<?> post) {
        strand.execute(() -> invoke(what, () -> listener.onPost(post)));
    }

    /** One sense() call (caller is on the strand). */
    void sense(String what) {
        if (!(spec.instance() instanceof ISensor s) || state != ModuleState.ACTIVE) {
            return;
        }
        stats.countSense();
        invoke(what, s::sense);
    }

    private void fault(String what, Throwable t) {
        long failures = stats.countFailure(what, t);
        long now = clock.nanos();
        Optional<Duration> backoff = restartPolicy.onFailure(now);
        if (backoff.isEmpty()) {
            LOG.error("module {} failed in {} ({} failures in a row, limit {}): marking it FAILED; the rest of the"
                    + " system runs on", name(), what, restartPolicy.consecutiveFailures(), restartPolicy.limit(), t);
            markFailed();
            return;
        }
        long backoffMs = backoff.get().toMillis();
        LOG.error("module {} threw in {} (failure {}); restarting it in {} ms", name(), what, failures, backoffMs, t);
        state = ModuleState.RESTARTING;
        generation++;
        try {
            spec.instance().deactivate();
        } catch (Throwable e) {
            LOG.warn("module {}: deactivate() during restart threw {}", name(), e.toString());
        }
        strand.schedule(now + backoffMs * 1_000_000L, this::restart);
    }

    private void restart() {
        if (state != ModuleState.RESTARTING) {
            return;
        }
        activity = "activate (restart)";
        try {
            spec.instance().activate();
            state = ModuleState.ACTIVE;
            stats.countRestart();
            LOG.info("module {} restarted", name());
            trigger.arm();
        } catch (Throwable t) {
            state = ModuleState.ACTIVE;
            contain("activate (restart)", t);
        } finally {
            activity = null;
            afterCallback();
        }
    }

    /** Gives up on the module: no more callbacks; deactivate it, best effort. */
    void markFailed() {
        ModuleState previous = state;
        state = ModuleState.FAILED;
        generation++;
        for (Subscription s : subscriptions) {
            s.close();
        }
        if (previous == ModuleState.ACTIVE || previous == ModuleState.RESTARTING) {
            try {
                spec.instance().deactivate();
            } catch (Throwable e) {
                LOG.warn("module {}: deactivate() after failure threw {}", name(), e.toString());
            }
        }
    }

    /** Stops callbacks and closes subscriptions (removal, shutdown). */
    void disarm() {
        generation++;
        for (Subscription s : subscriptions) {
            s.close();
        }
        subscriptions.clear();
    }

    /**
     * One of the module's workers failed with a VirtualMachineError (called on that worker's thread):
     * the module is marked FAILED, on its strand, as if a callback had thrown it.
     */
    void workerFailed(String worker, Throwable error) {
        stats.countFailure(worker, error);
        LOG.error("module {}: {} failed with {}: marking the module FAILED; the rest of the system runs on", name(),
                worker, error.toString());
        strand.execute(this::markFailed);
    }

    /** Marks {@code close()} as called; true the first time only (the stop path and a change may both try). */
    boolean claimClose() {
        return closeCalled.compareAndSet(false, true);
    }

    /**
     * Gives up on a module stuck in {@code what} (configure, deactivate...): FAILED, no more callbacks,
     * subscriptions closed. Nothing waits for it any more; {@code cleanup} runs once the stuck call
     * returns, on the thread that ran it (at once, here, if it has returned already). See
     * {@link ModuleLifecycle#abandon}.
     */
    void abandon(String what, Runnable cleanup) {
        abandonedIn = what;
        state = ModuleState.FAILED;
        stats.countFailure(what, new IllegalStateException(what + "() did not return: abandoned"));
        disarm();
        afterAbandonedCall.set(cleanup);
        if (strand.busySinceNanos() == Long.MIN_VALUE) {
            // the call returned meanwhile: no code of the module runs now (it is FAILED and disarmed)
            afterCallback();
        }
    }

    /** After every callback: if the module was abandoned in it, the cleanup runs now (once). */
    private void afterCallback() {
        if (abandonedIn != null) {
            Runnable r = afterAbandonedCall.getAndSet(null);
            if (r != null) {
                r.run();
            }
        }
    }

    /** What the module was stuck in when it was abandoned, or null. */
    String abandonedIn() {
        return abandonedIn;
    }

    /** After abandonment: the stuck call returned at last (the module was then closed). */
    void abandonedCallReturned() {
        abandonedCallReturned = true;
    }

    /** Whether the call the module was abandoned in is still running. */
    boolean abandonedCallRunning() {
        return abandonedIn != null && !abandonedCallReturned;
    }

    /**
     * Names of the live threads the module started itself: those in its thread group other than its
     * strand and its workers (which are the framework's). Threads it started from elsewhere (in its
     * constructor, or in a pool the JVM shares) are not seen.
     */
    List<String> ownThreads() {
        List<String> names = new ArrayList<>();
        for (Thread t : ownThreadObjects()) {
            names.add(t.getName());
        }
        return names;
    }

    /** Interrupts the threads the module started itself (once it is closed); returns their names. */
    List<String> interruptOwnThreads() {
        List<String> names = new ArrayList<>();
        for (Thread t : ownThreadObjects()) {
            names.add(t.getName());
            t.interrupt();
        }
        return names;
    }

    private List<Thread> ownThreadObjects() {
        List<Thread> own = new ArrayList<>();
        if (threads == null) {
            return own;
        }
        Thread[] found = new Thread[threads.activeCount() + 16];
        int n = threads.enumerate(found, true);
        for (int i = 0; i < n; i++) {
            Thread t = found[i];
            if (t.isAlive() && !strand.runsOn(t) && !workers.owns(t)) {
                own.add(t);
            }
        }
        return own;
    }
}
