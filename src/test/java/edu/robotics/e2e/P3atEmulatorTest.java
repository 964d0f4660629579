package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.P3ATBump;
import edu.robotics.P3ATSonar;
import edu.robotics.arcos.P3atBase;
import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.BumperState;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.SonarReadings;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveForTask;
import edu.robotics.framework.motion.DriveToPointTask;
import edu.robotics.framework.motion.TurnToHeadingTask;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import edu.robotics.framework.task.TaskState;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.nio.file.Path;
import java.nio.file.StandardWatchEventKinds;
import java.nio.file.WatchKey;
import java.nio.file.WatchService;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.assertj.core.data.Offset;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

/**
 * The P3AT driver in a real running system (threads, system clock) against the Python emulator's
 * ARCOS firmware: handshake and clean CLOSE, odometry against the emulator's ground truth while
 * built-in drive tasks run, the keep-alive holding the robot's watchdog off, and the watchdog
 * stopping the robot when the control loop stalls. Skipped without a Python that has pyserial.
 * The emulator and the driver run in real time, so the test polls for conditions with deadlines
 * and never asserts on durations.
 */
@ExtendWith(EmulatorProcess.StderrOnFailure.class)
class P3atEmulatorTest {
    private static final Duration WAIT = Duration.ofSeconds(30);

    @TempDir
    Path tmp;

    private EmulatorProcess emulator;
    private RobotSystem system;
    /** Tells when the emulator writes its truth file (every 100 ms): awaits re-check on that, not on a timer. */
    private WatchService truthWatch;

    @BeforeEach
    void requireEmulator() {
        EmulatorProcess.assumeAvailable();
    }

    @AfterEach
    void stopAll() {
        if (system != null) {
            system.stop();
        }
        if (emulator != null) {
            emulator.close();
        }
        if (truthWatch != null) {
            try {
                truthWatch.close();
            } catch (java.io.IOException ignored) {
                // the temporary directory goes away with the test
            }
        }
    }

    private void startEmulator(String... extra) throws Exception {
        startEmulatorOn("tcp://127.0.0.1:0", extra);
    }

    private void startEmulatorOn(String endpoint, String... extra) throws Exception {
        truthWatch = tmp.getFileSystem().newWatchService();
        tmp.register(truthWatch, StandardWatchEventKinds.ENTRY_CREATE, StandardWatchEventKinds.ENTRY_MODIFY);
        emulator = EmulatorProcess.builder().world("sim/worlds/empty_room.world").p3at(endpoint)
                .truthFile(tmp.resolve("truth.jsonl")).seed(7).arg(extra).start();
    }

    /** A running system with both P3AT sensors and the given advisers, its base on the emulator. */
    private void startSystem(Map<String, String> parameters, IAdviser... advisers) throws Exception {
        String endpoint = emulator.endpoint("p3at");
        // a pty endpoint is a serial device for the driver
        startSystem(endpoint.startsWith("pty:") ? emulator.ptyPath("p3at").toString() : endpoint, parameters, advisers);
    }

    private void startSystem(String port, Map<String, String> parameters, IAdviser... advisers) throws Exception {
        List<ModuleSpec> specs = new ArrayList<>();
        specs.add(spec(ModuleType.SPACE, new DCS()));
        specs.add(spec(ModuleType.EXECUTOR, new DfltExecutor()));
        specs.add(spec(ModuleType.ARBITER, new DfltArbiter()));
        specs.add(spec(ModuleType.SENSOR, new P3ATSonar()));
        specs.add(spec(ModuleType.SENSOR, new P3ATBump()));
        for (IAdviser a : advisers) {
            specs.add(spec(ModuleType.ADVISER, a));
        }
        List<ConfigFile.ParameterLine> lines = new ArrayList<>();
        lines.add(new ConfigFile.ParameterLine(1, "p3at.port", port));
        lines.add(new ConfigFile.ParameterLine(2, "status.period_s", "0"));
        int n = 3;
        for (Map.Entry<String, String> e : parameters.entrySet()) {
            lines.add(new ConfigFile.ParameterLine(n++, e.getKey(), e.getValue()));
        }
        system = new RobotSystem(new SystemAssembler(getClass().getClassLoader()).planFor("e2e", specs, lines),
                new ThreadScheduler());
        system.start();
    }

    private static ModuleSpec spec(ModuleType type, IModule module) {
        return new ModuleSpec(type, module.getClass().getSimpleName(), module, "e2e", Optional.empty());
    }

    /**
     * Waits until the condition holds, re-checking it each time the emulator writes its truth file
     * (every 100 ms while it runs; the file system reports it) rather than on a timer of our own.
     */
    private void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + WAIT.toNanos();
        while (!condition.getAsBoolean()) {
            long left = deadline - System.nanoTime();
            if (left <= 0) {
                throw new AssertionError("timed out after " + WAIT.toSeconds() + " s waiting until " + what);
            }
            WatchKey key = truthWatch.poll(left, TimeUnit.NANOSECONDS);
            if (key != null) {
                key.pollEvents();
                key.reset();
            }
        }
    }

    /** The newest ground-truth state record. */
    private JsonNode truth() {
        return emulator.latestTruthState().orElseThrow(() -> new AssertionError("no truth state yet"));
    }

    private JsonNode truthP3at() throws Exception {
        return truth().path("devices").path("p3at");
    }

    /** Waits until three more status packets reached the driver after the robot came to rest. */
    private void awaitPosesAtRest() throws InterruptedException {
        long posted = poseCount();
        await(() -> poseCount() >= posted + 3, "three more poses are posted at rest");
    }

    private long poseCount() {
        return system.space().latest(Pose2D.ROBOT_POSE).map(p -> p.keyIndex() + 1).orElse(0L);
    }

    private Optional<Pose2D> pose() {
        return system.space().latest(Pose2D.ROBOT_POSE).map(p -> p.value());
    }

    private boolean truthHolds(java.util.function.Predicate<JsonNode> p) {
        try {
            return p.test(truth());
        } catch (Exception | AssertionError e) {
            return false;
        }
    }

    /** Proposes its tasks once, in order, and reports how the last one ended. */
    public static final class Script implements IAdviser {
        private final Task task;
        private volatile TaskState state = TaskState.UNKNOWN;
        private boolean proposed;

        Script(Task task) {
            this.task = task;
        }

        @Override
        public void configure(ModuleContext context) {
        }

        @Override
        public Plan advise(AdviserContext context) {
            state = context.stateOf(task);
            if (proposed) {
                return Plan.none();
            }
            proposed = true;
            return Plan.of(5, task);
        }

        TaskState state() {
            return state;
        }
    }

    @Test
    void handshakeOpensASessionPostsTheRobotStateAndStopClosesItCleanly() throws Exception {
        startEmulator();
        startSystem(Map.of());
        assertThat(system.deviceNames()).containsExactly(P3atBase.DEVICE_NAME);
        await(() -> system.space().latest(DeviceHealth.key("p3at")).map(h -> h.value().connected()).orElse(false),
                "health says connected");
        await(() -> system.space().latest(SonarReadings.KEY).isPresent()
                && system.space().latest(BumperState.KEY).isPresent(), "sonar and bumpers are posted");
        await(() -> truthHolds(t -> t.path("devices").path("p3at").path("motors_enabled").asBoolean()),
                "the emulator's motors are enabled");
        assertThat(truthP3at().path("sessions").asInt()).isEqualTo(1);
        SonarReadings sonar = system.space().latest(SonarReadings.KEY).orElseThrow().value();
        assertThat(sonar.count()).isEqualTo(16);

        system.stop();
        await(() -> truthHolds(t -> {
            JsonNode p = t.path("devices").path("p3at");
            return !p.path("motors_enabled").asBoolean() && p.path("state").asText().contains("SYNC0");
        }), "the emulator saw the session closed and its motors disabled");
        assertThat(emulator.stderr()).contains("CLOSE");
        assertThat(truthP3at().path("bad_checksums").asInt()).isZero();
        system = null;
    }

    @Test
    void odometryTracksTheGroundTruthWhileDrivingAnArcThenToAPoint() throws Exception {
        startEmulator();
        Task drive = new DriveForTask(300, Math.toRadians(15), Duration.ofSeconds(3))
                .andThen(new DriveToPointTask(1500, 0, 40, 300), new TurnToHeadingTask(Math.PI / 2,
                        Math.toRadians(2), Math.toRadians(60)));
        Script script = new Script(drive);
        startSystem(Map.of(), script);
        await(() -> script.state().isEnded(), "the drive tasks end");
        assertThat(script.state()).isEqualTo(TaskState.FINISHED);
        await(() -> truthHolds(t -> Math.abs(t.path("velocity").path("v").asDouble()) < 1e-6
                && Math.abs(t.path("velocity").path("w").asDouble()) < 1e-6), "the robot is at rest");
        awaitPosesAtRest();
        JsonNode odometry = truth().path("odometry");
        Pose2D p = pose().orElseThrow();
        // the emulator's odometry is metres in the robot's own frame, which starts at the origin
        assertThat(p.xMm()).isCloseTo(odometry.path("x").asDouble() * 1000, Offset.offset(3.0));
        assertThat(p.yMm()).isCloseTo(odometry.path("y").asDouble() * 1000, Offset.offset(3.0));
        assertThat(Pose2D.normalizeAngle(p.headingRad() - odometry.path("theta").asDouble()))
                .isCloseTo(0, Offset.offset(Math.toRadians(0.5)));
        // the tasks did what they promise, measured by the emulator
        assertThat(Math.hypot(odometry.path("x").asDouble() * 1000 - 1500, odometry.path("y").asDouble() * 1000))
                .isLessThan(60);
        assertThat(Pose2D.normalizeAngle(odometry.path("theta").asDouble() - Math.PI / 2))
                .isCloseTo(0, Offset.offset(Math.toRadians(3)));
    }

    @Test
    void theKeepAliveHoldsTheRobotsWatchdogOffWhileDrivingAndIdling() throws Exception {
        startEmulator();
        Script script = new Script(new DriveForTask(200, 0, Duration.ofSeconds(4)));
        startSystem(Map.of(), script);
        await(() -> script.state().isEnded(), "the drive ends");
        long sipsAtEnd = truthP3at().path("sips_sent").asLong();
        await(() -> truthHolds(t -> t.path("devices").path("p3at").path("sips_sent").asLong() > sipsAtEnd + 30),
                "three more seconds pass idle");
        assertThat(truthP3at().path("watchdog_trips").asInt()).isZero();
        assertThat(truth().path("odometry").path("x").asDouble()).isGreaterThan(0.6);
    }

    @Test
    void aSerialLinkToAnShControllerWithMinimalSipsWorksOverAPseudoTerminal() throws Exception {
        // the other controller (positions in mm), SIPs that end after DIGOUT, and the serial path
        startEmulatorOn("pty:" + tmp.resolve("ttyP3AT"), "--p3at-subclass", "p3at-sh", "--p3at-sip-format", "minimal");
        Script script = new Script(new DriveForTask(250, Math.toRadians(-10), Duration.ofSeconds(2)));
        startSystem(Map.of(), script);
        await(() -> script.state().isEnded(), "the drive ends");
        await(() -> truthHolds(t -> Math.abs(t.path("velocity").path("v").asDouble()) < 1e-6), "the robot is at rest");
        awaitPosesAtRest();
        JsonNode odometry = truth().path("odometry");
        Pose2D p = pose().orElseThrow();
        assertThat(odometry.path("x").asDouble()).isGreaterThan(0.3);
        assertThat(p.xMm()).isCloseTo(odometry.path("x").asDouble() * 1000, Offset.offset(3.0));
        assertThat(p.yMm()).isCloseTo(odometry.path("y").asDouble() * 1000, Offset.offset(3.0));
        assertThat(truthP3at().path("bad_checksums").asInt()).isZero();
        system.stop();
        await(() -> truthHolds(t -> !t.path("devices").path("p3at").path("motors_enabled").asBoolean()
                && t.path("devices").path("p3at").path("state").asText().contains("SYNC0")), "the session is closed");
        system = null;
    }

    /** Drives for a while through the actuator, then blocks the executor (a hung task) for a long time. */
    static final class HangingTask implements Task {
        /** Released by the test once it has seen what it waits for; the stall lasts until then (at most 30 s). */
        final java.util.concurrent.CountDownLatch release = new java.util.concurrent.CountDownLatch(1);
        private long start;

        @Override
        public Set<Resource> requirements() {
            return Set.of(Resource.DRIVE);
        }

        @Override
        public void start(TaskContext context) {
            start = context.nowNanos();
        }

        @Override
        public void step(TaskContext context) throws InterruptedException {
            context.actuator(Resource.DRIVE, DriveActuator.class).setVelocity(250, 0);
            if (context.nowNanos() - start > Duration.ofSeconds(1).toNanos()) {
                // the stall under test: the control loop cannot complete a cycle until the test lets go
                release.await(30, TimeUnit.SECONDS);
            }
        }

        @Override
        public boolean finished(TaskContext context) {
            return false;
        }
    }

    @Test
    void whenTheControlLoopStallsTheRobotsOwnWatchdogStopsIt() throws Exception {
        startEmulator();
        // a long command timeout, so that it is the robot's watchdog that stops it
        HangingTask hang = new HangingTask();
        startSystem(Map.of("p3at.command_timeout_s", "30"), new Script(hang));
        await(() -> truthHolds(t -> t.path("velocity").path("v").asDouble() > 0.2), "the robot drives");
        await(() -> truthHolds(t -> t.path("devices").path("p3at").path("watchdog_trips").asInt() >= 1),
                "the emulator's watchdog trips");
        await(() -> truthHolds(t -> Math.abs(t.path("velocity").path("v").asDouble()) < 1e-6), "the robot stops");
        assertThat(truthP3at().path("sessions").asInt()).as("the connection stayed up").isEqualTo(1);
        hang.release.countDown();
    }
}
