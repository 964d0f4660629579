package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.Post;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.fleet.RobotPresence;
import org.junit.jupiter.api.Test;

/** space.broker=embedded: the first robot runs Moquette in its own JVM (MQTT 3.1.1), the other connects to it. */
class EmbeddedBrokerTest {

    @Test
    void twoRobotsShareLandmarksThroughTheBrokerOneOfThemRuns() throws Exception {
        try (SpaceRobot host = SpaceRobot.start("alpha", "embedded", "space.embedded_listen", "127.0.0.1:0")) {
            int port = host.space.embeddedBrokerPort().orElseThrow();
            host.awaitConnected();
            assertThat(host.space.status().protocol()).isEqualTo("3.1.1");
            try (SpaceRobot guest = SpaceRobot.start("bravo", "mqtt://127.0.0.1:" + port, "space.protocol", "3.1.1")) {
                guest.awaitConnected();
                host.post(MapLandmark.key("object-1"), new MapLandmark("object-1", 1, 2, 0.1, "cylinder", 0));
                guest.post(MapLandmark.key("object-2"), new MapLandmark("object-2", 3, 4, 0.1, "cylinder", 0));
                guest.awaitCaughtUpWith(host);
                host.awaitCaughtUpWith(guest);
                Post<MapLandmark> got = guest.remote("alpha", MapLandmark.key("object-1")).orElseThrow();
                assertThat(got.source()).isEqualTo("alpha");
                assertThat(got.value().yM()).isEqualTo(2);
                assertThat(host.remote("bravo", MapLandmark.key("object-2"))).isPresent();
            }
            // the guest said goodbye over 3.1.1 too
            host.awaitUntil(() -> host.sys.latest(RobotPresence.key("bravo"))
                    .map(p -> p.state() == RobotPresence.State.OFFLINE).orElse(false), "bravo is offline");
        }
    }

    @Test
    void aBurstOfSharedPostsBeyondMoquettesDefaultSessionQueueAllArrive() throws Exception {
        // Moquette's default session queue (1024 commands) dropped QoS 1 publishes of such a burst
        int burst = 20_000;
        try (SpaceRobot host = SpaceRobot.start("alpha", "embedded", "space.embedded_listen", "127.0.0.1:0")) {
            int port = host.space.embeddedBrokerPort().orElseThrow();
            host.awaitConnected();
            try (SpaceRobot guest = SpaceRobot.start("bravo", "mqtt://127.0.0.1:" + port, "space.protocol", "3.1.1")) {
                guest.awaitConnected();
                for (int i = 0; i < burst; i++) {
                    host.post(MapLandmark.key("object-" + i), new MapLandmark("object-" + i, i, 0, 0.1, "cylinder", 0));
                }
                guest.awaitUntil(() -> guest.remote("alpha", MapLandmark.key("object-" + (burst - 1))).isPresent(),
                        "the last landmark of the burst");
                for (int i = 0; i < burst; i++) {
                    assertThat(guest.remote("alpha", MapLandmark.key("object-" + i))).as("object-" + i).isPresent();
                }
            }
        }
    }
}
