package edu.robotics.live;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.runtime.LiveControls;
import edu.robotics.framework.runtime.injection.SharedSecret;
import edu.robotics.mcap.McapMessage;
import edu.robotics.mcap.McapReader;
import edu.robotics.mcap.McapRecord;
import edu.robotics.recording.ChannelCatalogue;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The live server against the official client library, {@code @foxglove/ws-protocol}'s
 * {@code FoxgloveClient}, with the JSON messages checked against the official {@code @foxglove/schemas}
 * JSON Schemas (ajv), and against a flight recording made at the same time from the same space.
 * Skipped without node or the npm packages of {@code tools/interop}.
 */
class FoxgloveClientInteropTest {
    private static final String TOKEN = "live-test-token-0123456789";
    private static final ChannelCatalogue.Settings JSON_CHANNELS =
            ChannelCatalogue.Settings.DEFAULT.withEncoding(ChannelCatalogue.Encoding.JSON);

    @TempDir
    Path dir;

    private static LiveServer.Options options() {
        return LiveServer.Options.DEFAULT.withChannels(JSON_CHANNELS).withToken(Optional.of(SharedSecret.of(TOKEN)))
                .withHealthPeriod(Duration.ofMillis(200));
    }

    @Test
    void aViewerGetsTheRecordersChannelsValidMessagesServicesAndLiveParameters() throws Exception {
        Path recording = dir.resolve("beside.mcap");
        JsonNode r;
        int declared;
        try (LiveTestSystem t = LiveTestSystem.start("SyntheticLaser.rate_hz=20\n", options(), recording);
             NodeClient node = NodeClient.start(dir, "session", t.url(), TOKEN)) {
            r = node.report();
            declared = t.system.live().parameters().size();
            assertThat(t.system.live().parameter("SyntheticLaser.range_m").orElseThrow().value()).isEqualTo("2.5");
            t.finishRecording();
        }
        JsonNode info = r.get("serverInfo");
        assertThat(texts(info.get("capabilities"))).contains("time", "services", "parameters", "parametersSubscribe");
        assertThat(texts(info.get("supportedEncodings"))).containsExactly("json");
        assertThat(texts(r.get("services"))).containsExactly("modules", "set_adviser_enabled", "authenticate");

        // every advertised topic is the recorder's, with the same encoding and schema
        Map<String, JsonNode> live = new HashMap<>();
        for (JsonNode c : r.get("topics")) {
            live.put(c.get("topic").asText(), c);
        }
        assertThat(live.keySet()).contains("laser/scan", "transforms/laser", "robot/pose", "objects/vectors",
                "landmarks/object-1", "runtime/tasks", "scene/landmarks", "scene/trajectory");
        List<Long> recordedScans = new ArrayList<>();
        try (McapReader mcap = McapReader.open(recording)) {
            for (McapRecord.Channel c : mcap.channels().values()) {
                JsonNode l = live.get(c.topic());
                if (l == null) {
                    continue; // posted after the viewer left (health, the last task events)
                }
                McapRecord.Schema s = mcap.schema(c.schemaId()).orElseThrow();
                assertThat(l.get("encoding").asText()).as(c.topic()).isEqualTo(c.messageEncoding());
                assertThat(l.get("schemaName").asText()).as(c.topic()).isEqualTo(s.name());
                assertThat(l.get("schemaEncoding").asText()).as(c.topic()).isEqualTo(s.encoding());
                assertThat(l.get("schemaLength").asInt()).as(c.topic())
                        .isEqualTo(new String(s.data(), StandardCharsets.UTF_8).length());
            }
            for (McapMessage m : mcap.messages()) {
                if (m.topic().equals("laser/scan")) {
                    recordedScans.add(m.logTime());
                }
            }
        }
        assertThat(live.get("laser/scan").get("schemaName").asText()).isEqualTo("foxglove.LaserScan");
        assertThat(live.get("objects/vectors").get("schemaName").asText()).isEqualTo("foxglove.SceneUpdate");

        // the scans arrive at the sensor's rate: each one the recorder wrote while the viewer watched, in order
        List<Long> received = new ArrayList<>();
        r.get("scanTimes").forEach(n -> received.add(Long.parseLong(n.asText())));
        assertThat(received).hasSizeGreaterThanOrEqualTo(15);
        int first = recordedScans.indexOf(received.get(0));
        assertThat(first).as("the first scan received is one the recorder wrote").isNotNegative();
        assertThat(received).isEqualTo(recordedScans.subList(first, first + received.size()));

        // the JSON messages of Foxglove schemas are valid against the official JSON Schemas
        assertThat(r.get("schemaErrors")).isEmpty();
        assertThat(r.get("validated").path("foxglove.LaserScan").asInt()).isGreaterThanOrEqualTo(15);
        assertThat(r.get("validated").path("foxglove.FrameTransform").asInt()).isGreaterThanOrEqualTo(15);
        assertThat(r.get("validated").path("foxglove.SceneUpdate").asInt()).isGreaterThanOrEqualTo(15);

        // the module listing, and switching the adviser off and on with the token
        JsonNode modules = r.get("modules").get("body").get("modules");
        JsonNode laser = find(modules, "SyntheticLaser");
        assertThat(laser.get("type").asText()).isEqualTo("ISensor");
        assertThat(laser.get("state").asText()).isEqualTo("ACTIVE");
        assertThat(laser.get("failures").asLong()).isZero();
        JsonNode adviser = find(modules, "BusyAdviser");
        assertThat(adviser.get("enabled").asBoolean()).isTrue();
        assertThat(adviser.get("tasks")).hasSize(1);
        assertThat(adviser.get("tasks").get(0).get("name").asText()).startsWith("driveFor(200 mm/s");
        assertThat(r.get("disableWithoutToken").get("message").asText()).contains("needs the injection token");
        assertThat(r.get("wrongToken").get("message").asText()).isEqualTo("wrong token");
        assertThat(r.get("disabled").get("ok").asBoolean()).isTrue();
        assertThat(r.get("disabled").get("body").get("interrupted_tasks")).hasSize(1);
        JsonNode after = find(r.get("modulesAfter").get("body").get("modules"), "BusyAdviser");
        assertThat(after.get("enabled").asBoolean()).isFalse();
        assertThat(r.get("enabled").get("body").get("enabled").asBoolean()).isTrue();

        // parameters: every declared one readable; the live one set after authenticating, with its effect
        assertThat(r.get("parameterCount").asInt()).isEqualTo(declared);
        assertThat(r.get("rangeParameter").get("value").asDouble()).isEqualTo(2.0);
        assertThat(r.get("rangeParameter").get("type").asText()).isEqualTo("float64");
        assertThat(r.get("refusedUnauthenticated")).isNotEmpty();
        assertThat(r.get("auth").get("body").get("authenticated").asBoolean()).isTrue();
        assertThat(r.get("setReply").get(0).get("value").asDouble()).isEqualTo(2.5);
        assertThat(r.get("invalidReply").get(0).get("value").asDouble()).as("the old value stays").isEqualTo(2.5);
        assertThat(r.get("refusedInvalid").get(0).asText()).contains("SyntheticLaser.range_m=1000 is out of range");
        assertThat(r.get("updates").toString()).contains("\"value\":2.5");
    }

    @Test
    void tenViewersOneOfThemStalledDoNotSlowTheRobot() throws Exception {
        // 256 KiB of raw bytes with every scan: the stalled viewer's socket is full within seconds
        try (LiveTestSystem t = LiveTestSystem.start("SyntheticLaser.rate_hz=20\nSyntheticLaser.bulk_bytes=262144\n",
                options());
             NodeClient node = NodeClient.start(dir, "fanout", t.url(), "10")) {
            assertThat(node.readLine()).isEqualTo("READY");
            Wait.until(() -> t.server.health().clients() == 10, Duration.ofSeconds(30), "ten viewers");
            Wait.until(() -> t.server.health().viewers().stream().anyMatch(v -> v.dropped() > 0),
                    Duration.ofSeconds(60), "the stalled viewer dropping messages");
            long cycles = t.system.controlLoop().cycles();
            Wait.until(() -> t.system.controlLoop().cycles() >= cycles + 20, Duration.ofSeconds(60),
                    "20 more control cycles while the viewer is stalled");
            LiveServerHealth h = t.server.health();
            assertThat(h.clients()).as("the stalled viewer is still connected").isEqualTo(10);
            assertThat(h.viewers().stream().filter(v -> v.dropped() > 0)).hasSize(1);
            Post<LaserRangeScanData> last = t.system.space().latest(LaserRangeScanData.KEY).orElseThrow();
            long epoch = t.system.scheduler().clock().epochOffsetNanos() + last.timeNanos();
            node.writeLine("DONE " + epoch);
            JsonNode r = node.report();
            for (JsonNode reader : r.get("readers")) {
                assertThat(Long.parseLong(reader.get("latest").asText())).isGreaterThanOrEqualTo(epoch);
                assertThat(reader.get("closed").isNull()).isTrue();
            }
            assertThat(r.get("readers")).hasSize(9);
            assertThat(r.get("stalledOpen").asBoolean()).isTrue();
            for (LiveControls.ModuleStatus m : t.system.live().modules()) {
                assertThat(m.module().failures()).as(m.module().name()).isZero();
            }
        }
    }

    @Test
    void garbageAndAbuseGetProtocolErrorsAndLeaveTheRobotUndisturbed() throws Exception {
        try (LiveTestSystem t = LiveTestSystem.start("", options());
             NodeClient node = NodeClient.start(dir, "badinput", t.url(),
                     Integer.toString(LiveServer.Options.DEFAULT.maxMessageBytes()))) {
            JsonNode r = node.report();
            for (JsonNode a : r.get("answered")) {
                assertThat(a.get("status").isNull()).as(a.get("what").asText() + ": expected a status with '"
                        + a.get("expect").asText() + "'").isFalse();
            }
            assertThat(r.get("statusCount").asInt()).as("one status per bad request, none for the 2000 good pairs")
                    .isEqualTo(r.get("answered").size());
            assertThat(r.get("stillOpen").asBoolean()).isTrue();
            assertThat(r.get("bigClose").get("code").asInt()).isEqualTo(1009);
            assertThat(r.get("plainClosed").asInt()).isEqualTo(1002);
            assertThat(r.get("tcp").asText()).startsWith("HTTP/1.1 400");
            assertThat(r.get("servedAfter").asText()).isEqualTo("robot");
            long cycles = t.system.controlLoop().cycles();
            Wait.until(() -> t.system.controlLoop().cycles() > cycles + 5, Duration.ofSeconds(30),
                    "the control loop running on");
            assertThat(t.system.isRunning()).isTrue();
            for (LiveControls.ModuleStatus m : t.system.live().modules()) {
                assertThat(m.module().failures()).as(m.module().name()).isZero();
            }
        }
    }

    private static List<String> texts(JsonNode array) {
        List<String> out = new ArrayList<>();
        array.forEach(n -> out.add(n.asText()));
        return out;
    }

    private static JsonNode find(JsonNode modules, String name) {
        for (JsonNode m : modules) {
            if (m.get("name").asText().equals(name)) {
                return m;
            }
        }
        throw new AssertionError("no module " + name + " in " + modules);
    }
}
