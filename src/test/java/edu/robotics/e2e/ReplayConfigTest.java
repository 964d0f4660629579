package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.app.Main;
import edu.robotics.mcap.McapMessage;
import edu.robotics.mcap.McapReader;
import edu.robotics.replay.PythonTools;
import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code config/replay.conf} as users run it: the whole system, threaded, on a recording. */
class ReplayConfigTest {

    @TempDir
    Path dir;

    @Test
    void theReplayConfigurationRunsTheDetectorOnARecordingAndRecordsTheRun() throws Exception {
        Path fixture = Path.of(ReplayConfigTest.class.getResource("/recordings/ied_course_start.mcap").toURI());
        String conf = Files.readString(PythonTools.repoRoot().resolve("config/replay.conf"))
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
