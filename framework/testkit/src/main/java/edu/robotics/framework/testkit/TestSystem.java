package edu.robotics.framework.testkit;

import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.IModule;
import edu.robotics.framework.Key;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Post;
import edu.robotics.framework.Resource;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.ModuleView;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.StartupException;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.SystemPlan;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import edu.robotics.framework.runtime.schedule.ManualScheduler;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * A whole system on a manual clock, for module tests: the real runtime (space, arbiter, executor,
 * control loop, restart policy) with every callback run deterministically on the test thread when
 * the test calls {@link #advance}. No sleeps, same result on any machine.
 *
 * <pre>{@code
 * try (TestSystem sys = TestSystem.builder().sensor(new ObjectSensor()).parameter("ObjectSensor.lambda_deg", "10").build()) {
 *     sys.post(LaserRangeScanData.KEY, scan);
 *     sys.advance(Duration.ofMillis(100));
 *     assertThat(sys.space().latest(MapVectors.KEY)).isPresent();
 * }
 * }</pre>
 */
public final class TestSystem implements AutoCloseable {
    private final RobotSystem system;
    private final ManualScheduler scheduler;

    private TestSystem(RobotSystem system, ManualScheduler scheduler) {
        this.system = system;
        this.scheduler = scheduler;
        // a post from a driver's worker thread wakes awaitUntil, like an action queued on a strand
        system.space().subscribe("", post -> scheduler.noteActivity());
    }

    /**
     * For modules with real I/O (a driver against a fake device on a socket): runs what is queued,
     * checks the condition, and waits (real time) for the next post or queued action, until the
     * condition holds. The manual clock does not move; call {@link #advance} for that. Fails after
     * {@code timeout} with a message naming {@code what}.
     */
    public void awaitUntil(java.util.function.BooleanSupplier condition, Duration timeout, String what)
            throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (true) {
            long seen = scheduler.activityVersion();
            scheduler.runUntilIdle();
            if (condition.getAsBoolean()) {
                return;
            }
            if (!scheduler.awaitActivity(seen, deadline)) {
                scheduler.runUntilIdle();
                if (condition.getAsBoolean()) {
                    return;
                }
                throw new AssertionError("timed out after " + timeout.toSeconds() + " s waiting until " + what);
            }
        }
    }

    public static Builder builder() {
        return new Builder();
    }

    /**
     * Starts the system a configuration file defines, as {@code robot.jar FILE} would (the same
     * validation; relative paths resolved against the file's directory), but on {@code clock}: a test
     * of a shipped configuration that runs the same on any machine. Modules that talk to devices do so
     * for real.
     *
     * @throws IllegalArgumentException listing every error, each as {@code FILE:LINE: message}, when
     *                                  the file is invalid
     */
    public static TestSystem fromFile(java.nio.file.Path file, ManualClock clock) throws StartupException {
        SystemPlan plan;
        try {
            plan = new SystemAssembler(TestSystem.class.getClassLoader()).assemble(ConfigFile.read(file));
        } catch (InvalidConfigurationException e) {
            throw new IllegalArgumentException(e.getMessage(), e);
        }
        ManualScheduler scheduler = new ManualScheduler(clock);
        RobotSystem system = new RobotSystem(plan, scheduler);
        system.start();
        scheduler.runUntilIdle();
        return new TestSystem(system, scheduler);
    }

    /** Moves the clock forward, running every timer, callback and control cycle due, in order. */
    public TestSystem advance(Duration d) {
        scheduler.advance(d);
        return this;
    }

    /** Runs queued callbacks without moving time. */
    public TestSystem runUntilIdle() {
        scheduler.runUntilIdle();
        return this;
    }

    /** Posts as the test (source {@code "test"}) and delivers the resulting callbacks. */
    public <T> Post<T> post(Key<T> key, T value) {
        Post<T> p = system.space().post("test", key, value);
        scheduler.runUntilIdle();
        return p;
    }

    public ICollaborationSpace space() {
        return system.space();
    }

    /** The newest value of a key, if any. */
    public <T> Optional<T> latest(Key<T> key) {
        return system.space().latest(key).map(Post::value);
    }

    public ManualClock clock() {
        return scheduler.manualClock();
    }

    public RobotSystem system() {
        return system;
    }

    public ManualScheduler scheduler() {
        return scheduler;
    }

    /** The module with this instance name. */
    public ModuleView module(String name) {
        return system.module(name).orElseThrow(() -> new IllegalArgumentException("no module " + name));
    }

    @Override
    public void close() {
        system.stop();
    }

    /** Collects modules, parameters and actuators; {@link #build()} starts the system. */
    public static final class Builder {
        private final List<ModuleSpec> modules = new ArrayList<>();
        private final List<ConfigFile.ParameterLine> parameters = new ArrayList<>();
        private final List<java.util.function.Consumer<RobotSystem>> actuators = new ArrayList<>();
        private ManualClock clock = new ManualClock();
        private int line;

        /** Adds a module of the type it implements (ISensor, IAdviser, ...). */
        public Builder module(IModule module) {
            ModuleType type = ModuleType.of(module).orElseThrow(
                    () -> new IllegalArgumentException(module.getClass().getName() + " implements no module type"));
            modules.add(new ModuleSpec(type, module.getClass().getSimpleName(), module, "test:" + (++line),
                    Optional.empty()));
            return this;
        }

        public Builder sensor(edu.robotics.framework.ISensor sensor) {
            return module(sensor);
        }

        public Builder adviser(edu.robotics.framework.IAdviser adviser) {
            return module(adviser);
        }

        /** Sets a parameter as a configuration line would ({@code ObjectSensor.lambda_deg}, {@code "10"}). */
        public Builder parameter(String key, String value) {
            parameters.add(new ConfigFile.ParameterLine(++line, key, value));
            return this;
        }

        /** Provides an actuator (a test double for the drive) to tasks that declare the resource. */
        public <A> Builder actuator(Resource resource, Class<A> type, A actuator) {
            actuators.add(sys -> sys.provideActuator(resource, type, actuator));
            return this;
        }

        /** Uses this clock (default: a new ManualClock at 0). */
        public Builder clock(ManualClock c) {
            this.clock = c;
            return this;
        }

        /**
         * Validates and starts the system: missing core modules get the defaults (DCS, DfltArbiter,
         * DfltExecutor). Invalid parameters throw {@link IllegalArgumentException} listing every error.
         */
        public TestSystem build() throws StartupException {
            List<ModuleSpec> all = new ArrayList<>(modules);
            addDefault(all, ModuleType.SPACE, new DCS());
            addDefault(all, ModuleType.EXECUTOR, new DfltExecutor());
            addDefault(all, ModuleType.ARBITER, new DfltArbiter());
            SystemPlan plan;
            try {
                plan = new SystemAssembler(TestSystem.class.getClassLoader()).planFor("test", all, parameters);
            } catch (InvalidConfigurationException e) {
                throw new IllegalArgumentException(e.getMessage(), e);
            }
            ManualScheduler scheduler = new ManualScheduler(clock);
            RobotSystem system = new RobotSystem(plan, scheduler);
            for (java.util.function.Consumer<RobotSystem> a : actuators) {
                a.accept(system);
            }
            system.start();
            scheduler.runUntilIdle();
            return new TestSystem(system, scheduler);
        }

        private static void addDefault(List<ModuleSpec> all, ModuleType type, IModule module) {
            for (ModuleSpec s : all) {
                if (s.type() == type) {
                    return;
                }
            }
            all.add(new ModuleSpec(type, module.getClass().getSimpleName(), module, "default", Optional.empty()));
        }
    }
}
