package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.SharedDevice;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

/**
 * The stop path on real threads: motion stops at once, and the whole stop completes, even while a
 * module change is stuck (a module in configure): the stop never waits for the change. The change,
 * once its module returns, finds the system stopped and closes that module again. The waits are on
 * latches the test controls, not on time.
 */
class StopSequenceTest {

    /** A shared device that records being told to stop motion, and being closed. */
    static final class Gizmo implements SharedDevice {
        final CountDownLatch stopping = new CountDownLatch(1);
        volatile boolean closed;

        @Override
        public void systemStopping() {
            stopping.countDown();
        }

        @Override
        public void close() {
            closed = true;
        }
    }

    /** A sensor that acquires the gizmo, as a base driver acquires the robot. */
    public static final class GizmoUser implements ISensor {
        final Gizmo gizmo = new Gizmo();

        @Override
        public void configure(ModuleContext context) throws Exception {
            context.devices().acquire("gizmo", Gizmo.class, c -> gizmo);
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.onSignal();
        }

        @Override
        public void sense() {
            // driven by nothing in this test
        }
    }

    /** A sensor whose configure() blocks until the test releases it (or its thread is interrupted). */
    public static final class SlowToConfigure implements ISensor {
        final CountDownLatch entered = new CountDownLatch(1);
        final CountDownLatch release = new CountDownLatch(1);
        final List<String> lifecycle = new java.util.concurrent.CopyOnWriteArrayList<>();

        @Override
        public void configure(ModuleContext context) throws InterruptedException {
            entered.countDown();
            try {
                release.await(30, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                lifecycle.add("configure interrupted");
                throw e;
            }
            lifecycle.add("configure");
        }

        @Override
        public void activate() {
            lifecycle.add("activate");
        }

        @Override
        public void close() {
            lifecycle.add("close");
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.onSignal();
        }

        @Override
        public void sense() {
            // never driven
        }
    }

    private static ModuleSpec spec(IModule m, String origin) {
        return new ModuleSpec(ModuleType.of(m).orElseThrow(), m.getClass().getSimpleName(), m, origin, Optional.empty());
    }

    private static RobotSystem system(IModule... modules) throws Exception {
        List<ModuleSpec> specs = new ArrayList<>();
        for (IModule m : List.of(new DCS(), new DfltExecutor(), new DfltArbiter())) {
            specs.add(spec(m, "test"));
        }
        for (IModule m : modules) {
            specs.add(spec(m, "test"));
        }
        List<ConfigFile.ParameterLine> lines = List.of(new ConfigFile.ParameterLine(1, "status.period_s", "0"));
        return new RobotSystem(new SystemAssembler().planFor("stop", specs, lines), new ThreadScheduler());
    }

    @Test
    void theStopCompletesWithoutWaitingForAStuckModuleChangeWhichIsThenAbandoned() throws Exception {
        GizmoUser user = new GizmoUser();
        RobotSystem sys = system(user);
        sys.start();
        SlowToConfigure slow = new SlowToConfigure();
        AtomicReference<String> refusal = new AtomicReference<>();
        Thread injector = new Thread(() -> {
            try {
                sys.inject(spec(slow, "injected from test"), List.of());
            } catch (ModuleChangeException e) {
                refusal.set(e.getMessage());
            }
        }, "injector");
        Thread stopper = new Thread(sys::stop, "stopper");
        try {
            injector.start();
            assertThat(slow.entered.await(10, TimeUnit.SECONDS)).as("the injected module is in configure").isTrue();
            stopper.start();
            assertThat(user.gizmo.stopping.await(10, TimeUnit.SECONDS))
                    .as("the device is told to stop motion while the change is still in progress").isTrue();
            stopper.join(10_000);
            assertThat(stopper.isAlive()).as("the stop does not wait for the change").isFalse();
            assertThat(sys.awaitStop(Duration.ZERO)).isTrue();
            assertThat(user.gizmo.closed).isTrue();
            assertThat(injector.isAlive()).as("the change is still stuck in configure").isTrue();
        } finally {
            slow.release.countDown();
        }
        injector.join(10_000);
        assertThat(injector.isAlive()).isFalse();
        assertThat(refusal.get()).contains("the system began to stop while SlowToConfigure was being configured");
        // the stop interrupts the threads of the strands it ends (the module's is stuck in configure)
        assertThat(slow.lifecycle).containsExactly("configure interrupted", "close");
        assertThat(sys.module("SlowToConfigure")).isEmpty();
    }
}
