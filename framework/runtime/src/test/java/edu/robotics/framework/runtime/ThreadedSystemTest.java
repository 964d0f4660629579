package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.read.ListAppender;
import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.framework.IModule;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.fixtures.BlockingSensor;
import edu.robotics.framework.runtime.fixtures.CountingSensor;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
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
}
