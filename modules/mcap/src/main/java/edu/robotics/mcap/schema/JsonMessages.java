package edu.robotics.mcap.schema;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.json.JsonReadFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;

/**
 * Shared JSON plumbing of the Foxglove encodings: a Jackson generator for writing, a lenient parser
 * for reading (accepting the {@code NaN}/{@code Infinity} tokens that Python's {@code json.dumps}
 * writes), Foxglove {@code {sec, nsec}} times, and checked field access that fails with
 * {@link MessageDecodeException}.
 */
final class JsonMessages {

    // Schubfach double formatting: ranges are most of a scan's bytes
    private static final JsonFactory FACTORY = JsonFactory.builder()
            .enable(com.fasterxml.jackson.core.StreamWriteFeature.USE_FAST_DOUBLE_WRITER).build();
    // FastDoubleParser (bundled with jackson-core) for reading: the replay profile showed the JDK's
    // decimal-to-double conversion as the largest single cost of a JSON scan's 722 numbers
    private static final ObjectMapper READER = JsonMapper.builder()
            .enable(JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS)
            .enable(com.fasterxml.jackson.core.StreamReadFeature.USE_FAST_DOUBLE_PARSER)
            .build();

    private JsonMessages() {
    }

    /** Writes one JSON document with {@code body} and returns its UTF-8 bytes. */
    static byte[] write(JsonBody body) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(256);
        try (JsonGenerator g = FACTORY.createGenerator(out)) {
            body.write(g);
        } catch (IOException e) {
            throw new UncheckedIOException("writing JSON to memory failed", e);
        }
        return out.toByteArray();
    }

    /** Code that writes one JSON value with a generator. */
    interface JsonBody {
        void write(JsonGenerator g) throws IOException;
    }

    static JsonNode parse(byte[] json, String what) {
        try {
            JsonNode n = READER.readTree(json);
            if (n == null || !n.isObject()) {
                throw new MessageDecodeException(what + " message is not a JSON object");
            }
            return n;
        } catch (JsonProcessingException e) {
            throw new MessageDecodeException(what + " message is not valid JSON: " + e.getOriginalMessage(), e);
        } catch (IOException e) {
            throw new MessageDecodeException(what + " message could not be read: " + e.getMessage(), e);
        }
    }

    /** Writes a Foxglove time {@code {"sec": s, "nsec": ns}} from nanoseconds (must be &ge; 0). */
    static void writeTime(JsonGenerator g, String field, long nanos) throws IOException {
        if (nanos < 0) {
            throw new IllegalArgumentException("Foxglove times are >= 0, got " + nanos + " ns");
        }
        g.writeObjectFieldStart(field);
        g.writeNumberField("sec", nanos / 1_000_000_000L);
        g.writeNumberField("nsec", nanos % 1_000_000_000L);
        g.writeEndObject();
    }

    static long readTime(JsonNode parent, String field, String what) {
        JsonNode t = object(parent, field, what);
        long sec = integer(t, "sec", what);
        long nsec = integer(t, "nsec", what);
        if (nsec < 0 || nsec > 999_999_999L) {
            throw new MessageDecodeException(what + ": " + field + ".nsec out of range: " + nsec);
        }
        return Math.addExact(Math.multiplyExact(sec, 1_000_000_000L), nsec);
    }

    static JsonNode object(JsonNode parent, String field, String what) {
        JsonNode n = parent.get(field);
        if (n == null || !n.isObject()) {
            throw new MessageDecodeException(what + ": field " + field + " is missing or not an object");
        }
        return n;
    }

    static JsonNode array(JsonNode parent, String field, String what) {
        JsonNode n = parent.get(field);
        if (n == null || !n.isArray()) {
            throw new MessageDecodeException(what + ": field " + field + " is missing or not an array");
        }
        return n;
    }

    static String text(JsonNode parent, String field, String what) {
        JsonNode n = parent.get(field);
        if (n == null || !n.isTextual()) {
            throw new MessageDecodeException(what + ": field " + field + " is missing or not a string");
        }
        return n.asText();
    }

    static double number(JsonNode parent, String field, String what) {
        JsonNode n = parent.get(field);
        if (n == null || !n.isNumber()) {
            throw new MessageDecodeException(what + ": field " + field + " is missing or not a number");
        }
        return n.asDouble();
    }

    /** An optional number: {@code fallback} when absent. */
    static double number(JsonNode parent, String field, double fallback, String what) {
        return parent.has(field) ? number(parent, field, what) : fallback;
    }

    static long integer(JsonNode parent, String field, String what) {
        JsonNode n = parent.get(field);
        if (n == null || !n.isIntegralNumber() || !n.canConvertToLong()) {
            throw new MessageDecodeException(what + ": field " + field + " is missing or not an integer");
        }
        return n.asLong();
    }

    static byte[] utf8(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }
}
