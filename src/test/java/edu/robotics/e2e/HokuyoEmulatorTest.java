package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.RangeState;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code ISensor=edu.robotics.UKYOLaser} in a real system (configuration text, runtime threads,
 * system clock, jSerialComm on a pseudo-terminal) against the emulated URG-04LX: the SCIP 1.1 switch
 * and start-up, scans at 10 Hz whose ranges match the ray-cast room of the emulator's ground truth,
 * laser off on stop, reconnection after the device disappears, corrupt scans and a stream left
 * running, and the UTM-30LX geometry from PP. Skipped when the emulator's Python is not set up.
 */
@ExtendWith(EmulatorProcess.StderrOnFailure.class)
class HokuyoEmulatorTest {
    private static final String WORLD = "sim/worlds/empty_room.world";
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final Duration START_LIMIT = Duration.ofSeconds(15);

    @TempDir
    Path dir;

    private final List<RobotSystem> systems = new ArrayList<>();
    private final List<EmulatorProcess> emulators = new ArrayList<>();

    @BeforeEach
    void needsTheEmulator() {
        EmulatorProcess.assumeAvailable();
    }

    /** Systems first (their driver switches the laser off), then the emulators. */
    @AfterEach
    void closeAll() {
        systems.forEach(RobotSystem::stop);
        emulators.forEach(EmulatorProcess::close);
    }

    private Path pty() {
        return dir.resolve("ttyURG");
    }

    private EmulatorProcess emulator(String... more) throws IOException {
        EmulatorProcess emu = EmulatorProcess.builder().world(WORLD).arg("--hokuyo", "pty:" + pty())
                .truthFile(dir.resolve("truth.jsonl")).seed(5).arg("--hokuyo-noise-mm", "0")
                .arg("--pty-baud-check", "strict").arg(more).start();
        emulators.add(emu);
        return emu;
    }

    /** The paper's configuration lines the system needs here, plus the Hokuyo's port. */
    private RobotSystem system(String... moreLines) throws Exception {
        List<String> lines = new ArrayList<>(List.of(
                "ICollaborationSpace=edu.robotics.DCS",
                "ITaskExecutor=edu.robotics.DfltExecutor",
                "IArbiter=edu.robotics.DfltArbiter",
                "ISensor=edu.robotics.UKYOLaser",
                "hokuyo.port=" + pty(),
                "hokuyo.health_period_s=0.2"));
        lines.addAll(Arrays.asList(moreLines));
        ConfigFile config = ConfigFile.parse("hokuyo-e2e.conf", dir, String.join("\n", lines) + "\n");
        RobotSystem sys = new RobotSystem(new SystemAssembler().assemble(config), new ThreadScheduler());
        systems.add(sys);
        sys.start();
        return sys;
    }

    private static boolean eventually(Duration limit, BooleanSupplier condition) {
        long deadline = System.nanoTime() + limit.toNanos();
        while (System.nanoTime() < deadline) {
            if (condition.getAsBoolean()) {
                return true;
            }
            LockSupport.parkNanos(20_000_000L);
        }
        return condition.getAsBoolean();
    }

    private static Optional<Post<LaserRangeScanData>> latestScan(RobotSystem sys) {
        return sys.space().latest(LaserRangeScanData.KEY);
    }

    private static long scansPosted(RobotSystem sys) {
        return latestScan(sys).map(p -> p.keyIndex() + 1).orElse(0L);
    }

    private static Optional<DeviceHealth> health(RobotSystem sys) {
        return sys.space().latest(DeviceHealth.key("hokuyo")).map(Post::value);
    }

    private static LaserRangeScanData awaitScans(RobotSystem sys, long count) {
        assertThat(eventually(START_LIMIT, () -> scansPosted(sys) >= count))
                .as("%d scans within %s; health %s", count, START_LIMIT, health(sys)).isTrue();
        return latestScan(sys).orElseThrow().value();
    }

    // ----------------------------------------------------------------- ground truth

    private record Segment(double x1, double y1, double x2, double y2) {
    }

    /** The room's walls and the laser pose, from the emulator's truth file (world line, last state). */
    private record Room(List<Segment> walls, double x, double y, double theta) {

        static Room read(EmulatorProcess emu) {
            List<String> lines = emu.truthLines();
            try {
                JsonNode world = JSON.readTree(lines.get(0));
                JsonNode state = JSON.readTree(lines.get(lines.size() - 1));
                List<Segment> walls = new ArrayList<>();
                for (JsonNode o : world.get("world").get("objects")) {
                    if (o.get("kind").asText().equals("wall")) {
                        walls.add(new Segment(o.get("x1").asDouble(), o.get("y1").asDouble(), o.get("x2").asDouble(),
                                o.get("y2").asDouble()));
                    }
                }
                JsonNode pose = state.get("pose");
                JsonNode mount = state.get("devices").get("hokuyo").get("mount");
                double th = pose.get("theta").asDouble();
                double mx = mount.get("x").asDouble();
                double my = mount.get("y").asDouble();
                return new Room(walls, pose.get("x").asDouble() + Math.cos(th) * mx - Math.sin(th) * my,
                        pose.get("y").asDouble() + Math.sin(th) * mx + Math.cos(th) * my,
                        th + mount.get("theta").asDouble());
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }

        /** Distance in mm along a beam at {@code angle} (laser frame, counter-clockwise) to the nearest wall. */
        double rangeMm(double angle) {
            double dx = Math.cos(theta + angle);
            double dy = Math.sin(theta + angle);
            double best = Double.POSITIVE_INFINITY;
            for (Segment w : walls) {
                double ex = w.x2 - w.x1;
                double ey = w.y2 - w.y1;
                double den = dx * ey - dy * ex;
                if (Math.abs(den) < 1e-12) {
                    continue;
                }
                double t = ((w.x1 - x) * ey - (w.y1 - y) * ex) / den;
                double u = ((w.x1 - x) * dy - (w.y1 - y) * dx) / den;
                if (t > 0 && u >= 0 && u <= 1) {
                    best = Math.min(best, t);
                }
            }
            return best * 1000;
        }
    }

    /** The emulated sensor's state from the newest truth line. */
    private static JsonNode deviceState(EmulatorProcess emu) {
        List<String> lines = emu.truthLines();
        try {
            return JSON.readTree(lines.get(lines.size() - 1)).get("devices").get("hokuyo");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    // ----------------------------------------------------------------- tests

    @Test
    void paperConfigurationStreamsScansOfTheRoom() throws Exception {
        EmulatorProcess emu = emulator();
        RobotSystem sys = system();
        LaserRangeScanData scan = awaitScans(sys, 5);
        assertThat(scan.count()).isEqualTo(682);
        assertThat(scan.frameId()).isEqualTo("laser");
        assertThat(Math.toDegrees(scan.startAngleRad())).isCloseTo(-119.53125, within(1e-9));
        assertThat(scan.maxRangeMm()).isEqualTo(5600);
        Room room = Room.read(emu);
        int compared = 0;
        for (int i = 0; i < scan.count(); i += 31) {
            double expected = room.rangeMm(scan.angleRad(i));
            assertThat(scan.state(i)).as("reading %d", i).isEqualTo(RangeState.VALID);
            assertThat((double) scan.rangeMm(i)).as("reading %d at %.2f deg", i, Math.toDegrees(scan.angleRad(i)))
                    .isCloseTo(expected, within(2.0));
            compared++;
        }
        assertThat(compared).isEqualTo(22);
        DeviceHealth h = health(sys).orElseThrow();
        assertThat(h.connected()).isTrue();
        assertThat(h.state()).startsWith("acquiring: streaming MD0044072501000");
        assertThat(h.badChecksums()).isZero();
    }

    @Test
    void scansArriveAtTenHertzWithMeasurementTimes() throws Exception {
        emulator();
        RobotSystem sys = system();
        awaitScans(sys, 3);
        // 20 more scans, however long a loaded machine takes to hand them over: the rate is read from the
        // scans' own measurement times (the sensor's clock), not from when this machine got round to them
        awaitScans(sys, scansPosted(sys) + 20);
        List<Post<LaserRangeScanData>> posts = sys.space().history(LaserRangeScanData.KEY);
        List<Long> periods = new ArrayList<>();
        List<Long> delays = new ArrayList<>();
        for (int i = posts.size() - 20; i < posts.size(); i++) {
            periods.add(posts.get(i).value().acquisitionNanos() - posts.get(i - 1).value().acquisitionNanos());
            delays.add(posts.get(i).timeNanos() - posts.get(i).value().acquisitionNanos());
        }
        periods.sort(Long::compare);
        delays.sort(Long::compare);
        assertThat((double) periods.get(periods.size() / 2)).as("median scan period, ns").isCloseTo(100e6, within(2e6));
        // measured before it was posted: at least the time the scan itself takes (about 2/3 of a turn at
        // 10 Hz) and its transfer; the upper bound only catches a time stamp that is not a measurement time
        long medianDelay = delays.get(delays.size() / 2);
        assertThat(medianDelay).as("median post time minus measurement time, ns").isBetween(60_000_000L, 1_000_000_000L);
    }

    @Test
    void stoppingTheSystemSwitchesTheLaserOff() throws Exception {
        EmulatorProcess emu = emulator();
        RobotSystem sys = system();
        awaitScans(sys, 3);
        assertThat(deviceState(emu).get("laser").asBoolean()).isTrue();
        sys.stop();
        assertThat(eventually(Duration.ofSeconds(30), () -> !deviceState(emu).get("laser").asBoolean()
                && deviceState(emu).get("streaming").isNull())).as("laser off after stop").isTrue();
    }

    @Test
    void reconnectsAfterTheDeviceDisappears() throws Exception {
        EmulatorProcess first = emulator();
        RobotSystem sys = system();
        awaitScans(sys, 3);
        first.close();                                  // the pty vanishes, as a USB unplug
        assertThat(eventually(Duration.ofSeconds(30), () -> health(sys).map(h -> !h.connected()).orElse(false)))
                .as("health reports the loss: %s", health(sys)).isTrue();
        long before = scansPosted(sys);
        emulator();                                     // replugged: a new pty at the same path, power-up state
        assertThat(eventually(Duration.ofSeconds(25), () -> scansPosted(sys) > before + 3))
                .as("scans again after the replug; health %s", health(sys)).isTrue();
        DeviceHealth h = health(sys).orElseThrow();
        assertThat(h.reconnects()).isEqualTo(1);
        assertThat(h.connected()).isTrue();
    }

    @Test
    void corruptScansAreCountedAndTheStreamGoesOn() throws Exception {
        emulator("--hokuyo-fault", "corrupt-every=3");
        RobotSystem sys = system();
        awaitScans(sys, 12);
        DeviceHealth h = health(sys).orElseThrow();
        assertThat(h.badChecksums()).isGreaterThanOrEqualTo(3);
        assertThat(h.state()).startsWith("acquiring").contains("bad scans");
        assertThat(h.state()).contains("0 resets");
    }

    @Test
    void streamLeftRunningIsReplacedByTheConfiguredOne() throws Exception {
        EmulatorProcess emu = emulator("--hokuyo-fault", "stream-at-start");
        RobotSystem sys = system("hokuyo.cluster=2", "hokuyo.start_step=128", "hokuyo.end_step=640");
        LaserRangeScanData scan = awaitScans(sys, 3);
        assertThat(scan.count()).isEqualTo(257);
        assertThat(deviceState(emu).get("streaming").asText()).isEqualTo("MD0128064002000");
        assertThat(Math.toDegrees(scan.angleStepRad())).isCloseTo(0.703125, within(1e-9));
    }

    @Test
    void utm30lxGeometryComesFromItsParameters() throws Exception {
        emulator("--hokuyo-model", "utm-30lx");
        RobotSystem sys = system();
        LaserRangeScanData scan = awaitScans(sys, 10);
        assertThat(scan.count()).isEqualTo(1081);
        assertThat(Math.toDegrees(scan.startAngleRad())).isCloseTo(-135.0, within(1e-9));
        assertThat(Math.toDegrees(scan.angleRad(1080))).isCloseTo(135.0, within(1e-9));
        assertThat(scan.maxRangeMm()).isEqualTo(60000);
    }
}
