package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.fleet.RobotPresence;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The documented topic layout and payload (docs/shared-space.md) read and written by Mosquitto's own
 * command-line clients, which know nothing of this code: what {@code mosquitto_sub} prints of our
 * messages, and what a message {@code mosquitto_pub} sends by the documentation does in our space.
 */
class MosquittoClientsTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;
    private LocalMosquitto broker;
    private SpaceRobot alpha;

    private static Path tool(String name) {
        for (String d : List.of("/usr/bin", "/usr/local/bin", "/opt/homebrew/bin")) {
            Path p = Path.of(d, name);
            if (Files.isExecutable(p)) {
                return p;
            }
        }
        return null;
    }

    @BeforeEach
    void start() throws Exception {
        Assumptions.assumeTrue(LocalMosquitto.unavailable().isEmpty(), () -> "skipped: " + LocalMosquitto.unavailable().get());
        Assumptions.assumeTrue(tool("mosquitto_sub") != null && tool("mosquitto_pub") != null,
                "skipped: mosquitto_sub/mosquitto_pub are not installed (Debian: apt-get install mosquitto-clients)");
        broker = LocalMosquitto.start(dir.resolve("broker"));
        alpha = SpaceRobot.start("alpha", broker.url(), "space.origin", "1,1,90");
        alpha.awaitConnected();
    }

    @AfterEach
    void stop() {
        if (alpha != null) {
            alpha.close();
        }
        if (broker != null) {
            broker.close();
        }
    }

    private String run(String... command) throws IOException, InterruptedException {
        Path out = Files.createTempFile(dir, "out", ".txt");
        Process p = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(out.toFile()).start();
        assertThat(p.waitFor(20, TimeUnit.SECONDS)).as("%s finished", command[0]).isTrue();
        String text = Files.readString(out, StandardCharsets.UTF_8);
        assertThat(p.exitValue()).as("%s: %s", command[0], text).isZero();
        return text;
    }

    @Test
    void mosquittoSubReadsTheDocumentedTopicContentTypePropertiesAndPayload() throws Exception {
        Post<MapLandmark> posted = alpha.post(MapLandmark.key("object-1"),
                new MapLandmark("object-1", 1.0, 0.0, 0.15, "cylinder", 0));
        alpha.awaitUntil(() -> alpha.space.status().published() >= 2, "alpha published its landmark");
        // the retained value, handed out on subscribing: one message, then exit
        String line = run(tool("mosquitto_sub").toString(), "-h", "127.0.0.1", "-p", Integer.toString(broker.port()),
                "-V", "5", "-q", "1", "-t", "robot-space/v1/+/space/landmarks/#", "-C", "1", "-W", "10",
                "-F", "%t|%q|%r|%C|%P|%p").strip();
        String[] f = line.split("\\|", 6);
        assertThat(f[0]).isEqualTo("robot-space/v1/alpha/space/landmarks/object-1");
        assertThat(f[1]).isEqualTo("1");
        assertThat(f[2]).isEqualTo("1");
        assertThat(f[3]).isEqualTo("application/vnd.robot-space.landmark.v1+json");
        assertThat(f[4]).contains("robot:alpha", "type:landmark", "seq:", "epoch:", "stamp_unix_ns:");
        JsonNode payload = JSON.readTree(f[5]);
        assertThat(payload.get("robot").asText()).isEqualTo("alpha");
        assertThat(payload.get("key").asText()).isEqualTo("landmarks/object-1");
        assertThat(payload.get("type").asText()).isEqualTo("landmark");
        assertThat(payload.get("seq").asLong()).isPositive();
        assertThat(f[4]).contains("seq:" + payload.get("seq").asLong());
        assertThat(payload.get("stamp_unix_ns").asLong()).isEqualTo(posted.timeNanos() + alpha.sys.clock().epochOffsetNanos());
        JsonNode v = payload.get("value");
        // alpha's (1, 0) from its start at (1, 1) facing north is (1, 2) on the course
        assertThat(v.get("x_m").asDouble()).isCloseTo(1.0, within(1e-9));
        assertThat(v.get("y_m").asDouble()).isCloseTo(2.0, within(1e-9));
        assertThat(v.get("radius_m").asDouble()).isEqualTo(0.15);
        assertThat(v.get("id").asText()).isEqualTo("object-1");
    }

    @Test
    void aMessageWrittenByTheDocumentationWithMosquittoPubArrivesInTheSpace() throws Exception {
        String base = "robot-space/v1/echo/";
        List<String> pub = new ArrayList<>(List.of(tool("mosquitto_pub").toString(), "-h", "127.0.0.1", "-p",
                Integer.toString(broker.port()), "-V", "5", "-q", "1", "-r"));
        List<String> presence = new ArrayList<>(pub);
        presence.addAll(List.of("-t", base + "presence", "-m",
                "{\"robot\":\"echo\",\"epoch\":1,\"seq\":1,\"stamp_unix_ns\":0,\"type\":\"presence\","
                        + "\"value\":{\"state\":\"online\"}}"));
        run(presence.toArray(String[]::new));
        List<String> landmark = new ArrayList<>(pub);
        landmark.addAll(List.of("-t", base + "space/landmarks/object-9",
                "-D", "publish", "content-type", "application/vnd.robot-space.landmark.v1+json",
                "-D", "publish", "user-property", "robot", "echo",
                "-m", "{\"robot\":\"echo\",\"epoch\":1,\"seq\":2,\"stamp_unix_ns\":0,\"key\":\"landmarks/object-9\","
                        + "\"type\":\"landmark\",\"value\":{\"id\":\"object-9\",\"x_m\":4.0,\"y_m\":3.0,"
                        + "\"radius_m\":0.2,\"label\":\"cylinder\",\"visited_unix_ns\":0}}"));
        run(landmark.toArray(String[]::new));
        alpha.awaitUntil(() -> alpha.remote("echo", MapLandmark.key("object-9")).isPresent(), "alpha took echo's landmark");
        Post<MapLandmark> got = alpha.remote("echo", MapLandmark.key("object-9")).orElseThrow();
        assertThat(got.source()).isEqualTo("echo");
        // (4, 3) on the course is 2 m ahead of alpha's start (1, 1) facing north and 3 m to its right
        assertThat(got.value().xM()).isCloseTo(2.0, within(1e-9));
        assertThat(got.value().yM()).isCloseTo(-3.0, within(1e-9));
        assertThat(alpha.sys.latest(RobotPresence.key("echo"))).isPresent();
        assertThat(alpha.space.status().badTotal()).isZero();
    }
}
