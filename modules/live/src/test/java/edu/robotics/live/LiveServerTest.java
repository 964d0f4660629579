package edu.robotics.live;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.live.fixtures.SyntheticLaser;
import edu.robotics.recording.ChannelCatalogue;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.Base64;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * The live server with the JDK's WebSocket client on a manual-clock system: admission, the protobuf
 * advertisement, the server time, latched channels, refusals. (The official client library's view is
 * {@link FoxgloveClientInteropTest}.)
 */
class LiveServerTest {

    private static TestSystem system() throws Exception {
        return TestSystem.builder().sensor(new SyntheticLaser()).parameter("SyntheticLaser.rate_hz", "10").build();
    }

    private static LiveServer serve(TestSystem sys, LiveServer.Options o) throws Exception {
        return LiveServer.start(o.withHealthPeriod(Duration.ZERO), sys.space(), sys.clock(), sys.system().live());
    }

    @Test
    void aViewerBeyondTheLimitIsToldWhyAndClosedWithTryAgainLater() throws Exception {
        try (TestSystem sys = system(); LiveServer server = serve(sys, LiveServer.Options.DEFAULT.withMaxClients(1));
             JdkViewer first = new JdkViewer(server.url())) {
            first.await("serverInfo");
            try (JdkViewer second = new JdkViewer(server.url())) {
                assertThat(second.await("status").get("message").asText())
                        .contains("at most 1 viewers at once (live.max_clients)");
                assertThat(second.closeCode.get(10, TimeUnit.SECONDS)).isEqualTo(1013);
            }
            assertThat(server.health().refused()).isEqualTo(1);
            assertThat(server.health().clients()).isEqualTo(1);
        }
    }

    @Test
    void aClientThatDoesNotOfferTheFoxgloveSubprotocolIsClosedWithProtocolError() throws Exception {
        try (TestSystem sys = system(); LiveServer server = serve(sys, LiveServer.Options.DEFAULT);
             JdkViewer plain = new JdkViewer(server.url(), null)) {
            assertThat(plain.closeCode.get(10, TimeUnit.SECONDS)).isEqualTo(1002);
        }
    }

    @Test
    void protobufChannelsCarryTheRecordersDescriptorsInBase64AndTheRecordersBytes() throws Exception {
        try (TestSystem sys = system(); LiveServer server = serve(sys, LiveServer.Options.DEFAULT);
             JdkViewer v = new JdkViewer(server.url())) {
            assertThat(v.subprotocol()).isEqualTo("foxglove.websocket.v1");
            v.await("serverInfo");
            sys.advance(Duration.ofMillis(100));
            JsonNode scan = v.channel("laser/scan");
            Post<LaserRangeScanData> post = sys.space().latest(LaserRangeScanData.KEY).orElseThrow();
            ChannelCatalogue reference = new ChannelCatalogue(ChannelCatalogue.Settings.DEFAULT,
                    sys.clock().epochOffsetNanos());
            List<ChannelCatalogue.Message> expected = reference.translate(post);
            ChannelCatalogue.Message scanMessage = expected.get(expected.size() - 1);
            assertThat(scan.get("encoding").asText()).isEqualTo("protobuf");
            assertThat(scan.get("schemaEncoding").asText()).isEqualTo("protobuf");
            assertThat(scan.get("schemaName").asText()).isEqualTo("foxglove.LaserScan");
            assertThat(Base64.getDecoder().decode(scan.get("schema").asText()))
                    .isEqualTo(scanMessage.channel().schemaData());

            v.send("{\"op\": \"subscribe\", \"subscriptions\": [{\"id\": 7, \"channelId\": "
                    + scan.get("id").asInt() + "}]}");
            JdkViewer.Binary m = v.awaitBinary(1, b -> b.subscriptionId() == 7);
            assertThat(m.timeNanos()).isEqualTo(scanMessage.logTimeNanos());
            assertThat(m.payload()).isEqualTo(scanMessage.data());
        }
    }

    @Test
    void theServerTimeIsTheSystemClocksEpochTime() throws Exception {
        try (TestSystem sys = system(); LiveServer server = serve(sys, LiveServer.Options.DEFAULT);
             JdkViewer v = new JdkViewer(server.url())) {
            long now = sys.clock().epochOffsetNanos() + sys.clock().nanos();
            assertThat(v.awaitBinary(2, b -> true).timeNanos()).isEqualTo(now);
            sys.advance(Duration.ofSeconds(3));
            long later = now + 3_000_000_000L;
            assertThat(v.awaitBinary(2, b -> b.timeNanos() != now).timeNanos()).isEqualTo(later);
        }
    }

    @Test
    void aNewSubscriptionStartsWithTheChannelsLatestMessage() throws Exception {
        try (TestSystem sys = system(); LiveServer server = serve(sys, LiveServer.Options.DEFAULT)) {
            sys.post(MapLandmark.key("door"), new MapLandmark("door", 3, 1, 0.4, "seen", 0));
            sys.advance(Duration.ofMillis(100));
            try (JdkViewer v = new JdkViewer(server.url())) {
                JsonNode door = v.channel("landmarks/door");
                v.send("{\"op\": \"subscribe\", \"subscriptions\": [{\"id\": 1, \"channelId\": "
                        + door.get("id").asInt() + "}]}");
                JdkViewer.Binary m = v.awaitBinary(1, b -> b.subscriptionId() == 1);
                assertThat(new String(m.payload(), StandardCharsets.UTF_8)).contains("\"id\":\"door\"");
            }
        }
    }

    @Test
    void withoutAnInjectionTokenNoChangeIsAccepted() throws Exception {
        try (TestSystem sys = system(); LiveServer server = serve(sys, LiveServer.Options.DEFAULT);
             JdkViewer v = new JdkViewer(server.url())) {
            v.await("advertiseServices");
            byte[] request = "{\"adviser\": \"X\", \"enabled\": false, \"token\": \"t\"}".getBytes(StandardCharsets.UTF_8);
            ByteBuffer call = ByteBuffer.allocate(1 + 12 + 4 + request.length).order(ByteOrder.LITTLE_ENDIAN);
            call.put((byte) 2).putInt(LiveServices.SET_ADVISER_ENABLED_ID).putInt(41).putInt(4)
                    .put("json".getBytes(StandardCharsets.US_ASCII)).put(request).flip();
            v.send(call);
            JsonNode failure = v.await("serviceCallFailure");
            assertThat(failure.get("callId").asInt()).isEqualTo(41);
            assertThat(failure.get("message").asText()).contains("no injection token");

            v.send("{\"op\": \"setParameters\", \"id\": \"s\", \"parameters\": [{\"name\": \"SyntheticLaser.range_m\","
                    + " \"value\": 3}]}");
            assertThat(v.await("status").get("message").asText()).contains("no injection token");
            JsonNode values = v.await("parameterValues", m -> "s".equals(m.path("id").asText()));
            assertThat(values.get("parameters").get(0).get("value").asDouble()).isEqualTo(2.0);
        }
    }

    @Test
    void theModuleServiceListsEveryModuleWithoutAToken() throws Exception {
        try (TestSystem sys = system(); LiveServer server = serve(sys, LiveServer.Options.DEFAULT);
             JdkViewer v = new JdkViewer(server.url())) {
            v.await("advertiseServices");
            ByteBuffer call = ByteBuffer.allocate(1 + 12 + 4 + 2).order(ByteOrder.LITTLE_ENDIAN);
            call.put((byte) 2).putInt(LiveServices.MODULES_ID).putInt(5).putInt(4)
                    .put("json".getBytes(StandardCharsets.US_ASCII)).put("{}".getBytes(StandardCharsets.US_ASCII)).flip();
            v.send(call);
            JdkViewer.Binary response = v.awaitBinary(3, b -> true);
            ByteBuffer b = ByteBuffer.wrap(response.payload()).order(ByteOrder.LITTLE_ENDIAN);
            assertThat(b.getInt()).isEqualTo(LiveServices.MODULES_ID);
            assertThat(b.getInt()).isEqualTo(5);
            byte[] enc = new byte[b.getInt()];
            b.get(enc);
            assertThat(new String(enc, StandardCharsets.US_ASCII)).isEqualTo("json");
            byte[] body = new byte[b.remaining()];
            b.get(body);
            String json = new String(body, StandardCharsets.UTF_8);
            assertThat(json).contains("\"name\":\"SyntheticLaser\"", "\"name\":\"DCS\"", "\"name\":\"DfltExecutor\"");
        }
    }
}
