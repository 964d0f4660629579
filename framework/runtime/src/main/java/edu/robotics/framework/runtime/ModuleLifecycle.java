package edu.robotics.framework.runtime;

import edu.robotics.framework.IAdviser;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.ITaskExecutor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.runtime.schedule.StrandBlockedException;
import java.io.IOException;
import java.time.Duration;
import java.util.List;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The lifecycle steps of one hosted module — configure, activate, deactivate, close — each run on
 * the module's strand within a bound, shared by start-up, run-time changes and the stop path.
 * Configure reads a sensor's schedule (and binds the executor to the task environment); activate
 * starts what drives the module (its sensor trigger, an adviser's watched keys); close stops its
 * workers, releases its devices and ends its strand. Whatever a module throws from these, an
 * {@link Error} included, is its own failure. Deactivate and close take effect once, whoever asks
 * (a change and the stop path may both), and a module stuck in one of them can be abandoned
 * ({@link #abandon}): nothing waits for it any more.
 */
final class ModuleLifecycle {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    private final RuntimeSettings settings;
    private final ICollaborationSpace space;
    private final TaskEnvironment tasks;
    private final ControlLoop control;
    private final DeviceRegistry devices;
    private final AbandonedModules abandoned;

    ModuleLifecycle(RuntimeSettings settings, ICollaborationSpace space, TaskEnvironment tasks, ControlLoop control,
                    DeviceRegistry devices, AbandonedModules abandoned) {
        this.settings = settings;
        this.space = space;
        this.tasks = tasks;
        this.control = control;
        this.devices = devices;
        this.abandoned = abandoned;
    }

    void configure(ModuleHost h) throws StartupException {
        try {
            h.lifecycle("configure", () -> h.module().configure(h.context()), settings.configureBound());
            h.setState(ModuleState.CONFIGURED);
            h.trigger().readSchedule();
            if (h.type() == ModuleType.EXECUTOR) {
                h.lifecycle("bind", () -> ((ITaskExecutor) h.module()).bind(tasks), settings.configureBound());
            }
        } catch (Throwable e) {
            if (!timedOut(e)) {
                h.setState(ModuleState.FAILED);
            }
            throw new StartupException("module " + h.name() + " (" + h.spec().origin() + ") failed to configure: "
                    + describe(e), e);
        }
    }

    void activate(ModuleHost h) throws StartupException {
        try {
            h.lifecycle("activate", () -> h.module().activate(), settings.configureBound());
        } catch (Throwable e) {
            if (!timedOut(e)) {
                h.setState(ModuleState.FAILED);
            }
            throw new StartupException("module " + h.name() + " (" + h.spec().origin() + ") failed to activate: "
                    + describe(e), e);
        }
        h.setState(ModuleState.ACTIVE);
        h.trigger().arm();
        h.trigger().subscribe(space);
        if (h.module() instanceof IAdviser a) {
            for (Key<?> k : a.watchedKeys()) {
                String name = k.name();
                h.track(space.subscribe(name, post -> {
                    if (post.key().name().equals(name)) {
                        control.requestCycle();
                    }
                }));
            }
        }
    }

    /**
     * Whether a lifecycle step failed because the module did not return from it in time (or the
     * thread waiting for it was interrupted: the stop path stopping the injection server), rather than
     * because it threw: the module is then still in that call.
     */
    static boolean timedOut(Throwable e) {
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof StrandBlockedException || t instanceof InterruptedException) {
                return true;
            }
        }
        return false;
    }

    /**
     * Deactivates within {@code bound} (if the module is active or restarting when its turn comes on
     * its strand); a failure is logged and the module left as it is.
     *
     * @return false when the module did not return in time (it is stuck in a callback)
     */
    boolean deactivate(ModuleHost h, Duration bound) {
        try {
            h.lifecycle("deactivate", () -> {
                ModuleState s = h.state();
                if (s == ModuleState.ACTIVE || s == ModuleState.RESTARTING) {
                    h.module().deactivate();
                    h.setState(ModuleState.INACTIVE);
                }
            }, bound);
            return true;
        } catch (Throwable e) {
            LOG.warn("module {} failed to deactivate within {} ms: {}", h.name(), bound.toMillis(), describe(e));
            return !timedOut(e);
        }
    }

    /**
     * Closes the module, stops its workers, releases its devices and ends its strand, all within
     * {@code bound}; threads the module started and left running are reported and interrupted.
     */
    void close(ModuleHost h, Duration bound) {
        if (h.state() == ModuleState.CLOSED) {
            return;
        }
        long deadline = System.nanoTime() + bound.toNanos();
        try {
            h.lifecycle("close", () -> {
                if (h.claimClose()) {
                    h.module().close();
                }
            }, bound);
        } catch (Throwable e) {
            LOG.warn("module {} failed to close within {} ms: {}", h.name(), bound.toMillis(), describe(e));
        }
        if (h.state() != ModuleState.FAILED) {
            h.setState(ModuleState.CLOSED);
        }
        h.workers.stopAll(left(deadline));
        devices.release(h, left(deadline));
        h.strand().shutdown(left(deadline));
        List<String> leftOver = h.interruptOwnThreads();
        if (!leftOver.isEmpty()) {
            LOG.warn("module {} left threads of its own running after close(): {} (interrupted; the framework cannot"
                    + " stop them)", h.name(), leftOver);
        }
    }

    /**
     * Gives up on a module stuck in {@code what} (its configure, activate or deactivate did not return
     * within its bound): it is marked FAILED and listed as abandoned, its workers stop, its devices
     * are released; should the stuck call ever return, the module is closed on its strand, which then
     * ends. Nothing here waits for the module.
     */
    void abandon(ModuleHost h, String what, Duration bound) {
        abandoned.add(h, what);
        LOG.error("module {} is abandoned in {}(): it did not return within its bound, or the stop interrupted it; it"
                + " is FAILED, and its thread is left to return by itself (listed until it does)", h.name(), what);
        h.abandon(what, () -> {
            // the stuck call returned at last
            if (h.claimClose()) {
                try {
                    h.module().close();
                } catch (Throwable t) {
                    LOG.warn("module {}: close() after its abandoned {}() returned threw {}", h.name(), what, t.toString());
                }
            }
            devices.release(h, bound);
            h.abandonedCallReturned();
            LOG.info("module {}: its abandoned {}() returned; the module is closed", h.name(), what);
            h.strand().shutdown(Duration.ZERO);
        });
        long deadline = System.nanoTime() + bound.toNanos();
        h.workers.stopAll(left(deadline));
        devices.release(h, left(deadline));
    }

    private static Duration left(long deadline) {
        return Duration.ofNanos(Math.max(1_000_000, deadline - System.nanoTime()));
    }

    /** Closes the class loader of an injected module (plugins from the configuration close with the system). */
    static void closePlugin(ModuleSpec spec) {
        if (spec.plugin().isPresent() && spec.origin().startsWith("injected")) {
            try {
                spec.plugin().get().close();
            } catch (IOException e) {
                LOG.warn("could not close the class loader of {}: {}", spec.name(), e.toString());
            }
        }
    }

    /** An exception's message for a person, or the exception itself when it has none. */
    static String describe(Throwable e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.toString() : (e instanceof Error ? e.getClass().getName() + ": " + m : m);
    }
}
