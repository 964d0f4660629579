package edu.robotics.framework.runtime;

import edu.robotics.framework.ITaskExecutor;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.runtime.injection.InjectionServer;
import edu.robotics.framework.runtime.loading.ModuleClassFinder;
import edu.robotics.framework.runtime.schedule.Scheduler;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The order in which a system stops, within {@code runtime.shutdown_bound_ms}. First motion stops:
 * the control loop and the status reporter stop scheduling, and every device is told, each on a
 * thread of its own and all at once (a base driver has its link thread send STOP, ENABLE 0 and
 * CLOSE); this step takes no lock and calls no module. Then the module list is sealed (a change
 * still in progress finishes by closing its module again; nobody waits for it), and the injection
 * server stops, every task is interrupted, and the modules are disarmed, deactivated and closed in
 * reverse start order, each step with a share of what is left of the budget, so a module stuck in a
 * callback costs that share and no more; last the leftover devices, the strands and the plugin class
 * loaders are closed. Every wait here is bounded: the stop path never waits on a module change or
 * for a module callback beyond its share.
 */
final class StopSequence {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    private final RuntimeSettings settings;
    private final DeviceRegistry devices;
    private final ControlLoop control;
    private final StatusReporter status;
    private final HostedModules modules;
    private final ModuleLifecycle lifecycle;
    private final ModuleChanges changes;
    private final Scheduler scheduler;
    private final ModuleClassFinder plugins;

    StopSequence(RuntimeSettings settings, DeviceRegistry devices, ControlLoop control, StatusReporter status,
                 HostedModules modules, ModuleLifecycle lifecycle, ModuleChanges changes, Scheduler scheduler,
                 ModuleClassFinder plugins) {
        this.settings = settings;
        this.devices = devices;
        this.control = control;
        this.status = status;
        this.modules = modules;
        this.lifecycle = lifecycle;
        this.changes = changes;
        this.scheduler = scheduler;
        this.plugins = plugins;
    }

    /**
     * Stops a running (or starting) system: motion first, then everything else in reverse order.
     *
     * @param injection     takes the injection server (null when there is none, or none yet)
     * @param startFinished counted down when {@code start()} has returned (at once if it had already)
     */
    void stop(Supplier<InjectionServer> injection, CountDownLatch startFinished) {
        long start = System.nanoTime();
        long budget = settings.shutdownBound().toNanos();
        haltMotion(remaining(start, budget, 2));
        modules.seal();
        changes.inProgress().ifPresent(h -> {
            // a module still being configured by a change: its workers stop now; the change closes the rest
            h.disarm();
            h.workers.stopAll(remaining(start, budget, 8));
        });
        try {
            // start-up notices the stop at its next step; a module stuck in configure is not waited for
            startFinished.await(remaining(start, budget, 8).toNanos(), TimeUnit.NANOSECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        InjectionServer server = injection.get();
        if (server != null) {
            server.stop(remaining(start, budget, 4));
        }
        ModuleHost executorHost = modules.single(ModuleType.EXECUTOR);
        if (executorHost.state() != ModuleState.LOADED && executorHost.state() != ModuleState.CLOSED) {
            try {
                executorHost.lifecycle("interruptAll", () -> ((ITaskExecutor) executorHost.module())
                        .interruptAll("shutdown"), remaining(start, budget, 4));
            } catch (Exception e) {
                LOG.warn("could not interrupt the running tasks: {}", ModuleLifecycle.describe(e));
            }
        }
        List<ModuleHost> reverse = modules.reversed();
        for (ModuleHost h : reverse) {
            h.disarm();
        }
        for (ModuleHost h : reverse) {
            if (h.state() == ModuleState.ACTIVE || h.state() == ModuleState.RESTARTING) {
                lifecycle.deactivate(h, remaining(start, budget, 3));
            }
        }
        for (ModuleHost h : reverse) {
            // a module start-up never configured (LOADED) has nothing to close
            if (h.state() != ModuleState.CLOSED && h.state() != ModuleState.LOADED) {
                lifecycle.close(h, remaining(start, budget, 2));
                ModuleLifecycle.closePlugin(h.spec());
            }
        }
        devices.closeAll(remaining(start, budget, 2));
        release(server);
    }

    /**
     * Undoes a start-up that failed: motion stops (nothing was told to move), the active modules are
     * deactivated and the configured ones closed, in reverse order.
     *
     * @param configured the modules whose configure() succeeded
     */
    void abort(List<ModuleHost> configured, InjectionServer injection) {
        Duration bound = settings.shutdownBound();
        control.stop();
        status.stop();
        devices.systemStopping(bound);
        modules.seal();
        if (injection != null) {
            injection.stop(bound);
        }
        List<ModuleHost> reverse = modules.reversed();
        for (ModuleHost h : reverse) {
            if (h.state() == ModuleState.ACTIVE) {
                lifecycle.deactivate(h, bound);
            }
        }
        for (ModuleHost h : reverse) {
            if (configured.contains(h) || h.state() == ModuleState.FAILED) {
                lifecycle.close(h, bound);
            }
        }
        devices.closeAll(bound);
        release(injection);
    }

    /**
     * The first step, which must stay free of locks and module calls: the loops stop scheduling, the
     * devices are told to stop motion (each on a thread of its own, waited for at most {@code bound}).
     */
    private void haltMotion(Duration bound) {
        control.stop();
        status.stop();
        devices.systemStopping(bound);
    }

    private void release(InjectionServer injection) {
        if (injection != null) {
            injection.close();
        }
        scheduler.close();
        plugins.close();
    }

    private static Duration remaining(long start, long budget, int share) {
        long left = budget - (System.nanoTime() - start);
        return Duration.ofNanos(Math.max(1_000_000, left / share));
    }
}
