package edu.robotics.framework.runtime;

import edu.robotics.framework.ITaskExecutor;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.params.ParameterTable;
import edu.robotics.framework.task.ActiveTask;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.locks.ReentrantLock;
import java.util.function.Supplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Run-time changes to a running system: inject a sensor or adviser, hot-swap one for a new
 * implementation, remove one. Changes happen one at a time, under this class's own lock; a change
 * that fails leaves the system exactly as it was, the devices its old version shares included (they
 * are released by module, not by name).
 *
 * <p>Every call into a module here is bounded ({@code runtime.configure_bound_ms}), and a module
 * that does not return in time is abandoned rather than waited for again, so a change holds the
 * lock for at most one bound per step (configure, activate) and the next one gets its turn. The stop path never takes this
 * lock nor waits for a change: it seals the module list, and a change that finishes later finds the
 * system stopping and closes its module again ({@link #inProgress} lets the stop path stop the
 * workers of a module still being configured).
 */
final class ModuleChanges {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    private final ReentrantLock lock = new ReentrantLock();
    private final HostedModules modules;
    private final ModuleLifecycle lifecycle;
    private final RuntimeSettings settings;
    private final Supplier<SystemPhase> phase;
    /** The module being brought up by the change in progress, or null. */
    private volatile ModuleHost pending;

    ModuleChanges(HostedModules modules, ModuleLifecycle lifecycle, RuntimeSettings settings,
                  Supplier<SystemPhase> phase) {
        this.modules = modules;
        this.lifecycle = lifecycle;
        this.settings = settings;
        this.phase = phase;
    }

    /** See {@link RobotSystem#inject}. */
    ModuleView inject(ModuleSpec spec, List<ConfigFile.ParameterLine> params) throws ModuleChangeException {
        lock.lock();
        try {
            requireRunning();
            requireInjectable(spec);
            if (modules.named(spec.name()) != null) {
                throw new ModuleChangeException("a module named " + spec.name() + " is already running; use replace");
            }
            ParameterTable extended = InjectedParameters.extend(modules.parameters(), spec, params);
            ModuleHost h = modules.host(spec, extended);
            pending = h;
            try {
                configure(h);
                requireStillRunning(h);
                activate(h);
                if (!modules.addUnlessSealed(h)) {
                    closeQuietly(h);
                    throw stoppedDuring(h);
                }
            } finally {
                pending = null;
            }
            modules.adoptParameters(extended);
            LOG.info("module {} ({}) injected: {}", spec.name(), spec.type().configName(), spec.origin());
            return ModuleView.of(h);
        } finally {
            lock.unlock();
        }
    }

    /**
     * See {@link RobotSystem#remove}. A module stuck in a callback (its deactivate() cannot run
     * within the bound) is abandoned: it leaves the system at once, its thread is left to return.
     */
    void remove(String name) throws ModuleChangeException {
        lock.lock();
        try {
            requireRunning();
            ModuleHost h = running(name);
            requireInjectable(h.spec());
            LOG.info("removing module {}", name);
            interruptTasksOf(name);
            h.disarm();
            if (!lifecycle.deactivate(h, settings.configureBound())) {
                String stuckIn = h.activity() == null ? "deactivate" : h.activity();
                modules.remove(h);
                lifecycle.abandon(h, stuckIn, settings.configureBound());
                ModuleLifecycle.closePlugin(h.spec());
                LOG.warn("module {} removed while stuck in {}(): its thread is abandoned", name, stuckIn);
                return;
            }
            lifecycle.close(h, settings.configureBound());
            ModuleLifecycle.closePlugin(h.spec());
            modules.remove(h);
            LOG.info("module {} removed", name);
        } finally {
            lock.unlock();
        }
    }

    /** See {@link RobotSystem#replace}. */
    ModuleView replace(String name, ModuleSpec replacement, List<ConfigFile.ParameterLine> params)
            throws ModuleChangeException {
        lock.lock();
        try {
            requireRunning();
            ModuleHost old = running(name);
            requireInjectable(old.spec());
            if (replacement.type() != old.type()) {
                throw new ModuleChangeException(name + " is an " + old.type().configName() + "; its replacement must"
                        + " be one too, not an " + replacement.type().configName());
            }
            requireInjectable(replacement);
            ModuleSpec named = new ModuleSpec(replacement.type(), name, replacement.instance(), replacement.origin(),
                    replacement.plugin());
            ParameterTable extended = InjectedParameters.extend(modules.parameters(), named, params);
            ModuleHost fresh = modules.host(named, extended);
            pending = fresh;
            try {
                configure(fresh);
                requireStillRunning(fresh);
                interruptTasksOf(name);
                // the old module stays armed while inactive (its callbacks are skipped), so a rollback is one activate()
                if (!lifecycle.deactivate(old, settings.configureBound())) {
                    closeQuietly(fresh);
                    throw new ModuleChangeException("module " + name + " did not deactivate within "
                            + settings.configureBound().toMillis() + " ms (it is stuck in " + old.activity()
                            + "()): nothing was replaced; remove it instead");
                }
                try {
                    activate(fresh);
                } catch (ModuleChangeException e) {
                    reactivate(old);
                    throw e;
                }
                if (!modules.swapUnlessSealed(old, fresh)) {
                    closeQuietly(fresh);
                    throw stoppedDuring(fresh);
                }
            } finally {
                pending = null;
            }
            old.disarm();
            lifecycle.close(old, settings.configureBound());
            ModuleLifecycle.closePlugin(old.spec());
            modules.adoptParameters(extended);
            LOG.info("module {} replaced by {} ({})", name, named.instance().getClass().getName(), named.origin());
            return ModuleView.of(fresh);
        } finally {
            lock.unlock();
        }
    }

    /** The module a change in progress is bringing up (not listed yet), if any; for the stop path. */
    Optional<ModuleHost> inProgress() {
        return Optional.ofNullable(pending);
    }

    private void requireRunning() throws ModuleChangeException {
        SystemPhase p = phase.get();
        if (p != SystemPhase.RUNNING) {
            throw new ModuleChangeException("the system is not running (" + p + ")");
        }
    }

    /** After configure, which may take long: a system that began to stop meanwhile takes the change no further. */
    private void requireStillRunning(ModuleHost configured) throws ModuleChangeException {
        if (phase.get() != SystemPhase.RUNNING) {
            closeQuietly(configured);
            throw stoppedDuring(configured);
        }
    }

    private ModuleChangeException stoppedDuring(ModuleHost h) {
        return new ModuleChangeException("the system began to stop while " + h.name() + " was being configured ("
                + phase.get() + "): the change is abandoned");
    }

    private ModuleHost running(String name) throws ModuleChangeException {
        ModuleHost h = modules.named(name);
        if (h == null) {
            throw new ModuleChangeException("no module named " + name + " (running: " + modules.names() + ")");
        }
        return h;
    }

    private static void requireInjectable(ModuleSpec spec) throws ModuleChangeException {
        if (spec.type().single()) {
            throw new ModuleChangeException("a system has exactly one " + spec.type().configName()
                    + ": it cannot be injected, removed or replaced at run time (only ISensor and IAdviser modules can)");
        }
    }

    /** Configures a new module; one that fails is closed, one that does not return in time is abandoned. */
    private void configure(ModuleHost h) throws ModuleChangeException {
        try {
            lifecycle.configure(h);
        } catch (StartupException e) {
            giveUp(h, "configure", e);
            if (phase.get() != SystemPhase.RUNNING) {
                throw stoppedDuring(h);
            }
            throw new ModuleChangeException(e.getMessage(), e.getCause());
        }
    }

    /** Activates a new module; one that fails is closed, one that does not return in time is abandoned. */
    private void activate(ModuleHost h) throws ModuleChangeException {
        try {
            lifecycle.activate(h);
        } catch (StartupException e) {
            giveUp(h, "activate", e);
            throw new ModuleChangeException(e.getMessage(), e.getCause());
        }
    }

    private void giveUp(ModuleHost h, String step, StartupException e) {
        if (ModuleLifecycle.timedOut(e)) {
            lifecycle.abandon(h, step, settings.configureBound());
        } else {
            closeQuietly(h);
        }
    }

    /** After a replacement failed to activate: the old module runs again (it was only deactivated). */
    private void reactivate(ModuleHost old) {
        try {
            old.lifecycle("activate", () -> old.module().activate(), settings.configureBound());
            old.setState(ModuleState.ACTIVE);
        } catch (Throwable ex) {
            old.markFailed();
            LOG.error("module {}: could not reactivate the old version after a failed replace: {}", old.name(),
                    ModuleLifecycle.describe(ex));
        }
    }

    /** Closes a module of a change that did not go through (its strand is free: it returned from its calls). */
    private void closeQuietly(ModuleHost h) {
        h.disarm();
        if (h.state() == ModuleState.ACTIVE) {
            lifecycle.deactivate(h, settings.configureBound());
        }
        lifecycle.close(h, settings.configureBound());
    }

    private void interruptTasksOf(String adviser) {
        ModuleHost executorHost = modules.single(ModuleType.EXECUTOR);
        try {
            executorHost.lifecycle("interrupt tasks of " + adviser, () -> {
                ITaskExecutor executor = (ITaskExecutor) executorHost.module();
                for (ActiveTask t : executor.running()) {
                    if (t.adviser().equals(adviser)) {
                        executor.interrupt(t, adviser + " was removed");
                    }
                }
            }, settings.controlCallBound());
        } catch (Exception e) {
            LOG.warn("could not interrupt the tasks of {}: {}", adviser, ModuleLifecycle.describe(e));
        }
    }
}
