package edu.robotics.app.space;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.MqttSpace;
import edu.robotics.app.Main;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.space.mqtt.LocalMosquitto;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** robot.jar space: the shared space on a Mosquitto broker as JSON lines. */
class SpaceCommandTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    private static int run(StringWriter out, StringWriter err, String... args) {
        CommandLine cli = Main.commandLine();
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        return cli.execute(args);
    }

    @Test
    void printsEveryRobotsRetainedValuesAsJsonLines() throws Exception {
        Assumptions.assumeTrue(LocalMosquitto.unavailable().isEmpty(), () -> "skipped: " + LocalMosquitto.unavailable().get());
        try (LocalMosquitto broker = LocalMosquitto.start(dir.resolve("broker"));
             TestSystem robot = TestSystem.builder().module(new MqttSpace()).parameter("space.robot", "robot1")
                     .parameter("space.broker", broker.url()).build()) {
            MqttSpace space = (MqttSpace) robot.space();
            robot.awaitUntil(() -> space.status().connected(), Duration.ofSeconds(30), "connected");
            robot.post(MapLandmark.key("object-1"), new MapLandmark("object-1", 1.5, 2.5, 0.1, "cylinder", 0));
            robot.post(Pose2D.ROBOT_POSE, new Pose2D(100, 200, 0.25));
            robot.awaitUntil(() -> space.status().published() >= 3, Duration.ofSeconds(30), "published");
            StringWriter out = new StringWriter();
            StringWriter err = new StringWriter();
            int code = run(out, err, "space", "--broker", broker.url());
            assertThat(code).as(err.toString()).isZero();
            List<JsonNode> lines = new ArrayList<>();
            for (String l : out.toString().split("\n")) {
                lines.add(JSON.readTree(l));
            }
            // sorted by topic: robot1's presence, then its keys
            assertThat(lines).extracting(l -> l.get("key").isNull() ? "presence" : l.get("key").asText())
                    .containsExactlyInAnyOrder("presence", "landmarks/object-1", "robot/pose");
            JsonNode landmark = lines.stream().filter(l -> l.get("key").asText().equals("landmarks/object-1"))
                    .findFirst().orElseThrow();
            assertThat(landmark.get("robot").asText()).isEqualTo("robot1");
            assertThat(landmark.get("type").asText()).isEqualTo("landmark");
            assertThat(landmark.get("retained").asBoolean()).isTrue();
            assertThat(landmark.get("stamp").asText()).endsWith("Z");
            assertThat(landmark.get("value").get("x_m").asDouble()).isEqualTo(1.5);
        }
    }

    @Test
    void anUnreachableBrokerIsExitOneAndABadAddressExitTwo() {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        assertThat(run(out, err, "space", "--broker", "http://x")).isEqualTo(2);
        assertThat(err.toString()).contains("unknown scheme");
        assertThat(run(out, err, "space", "--broker", "mqtt://127.0.0.1:1", "--wait-s", "0.5")).isEqualTo(1);
        assertThat(err.toString()).contains("cannot reach mqtt://127.0.0.1:1");
    }
}
