package edu.robotics.app.space;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.MqttSpace;
import edu.robotics.app.Main;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.testkit.TestSystem;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** robot.jar broker: the embedded broker in a process of its own, which two robots share a landmark through. */
class BrokerCommandTest {
    private static final Duration WAIT = Duration.ofSeconds(30);

    @TempDir
    Path dir;
    private Process broker;

    @AfterEach
    void stop() {
        if (broker != null) {
            broker.destroyForcibly();
        }
    }

    private static TestSystem robot(String name, String url) throws Exception {
        return TestSystem.builder().module(new MqttSpace()).parameter("space.robot", name)
                .parameter("space.broker", url).parameter("space.protocol", "3.1.1").build();
    }

    @Test
    void twoRobotsShareALandmarkThroughTheBrokerProcessAndItStopsCleanlyOnSigterm() throws Exception {
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        broker = new ProcessBuilder(java.toString(), "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                "broker", "--listen", "127.0.0.1:0").redirectError(dir.resolve("broker.log").toFile()).start();
        BufferedReader out = new BufferedReader(new InputStreamReader(broker.getInputStream(), StandardCharsets.UTF_8));
        String line = out.readLine();
        assertThat(line).as("the broker's first line").isNotNull().startsWith("LISTENING 127.0.0.1:");
        String url = "mqtt://" + line.substring("LISTENING ".length());
        assertThat(url).doesNotEndWith(":0");
        try (TestSystem alpha = robot("alpha", url); TestSystem bravo = robot("bravo", url)) {
            MqttSpace a = (MqttSpace) alpha.space();
            alpha.awaitUntil(() -> a.status().connected(), WAIT, "alpha connected");
            alpha.post(MapLandmark.key("object-1"), new MapLandmark("object-1", 1, 2, 0.15, "cylinder", 0));
            bravo.awaitUntil(() -> bravo.latest(Fleet.remoteKey("alpha", MapLandmark.key("object-1"))).isPresent(),
                    WAIT, "bravo has alpha's landmark");
        }
        broker.destroy(); // SIGTERM
        assertThat(broker.waitFor(WAIT.toSeconds(), TimeUnit.SECONDS)).as("the broker stopped").isTrue();
        assertThat(broker.exitValue()).isIn(0, 143);
    }
}
