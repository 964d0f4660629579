package edu.robotics.space.mqtt;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * One message on a shared topic (docs/shared-space.md, "Payload"): a UTF-8 JSON object that says
 * who posted ({@code robot}, and {@code epoch}: when that robot's space started, on its own clock),
 * the poster's sequence number ({@code seq}: strictly increasing over everything one robot's space
 * publishes, so a receiver keeps order per poster and drops duplicates), the poster's stamp
 * ({@code stamp_unix_ns}: its wall clock at the post; shown, never used to order), the key and the
 * value's type, and the value. The header is in the payload, as VDA 5050 does it, so the same bytes
 * work over MQTT 3.1.1 (the embedded broker); over MQTT 5 the same facts also go out as user
 * properties, with the value type's content type. Immutable.
 *
 * @param robot          posting robot
 * @param epoch          the poster's start, ms of its wall clock (orders its restarts, nothing else)
 * @param seq            the poster's sequence number, from 1
 * @param stampUnixNanos the poster's wall clock when it posted, ns since 1970
 * @param key            the key ({@code null} for presence messages)
 * @param type           the value type ({@code landmark}, ..., or {@code presence})
 * @param value          the value's JSON
 */
public record Envelope(String robot, long epoch, long seq, long stampUnixNanos, String key, String type,
                       JsonNode value) {

    /** The type of presence messages. */
    public static final String PRESENCE_TYPE = "presence";

    static final ObjectMapper JSON = new ObjectMapper();

    static {
        // a hostile payload cannot make the parser build deep or huge trees (the size is checked before)
        JSON.getFactory().setStreamReadConstraints(StreamReadConstraints.builder().maxNestingDepth(32)
                .maxStringLength(1 << 20).maxNumberLength(64).build());
    }

    /** The payload bytes. */
    public byte[] toBytes() {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("robot", robot).put("epoch", epoch).put("seq", seq).put("stamp_unix_ns", stampUnixNanos);
        if (key != null) {
            n.put("key", key);
        }
        n.put("type", type);
        n.set("value", value);
        try {
            return JSON.writeValueAsBytes(n);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot write a JSON tree", e);
        }
    }

    /** The MQTT v5 user properties: the header fields as text. */
    public Map<String, String> userProperties() {
        Map<String, String> p = new LinkedHashMap<>();
        p.put("robot", robot);
        p.put("epoch", Long.toString(epoch));
        p.put("seq", Long.toString(seq));
        p.put("stamp_unix_ns", Long.toString(stampUnixNanos));
        p.put("type", type);
        return p;
    }

    /**
     * Reads a payload; {@link BadPayloadException} says what is wrong. The size is checked before
     * anything is parsed.
     */
    public static Envelope parse(byte[] payload, int maxBytes) throws BadPayloadException {
        if (payload.length > maxBytes) {
            throw new BadPayloadException(BadPayloadReason.TOO_LARGE, payload.length + " bytes, more than the "
                    + maxBytes + " of space.max_payload_bytes");
        }
        JsonNode n;
        try {
            n = JSON.readTree(payload);
        } catch (IOException | RuntimeException e) {
            throw new BadPayloadException(BadPayloadReason.NOT_JSON, "not JSON: " + firstLine(e.getMessage()));
        }
        if (n == null || !n.isObject()) {
            throw new BadPayloadException(BadPayloadReason.NOT_JSON, "not a JSON object");
        }
        String robot = headerText(n, "robot");
        long epoch = headerLong(n, "epoch");
        long seq = headerLong(n, "seq");
        long stamp = headerLong(n, "stamp_unix_ns");
        JsonNode key = n.get("key");
        if (key != null && !key.isTextual()) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "field 'key' must be text");
        }
        String type = headerText(n, "type");
        JsonNode value = n.get("value");
        if (value == null) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "field 'value' is missing");
        }
        if (seq < 1) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "seq must be >= 1");
        }
        return new Envelope(robot, epoch, seq, stamp, key == null ? null : key.textValue(), type, value);
    }

    /**
     * Checks the MQTT v5 user properties against the payload's header: a field given in both must
     * agree (a message edited or forged half-way is dropped).
     */
    public void checkProperties(Map<String, String> properties) throws BadPayloadException {
        Map<String, String> mine = userProperties();
        for (Map.Entry<String, String> e : properties.entrySet()) {
            String expected = mine.get(e.getKey());
            if (expected != null && !expected.equals(e.getValue())) {
                throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "user property " + e.getKey() + "="
                        + e.getValue() + " disagrees with the payload's " + expected);
            }
        }
    }

    private static String headerText(JsonNode n, String field) throws BadPayloadException {
        JsonNode v = n.get(field);
        if (v == null || !v.isTextual()) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "field '" + field + "' must be text");
        }
        return v.textValue();
    }

    private static long headerLong(JsonNode n, String field) throws BadPayloadException {
        JsonNode v = n.get(field);
        if (v == null || !v.isIntegralNumber() || !v.canConvertToLong()) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "field '" + field + "' must be an integer");
        }
        return v.longValue();
    }

    private static String firstLine(String s) {
        if (s == null) {
            return "unreadable";
        }
        int nl = s.indexOf('\n');
        return nl < 0 ? s : s.substring(0, nl);
    }
}
