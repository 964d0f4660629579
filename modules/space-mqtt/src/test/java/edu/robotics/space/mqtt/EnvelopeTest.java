package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import org.junit.jupiter.api.Test;

class EnvelopeTest {
    private static final int MAX = 65_536;

    private static Envelope sample() {
        return new Envelope("robot1", 1_700_000_000_000L, 7, 1_700_000_000_123_000_000L, "landmarks/object-1",
                "landmark", JsonNodeFactory.instance.objectNode().put("id", "object-1"));
    }

    private static BadPayloadReason reasonOf(String payload) {
        try {
            Envelope.parse(payload.getBytes(StandardCharsets.UTF_8), MAX);
            return null;
        } catch (BadPayloadException e) {
            return e.reason();
        }
    }

    @Test
    void roundTripsEveryHeaderField() throws Exception {
        Envelope e = sample();
        assertThat(Envelope.parse(e.toBytes(), MAX)).isEqualTo(e);
    }

    @Test
    void payloadIsTheDocumentedJsonObject() {
        String text = new String(sample().toBytes(), StandardCharsets.UTF_8);
        assertThat(text).isEqualTo("{\"robot\":\"robot1\",\"epoch\":1700000000000,\"seq\":7,"
                + "\"stamp_unix_ns\":1700000000123000000,\"key\":\"landmarks/object-1\",\"type\":\"landmark\","
                + "\"value\":{\"id\":\"object-1\"}}");
    }

    @Test
    void garbageIsNotJson() {
        assertThat(reasonOf("\u0000\u0001garbage")).isEqualTo(BadPayloadReason.NOT_JSON);
        assertThat(reasonOf("[1,2,3]")).isEqualTo(BadPayloadReason.NOT_JSON);
        assertThat(reasonOf("{\"robot\":")).isEqualTo(BadPayloadReason.NOT_JSON);
    }

    @Test
    void missingOrMistypedHeaderFieldsAreBadEnvelopes() {
        assertThat(reasonOf("{\"robot\":\"r\",\"epoch\":1,\"seq\":1,\"stamp_unix_ns\":1,\"type\":\"landmark\"}"))
                .isEqualTo(BadPayloadReason.BAD_ENVELOPE);
        assertThat(reasonOf("{\"robot\":\"r\",\"epoch\":\"1\",\"seq\":1,\"stamp_unix_ns\":1,\"type\":\"t\",\"value\":1}"))
                .isEqualTo(BadPayloadReason.BAD_ENVELOPE);
        assertThat(reasonOf("{\"robot\":\"r\",\"epoch\":1,\"seq\":0,\"stamp_unix_ns\":1,\"type\":\"t\",\"value\":1}"))
                .isEqualTo(BadPayloadReason.BAD_ENVELOPE);
    }

    @Test
    void payloadOverTheLimitIsRefusedBeforeParsing() {
        byte[] huge = new byte[MAX + 1];
        assertThatThrownBy(() -> Envelope.parse(huge, MAX)).isInstanceOf(BadPayloadException.class)
                .satisfies(e -> assertThat(((BadPayloadException) e).reason()).isEqualTo(BadPayloadReason.TOO_LARGE));
    }

    @Test
    void deeplyNestedJsonIsRefused() {
        String deep = "[".repeat(5000) + "]".repeat(5000);
        assertThat(reasonOf(deep)).isEqualTo(BadPayloadReason.NOT_JSON);
    }

    @Test
    void userPropertiesThatDisagreeWithThePayloadAreRefused() throws Exception {
        Envelope e = sample();
        e.checkProperties(e.userProperties());
        e.checkProperties(Map.of("something-else", "x"));
        assertThatThrownBy(() -> e.checkProperties(Map.of("seq", "8"))).isInstanceOf(BadPayloadException.class);
    }
}
