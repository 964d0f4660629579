package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;

import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.mqtt5.Mqtt5BlockingClient;
import com.hivemq.client.mqtt.mqtt5.Mqtt5Client;
import edu.robotics.framework.Key;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.fleet.RobotPresence;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Robots sharing their spaces through a real Mosquitto broker, started by the test on a free port. */
class MqttSpaceMosquittoTest {
    private static final Key<String> NOTE = Key.of("notes/local", String.class);
    private static final Key<String> SHARED_NOTE = Key.of("landmarks/note", String.class);

    @TempDir
    Path dir;
    private LocalMosquitto broker;
    private final List<AutoCloseable> open = new ArrayList<>();

    @BeforeEach
    void startBroker() throws Exception {
        Assumptions.assumeTrue(LocalMosquitto.unavailable().isEmpty(), () -> "skipped: " + LocalMosquitto.unavailable().get());
        broker = LocalMosquitto.start(dir.resolve("broker"));
    }

    @AfterEach
    void stop() throws Exception {
        for (AutoCloseable c : open) {
            c.close();
        }
        if (broker != null) {
            broker.close();
        }
    }

    private SpaceRobot robot(String name, String... parameters) throws Exception {
        SpaceRobot r = SpaceRobot.start(name, broker.url(), parameters);
        open.add(0, r);
        return r;
    }

    private static MapLandmark landmark(String id, double x, double y) {
        return new MapLandmark(id, x, y, 0.15, "cylinder", 1_000);
    }

    @Test
    void aLandmarkPostedOnOneRobotAppearsOnTheOtherWithThePostersName() throws Exception {
        SpaceRobot a = robot("alpha");
        SpaceRobot b = robot("bravo");
        a.awaitConnected();
        b.awaitConnected();
        a.post(MapLandmark.key("object-1"), landmark("object-1", 2.0, 3.0));
        b.awaitUntil(() -> b.remote("alpha", MapLandmark.key("object-1")).isPresent(), "bravo sees alpha's landmark");
        Post<MapLandmark> got = b.remote("alpha", MapLandmark.key("object-1")).orElseThrow();
        assertThat(got.source()).isEqualTo("alpha");
        assertThat(got.value().xM()).isEqualTo(2.0);
        assertThat(got.value().yM()).isEqualTo(3.0);
        assertThat(got.key().name()).isEqualTo("fleet/alpha/landmarks/object-1");
        // and the helper advisers use finds it as visited, by position
        assertThat(Fleet.landmarkNear(viewOf(b), 2.1, 3.0, 0.5)).map(Post::source).contains("alpha");
        assertThat(Fleet.landmarkNear(viewOf(b), 2.7, 3.0, 0.5)).isEmpty();
    }

    /** Fleet's helpers read a module's Space; the test's space is the system's, seen through the same interface. */
    private static edu.robotics.framework.Space viewOf(SpaceRobot r) {
        return new SpaceOnCollaborationSpace(r.sys.space());
    }

    @Test
    void keysOutsideTheSharedListStayLocal() throws Exception {
        SpaceRobot a = robot("alpha");
        SpaceRobot b = robot("bravo");
        a.awaitConnected();
        b.awaitConnected();
        a.post(NOTE, "only for alpha");
        a.post(SHARED_NOTE, "for everyone");
        b.awaitCaughtUpWith(a);
        assertThat(b.remote("alpha", SHARED_NOTE).map(Post::value)).contains("for everyone");
        assertThat(b.remote("alpha", NOTE)).isEmpty();
        assertThat(b.sys.space().keys()).noneMatch(k -> k.name().contains("notes/"));
    }

    @Test
    void aRobotThatJoinsLaterGetsTheRetainedState() throws Exception {
        SpaceRobot a = robot("alpha");
        a.awaitConnected();
        a.post(MapLandmark.key("object-1"), landmark("object-1", 1, 1));
        a.post(MapLandmark.key("object-2"), landmark("object-2", 5, 1));
        a.post(Pose2D.ROBOT_POSE, new Pose2D(100, 200, 0.5));
        a.post(Pose2D.ROBOT_POSE, new Pose2D(300, 400, 0.6));
        SpaceRobot late = robot("charlie");
        late.awaitCaughtUpWith(a);
        assertThat(late.remote("alpha", MapLandmark.key("object-2"))).isPresent();
        // retained is the newest value: the later pose
        assertThat(late.remote("alpha", Pose2D.ROBOT_POSE).map(Post::value)).contains(new Pose2D(300, 400, 0.6));
        // retained messages make alpha known, but only a live message makes it live
        late.awaitUntil(() -> late.sys.latest(RobotPresence.key("alpha")).isPresent(), "charlie knows alpha");
    }

    @Test
    void positionsArriveInTheReceiversFrame() throws Exception {
        // alpha starts at (1, 1) facing north, bravo at (4, 0) facing west
        SpaceRobot a = robot("alpha", "space.origin", "1,1,90");
        SpaceRobot b = robot("bravo", "space.origin", "4,0,180");
        a.awaitConnected();
        b.awaitConnected();
        a.post(MapLandmark.key("object-1"), landmark("object-1", 1.0, 0.0)); // 1 m ahead of alpha: (1, 2) shared
        b.awaitCaughtUpWith(a);
        MapLandmark got = b.remote("alpha", MapLandmark.key("object-1")).orElseThrow().value();
        // (1, 2) shared is 3 m ahead of bravo and 2 m to its right
        assertThat(got.xM()).isCloseTo(3.0, org.assertj.core.api.Assertions.within(1e-9));
        assertThat(got.yM()).isCloseTo(-2.0, org.assertj.core.api.Assertions.within(1e-9));
    }

    @Test
    void redeliveredAndOlderMessagesAreDroppedAndCounted() throws Exception {
        SpaceRobot b = robot("bravo");
        b.awaitConnected();
        Mqtt5BlockingClient raw = Mqtt5Client.builder().identifier("raw").serverHost("127.0.0.1")
                .serverPort(broker.port()).buildBlocking();
        raw.connect();
        String topic = "robot-space/v1/delta/space/landmarks/note";
        raw.publishWith().topic(topic).payload(envelope("delta", 5, "\"five\"")).qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(topic).payload(envelope("delta", 5, "\"five\"")).qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(topic).payload(envelope("delta", 4, "\"four\"")).qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(topic).payload(envelope("delta", 6, "\"six\"")).qos(MqttQos.AT_LEAST_ONCE).send();
        b.awaitUntil(() -> b.space.highestSeqFrom("delta") == 6, "bravo took seq 6");
        b.awaitUntil(() -> b.space.status().duplicates() == 1 && b.space.status().older() == 1, "dropped counted");
        List<String> values = b.sys.space().history(Fleet.remoteKey("delta", SHARED_NOTE)).stream().map(Post::value).toList();
        assertThat(values).containsExactly("five", "six");
        raw.disconnect();
    }

    @Test
    void garbageWrongTypesAndHugePayloadsAreCountedAndDroppedAndTheSpaceCarriesOn() throws Exception {
        SpaceRobot b = robot("bravo", "space.max_payload_bytes", "4096");
        b.awaitConnected();
        Mqtt5BlockingClient raw = Mqtt5Client.builder().identifier("raw").serverHost("127.0.0.1")
                .serverPort(broker.port()).buildBlocking();
        raw.connect();
        String root = "robot-space/v1/delta/space/";
        raw.publishWith().topic(root + "landmarks/a").payload(new byte[] {0, 1, 2, (byte) 0xff}).qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(root + "landmarks/b").payload(envelope("delta", 2, "{\"id\": 3}", "landmark"))
                .qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(root + "landmarks/c").payload(envelope("delta", 3, "1", "teapot"))
                .qos(MqttQos.AT_LEAST_ONCE).send();
        // over space.max_payload_bytes but under the client's packet limit (that plus 64 KiB), which the broker enforces
        raw.publishWith().topic(root + "landmarks/d").payload(new byte[10_000]).qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(root + "landmarks/e").payload(envelope("echo", 4, "\"not mine\""))
                .qos(MqttQos.AT_LEAST_ONCE).send();
        // the same key first as text, then as a number: the second does not fit the key's type
        raw.publishWith().topic(root + "landmarks/f").payload(envelope("delta", 5, "\"text\"")).qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(root + "landmarks/f").payload(envelope("delta", 6, "2.5", "number"))
                .qos(MqttQos.AT_LEAST_ONCE).send();
        raw.publishWith().topic(root + "landmarks/ok").payload(envelope("delta", 7, "\"fine\"")).qos(MqttQos.AT_LEAST_ONCE).send();
        // one publisher's messages arrive in order: once the last, good one is in, the others were judged
        b.awaitUntil(() -> b.remote("delta", Key.of("landmarks/ok", String.class)).isPresent(), "the good one arrived");
        SharedSpaceStatus s = b.space.status();
        assertThat(s.bad()).containsEntry("NOT_JSON", 1L).containsEntry("BAD_VALUE", 1L).containsEntry("UNKNOWN_TYPE", 1L)
                .containsEntry("TOO_LARGE", 1L).containsEntry("BAD_ENVELOPE", 1L).containsEntry("WRONG_TYPE_FOR_KEY", 1L);
        assertThat(b.remote("delta", Key.of("landmarks/f", String.class)).map(Post::value)).contains("text");
        raw.disconnect();
    }

    private static byte[] envelope(String robot, long seq, String valueJson) {
        return envelope(robot, seq, valueJson, "text");
    }

    private static byte[] envelope(String robot, long seq, String valueJson, String type) {
        return ("{\"robot\":\"" + robot + "\",\"epoch\":1,\"seq\":" + seq + ",\"stamp_unix_ns\":0,\"type\":\"" + type
                + "\",\"value\":" + valueJson + "}").getBytes(StandardCharsets.UTF_8);
    }

    @Test
    void aRobotStartedWhileTheBrokerIsDownWorksLocallyAndSendsWhatItPostedOnceTheBrokerIsUp() throws Exception {
        broker.kill();
        SpaceRobot a = robot("alpha");
        a.post(MapLandmark.key("object-1"), landmark("object-1", 1, 1));
        a.post(MapLandmark.key("object-2"), landmark("object-2", 2, 2));
        assertThat(a.sys.latest(MapLandmark.key("object-2"))).isPresent();
        assertThat(a.space.status().connected()).isFalse();
        broker.restart();
        SpaceRobot b = robot("bravo");
        b.awaitCaughtUpWith(a);
        assertThat(b.remote("alpha", MapLandmark.key("object-1"))).isPresent();
        assertThat(b.remote("alpha", MapLandmark.key("object-2"))).isPresent();
    }

    @Test
    void aBrokerKilledAndRestartedGetsEveryRobotsStateBackAndNothingIsLost() throws Exception {
        SpaceRobot a = robot("alpha");
        SpaceRobot b = robot("bravo");
        a.awaitConnected();
        b.awaitConnected();
        a.post(MapLandmark.key("object-1"), landmark("object-1", 1, 1));
        b.post(MapLandmark.key("object-2"), landmark("object-2", 2, 2));
        a.awaitCaughtUpWith(b);
        b.awaitCaughtUpWith(a);
        broker.kill();
        a.awaitUntil(() -> !a.space.status().connected(), "alpha noticed the broker is gone");
        a.post(MapLandmark.key("object-3"), landmark("object-3", 3, 3));
        b.post(MapLandmark.key("object-4"), landmark("object-4", 4, 4));
        broker.restart(); // an empty broker: no persistence, no retained messages
        a.awaitCaughtUpWith(b);
        b.awaitCaughtUpWith(a);
        assertThat(b.remote("alpha", MapLandmark.key("object-3"))).isPresent();
        assertThat(a.remote("bravo", MapLandmark.key("object-4"))).isPresent();
        // the restarted broker holds both robots' state again: a newcomer gets all four landmarks
        SpaceRobot c = robot("charlie");
        c.awaitCaughtUpWith(a);
        c.awaitCaughtUpWith(b);
        assertThat(Fleet.latestFromAnyRobot(viewOf(c), MapLandmark.PREFIX)).hasSize(4);
        assertThat(a.space.status().connects()).isEqualTo(2);
    }

    @Test
    void aSilentRobotIsMarkedStaleOnTheReceiversClock() throws Exception {
        ManualClock clock = new ManualClock();
        SpaceRobot a = SpaceRobot.start("alpha", broker.url(), clock, new String[0]);
        open.add(a);
        SpaceRobot b = robot("bravo");
        a.awaitConnected();
        b.awaitConnected();
        // "connected" is not "subscribed": a post bravo makes before alpha's subscription is in place
        // reaches alpha only as retained state (a STALE presence, "known only from retained state"), so
        // bravo posts again until alpha has heard it live
        for (int attempt = 1; !a.sys.latest(RobotPresence.key("bravo")).map(RobotPresence::live).orElse(false); attempt++) {
            assertThat(attempt).as("posts before alpha hears bravo live").isLessThanOrEqualTo(5);
            long seq = b.space.lastSeq();
            b.post(Pose2D.ROBOT_POSE, new Pose2D(1, 2, attempt * 0.01));
            a.awaitUntil(() -> a.space.highestSeqFrom("bravo") > seq, "alpha has bravo's post " + (seq + 1));
        }
        a.awaitUntil(() -> a.remote("bravo", Pose2D.ROBOT_POSE).isPresent(), "alpha has bravo's pose");
        // bravo's clock stands still, so it sends no heartbeat; alpha's moves on past the 3 s timeout
        a.sys.advance(Duration.ofSeconds(5));
        a.awaitUntil(() -> a.sys.latest(RobotPresence.key("bravo")).map(p -> p.state() == RobotPresence.State.STALE)
                .orElse(false), "bravo is stale");
        assertThat(a.remote("bravo", Pose2D.ROBOT_POSE)).isPresent();
        assertThat(Fleet.isLive(viewOf(a), "bravo")).isFalse();
    }

    @Test
    void aRobotThatStopsSaysItIsOffline() throws Exception {
        SpaceRobot a = robot("alpha");
        SpaceRobot b = SpaceRobot.start("bravo", broker.url());
        a.awaitConnected();
        b.awaitConnected();
        b.post(Pose2D.ROBOT_POSE, new Pose2D(1, 2, 0));
        a.awaitCaughtUpWith(b);
        b.close();
        a.awaitUntil(() -> a.sys.latest(RobotPresence.key("bravo")).map(p -> p.state() == RobotPresence.State.OFFLINE)
                .orElse(false), "bravo is offline");
    }

    @Test
    void aPartitionedRobotCarriesOnAloneAndMergesWhenTheLinkIsBack() throws Exception {
        try (PartitionRelay relay = new PartitionRelay(broker.port())) {
            SpaceRobot a = SpaceRobot.start("alpha", relay.url(), "space.reconnect_max_s", "0.5");
            open.add(0, a);
            SpaceRobot b = robot("bravo");
            a.awaitConnected();
            b.awaitConnected();
            a.post(MapLandmark.key("object-1"), landmark("object-1", 1, 1));
            b.awaitCaughtUpWith(a);

            relay.cut(); // alpha is cut off; bravo still has the broker
            a.awaitUntil(() -> !a.space.status().connected(), "alpha noticed it is cut off");
            b.awaitUntil(() -> b.sys.latest(RobotPresence.key("alpha")).map(p -> p.state() == RobotPresence.State.OFFLINE)
                    .orElse(false), "bravo learns from alpha's will that alpha is gone");
            a.post(MapLandmark.key("object-2"), landmark("object-2", 2, 2));
            b.post(MapLandmark.key("object-3"), landmark("object-3", 3, 3));
            // each carries on with its own space
            assertThat(a.sys.latest(MapLandmark.key("object-2"))).isPresent();
            assertThat(a.remote("bravo", MapLandmark.key("object-3"))).isEmpty();
            assertThat(b.remote("alpha", MapLandmark.key("object-2"))).isEmpty();

            relay.heal();
            a.awaitConnected();
            a.awaitCaughtUpWith(b);
            b.awaitCaughtUpWith(a);
            assertThat(b.remote("alpha", MapLandmark.key("object-2"))).isPresent();
            assertThat(a.remote("bravo", MapLandmark.key("object-3"))).isPresent();
            assertThat(Fleet.latestFromAnyRobot(viewOf(a), MapLandmark.PREFIX)).hasSize(3);
            assertThat(Fleet.latestFromAnyRobot(viewOf(b), MapLandmark.PREFIX)).hasSize(3);
            b.awaitUntil(() -> b.sys.latest(RobotPresence.key("alpha")).map(RobotPresence::live).orElse(false),
                    "alpha is live again for bravo");
        }
    }
}
