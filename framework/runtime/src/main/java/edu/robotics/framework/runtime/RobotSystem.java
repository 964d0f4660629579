package edu.robotics.framework.runtime;

import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.ITaskExecutor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.ModuleHealth;
import edu.robotics.framework.runtime.injection.InjectionConfig;
import edu.robotics.framework.runtime.injection.InjectionServer;
import edu.robotics.framework.runtime.injection.InjectionSetupException;
import edu.robotics.framework.runtime.params.ModuleParameters;
import edu.robotics.framework.runtime.params.ParameterTable;
import edu.robotics.framework.runtime.schedule.Scheduler;
import edu.robotics.framework.runtime.schedule.Strand;
import edu.robotics.framework.task.SensingRequest;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A running system: the modules of a {@link SystemPlan} hosted on their own strands, the shared
 * devices, the control loop, the status reporter and the watchdog. Start-up configures every module
 * in order (space, executor, arbiter, sensors, advisers), then activates them in the same order,
 * then tells the devices the system is active; any failure before that point closes what was opened
 * and nothing has moved. Shutdown stops motion first, then deactivates and closes everything in
 * reverse order, within a time budget.
 */
public final class RobotSystem implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    private enum Phase { NEW, STARTING, RUNNING, STOPPING, STOPPED }

    private final SystemPlan plan;
    private final Scheduler scheduler;
    private final RuntimeSettings settings;
    private volatile ParameterTable parameters;
    private final ICollaborationSpace space;
    private final ActuatorRegistry actuators = new ActuatorRegistry();
    private final DeviceRegistry devices;
    private final List<ModuleHost> hosts = new CopyOnWriteArrayList<>();
    private final Map<ModuleHost, ModuleHost.Context> contexts = new ConcurrentHashMap<>();
    private final ModuleHost executorHost;
    private final ModuleHost arbiterHost;
    private final TaskEnvironment tasks;
    private final ControlLoop control;
    private final StatusReporter status;
    private final ControlLoopStatus controlStatus;
    private final CountDownLatch stopped = new CountDownLatch(1);
    private volatile Phase phase = Phase.NEW;
    private Thread shutdownHook;
    /** The network injection server, or null when {@code injection.port} is unset. */
    private volatile InjectionServer injection;

    public RobotSystem(SystemPlan plan, Scheduler scheduler) {
        this.plan = plan;
        this.scheduler = scheduler;
        this.parameters = plan.parameters();
        Parameters all = new ModuleParameters(null, parameters);
        this.settings = RuntimeSettings.from(all);
        ModuleSpec spaceSpec = find(ModuleType.SPACE);
        this.space = (ICollaborationSpace) spaceSpec.instance();
        Strand controlStrand = scheduler.strand("control");
        ControlLoopStatus[] controlRef = new ControlLoopStatus[1];
        ControlLoopStatus controlStatus = new ControlLoopStatus() {
            @Override
            public long lastCycleNanos() {
                return controlRef[0] == null ? Long.MIN_VALUE : controlRef[0].lastCycleNanos();
            }

            @Override
            public long cycles() {
                return controlRef[0] == null ? 0 : controlRef[0].cycles();
            }
        };
        this.controlStatus = controlStatus;
        this.devices = new DeviceRegistry(scheduler, space, () -> new ModuleParameters(null, this.parameters),
                controlStatus, actuators);
        for (ModuleSpec m : plan.modules()) {
            hosts.add(newHost(m, controlStatus));
        }
        this.executorHost = host(ModuleType.EXECUTOR);
        this.arbiterHost = host(ModuleType.ARBITER);
        ControlLoop[] loopRef = new ControlLoop[1];
        this.tasks = new TaskEnvironment(space, actuators, () -> loopRef[0].cycleNanos(), this::requestSensing,
                executorHost);
        this.control = new ControlLoop(controlStrand, this::adviserHosts, arbiterHost, executorHost, tasks,
                h -> contexts.get(h).space(), actuators::provides, scheduler.clock(), settings.controlPeriod(),
                settings.controlCallBound());
        loopRef[0] = control;
        controlRef[0] = control;
        this.status = new StatusReporter(this, scheduler, settings);
    }

    private ModuleHost newHost(ModuleSpec m, ControlLoopStatus controlStatus) {
        return newHost(m, controlStatus, parameters);
    }

    private ModuleHost newHost(ModuleSpec m, ControlLoopStatus controlStatus, ParameterTable table) {
        Strand strand = scheduler.strand("module " + m.name());
        Logger log = LoggerFactory.getLogger("module." + m.name());
        ModuleHost h = new ModuleHost(m, strand, scheduler.clock(), settings.restartLimit(),
                new WorkerSet(m.name(), scheduler, log));
        Space view = new SpaceView(space, m.name(), h::deliver, h::track);
        contexts.put(h, h.new Context(view, new ModuleParameters(m.namespace(), table),
                devices.forModule(m.name()), controlStatus));
        return h;
    }

    private ModuleSpec find(ModuleType type) {
        for (ModuleSpec m : plan.modules()) {
            if (m.type() == type) {
                return m;
            }
        }
        throw new IllegalArgumentException("the plan has no " + type.configName());
    }

    private ModuleHost host(ModuleType type) {
        for (ModuleHost h : hosts) {
            if (h.type() == type) {
                return h;
            }
        }
        throw new IllegalArgumentException("no " + type.configName());
    }

    private List<ModuleHost> adviserHosts() {
        List<ModuleHost> out = new ArrayList<>();
        for (ModuleHost h : hosts) {
            if (h.type() == ModuleType.ADVISER) {
                out.add(h);
            }
        }
        return out;
    }

    /** Configures and activates every module, then starts the control loop. */
    public synchronized void start() throws StartupException {
        if (phase != Phase.NEW) {
            throw new IllegalStateException("already started");
        }
        phase = Phase.STARTING;
        long t0 = scheduler.clock().nanos();
        List<ModuleHost> configured = new ArrayList<>();
        try {
            // before any module is configured: a misconfigured server refuses start-up with nothing moved
            injection = openInjectionServer();
            for (ModuleHost h : hosts) {
                configure(h);
                configured.add(h);
            }
            for (ModuleHost h : hosts) {
                activate(h);
            }
        } catch (StartupException e) {
            LOG.error("start-up failed: {}; closing what was opened, nothing was activated beyond it", e.getMessage());
            abort(configured);
            throw e;
        }
        devices.systemActive();
        control.start();
        status.start();
        phase = Phase.RUNNING;
        if (injection != null) {
            injection.start();
        }
        LOG.info("system from {} active: {} modules in {} ms", plan.source(), hosts.size(),
                (scheduler.clock().nanos() - t0) / 1_000_000);
    }

    private InjectionServer openInjectionServer() throws StartupException {
        InjectionConfig config = InjectionConfig.from(new ModuleParameters(null, parameters));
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

    private void configure(ModuleHost h) throws StartupException {
        ModuleHost.Context ctx = contexts.get(h);
        try {
            h.lifecycle("configure", () -> h.module().configure(ctx), settings.configureBound());
            h.setState(ModuleState.CONFIGURED);
            h.readSchedule();
            if (h.type() == ModuleType.EXECUTOR) {
                h.lifecycle("bind", () -> ((ITaskExecutor) h.module()).bind(tasks), settings.configureBound());
            }
        } catch (Exception | LinkageError e) {
            h.setState(ModuleState.FAILED);
            throw new StartupException("module " + h.name() + " (" + h.spec().origin() + ") failed to configure: "
                    + describe(e), e);
        }
    }

    private void activate(ModuleHost h) throws StartupException {
        try {
            h.lifecycle("activate", () -> h.module().activate(), settings.configureBound());
        } catch (Exception | LinkageError e) {
            h.setState(ModuleState.FAILED);
            throw new StartupException("module " + h.name() + " (" + h.spec().origin() + ") failed to activate: "
                    + describe(e), e);
        }
        h.setState(ModuleState.ACTIVE);
        h.arm();
        h.subscribeSchedule(space);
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

    private static String describe(Throwable e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.toString() : m;
    }

    private void abort(List<ModuleHost> configured) {
        Duration bound = settings.shutdownBound();
        devices.systemStopping();
        if (injection != null) {
            injection.stop(bound);
        }
        List<ModuleHost> reverse = new ArrayList<>(hosts);
        Collections.reverse(reverse);
        for (ModuleHost h : reverse) {
            if (h.state() == ModuleState.ACTIVE) {
                deactivate(h, bound);
            }
        }
        for (ModuleHost h : reverse) {
            if (configured.contains(h) || h.state() == ModuleState.FAILED) {
                close(h, bound);
            }
        }
        devices.closeAll(bound);
        if (injection != null) {
            injection.close();
        }
        scheduler.close();
        plan.finder().close();
        phase = Phase.STOPPED;
        stopped.countDown();
    }

    /**
     * Stops the system: devices stop motion first, the control loop stops and interrupts every task,
     * then modules are deactivated and closed in reverse start order, all within the shutdown budget.
     * Idempotent; safe from any thread (also the JVM shutdown hook).
     */
    public void stop() {
        synchronized (this) {
            if (phase == Phase.STOPPING || phase == Phase.STOPPED) {
                return;
            }
            if (phase == Phase.NEW) {
                phase = Phase.STOPPED;
                stopped.countDown();
                return;
            }
            phase = Phase.STOPPING;
        }
        long start = System.nanoTime();
        long budget = settings.shutdownBound().toNanos();
        LOG.info("shutting down");
        devices.systemStopping();
        control.stop();
        status.stop();
        if (injection != null) {
            // no module changes while shutting down; one in progress has finished (they hold this monitor)
            injection.stop(remaining(start, budget, 4));
        }
        try {
            executorHost.lifecycle("interruptAll", () -> ((ITaskExecutor) executorHost.module())
                    .interruptAll("shutdown"), remaining(start, budget, 4));
        } catch (Exception e) {
            LOG.warn("could not interrupt the running tasks: {}", describe(e));
        }
        List<ModuleHost> reverse = new ArrayList<>(hosts);
        Collections.reverse(reverse);
        for (ModuleHost h : reverse) {
            h.disarm();
        }
        for (ModuleHost h : reverse) {
            if (h.state() == ModuleState.ACTIVE || h.state() == ModuleState.RESTARTING) {
                deactivate(h, remaining(start, budget, 3));
            }
        }
        for (ModuleHost h : reverse) {
            close(h, remaining(start, budget, 2));
        }
        devices.closeAll(remaining(start, budget, 2));
        if (injection != null) {
            injection.close();
        }
        scheduler.close();
        plan.finder().close();
        phase = Phase.STOPPED;
        long ms = (System.nanoTime() - start) / 1_000_000;
        LOG.info("stopped in {} ms", ms);
        stopped.countDown();
        if (shutdownHook != null && Thread.currentThread() != shutdownHook) {
            try {
                Runtime.getRuntime().removeShutdownHook(shutdownHook);
            } catch (IllegalStateException ignored) {
                // the JVM is already shutting down
            }
        }
    }

    private static Duration remaining(long start, long budget, int share) {
        long left = budget - (System.nanoTime() - start);
        return Duration.ofNanos(Math.max(1_000_000, left / share));
    }

    private void deactivate(ModuleHost h, Duration bound) {
        try {
            h.lifecycle("deactivate", () -> h.module().deactivate(), bound);
            h.setState(ModuleState.INACTIVE);
        } catch (Exception | LinkageError e) {
            LOG.warn("module {} failed to deactivate within {} ms: {}", h.name(), bound.toMillis(), describe(e));
        }
    }

    private void close(ModuleHost h, Duration bound) {
        if (h.state() == ModuleState.CLOSED) {
            return;
        }
        try {
            h.lifecycle("close", () -> h.module().close(), bound);
        } catch (Exception | LinkageError e) {
            LOG.warn("module {} failed to close within {} ms: {}", h.name(), bound.toMillis(), describe(e));
        }
        if (h.state() != ModuleState.FAILED) {
            h.setState(ModuleState.CLOSED);
        }
        h.workers.stopAll(bound);
        devices.release(h.name(), bound);
        h.strand().shutdown(bound);
        if (phase == Phase.STOPPING) {
            closePlugin(h.spec());
        }
    }

    /** Stops the system when the JVM receives SIGINT or SIGTERM. */
    public synchronized void installShutdownHook() {
        if (shutdownHook == null) {
            shutdownHook = new Thread(this::stop, "robot-shutdown");
            Runtime.getRuntime().addShutdownHook(shutdownHook);
        }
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
    public synchronized ModuleView inject(ModuleSpec spec, List<edu.robotics.framework.runtime.config.ConfigFile.ParameterLine> params)
            throws ModuleChangeException {
        requireRunning();
        requireInjectable(spec);
        if (findHost(spec.name()) != null) {
            throw new ModuleChangeException("a module named " + spec.name() + " is already running; use replace");
        }
        ParameterTable extended = InjectedParameters.extend(parameters, spec, params);
        ModuleHost h = bringUp(spec, extended);
        hosts.add(h);
        parameters = extended;
        LOG.info("module {} ({}) injected: {}", spec.name(), spec.type().configName(), spec.origin());
        return view(h);
    }

    /**
     * Removes a sensor or adviser: its tasks are interrupted, then it is deactivated and closed, its
     * devices released and its plugin class loader closed. The space keeps everything it posted.
     */
    public synchronized void remove(String name) throws ModuleChangeException {
        requireRunning();
        ModuleHost h = findHost(name);
        if (h == null) {
            throw new ModuleChangeException("no module named " + name + " (running: " + names() + ")");
        }
        requireInjectable(h.spec());
        interruptTasksOf(name);
        tearDown(h);
        hosts.remove(h);
        LOG.info("module {} removed", name);
    }

    /**
     * Hot-swaps a sensor or adviser for a new implementation under the same name: the new one is
     * configured first (if that fails, the old one keeps running untouched), then the old one is
     * deactivated and the new one activated; if activation fails, the old one is reactivated. The
     * space keeps its knowledge throughout.
     */
    public synchronized ModuleView replace(String name, ModuleSpec replacement,
                                           List<edu.robotics.framework.runtime.config.ConfigFile.ParameterLine> params)
            throws ModuleChangeException {
        requireRunning();
        ModuleHost old = findHost(name);
        if (old == null) {
            throw new ModuleChangeException("no module named " + name + " (running: " + names() + ")");
        }
        requireInjectable(old.spec());
        if (replacement.type() != old.type()) {
            throw new ModuleChangeException(name + " is an " + old.type().configName() + "; its replacement must be"
                    + " one too, not an " + replacement.type().configName());
        }
        requireInjectable(replacement);
        ModuleSpec named = new ModuleSpec(replacement.type(), name, replacement.instance(), replacement.origin(),
                replacement.plugin());
        ParameterTable extended = InjectedParameters.extend(parameters, named, params);
        ModuleHost fresh = newHost(named, controlStatus, extended);
        configureForChange(fresh);
        interruptTasksOf(name);
        // the old module stays armed while inactive (its callbacks are skipped), so a rollback is one activate()
        deactivate(old, settings.configureBound());
        try {
            activateForChange(fresh);
        } catch (ModuleChangeException e) {
            closeQuietly(fresh);
            try {
                old.lifecycle("activate", () -> old.module().activate(), settings.configureBound());
                old.setState(ModuleState.ACTIVE);
            } catch (Exception ex) {
                old.markFailed();
                LOG.error("module {}: could not reactivate the old version after a failed replace: {}", name,
                        describe(ex));
            }
            throw e;
        }
        int index = hosts.indexOf(old);
        hosts.set(index, fresh);
        old.disarm();
        close(old, settings.configureBound());
        closePlugin(old.spec());
        parameters = extended;
        LOG.info("module {} replaced by {} ({})", name, named.instance().getClass().getName(), named.origin());
        return view(fresh);
    }

    private void requireRunning() throws ModuleChangeException {
        if (phase != Phase.RUNNING) {
            throw new ModuleChangeException("the system is not running (" + phase + ")");
        }
    }

    private static void requireInjectable(ModuleSpec spec) throws ModuleChangeException {
        if (spec.type().single()) {
            throw new ModuleChangeException("a system has exactly one " + spec.type().configName()
                    + ": it cannot be injected, removed or replaced at run time (only ISensor and IAdviser modules can)");
        }
    }

    private ModuleHost findHost(String name) {
        for (ModuleHost h : hosts) {
            if (h.name().equals(name)) {
                return h;
            }
        }
        return null;
    }

    private String names() {
        StringBuilder sb = new StringBuilder();
        for (ModuleHost h : hosts) {
            if (sb.length() > 0) {
                sb.append(", ");
            }
            sb.append(h.name());
        }
        return sb.toString();
    }

    private ModuleHost bringUp(ModuleSpec spec, ParameterTable table) throws ModuleChangeException {
        ModuleHost h = newHost(spec, controlStatus, table);
        configureForChange(h);
        try {
            activateForChange(h);
        } catch (ModuleChangeException e) {
            closeQuietly(h);
            throw e;
        }
        return h;
    }

    private void configureForChange(ModuleHost h) throws ModuleChangeException {
        try {
            configure(h);
        } catch (StartupException e) {
            closeQuietly(h);
            throw new ModuleChangeException(e.getMessage(), e.getCause());
        }
    }

    private void activateForChange(ModuleHost h) throws ModuleChangeException {
        try {
            activate(h);
        } catch (StartupException e) {
            throw new ModuleChangeException(e.getMessage(), e.getCause());
        }
    }

    private void closeQuietly(ModuleHost h) {
        h.disarm();
        if (h.state() == ModuleState.ACTIVE) {
            deactivate(h, settings.configureBound());
        }
        close(h, settings.configureBound());
    }

    private void tearDown(ModuleHost h) {
        h.disarm();
        if (h.state() == ModuleState.ACTIVE || h.state() == ModuleState.RESTARTING) {
            deactivate(h, settings.configureBound());
        }
        close(h, settings.configureBound());
        closePlugin(h.spec());
    }

    private static void closePlugin(ModuleSpec spec) {
        if (spec.plugin().isPresent() && spec.origin().startsWith("injected")) {
            try {
                spec.plugin().get().close();
            } catch (java.io.IOException e) {
                LOG.warn("could not close the class loader of {}: {}", spec.name(), e.toString());
            }
        }
    }

    private void interruptTasksOf(String adviser) {
        try {
            executorHost.lifecycle("interrupt tasks of " + adviser, () -> {
                ITaskExecutor executor = (ITaskExecutor) executorHost.module();
                for (edu.robotics.framework.task.ActiveTask t : executor.running()) {
                    if (t.adviser().equals(adviser)) {
                        executor.interrupt(t, adviser + " was removed");
                    }
                }
            }, settings.controlCallBound());
        } catch (Exception e) {
            LOG.warn("could not interrupt the tasks of {}: {}", adviser, describe(e));
        }
    }

    // ---- views --------------------------------------------------------------------------------------

    /** The collaboration space. */
    public ICollaborationSpace space() {
        return space;
    }

    public Scheduler scheduler() {
        return scheduler;
    }

    public ControlLoopStatus controlLoop() {
        return control;
    }

    public boolean isRunning() {
        return phase == Phase.RUNNING;
    }

    /** Where the injection server listens (the actual port when {@code injection.port=0}), if it runs. */
    public Optional<InetSocketAddress> injectionAddress() {
        InjectionServer s = injection;
        return s == null ? Optional.empty() : Optional.of(s.address());
    }

    /** Snapshots of every module, in start order. */
    public List<ModuleView> modules() {
        List<ModuleView> out = new ArrayList<>();
        for (ModuleHost h : hosts) {
            out.add(view(h));
        }
        return out;
    }

    /** A module by instance name. */
    public Optional<ModuleView> module(String name) {
        for (ModuleHost h : hosts) {
            if (h.name().equals(name)) {
                return Optional.of(view(h));
            }
        }
        return Optional.empty();
    }

    private ModuleView view(ModuleHost h) {
        return new ModuleView(h.name(), h.type(), h.module().getClass().getName(), h.state(), h.recentRateHz(),
                h.callbacks(), h.failures(), h.restarts(), h.lastError(), h.spec().origin());
    }

    /**
     * Makes an actuator available to tasks without a device, for test harnesses and applications
     * that embed the framework (a simulated drive, a test double).
     */
    public <A> void provideActuator(edu.robotics.framework.Resource resource, Class<A> type, A actuator) {
        actuators.provide(resource, type, actuator);
    }

    /** Names of the open shared devices. */
    public List<String> deviceNames() {
        return new ArrayList<>(devices.names());
    }

    /** Description of the last committed task, for the status line. */
    String lastCommitted() {
        return tasks.lastCommitted();
    }

    ControlLoop control() {
        return control;
    }

    List<ModuleHost> hosts() {
        return hosts;
    }

    RuntimeSettings settings() {
        return settings;
    }

    /** Runs one control cycle now (tests: also reachable through the scheduler). */
    void runControlCycle() {
        control.cycle();
    }

    // ---- active sensors --------------------------------------------------------------------------

    private SensingRequest requestSensing(String sensorName) {
        Request r = new Request();
        ModuleHost target = null;
        List<String> active = new ArrayList<>();
        for (ModuleHost h : hosts) {
            if (h.schedule() != null && h.schedule().kind() == SensorSchedule.Kind.REQUEST) {
                active.add(h.name());
                if (h.name().equals(sensorName)) {
                    target = h;
                }
            }
        }
        if (target == null) {
            r.finish(true, "no active sensor named " + sensorName + " (active sensors: "
                    + (active.isEmpty() ? "none" : String.join(", ", active)) + ")");
            return r;
        }
        ModuleHost t = target;
        t.strand().execute(() -> {
            if (t.state() != ModuleState.ACTIVE) {
                r.finish(true, sensorName + " is " + t.state());
                return;
            }
            long failuresBefore = t.failures();
            t.sense("sense (requested)");
            boolean failed = t.failures() != failuresBefore;
            r.finish(failed, failed ? t.lastError() : "");
        });
        return r;
    }

    private static final class Request implements SensingRequest {
        private volatile boolean done;
        private volatile boolean failed;
        private volatile String failure = "";

        void finish(boolean failed, String why) {
            this.failed = failed;
            this.failure = why;
            this.done = true;
        }

        @Override
        public boolean done() {
            return done;
        }

        @Override
        public boolean failed() {
            return failed;
        }

        @Override
        public String failure() {
            return failure;
        }
    }

    /** Posts each module's health (the status reporter calls this). */
    void postHealth(long now) {
        for (ModuleHost h : hosts) {
            try {
                space.post("runtime", ModuleHealth.key(h.name()), new ModuleHealth(h.name(), h.type().configName(),
                        h.state().name(), h.callbacks(), h.failures(), h.restarts(), h.recentRateHz(), h.lastError(),
                        now));
            } catch (RuntimeException e) {
                LOG.debug("could not post health of {}: {}", h.name(), e.toString());
            }
        }
    }
}
