package edu.robotics.space.mqtt;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;

/**
 * The JSON form of one value type on shared topics (docs/shared-space.md, "Values"): its type name
 * (the envelope's {@code type} and the MQTT content type), how a value leaves this robot and how it
 * arrives. Positions are converted between the local and the shared frame here, so the rest of the
 * space never sees a foreign frame. Implementations are stateless.
 *
 * @param <T> the Java type of the values
 */
public interface ValueCodec<T> {

    /** The type's name on the wire, e.g. {@code landmark}. */
    String type();

    /** The Java type of the values. */
    Class<T> javaType();

    /** The MQTT v5 content type of messages carrying this type. */
    default String contentType() {
        return "application/vnd.robot-space." + type() + ".v1+json";
    }

    /** The value as JSON, in the shared frame. */
    JsonNode encode(T value, ValueContext context, JsonNodeFactory json);

    /** The value from JSON in the shared frame, in the local frame; every field is checked. */
    T decode(JsonNode node, ValueContext context) throws BadPayloadException;
}
