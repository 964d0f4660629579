package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.Post;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.ModuleView;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.fixtures.CountingSensor;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;

/**
 * A real threaded system for injection tests: the core modules plus a {@link CountingSensor} at
 * 200 Hz with a deep history, and the injection server on 127.0.0.1, any free port, with a token
 * in a private file. Waits poll real conditions against a deadline; they never sleep to synchronise.
 */
final class LiveSystem implements AutoCloseable {
    static final String TOKEN = "test-token-0123456789abcdef";
    static final Duration DEADLINE = Duration.ofSeconds(20);

    final RobotSystem system;
    final Path tokenFile;

    private LiveSystem(RobotSystem system, Path tokenFile) {
        this.system = system;
        this.tokenFile = tokenFile;
    }

    /** Starts a system; {@code extra} are more parameter lines (key=value). */
    static LiveSystem start(Path dir, String... extra) throws Exception {
        Path token = dir.resolve("token");
        Files.writeString(token, TOKEN + "\n");
        if (java.nio.file.FileSystems.getDefault().supportedFileAttributeViews().contains("posix")) {
            Files.setPosixFilePermissions(token, java.nio.file.attribute.PosixFilePermissions.fromString("rw-------"));
        }
        List<String> params = new ArrayList<>(List.of("CountingSensor.rate_hz=200", "DCS.history=1000000",
                "status.period_s=0", "injection.port=0", "injection.token_file=" + token));
        params.addAll(List.of(extra));
        RobotSystem sys = new RobotSystem(plan(params, new CountingSensor()), new ThreadScheduler());
        sys.start();
        return new LiveSystem(sys, token);
    }

    static edu.robotics.framework.runtime.SystemPlan plan(List<String> params, IModule... modules) throws Exception {
        List<ModuleSpec> specs = new ArrayList<>();
        for (IModule m : List.of(new DCS(), new DfltExecutor(), new DfltArbiter())) {
            specs.add(spec(m));
        }
        for (IModule m : modules) {
            specs.add(spec(m));
        }
        List<ConfigFile.ParameterLine> lines = new ArrayList<>();
        for (String p : params) {
            int eq = p.indexOf('=');
            lines.add(new ConfigFile.ParameterLine(lines.size() + 1, p.substring(0, eq), p.substring(eq + 1)));
        }
        return new SystemAssembler().planFor("live", specs, lines);
    }

    private static ModuleSpec spec(IModule m) {
        return new ModuleSpec(ModuleType.of(m).orElseThrow(), m.getClass().getSimpleName(), m, "test", Optional.empty());
    }

    InetSocketAddress address() {
        return system.injectionAddress().orElseThrow();
    }

    InjectionClient client() throws Exception {
        return InjectionClient.connect(address(), TOKEN, Duration.ofSeconds(5), DEADLINE);
    }

    long counter() {
        return system.space().latest(CountingSensor.COUNT).map(Post::value).orElse(0L);
    }

    /** Waits until the counter has advanced by {@code n} from now: the sensor is still posting. */
    void awaitCounterAdvances(long n) throws InterruptedException {
        long from = counter();
        assertThat(eventually(() -> counter() >= from + n)).as("the counter advances past %d", from + n).isTrue();
    }

    /** Waits until the control loop has run {@code n} more cycles. */
    void awaitControlCycles(long n) throws InterruptedException {
        long from = system.controlLoop().cycles();
        assertThat(eventually(() -> system.controlLoop().cycles() >= from + n)).as("the control loop cycles").isTrue();
    }

    /** Every counter post from 1 to the newest, none missing, and the sensor never failed or restarted. */
    void assertCounterGaplessAndNeverRestarted() {
        List<Post<Long>> h = system.space().history(CountingSensor.COUNT);
        assertThat(h).isNotEmpty();
        assertThat(h.get(0).value()).isEqualTo(1L);
        for (int i = 1; i < h.size(); i++) {
            assertThat(h.get(i).value()).as("post %d follows post %d", i, i - 1).isEqualTo(h.get(i - 1).value() + 1);
        }
        ModuleView counting = system.module("CountingSensor").orElseThrow();
        assertThat(counting.state()).isEqualTo(ModuleState.ACTIVE);
        assertThat(counting.restarts()).isZero();
        assertThat(counting.failures()).isZero();
    }

    List<String> moduleNames() {
        return system.modules().stream().map(ModuleView::name).toList();
    }

    static boolean eventually(BooleanSupplier condition) throws InterruptedException {
        long deadline = System.nanoTime() + DEADLINE.toNanos();
        while (System.nanoTime() < deadline) {
            if (condition.getAsBoolean()) {
                return true;
            }
            TimeUnit.MILLISECONDS.sleep(2);
        }
        return condition.getAsBoolean();
    }

    @Override
    public void close() {
        system.stop();
    }
}
