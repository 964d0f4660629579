package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.ScanReplay;
import edu.robotics.app.Main;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.mcap.McapMessage;
import edu.robotics.mcap.McapReader;
import edu.robotics.replay.PythonTools;
import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code config/replay.conf} as users run it: the whole system on the recording the configuration
 * ships with ({@code config/recordings/ied-course.mcap}, 25 s of the IED mission on the simulated
 * course, made by {@code config/recordings/make-ied-course}), found from any working directory.
 */
class ReplayConfigTest {

    /** The course's start pose (sim/worlds/ied_course.world: robot 1.0 1.0 35): odometry starts at 0 there. */
    private static final double START_X = 1.0;
    private static final double START_Y = 1.0;
    private static final double START_HEADING = Math.toRadians(35);

    @TempDir
    Path dir;

    private static Path shippedConfig() {
        return PythonTools.repoRoot().resolve("config/replay.conf").toAbsolutePath().normalize();
    }

    private static Path shippedRecording() {
        return PythonTools.repoRoot().resolve("config/recordings/ied-course.mcap").toAbsolutePath().normalize();
    }

    /** A point of the world file in the recording's odometry frame (which starts at the start pose). */
    private static double[] inOdometryFrame(double worldX, double worldY) {
        double dx = worldX - START_X;
        double dy = worldY - START_Y;
        double c = Math.cos(START_HEADING);
        double s = Math.sin(START_HEADING);
        return new double[] {c * dx + s * dy, -s * dx + c * dy};
    }

    private static boolean near(MapVector v, double[] p, double metres) {
        return Math.hypot(v.xM() - p[0], v.yM() - p[1]) < metres;
    }

    private static long scansIn(Path recording) throws Exception {
        long n = 0;
        try (McapReader r = McapReader.open(recording)) {
            for (McapMessage m : r.messages()) {
                n += m.topic().equals("laser/scan") ? 1 : 0;
            }
        }
        return n;
    }

    @Test
    void theShippedConfigurationReplaysItsRecordingThroughTheDetectorOnAManualClock() throws Exception {
        // the test runs in app/, so recordings/ied-course.mcap is found only from the file's directory
        assertThat(Path.of("recordings/ied-course.mcap")).doesNotExist();
        List<Post<?>> scans = new ArrayList<>();
        List<MapVectors> results = new ArrayList<>();
        try (TestSystem sys = TestSystem.fromFile(shippedConfig(), new ManualClock())) {
            sys.space().subscribe(LaserRangeScanData.KEY.name(), scans::add);
            sys.space().subscribe(MapVectors.KEY.name(), p -> results.add((MapVectors) p.value()));
            // speed 1 as shipped: 25 s of recording take 25 s of the manual clock; bounded at 60 s
            for (int step = 0; step < 600; step++) {
                String state = sys.latest(ScanReplay.HEALTH).map(DeviceHealth::state).orElse("starting");
                if (state.equals("finished") || state.equals("damaged")) {
                    break;
                }
                sys.advance(Duration.ofMillis(100));
            }
            sys.advance(Duration.ofSeconds(1)); // the last scan's detection
            assertThat(sys.latest(ScanReplay.HEALTH).orElseThrow().state()).isEqualTo("finished");
        }
        long recorded = scansIn(shippedRecording());
        assertThat(recorded).isGreaterThan(100);
        assertThat(scans).hasSize((int) recorded);
        assertThat(results).hasSize((int) recorded); // ObjectSensor answered every scan
        assertThat(results).allSatisfy(r -> assertThat(r.vectors()).allMatch(MapVector::isWorld));

        // the 30 cm IED at (3.0, 2.2), 2.3 m ahead-left of the start, is found from the first scans on,
        // while the odometry is still good
        double[] ied30 = inOdometryFrame(3.0, 2.2);
        List<MapVectors> first = results.subList(0, 15);
        long seen = first.stream().filter(r -> r.vectors().stream().anyMatch(v -> near(v, ied30, 0.10))).count();
        assertThat(seen).as("scans of the first 15 with the 30 cm IED within 10 cm").isGreaterThanOrEqualTo(12);
        long withObjects = results.stream().filter(r -> !r.vectors().isEmpty()).count();
        assertThat(withObjects).as("scans with a detected object").isGreaterThan(recorded / 2);
    }

    @Test
    void theShippedConfigurationRunsFromAnotherWorkingDirectory() throws Exception {
        Path elsewhere = Files.createDirectories(dir.resolve("elsewhere"));
        String java = ProcessHandle.current().info().command().orElse("java");
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), "edu.robotics.app.Main",
                shippedConfig().toString(), "--duration", "3", "--record", "replayed.mcap", "--log-level", "INFO")
                .directory(elsewhere.toFile()).redirectErrorStream(true).redirectOutput(dir.resolve("out.txt").toFile())
                .start();
        boolean ended = p.waitFor(120, TimeUnit.SECONDS);
        if (!ended) {
            p.destroyForcibly();
        }
        String output = Files.readString(dir.resolve("out.txt"));
        assertThat(ended).as(output).isTrue();
        assertThat(p.exitValue()).as(output).isZero();
        // --record is relative to the working directory, as any command-line path
        Path out = elsewhere.resolve("replayed.mcap");
        Map<String, Integer> counts = new TreeMap<>();
        int withObjects = 0;
        ObjectMapper json = new ObjectMapper();
        try (McapReader r = McapReader.open(out)) {
            for (McapMessage m : r.messages()) {
                counts.merge(m.topic(), 1, Integer::sum);
                if (m.topic().equals("objects/vectors") && json.readTree(m.data()).get("entities").size() > 0) {
                    withObjects++; // foxglove.SceneUpdate: one entity per detected object
                }
            }
        }
        assertThat(counts).as(counts.toString()).containsKey("laser/scan").containsKey("robot/pose");
        assertThat(withObjects).as("scans with a detected object in " + counts).isPositive();
        assertThat(output).contains("replaying laser/scan").contains(shippedRecording().toString());
    }

    @Test
    void aMissingRecordingNamesTheConfigurationLineAndTheResolvedPath() throws Exception {
        Path conf = Files.copy(shippedConfig(), dir.resolve("replay.conf"));
        int line = Files.readAllLines(conf).indexOf("ScanReplay.file=recordings/ied-course.mcap") + 1;
        assertThat(line).as("the shipped file's ScanReplay.file line").isPositive();
        CommandLine cli = Main.commandLine();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        cli.setErr(new PrintWriter(err, true, StandardCharsets.UTF_8));
        cli.setOut(new PrintWriter(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
        int code = cli.execute(conf.toString(), "--duration", "1");
        String text = err.toString(StandardCharsets.UTF_8);
        assertThat(code).as(text).isEqualTo(1);
        assertThat(text).contains("ScanReplay.file (" + conf + ":" + line + "): no such recording: "
                + dir.resolve("recordings/ied-course.mcap").toAbsolutePath());
    }

    @Test
    void theReplayConfigurationRunsTheDetectorOnARecordingAndRecordsTheRun() throws Exception {
        Path fixture = Path.of(ReplayConfigTest.class.getResource("/recordings/ied_course_start.mcap").toURI());
        String conf = Files.readString(shippedConfig())
                .replaceAll("(?m)^ScanReplay\\.file=.*$", "ScanReplay.file=" + fixture.toString().replace("\\", "/"));
        Path file = Files.writeString(dir.resolve("replay.conf"), conf);
        Path out = dir.resolve("replayed.mcap");
        CommandLine cli = Main.commandLine();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        cli.setErr(new PrintWriter(err, true, StandardCharsets.UTF_8));
        cli.setOut(new PrintWriter(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
        // the fixture spans about 3 s at real time
        int code = cli.execute(file.toString(), "--duration", "4.5", "--record", out.toString());
        assertThat(code).as(err.toString(StandardCharsets.UTF_8)).isZero();
        Map<String, Integer> counts = new TreeMap<>();
        try (McapReader r = McapReader.open(out)) {
            for (McapMessage m : r.messages()) {
                counts.merge(m.topic(), 1, Integer::sum);
            }
        }
        assertThat(counts).as(counts.toString()).containsEntry("laser/scan", 15).containsEntry("objects/vectors", 15)
                .containsKey("robot/pose").containsKey("health/replay").containsKey("runtime/tasks");
    }
}
