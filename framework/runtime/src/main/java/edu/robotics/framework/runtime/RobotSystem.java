package edu.robotics.framework.runtime;

import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Resource;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.injection.InjectionConfig;
import edu.robotics.framework.runtime.injection.InjectionServer;
import edu.robotics.framework.runtime.injection.InjectionSetupException;
import edu.robotics.framework.runtime.params.ModuleParameters;
import edu.robotics.framework.runtime.schedule.Scheduler;
import edu.robotics.framework.runtime.schedule.Strand;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A running system: the modules of a {@link SystemPlan} hosted on their own strands, the shared
 * devices, the control loop, the status reporter and the watchdog. This class owns the lifecycle;
 * its parts own the rest: {@link HostedModules} (the modules and their hosts), {@link ModuleLifecycle}
 * (one module's steps), {@link ModuleChanges} (inject, replace, remove at run time),
 * {@link StopSequence} (the stop path), {@link SensingRequests} (active sensors), the
 * {@link InjectionServer} (the network interface) and {@link ProcessShutdown} (the JVM hook).
 *
 * <p>Start-up configures every module in order (space, executor, arbiter, sensors, advisers), then
 * activates them in the same order, then tells the devices the system is active; any failure before
 * that point closes what was opened and nothing has moved. Shutdown stops motion first, then
 * deactivates and closes everything in reverse order, within a time budget. A stop may come at any
 * time, during start-up too: it never waits for {@code start()}, a module change or a module
 * callback (see {@link StopSequence}).
 *
 * <p>An {@link Error} in a module's code fails that module only. One in a framework thread (a strand
 * outside module callbacks, a device's or the runtime's worker) leaves a system that cannot be
 * trusted to drive: it is stopped at once, motion first, and {@link #frameworkFailure()} says why
 * ({@code robot.jar} then exits 1).
 */
public final class RobotSystem implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    private final SystemPlan plan;
    private final Scheduler scheduler;
    private final RuntimeSettings settings;
    private final ICollaborationSpace space;
    private final ActuatorRegistry actuators = new ActuatorRegistry();
    private final DeviceRegistry devices;
    private final HostedModules modules;
    private final TaskEnvironment tasks;
    private final ControlLoop control;
    private final StatusReporter status;
    private final ModuleLifecycle lifecycle;
    private final ModuleChanges changes;
    private final StopSequence stopSequence;
    private final AdviserSwitches adviserSwitches = new AdviserSwitches();
    private final LiveControls live;
    private final CountDownLatch stopped = new CountDownLatch(1);
    private final CountDownLatch startFinished = new CountDownLatch(1);
    private final AbandonedModules abandoned = new AbandonedModules();
    /** Guards the phase's transitions (held for no longer than a compare and a write). */
    private final Object phaseLock = new Object();
    private final AtomicBoolean faulted = new AtomicBoolean();
    private volatile String frameworkFailure;
    /** Memory given back at a framework failure, so the stop path can run even when the heap is exhausted. */
    private volatile byte[] emergencyReserve = new byte[1 << 20];
    /** The control loop as drivers see it; made before the loop itself, which needs the devices. */
    private final ControlLoopStatus controlStatus = new ControlLoopStatus() {
        @Override
        public long lastCycleNanos() {
            ControlLoop c = control;
            return c == null ? Long.MIN_VALUE : c.lastCycleNanos();
        }

        @Override
        public long cycles() {
            ControlLoop c = control;
            return c == null ? 0 : c.cycles();
        }
    };
    private volatile SystemPhase phase = SystemPhase.NEW;
    /** The process hook owner this system registered with, or null. */
    private ProcessShutdown shutdownOwner;
    /** The network injection server, or null when {@code injection.port} is unset (or not open yet). */
    private final AtomicReference<InjectionServer> injection = new AtomicReference<>();

    public RobotSystem(SystemPlan plan, Scheduler scheduler) {
        this.plan = plan;
        this.scheduler = scheduler;
        this.settings = RuntimeSettings.from(new ModuleParameters(null, plan.parameters()));
        this.space = (ICollaborationSpace) spaceSpec(plan).instance();
        scheduler.onUncaught(this::frameworkFault);
        this.devices = new DeviceRegistry(scheduler, space, this::systemParameters, controlStatus, actuators,
                this::frameworkFault);
        this.modules = new HostedModules(scheduler, settings, space, plan.parameters(), devices, controlStatus);
        for (ModuleSpec m : plan.modules()) {
            modules.add(modules.host(m, plan.parameters()));
        }
        ModuleHost executorHost = modules.single(ModuleType.EXECUTOR);
        Strand controlStrand = scheduler.strand("control");
        this.tasks = new TaskEnvironment(space, actuators, this::controlCycleNanos, new SensingRequests(modules),
                executorHost);
        this.control = new ControlLoop(controlStrand, () -> adviserSwitches.enabled(modules.advisers()),
                modules.single(ModuleType.ARBITER),
                executorHost, tasks, h -> h.context().space(), actuators::provides, scheduler.clock(),
                settings.controlPeriod(), settings.controlCallBound());
        this.status = new StatusReporter(modules, control, tasks, space, scheduler, settings);
        this.live = new LiveControls(modules, control, controlStrand, adviserSwitches, settings);
        this.lifecycle = new ModuleLifecycle(settings, space, tasks, control, devices, abandoned);
        this.changes = new ModuleChanges(modules, lifecycle, settings, () -> phase);
        this.stopSequence = new StopSequence(settings, devices, control, status, modules, lifecycle, changes, scheduler,
                plan.finder());
    }

    /** The system-wide parameters (full keys) as of now: the configuration's and those injected since. */
    private Parameters systemParameters() {
        return new ModuleParameters(null, modules.parameters());
    }

    /** Clock time of the control cycle now running (tasks read it); the loop exists once a task runs. */
    private long controlCycleNanos() {
        return control.cycleNanos();
    }

    private static ModuleSpec spaceSpec(SystemPlan plan) {
        for (ModuleSpec m : plan.modules()) {
            if (m.type() == ModuleType.SPACE) {
                return m;
            }
        }
        throw new IllegalArgumentException("the plan has no " + ModuleType.SPACE.configName());
    }

    /**
     * Configures and activates every module, then starts the control loop. A stop during start-up
     * ends it: the stop path tears down what was made, and this throws.
     */
    public void start() throws StartupException {
        synchronized (phaseLock) {
            if (phase != SystemPhase.NEW) {
                throw new IllegalStateException("already started");
            }
            phase = SystemPhase.STARTING;
        }
        try {
            startUp();
        } finally {
            startFinished.countDown();
        }
    }

    private void startUp() throws StartupException {
        long t0 = scheduler.clock().nanos();
        List<ModuleHost> configured = new ArrayList<>();
        try {
            // before any module is configured: a misconfigured server refuses start-up with nothing moved
            InjectionServer server = openInjectionServer();
            injection.set(server);
            requireStarting();
            for (ModuleHost h : modules.all()) {
                requireStarting();
                lifecycle.configure(h);
                configured.add(h);
            }
            for (ModuleHost h : modules.all()) {
                requireStarting();
                lifecycle.activate(h);
            }
        } catch (StartupException e) {
            synchronized (phaseLock) {
                if (phase != SystemPhase.STARTING) {
                    // stop() came during start-up: its stop path tears down what was made
                    throw new StartupException("the system was stopped during start-up", e);
                }
                phase = SystemPhase.STOPPING;
            }
            LOG.error("start-up failed: {}; closing what was opened, nothing was activated beyond it", e.getMessage());
            stopSequence.abort(configured, injection.getAndSet(null));
            phase = SystemPhase.STOPPED;
            stopped.countDown();
            throw e;
        }
        synchronized (phaseLock) {
            if (phase != SystemPhase.STARTING) {
                throw new StartupException("the system was stopped during start-up", null);
            }
            phase = SystemPhase.RUNNING;
        }
        // a stop from now on is a normal one; these steps do nothing once it began
        devices.systemActive();
        control.start();
        status.start();
        InjectionServer server = injection.get();
        if (server != null) {
            server.start();
        }
        LOG.info("system from {} active: {} modules in {} ms", plan.source(), modules.size(),
                (scheduler.clock().nanos() - t0) / 1_000_000);
    }

    /** Between the steps of start-up: a stop that came meanwhile ends it. */
    private void requireStarting() throws StartupException {
        if (phase != SystemPhase.STARTING) {
            InjectionServer late = injection.getAndSet(null);
            if (late != null) {
                // opened after the stop path looked for it: nobody else will close it
                late.stop(Duration.ZERO);
                late.close();
            }
            throw new StartupException("the system was stopped during start-up", null);
        }
    }

    private InjectionServer openInjectionServer() throws StartupException {
        InjectionConfig config = InjectionConfig.from(systemParameters());
        if (!config.enabled()) {
            return null;
        }
        if (scheduler.isManual()) {
            throw new StartupException("injection.port is set (" + config.portOrigin() + ") but this system runs on a"
                    + " manual scheduler: the injection server needs real threads", null);
        }
        try {
            return InjectionServer.open(config, this, plan.finder().apiLoader(),
                    new WorkerSet("injection", scheduler, LoggerFactory.getLogger("robot.injection")));
        } catch (InjectionSetupException e) {
            throw new StartupException(e.getMessage(), e);
        }
    }

    /**
     * Stops the system: devices stop motion first, the control loop stops and interrupts every task,
     * then modules are deactivated and closed in reverse start order, all within the shutdown budget
     * (see {@link StopSequence}). Idempotent; safe from any thread (also the JVM shutdown hook), at
     * any time: during start-up, during a module change, while a module is stuck in a callback.
     */
    public void stop() {
        SystemPhase before;
        synchronized (phaseLock) {
            before = phase;
            if (before == SystemPhase.STOPPING || before == SystemPhase.STOPPED) {
                return;
            }
            if (before == SystemPhase.NEW) {
                phase = SystemPhase.STOPPED;
                stopped.countDown();
                return;
            }
            phase = SystemPhase.STOPPING;
        }
        long start = System.nanoTime();
        LOG.info(before == SystemPhase.STARTING ? "shutting down (during start-up)" : "shutting down");
        stopSequence.stop(() -> injection.getAndSet(null), startFinished);
        phase = SystemPhase.STOPPED;
        LOG.info("stopped in {} ms", (System.nanoTime() - start) / 1_000_000);
        stopped.countDown();
        ProcessShutdown owner;
        synchronized (this) {
            owner = shutdownOwner;
        }
        if (owner != null) {
            owner.forget(this);
        }
    }

    /**
     * Stops the system when the JVM receives SIGINT or SIGTERM, through the process's one shutdown
     * hook ({@link ProcessShutdown}); what else must happen at exit registers with
     * {@link edu.robotics.framework.ExitActions} and runs after this system has stopped.
     */
    public void installShutdownHook() {
        installShutdownHook(ProcessShutdown.process());
    }

    /** Registers with a given hook owner (tests run the hook themselves). */
    synchronized void installShutdownHook(ProcessShutdown owner) {
        if (shutdownOwner == null && phase != SystemPhase.STOPPED) {
            shutdownOwner = owner;
            owner.stopAtExit(this);
        }
    }

    /**
     * A framework thread failed with {@code error} outside any module's code: the system is stopped
     * at once, motion first, on a thread of its own, and the failure is kept for
     * {@link #frameworkFailure()}. Only the first failure counts.
     */
    private void frameworkFault(String where, Throwable error) {
        if (!faulted.compareAndSet(false, true)) {
            return;
        }
        emergencyReserve = null;
        frameworkFailure = where + ": " + error;
        try {
            LOG.error("framework thread {} failed with {}: the system can no longer be trusted to drive; stopping it"
                    + " (motors first)", where, error.toString(), error);
        } catch (Throwable ignored) {
            // logging itself may fail when memory is exhausted; stopping matters more
        }
        try {
            Thread t = new Thread(this::stop, "robot-fault-stop");
            t.setDaemon(true);
            t.start();
        } catch (Throwable e) {
            stop();
        }
    }

    /**
     * Why the framework stopped the system by itself (an {@link Error} in a framework thread, such as
     * running out of memory), or empty.
     */
    public Optional<String> frameworkFailure() {
        return Optional.ofNullable(frameworkFailure);
    }

    /** Waits until the system has stopped; true if it did within the timeout. */
    public boolean awaitStop(Duration timeout) throws InterruptedException {
        return stopped.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    @Override
    public void close() {
        stop();
    }

    // ---- run-time changes (module injection) -------------------------------------------------------

    /**
     * Adds a sensor or adviser to the running system: declares and validates its parameters,
     * configures and activates it, and starts driving it, without disturbing anything else. On any
     * failure the module is closed again and the system is exactly as before.
     *
     * @param spec   the module (its name must not be taken)
     * @param params its parameter lines (its own keys, or device keys not yet set)
     * @return the new module's view
     */
    public ModuleView inject(ModuleSpec spec, List<ConfigFile.ParameterLine> params) throws ModuleChangeException {
        return changes.inject(spec, params);
    }

    /**
     * Removes a sensor or adviser: its tasks are interrupted, then it is deactivated and closed, its
     * devices released and its plugin class loader closed. The space keeps everything it posted.
     */
    public void remove(String name) throws ModuleChangeException {
        changes.remove(name);
    }

    /**
     * Hot-swaps a sensor or adviser for a new implementation under the same name: the new one is
     * configured first (if that fails, the old one keeps running untouched), then the old one is
     * deactivated and the new one activated; if activation fails, the old one is reactivated. The
     * space keeps its knowledge throughout.
     */
    public ModuleView replace(String name, ModuleSpec replacement, List<ConfigFile.ParameterLine> params)
            throws ModuleChangeException {
        return changes.replace(name, replacement, params);
    }

    // ---- views --------------------------------------------------------------------------------------

    /** Module listing, adviser switches and live parameters, for a live view (docs/live.md). */
    public LiveControls live() {
        return live;
    }

    /** The collaboration space. */
    public ICollaborationSpace space() {
        return space;
    }

    /** The scheduler every strand and worker of this system runs on. */
    public Scheduler scheduler() {
        return scheduler;
    }

    /** The control loop's health (cycles, time of the last one). */
    public ControlLoopStatus controlLoop() {
        return control;
    }

    public boolean isRunning() {
        return phase == SystemPhase.RUNNING;
    }

    /** Where the injection server listens (the actual port when {@code injection.port=0}), if it runs. */
    public Optional<InetSocketAddress> injectionAddress() {
        InjectionServer s = injection.get();
        return s == null ? Optional.empty() : Optional.of(s.address());
    }

    /**
     * The modules given up on because a call into them did not return within its bound, and still
     * stuck in it (see {@link AbandonedModule}).
     */
    public List<AbandonedModule> abandonedModules() {
        return abandoned.list();
    }

    /**
     * Records a module given up on before it became part of the system: its constructor did not
     * return within the bound ({@code thread} is stuck in it). For the injection server.
     */
    public void recordAbandoned(String name, String className, String origin, String activity, Thread thread) {
        abandoned.add(name, className, origin, activity, thread);
    }

    /** Snapshots of every module, in start order. */
    public List<ModuleView> modules() {
        List<ModuleView> out = new ArrayList<>();
        for (ModuleHost h : modules.all()) {
            out.add(ModuleView.of(h));
        }
        return out;
    }

    /** A module by instance name. */
    public Optional<ModuleView> module(String name) {
        ModuleHost h = modules.named(name);
        return h == null ? Optional.empty() : Optional.of(ModuleView.of(h));
    }

    /**
     * Makes an actuator available to tasks without a device, for test harnesses and applications
     * that embed the framework (a simulated drive, a test double).
     */
    public <A> void provideActuator(Resource resource, Class<A> type, A actuator) {
        actuators.provide(resource, type, actuator);
    }

    /** Names of the open shared devices. */
    public List<String> deviceNames() {
        return new ArrayList<>(devices.names());
    }

    /** The longest a module's constructor, configure() or activate() may take ({@code runtime.configure_bound_ms}). */
    public Duration configureBound() {
        return settings.configureBound();
    }

    RuntimeSettings settings() {
        return settings;
    }
}
