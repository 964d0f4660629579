package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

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
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

/**
 * The real LMS200 driver and sensor module in a real system (configuration text, runtime threads,
 * system clock) against the Python emulator, over a pseudo-terminal and over TCP: the start-up
 * sequence, scans arriving, ranges compared with the ray-cast ground truth of the emulated room, and
 * reconnection after the emulator restarts. Skipped when the emulator's Python is not set up.
 */
@ExtendWith(EmulatorProcess.StderrOnFailure.class)
class Lms200EmulatorTest {
    private static final String WORLD = "sim/worlds/empty_room.world";
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @BeforeEach
    void needsTheEmulator() {
        EmulatorProcess.assumeAvailable();
    }

    private EmulatorProcess emulator(String lmsEndpoint, String... more) throws IOException {
        return EmulatorProcess.builder().world(WORLD).lms200(lmsEndpoint).truthFile(dir.resolve("truth.jsonl"))
                .seed(7).arg("--pty-baud-check", "strict").arg(more).start();
    }

    private RobotSystem system(String port, String baud) throws Exception {
        String conf = String.join("\n",
                "ISensor=edu.robotics.SickLMS200",
                "lms200.port=" + port,
                "lms200.baud=" + baud,
                "lms200.health_period_s=0.2",
                "");
        ConfigFile config = ConfigFile.parse("lms200-e2e.conf", dir, conf);
        RobotSystem sys = new RobotSystem(new SystemAssembler().assemble(config), new ThreadScheduler());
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

    private static Optional<LaserRangeScanData> latestScan(RobotSystem sys) {
        return sys.space().latest(LaserRangeScanData.KEY).map(Post::value);
    }

    private static Optional<DeviceHealth> health(RobotSystem sys) {
        return sys.space().latest(DeviceHealth.key("lms200")).map(Post::value);
    }

    private static long scansPosted(RobotSystem sys) {
        return sys.space().latest(LaserRangeScanData.KEY).map(p -> p.keyIndex() + 1).orElse(0L);
    }

    // ----------------------------------------------------------------- ground truth

    /** A wall of the emulated world, metres. */
    private record Wall(double x1, double y1, double x2, double y2) {
    }

    /** The room and the laser's pose in it, from the emulator's truth file. */
    private record Truth(List<Wall> walls, double laserX, double laserY, double laserTheta) {

        static Truth read(EmulatorProcess emu) {
            List<String> lines = emu.truthLines();
            try {
                JsonNode world = JSON.readTree(lines.get(0));
                JsonNode state = JSON.readTree(lines.get(lines.size() - 1));
                List<Wall> walls = new ArrayList<>();
                for (JsonNode o : world.get("world").get("objects")) {
                    if (o.get("kind").asText().equals("wall")) {
                        walls.add(new Wall(o.get("x1").asDouble(), o.get("y1").asDouble(), o.get("x2").asDouble(),
                                o.get("y2").asDouble()));
                    }
                }
                JsonNode pose = state.get("pose");
                JsonNode mount = world.get("robot").get("lms200_mount");
                double th = pose.get("theta").asDouble();
                double lx = pose.get("x").asDouble() + Math.cos(th) * mount.get("x").asDouble()
                        - Math.sin(th) * mount.get("y").asDouble();
                double ly = pose.get("y").asDouble() + Math.sin(th) * mount.get("x").asDouble()
                        + Math.cos(th) * mount.get("y").asDouble();
                return new Truth(walls, lx, ly, th + mount.get("theta").asDouble());
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }

        /** Distance in mm from the laser along a laser-frame angle to the nearest wall. */
        double rangeMm(double angle) {
            double dx = Math.cos(laserTheta + angle);
            double dy = Math.sin(laserTheta + angle);
            double best = Double.POSITIVE_INFINITY;
            for (Wall w : walls) {
                double ex = w.x2 - w.x1;
                double ey = w.y2 - w.y1;
                double den = dx * ey - dy * ex;
                if (Math.abs(den) < 1e-12) {
                    continue;
                }
                double t = ((w.x1 - laserX) * ey - (w.y1 - laserY) * ex) / den;
                double u = ((w.x1 - laserX) * dy - (w.y1 - laserY) * dx) / den;
                if (t > 0 && u >= 0 && u <= 1) {
                    best = Math.min(best, t);
                }
            }
            return best * 1000;
        }

        /** How many valid readings are within {@code toleranceMm} of the truth, and how many are valid. */
        int[] agreement(LaserRangeScanData s, double toleranceMm) {
            int valid = 0;
            int close = 0;
            for (int i = 0; i < s.count(); i++) {
                if (s.state(i) == RangeState.VALID) {
                    valid++;
                    if (Math.abs(s.rangeMm(i) - rangeMm(s.angleRad(i))) <= toleranceMm) {
                        close++;
                    }
                }
            }
            return new int[] {close, valid};
        }
    }

    private static JsonNode lastLmsState(EmulatorProcess emu) throws IOException {
        List<String> lines = emu.truthLines();
        return JSON.readTree(lines.get(lines.size() - 1)).get("devices").get("lms200");
    }

    private static void assertRangesMatchTheRoom(EmulatorProcess emu, LaserRangeScanData s) {
        assertThat(s.count()).isEqualTo(361);
        assertThat(Math.toDegrees(s.startAngleRad())).isCloseTo(-90.0, org.assertj.core.api.Assertions.within(1e-9));
        int[] agree = Truth.read(emu).agreement(s, 30); // noise sigma 5 mm, beams exactly at the corners aside
        assertThat(agree[1]).as("valid readings").isGreaterThanOrEqualTo(355);
        assertThat(agree[0]).as("readings within 30 mm of the truth").isGreaterThanOrEqualTo(agree[1] - 4);
    }

    // ----------------------------------------------------------------- tests

    @Test
    void overAPtyTheDriverFindsTheScannerAt9600SwitchesTo38400AndStreamsTheRoom() throws Exception {
        Path pty = dir.resolve("lms200");
        try (EmulatorProcess emu = emulator("pty:" + pty)) {
            RobotSystem sys = system(pty.toString(), "38400");
            try {
                assertThat(eventually(Duration.ofSeconds(20), () -> scansPosted(sys) >= 3)).isTrue();
                assertRangesMatchTheRoom(emu, latestScan(sys).orElseThrow());
                JsonNode lms = lastLmsState(emu);
                assertThat(lms.get("baud").asInt()).isEqualTo(38400);
                assertThat(lms.get("streaming").asBoolean()).isTrue();
                assertThat(lms.get("variant").get(1).asInt()).isEqualTo(50);
                DeviceHealth h = health(sys).orElseThrow();
                assertThat(h.connected()).isTrue();
                assertThat(h.state()).startsWith("streaming").contains("38400");
            } finally {
                sys.stop();
            }
            // the close sequence left the scanner quiet and at 9600 for the next user
            assertThat(eventually(Duration.ofSeconds(30), () -> {
                try {
                    JsonNode lms = lastLmsState(emu);
                    return lms.get("baud").asInt() == 9600 && !lms.get("streaming").asBoolean();
                } catch (IOException e) {
                    return false;
                }
            })).isTrue();
        }
    }

    @Test
    void overTcpTheDriverStreamsTheRoomWithoutTouchingTheRate() throws Exception {
        try (EmulatorProcess emu = emulator("tcp://127.0.0.1:0")) {
            RobotSystem sys = system(emu.endpoint("lms200"), "9600");
            try {
                assertThat(eventually(Duration.ofSeconds(20), () -> scansPosted(sys) >= 2)).isTrue();
                assertRangesMatchTheRoom(emu, latestScan(sys).orElseThrow());
                assertThat(lastLmsState(emu).get("baud").asInt()).isEqualTo(9600);
                LaserRangeScanData s = latestScan(sys).orElseThrow();
                // at 9600 Bd a 732-byte frame spends 762 ms on the wire: the scan is at least that old
                long age = sys.scheduler().clock().nanos() - s.acquisitionNanos();
                assertThat(age).isGreaterThan(762_000_000L);
            } finally {
                sys.stop();
            }
        }
    }

    @Test
    void overAPtyTheDriverReconnectsAfterTheEmulatorRestarts() throws Exception {
        Path pty = dir.resolve("lms200");
        RobotSystem sys;
        try (EmulatorProcess emu = emulator("pty:" + pty)) {
            sys = system(pty.toString(), "38400");
            assertThat(eventually(Duration.ofSeconds(20), () -> scansPosted(sys) >= 2)).isTrue();
        }
        try {
            assertThat(eventually(Duration.ofSeconds(30), () -> health(sys).map(h -> !h.connected()).orElse(false)))
                    .as("the driver notices the emulator is gone").isTrue();
            long before = scansPosted(sys);
            try (EmulatorProcess emu = emulator("pty:" + pty)) {
                assertThat(eventually(Duration.ofSeconds(30), () -> scansPosted(sys) >= before + 2)).isTrue();
                assertRangesMatchTheRoom(emu, latestScan(sys).orElseThrow());
                assertThat(health(sys).orElseThrow().reconnects()).isGreaterThanOrEqualTo(1);
                assertThat(lastLmsState(emu).get("baud").asInt()).isEqualTo(38400);
            }
        } finally {
            sys.stop();
        }
    }

    @Test
    void overTcpTheDriverReconnectsAfterTheEmulatorRestarts() throws Exception {
        int port;
        try (ServerSocket free = new ServerSocket(0)) {
            port = free.getLocalPort();
        }
        String endpoint = "tcp://127.0.0.1:" + port;
        RobotSystem sys;
        try (EmulatorProcess emu = emulator(endpoint)) {
            sys = system(endpoint, "9600");
            assertThat(eventually(Duration.ofSeconds(20), () -> scansPosted(sys) >= 1)).isTrue();
        }
        try {
            assertThat(eventually(Duration.ofSeconds(30), () -> health(sys).map(h -> !h.connected()).orElse(false)))
                    .isTrue();
            long before = scansPosted(sys);
            try (EmulatorProcess emu = emulator(endpoint)) {
                assertThat(eventually(Duration.ofSeconds(30), () -> scansPosted(sys) >= before + 2)).isTrue();
                assertRangesMatchTheRoom(emu, latestScan(sys).orElseThrow());
                assertThat(health(sys).orElseThrow().reconnects()).isGreaterThanOrEqualTo(1);
            }
        } finally {
            sys.stop();
        }
    }
}
