package edu.robotics.framework.runtime;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.Devices;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.Signal;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.Workers;
import edu.robotics.framework.runtime.schedule.Strand;
import edu.robotics.framework.runtime.schedule.StrandBlockedException;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Everything the runtime keeps about one running module: its strand (own thread), lifecycle state,
 * fault counters and restart policy, its sensor schedule, subscriptions and workers. All module
 * callbacks go through {@link #invoke}, which contains exceptions: a failure is logged with the
 * module's name, the module is deactivated and reactivated after a doubling back-off, and after too
 * many consecutive failures it is marked {@link ModuleState#FAILED} while the rest runs on.
 */
final class ModuleHost {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");
    private static final Duration FIRST_BACKOFF = Duration.ofMillis(100);
    private static final Duration MAX_BACKOFF = Duration.ofSeconds(10);
    private static final Duration FAILURE_MEMORY = Duration.ofSeconds(30);

    /** A module callback. */
    @FunctionalInterface
    interface Callback {
        void run() throws Exception;
    }

    private final ModuleSpec spec;
    private final Strand strand;
    private final Clock clock;
    private final int restartLimit;
    private final Logger moduleLog;
    private final List<Subscription> subscriptions = new CopyOnWriteArrayList<>();
    final WorkerSet workers;

    private volatile ModuleState state = ModuleState.LOADED;
    private volatile String activity;
    private volatile String lastError = "";
    private final AtomicLong callbacks = new AtomicLong();
    private final AtomicLong senses = new AtomicLong();
    private final AtomicLong failures = new AtomicLong();
    private final AtomicLong restarts = new AtomicLong();
    private int consecutiveFailures;
    private long lastFailureNanos = Long.MIN_VALUE / 2;
    private volatile int generation;
    private final AtomicBoolean sensePending = new AtomicBoolean();
    private SensorSchedule schedule;
    private volatile boolean blockedReported;
    private long rateWindowStart;
    private long rateWindowCount;
    private volatile double recentRateHz;

    ModuleHost(ModuleSpec spec, Strand strand, Clock clock, int restartLimit, WorkerSet workers) {
        this.spec = spec;
        this.strand = strand;
        this.clock = clock;
        this.restartLimit = restartLimit;
        this.workers = workers;
        this.moduleLog = LoggerFactory.getLogger("module." + spec.name());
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

    String lastError() {
        return lastError;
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

    SensorSchedule schedule() {
        return schedule;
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

    /** Sense calls per second since the previous call of this method (for the status line). */
    double sampleRate(long now) {
        long count = senses.get() > 0 ? senses.get() : callbacks.get();
        if (rateWindowStart != 0 && now > rateWindowStart) {
            recentRateHz = (count - rateWindowCount) * 1e9 / (now - rateWindowStart);
        }
        rateWindowStart = now;
        rateWindowCount = count;
        return recentRateHz;
    }

    double recentRateHz() {
        return recentRateHz;
    }

    /** Runs a lifecycle method on the module's strand within a bound. */
    void lifecycle(String what, Callback cb, Duration bound) throws Exception {
        strand.call(() -> {
            activity = what;
            try {
                cb.run();
            } finally {
                activity = null;
            }
            return null;
        }, bound);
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
        callbacks.incrementAndGet();
        try {
            cb.run();
        } catch (Throwable t) {
            if (t instanceof VirtualMachineError && !(t instanceof StackOverflowError)) {
                throw (VirtualMachineError) t;
            }
            fault(what, t);
        } finally {
            activity = null;
        }
    }

    /**
     * Calls into the module on its strand and waits at most {@code bound}: empty when the module is not
     * active, threw (the failure is handled), or is blocked (reported by the caller via the exception
     * text in the log).
     */
    <T> Optional<T> call(String what, Callable<T> task, Duration bound) {
        if (state != ModuleState.ACTIVE) {
            return Optional.empty();
        }
        try {
            return Optional.ofNullable(strand.call(() -> {
                if (state != ModuleState.ACTIVE) {
                    return null;
                }
                activity = what;
                callbacks.incrementAndGet();
                try {
                    return task.call();
                } catch (Throwable t) {
                    if (t instanceof VirtualMachineError && !(t instanceof StackOverflowError)) {
                        throw (VirtualMachineError) t;
                    }
                    fault(what, t);
                    return null;
                } finally {
                    activity = null;
                }
            }, bound));
        } catch (StrandBlockedException e) {
            if (!blockedReported) {
                blockedReported = true;
                LOG.warn("module {} did not finish {} within {} ms; skipping it until it returns", name(), what,
                        bound.toMillis());
            }
            return Optional.empty();
        } catch (Exception e) {
            LOG.error("runtime error calling {} of {}", what, name(), e);
            return Optional.empty();
        }
    }

    /**
     * Runs an action handed over with {@link ModuleContext#execute}: contained like a callback while
     * active; before activation or while restarting it still runs (a driver may deliver data early),
     * a failure then is only logged. Dropped once the module failed or closed.
     */
    private void runAction(Runnable action) {
        ModuleState s = state;
        if (s == ModuleState.ACTIVE) {
            invoke("execute", action::run);
        } else if (s == ModuleState.CONFIGURED || s == ModuleState.INACTIVE || s == ModuleState.RESTARTING) {
            try {
                action.run();
            } catch (RuntimeException e) {
                LOG.warn("module {}: action failed while {}: {}", name(), s, e.toString());
            }
        }
    }

    /** Dispatches a post to a listener on this module's strand. */
    void deliver(String what, PostListener listener, Post<?> post) {
        strand.execute(() -> invoke(what, () -> listener.onPost(post)));
    }

    private void fault(String what, Throwable t) {
        failures.incrementAndGet();
        lastError = what + ": " + t;
        long now = clock.nanos();
        if (now - lastFailureNanos > FAILURE_MEMORY.toNanos()) {
            consecutiveFailures = 0;
        }
        lastFailureNanos = now;
        consecutiveFailures++;
        if (consecutiveFailures > restartLimit) {
            LOG.error("module {} failed in {} ({} failures in a row, limit {}): marking it FAILED; the rest of the"
                    + " system runs on", name(), what, consecutiveFailures, restartLimit, t);
            markFailed();
            return;
        }
        long backoffMs = Math.min(MAX_BACKOFF.toMillis(), FIRST_BACKOFF.toMillis() << Math.min(20, consecutiveFailures - 1));
        LOG.error("module {} threw in {} (failure {}); restarting it in {} ms", name(), what, failures.get(),
                backoffMs, t);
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
            restarts.incrementAndGet();
            LOG.info("module {} restarted", name());
            arm();
        } catch (Throwable t) {
            if (t instanceof VirtualMachineError && !(t instanceof StackOverflowError)) {
                throw (VirtualMachineError) t;
            }
            state = ModuleState.ACTIVE;
            fault("activate (restart)", t);
        } finally {
            activity = null;
        }
    }

    /** Gives up on the module: no more callbacks; deactivate and close it, best effort. */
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

    // ---- sensors -------------------------------------------------------------------------------

    /** Reads the sensor's schedule after configure. */
    void readSchedule() throws Exception {
        if (spec.instance() instanceof ISensor s) {
            schedule = strand.call(s::schedule, Duration.ofSeconds(5));
            if (schedule == null) {
                throw new IllegalStateException(name() + ".schedule() returned null");
            }
        }
    }

    /** Starts driving a passive sensor (after activate, and again after a restart). */
    void arm() {
        if (schedule == null || schedule.kind() != SensorSchedule.Kind.RATE) {
            return;
        }
        int gen = generation;
        long period = schedule.period().toNanos();
        long first = clock.nanos() + period;
        strand.schedule(first, () -> tick(gen, first, period));
    }

    private void tick(int gen, long deadline, long period) {
        if (gen != generation || state == ModuleState.CLOSED || state == ModuleState.FAILED) {
            return;
        }
        sense("sense");
        // fixed-rate: the next deadline is a multiple of the period from the first, skipping missed ones
        long now = clock.nanos();
        long next = deadline + period;
        if (next <= now) {
            next += ((now - next) / period + 1) * period;
        }
        long at = next;
        strand.schedule(at, () -> tick(gen, at, period));
    }

    /** Subscribes a POST-scheduled sensor to its keys. */
    void subscribeSchedule(edu.robotics.framework.ICollaborationSpace space) {
        if (schedule == null || schedule.kind() != SensorSchedule.Kind.POST) {
            return;
        }
        for (Key<?> k : schedule.keys()) {
            String keyName = k.name();
            track(space.subscribe(keyName, post -> {
                if (post.key().name().equals(keyName)) {
                    requestSense();
                }
            }));
        }
    }

    /** Coalescing request for one sense() call (signal or post triggered). */
    void requestSense() {
        if (sensePending.compareAndSet(false, true)) {
            strand.execute(() -> {
                sensePending.set(false);
                sense("sense");
            });
        }
    }

    /** One sense() call on the strand (caller is on the strand). */
    void sense(String what) {
        if (!(spec.instance() instanceof ISensor s) || state != ModuleState.ACTIVE) {
            return;
        }
        senses.incrementAndGet();
        invoke(what, s::sense);
    }

    /** Stops callbacks and closes subscriptions (shutdown). */
    void disarm() {
        generation++;
        for (Subscription s : subscriptions) {
            s.close();
        }
        subscriptions.clear();
    }

    // ---- context -----------------------------------------------------------------------------------

    /** The module's view of the framework. */
    final class Context implements ModuleContext {
        private final Space space;
        private final Parameters parameters;
        private final Devices devices;
        private final ControlLoopStatus control;
        private final Signal signal = ModuleHost.this::requestSense;

        Context(Space space, Parameters parameters, Devices devices, ControlLoopStatus control) {
            this.space = space;
            this.parameters = parameters;
            this.devices = devices;
            this.control = control;
        }

        @Override
        public String name() {
            return spec.name();
        }

        @Override
        public Space space() {
            return space;
        }

        @Override
        public Clock clock() {
            return clock;
        }

        @Override
        public Parameters parameters() {
            return parameters;
        }

        @Override
        public Logger logger() {
            return moduleLog;
        }

        @Override
        public void execute(Runnable action) {
            strand.execute(() -> runAction(action));
        }

        @Override
        public Workers workers() {
            return workers;
        }

        @Override
        public Devices devices() {
            return devices;
        }

        @Override
        public Signal sensorSignal() {
            return signal;
        }

        @Override
        public ControlLoopStatus controlLoop() {
            return control;
        }
    }
}
