package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import edu.robotics.app.Main;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code config/p3at-lms200.conf}, the paper's real system on real serial ports, proven to wire up:
 * a user's copy with only its two port lines pointed at the emulator's pseudo-terminals (so the
 * serial code paths run: the LMS200 is found at 9600 Bd and switched to 38400, the P3AT at 9600)
 * runs the whole system in real time: the laser's scans reach ObjectSensor, ObjectAdvisor confirms
 * the 30 cm IED and drives the base to it, marks it visited, and the motors stop at shutdown.
 */
@ExtendWith(EmulatorProcess.StderrOnFailure.class)
class RealRobotConfigTest {
    /** A bound for a slow machine, not a timing expectation: the visit takes about 10 s. */
    private static final Duration VISIT_BOUND = Duration.ofSeconds(120);

    @TempDir
    Path dir;

    private EmulatorProcess emulator;
    private RobotSystem system;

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
    }

    private static Path shipped() {
        return EmulatorProcess.repoRoot().resolve("config/p3at-lms200.conf");
    }

    @Test
    void theShippedFilePassesTheConfigurationCheck() {
        CommandLine cli = Main.commandLine();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        cli.setOut(new PrintWriter(out, true, StandardCharsets.UTF_8));
        cli.setErr(new PrintWriter(out, true, StandardCharsets.UTF_8));
        int code = cli.execute("--check", shipped().toString());
        assertThat(code).as(out.toString(StandardCharsets.UTF_8)).isZero();
        assertThat(out.toString(StandardCharsets.UTF_8)).contains("ISensor P3ATSonar", "ISensor P3ATBump",
                "ISensor SickLMS200", "ISensor ObjectSensor", "IAdviser ObjectAdvisor");
    }

    @Test
    void withOnlyItsPortsPointedAtTheEmulatorItFindsDrivesToAndVisitsTheIed() throws Exception {
        emulator = EmulatorProcess.builder().world("sim/worlds/ied_course.world").seed(1)
                .lms200("pty:" + dir.resolve("ttyLMS200")).p3at("pty:" + dir.resolve("ttyP3AT"))
                .arg("--pty-baud-check", "strict").truthFile(dir.resolve("truth.jsonl")).start();
        // what a user does: copy the file and change the two port lines, nothing else
        List<String> original = Files.readAllLines(shipped());
        List<String> copy = new ArrayList<>();
        int changed = 0;
        for (String line : original) {
            String replaced = line.startsWith("p3at.port=") ? "p3at.port=" + emulator.ptyPath("p3at")
                    : line.startsWith("lms200.port=") ? "lms200.port=" + emulator.ptyPath("lms200") : line;
            changed += replaced.equals(line) ? 0 : 1;
            copy.add(replaced);
        }
        assertThat(changed).as("port lines in the shipped file").isEqualTo(2);
        Path conf = Files.write(dir.resolve("my-robot.conf"), copy);

        system = new RobotSystem(new SystemAssembler(getClass().getClassLoader()).assemble(ConfigFile.read(conf)),
                new ThreadScheduler());
        CountDownLatch visited = new CountDownLatch(1);
        AtomicReference<MapLandmark> landmark = new AtomicReference<>();
        List<MapVectors> detections = new java.util.concurrent.CopyOnWriteArrayList<>();
        AtomicReference<String> laserState = new AtomicReference<>("");
        system.space().subscribe(MapLandmark.PREFIX, p -> {
            landmark.compareAndSet(null, (MapLandmark) p.value());
            visited.countDown();
        });
        system.space().subscribe(MapVectors.KEY.name(), p -> detections.add((MapVectors) p.value()));
        system.space().subscribe("health/lms200", (Post<?> p) -> laserState.set(((DeviceHealth) p.value()).state()));
        system.start();

        assertThat(visited.await(VISIT_BOUND.toSeconds(), TimeUnit.SECONDS))
                .as("a landmark within %s; laser: %s; %d detection results", VISIT_BOUND, laserState.get(),
                        detections.size()).isTrue();
        assertThat(laserState.get()).contains("streaming 180/0.5 deg at 38400 Bd");
        assertThat(detections).anyMatch(d -> !d.vectors().isEmpty());
        // the landmark is the 30 cm IED at (3.0, 2.2) in the world: odometry starts at the start pose
        // (1.0, 1.0, 35 deg) and errs by a few cm over the 1.5 m drive
        MapLandmark l = landmark.get();
        double c = Math.cos(Math.toRadians(35));
        double s = Math.sin(Math.toRadians(35));
        double worldX = 1.0 + c * l.xM() - s * l.yM();
        double worldY = 1.0 + s * l.xM() + c * l.yM();
        assertThat(Math.hypot(worldX - 3.0, worldY - 2.2)).as("landmark at world (%.2f, %.2f)", worldX, worldY)
                .isLessThan(0.15);
        // the base really drove there: the true robot stands within reach of the IED
        JsonNode pose = emulator.latestTruthState().orElseThrow().path("pose");
        assertThat(Math.hypot(pose.path("x").asDouble() - 3.0, pose.path("y").asDouble() - 2.2))
                .as("true robot position %s", pose).isLessThan(1.2);

        system.stop();
        system = null;
        // motors stop on the way out: the robot is closed (back to waiting for SYNC0) and still
        JsonNode after = emulator.awaitTruth(t -> t.path("devices").path("p3at").path("state").asText()
                .contains("SYNC0"), Duration.ofSeconds(30), "the robot is closed");
        assertThat(after.path("velocity").path("v").asDouble()).isZero();
        assertThat(after.path("devices").path("p3at").path("motors_enabled").asBoolean()).isFalse();
    }
}
