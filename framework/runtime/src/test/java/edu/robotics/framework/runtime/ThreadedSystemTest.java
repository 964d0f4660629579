package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.read.ListAppender;
import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.DeviceContext;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.SharedDevice;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.fixtures.BlockingSensor;
import edu.robotics.framework.runtime.fixtures.CountingSensor;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.slf4j.LoggerFactory;

/**
 * The runtime on real threads: a blocked module is reported and does not stall the others, and
 * shutdown keeps its bound even when a module hangs. These wait on real conditions with generous
 * deadlines; they do not measure speed.
 */
class ThreadedSystemTest {
    private final ListAppender<ILoggingEvent> log = new ListAppender<>();
    private final Logger runtimeLog = (Logger) LoggerFactory.getLogger("robot.runtime");

    private ch.qos.logback.classic.Level levelBefore;

    @BeforeEach
    void captureLog() {
        log.start();
        levelBefore = runtimeLog.getLevel();
        runtimeLog.setLevel(ch.qos.logback.classic.Level.INFO);
        runtimeLog.addAppender(log);
    }

    @AfterEach
    void releaseLog() {
        runtimeLog.detachAppender(log);
        runtimeLog.setLevel(levelBefore);
    }

    private static RobotSystem system(List<String> params, IModule... modules) throws Exception {
        List<ModuleSpec> specs = new ArrayList<>();
        specs.add(spec(new DCS()));
        specs.add(spec(new DfltExecutor()));
        specs.add(spec(new DfltArbiter()));
        for (IModule m : modules) {
            specs.add(spec(m));
        }
        List<ConfigFile.ParameterLine> lines = new ArrayList<>();
        for (String p : params) {
            int eq = p.indexOf('=');
            lines.add(new ConfigFile.ParameterLine(lines.size() + 1, p.substring(0, eq), p.substring(eq + 1)));
        }
        SystemPlan plan = new SystemAssembler().planFor("threaded", specs, lines);
        return new RobotSystem(plan, new ThreadScheduler());
    }

    private static ModuleSpec spec(IModule m) {
        return new ModuleSpec(ModuleType.of(m).orElseThrow(), m.getClass().getSimpleName(), m, "test", Optional.empty());
    }

    private static boolean eventually(BooleanSupplier condition) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (System.nanoTime() < deadline) {
            if (condition.getAsBoolean()) {
                return true;
            }
            TimeUnit.MILLISECONDS.sleep(5);
        }
        return condition.getAsBoolean();
    }

    @Test
    void aBlockedModuleIsReportedWhileTheOthersKeepRunning() throws Exception {
        BlockingSensor blocking = new BlockingSensor();
        CountingSensor counting = new CountingSensor();
        RobotSystem sys = system(List.of("runtime.callback_bound_ms=100", "CountingSensor.rate_hz=100"), blocking,
                counting);
        sys.start();
        try {
            assertThat(blocking.entered.await(10, TimeUnit.SECONDS)).isTrue();
            long before = sys.space().latest(CountingSensor.COUNT).map(p -> p.value()).orElse(0L);
            assertThat(eventually(() -> log.list.stream().anyMatch(e ->
                    e.getFormattedMessage().startsWith("module BlockingSensor has been blocked in sense")))).isTrue();
            assertThat(eventually(() -> sys.space().latest(CountingSensor.COUNT).map(p -> p.value()).orElse(0L)
                    > before + 20)).as("the other sensor kept posting").isTrue();
            long cycles = sys.controlLoop().cycles();
            assertThat(eventually(() -> sys.controlLoop().cycles() > cycles + 3)).as("control loop kept cycling").isTrue();
            blocking.release.countDown();
            assertThat(eventually(() -> log.list.stream().anyMatch(e ->
                    e.getFormattedMessage().equals("module BlockingSensor is responsive again"))))
                    .as(() -> log.list.toString()).isTrue();
        } finally {
            blocking.release.countDown();
            sys.stop();
        }
    }

    @Test
    void shutdownKeepsItsBoundWhenAModuleHangsInDeactivate() throws Exception {
        BlockingSensor hangs = new BlockingSensor();
        hangs.release.countDown();
        hangs.blockInDeactivate = true;
        RobotSystem sys = system(List.of("runtime.shutdown_bound_ms=500"), hangs);
        sys.start();
        Thread stopper = new Thread(sys::stop);
        stopper.start();
        // without the bound this would hang for the 30 s the module blocks
        stopper.join(5_000);
        assertThat(stopper.isAlive()).isFalse();
        assertThat(sys.awaitStop(Duration.ZERO)).isTrue();
        assertThat(log.list).anyMatch(e -> e.getFormattedMessage().startsWith("module BlockingSensor failed to deactivate"));
    }

    /** An adviser whose first advise() blocks until the test releases it. */
    public static final class StuckAdviser implements IAdviser {
        final CountDownLatch entered = new CountDownLatch(1);
        final CountDownLatch release = new CountDownLatch(1);

        @Override
        public void configure(ModuleContext context) {
        }

        @Override
        public Plan advise(AdviserContext context) throws InterruptedException {
            entered.countDown();
            release.await(2, TimeUnit.MINUTES);
            return Plan.none();
        }
    }

    /** An adviser that records the clock time of every cycle it is asked in. */
    public static final class TimedAdviser implements IAdviser {
        final List<Long> cycles = new CopyOnWriteArrayList<>();

        @Override
        public void configure(ModuleContext context) {
        }

        @Override
        public Plan advise(AdviserContext context) {
            cycles.add(context.nowNanos());
            return Plan.none();
        }
    }

    @Test
    void anAdviserWithACallInFlightIsSkippedWithoutWaitingSoTheLoopKeepsItsRate() throws Exception {
        StuckAdviser stuck = new StuckAdviser();
        TimedAdviser timed = new TimedAdviser();
        Duration callBound = Duration.ofSeconds(2);
        RobotSystem sys = system(List.of("control.rate_hz=10", "control.call_bound_ms=" + callBound.toMillis()),
                stuck, timed);
        sys.start();
        try {
            assertThat(stuck.entered.await(30, TimeUnit.SECONDS)).as("the adviser blocks in advise()").isTrue();
            int from = timed.cycles.size();
            // 20 cycles take 2 s at 10 Hz; waiting the 2 s call bound in each would take 40 s
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
            while (timed.cycles.size() < from + 20 && System.nanoTime() < deadline) {
                TimeUnit.MILLISECONDS.sleep(10);
            }
            List<Long> seen = List.copyOf(timed.cycles);
            assertThat(seen.size()).as("cycles while the other adviser is blocked").isGreaterThanOrEqualTo(from + 20);
            int waits = 0;
            for (int i = Math.max(1, from); i < seen.size(); i++) {
                if (seen.get(i) - seen.get(i - 1) >= callBound.toNanos()) {
                    waits++;
                }
            }
            assertThat(waits).as("cycles that waited out the call bound of the blocked adviser").isLessThanOrEqualTo(1);
        } finally {
            stuck.release.countDown();
            sys.stop();
        }
    }

    /** A shared device (framework code, like a base driver) that runs out of memory once the system is active. */
    static final class FailingDevice implements SharedDevice {
        final CountDownLatch stopping = new CountDownLatch(1);
        final DeviceContext context;
        final boolean inWorker;

        FailingDevice(DeviceContext context, boolean inWorker) {
            this.context = context;
            this.inWorker = inWorker;
        }

        @Override
        public void systemActive() {
            if (inWorker) {
                context.workers().start("link", control -> {
                    throw new OutOfMemoryError("Java heap space (thrown by the test device's worker)");
                });
            } else {
                context.execute(() -> {
                    throw new OutOfMemoryError("Java heap space (thrown on the test device's strand)");
                });
            }
        }

        @Override
        public void systemStopping() {
            stopping.countDown();
        }

        @Override
        public void close() {
        }
    }

    /** Acquires a {@link FailingDevice}, as a driver module acquires its robot. */
    public static final class FailingDeviceUser implements ISensor {
        final boolean inWorker;
        volatile FailingDevice device;

        FailingDeviceUser(boolean inWorker) {
            this.inWorker = inWorker;
        }

        @Override
        public void configure(ModuleContext context) throws Exception {
            device = context.devices().acquire("failing", FailingDevice.class, c -> new FailingDevice(c, inWorker));
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.onSignal();
        }

        @Override
        public void sense() {
        }
    }

    @Test
    void anErrorInAFrameworkThreadStopsTheRobotMotionFirstAndIsReported() throws Exception {
        for (boolean inWorker : new boolean[] {true, false}) {
            FailingDeviceUser user = new FailingDeviceUser(inWorker);
            RobotSystem sys = system(List.of(), user);
            sys.start();
            try {
                assertThat(sys.awaitStop(Duration.ofSeconds(20))).as("in a worker: %s; the system stops", inWorker)
                        .isTrue();
                assertThat(user.device.stopping.getCount()).as("the device was told to stop motion").isZero();
                assertThat(sys.isRunning()).isFalse();
                assertThat(sys.frameworkFailure()).hasValueSatisfying(f -> assertThat(f).contains("OutOfMemoryError"));
            } finally {
                sys.stop();
            }
        }
    }
}
