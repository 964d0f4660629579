package edu.robotics.live;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import edu.robotics.recording.ChannelCatalogue;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.ByteBufAllocator;
import io.netty.buffer.Unpooled;
import java.nio.charset.StandardCharsets;
import java.util.Base64;
import java.util.Collection;

/**
 * The server's side of the wire format, from the Foxglove WebSocket protocol v1 (foxglove/ws-protocol
 * {@code docs/spec.md} as of commit 5efa728, the last revision of that document): JSON text messages
 * ({@code serverInfo}, {@code status}, {@code advertise}, {@code unadvertise},
 * {@code advertiseServices}, {@code parameterValues}, {@code serviceCallFailure}) and binary ones
 * (message data 0x01, time 0x02, service call response 0x03), integers little-endian.
 */
final class Wire {
    /** The one subprotocol this server speaks. */
    static final String SUBPROTOCOL = "foxglove.websocket.v1";
    static final byte MESSAGE_DATA = 0x01;
    static final byte TIME = 0x02;
    static final byte SERVICE_CALL_RESPONSE = 0x03;
    /** Client binary opcodes. */
    static final byte CLIENT_MESSAGE_DATA = 0x01;
    static final byte SERVICE_CALL_REQUEST = 0x02;

    static final int INFO = 0;
    static final int WARNING = 1;
    static final int ERROR = 2;

    static final ObjectMapper JSON = new ObjectMapper();

    private Wire() {
    }

    static String text(ObjectNode o) {
        return o.toString();
    }

    static ObjectNode op(String op) {
        ObjectNode o = JSON.createObjectNode();
        o.put("op", op);
        return o;
    }

    static String status(int level, String message) {
        ObjectNode o = op("status");
        o.put("level", level);
        o.put("message", message);
        return text(o);
    }

    /**
     * One channel of an {@code advertise}: the schema is text for {@code jsonschema} and {@code ros2msg},
     * base64 for binary schemas (a protobuf FileDescriptorSet), as the protocol says for each encoding.
     */
    static ObjectNode channel(ChannelCatalogue.Channel c) {
        ObjectNode o = JSON.createObjectNode();
        o.put("id", c.id());
        o.put("topic", c.topic());
        o.put("encoding", c.messageEncoding());
        o.put("schemaName", c.schemaName());
        o.put("schema", schemaText(c));
        if (!c.schemaEncoding().isEmpty()) {
            o.put("schemaEncoding", c.schemaEncoding());
        }
        return o;
    }

    static String schemaText(ChannelCatalogue.Channel c) {
        return "protobuf".equals(c.schemaEncoding()) || "flatbuffer".equals(c.schemaEncoding())
                ? Base64.getEncoder().encodeToString(c.schemaData())
                : new String(c.schemaData(), StandardCharsets.UTF_8);
    }

    static String advertise(Collection<ChannelCatalogue.Channel> channels) {
        ObjectNode o = op("advertise");
        ArrayNode a = o.putArray("channels");
        for (ChannelCatalogue.Channel c : channels) {
            a.add(channel(c));
        }
        return text(o);
    }

    /** A message data frame: opcode, subscription id (u32), log time (u64 ns), then the payload, not copied. */
    static ByteBuf messageData(ByteBufAllocator alloc, int subscriptionId, long timeNanos, byte[] payload) {
        ByteBuf header = alloc.buffer(13, 13);
        header.writeByte(MESSAGE_DATA);
        header.writeIntLE(subscriptionId);
        header.writeLongLE(timeNanos);
        return Unpooled.wrappedBuffer(header, Unpooled.wrappedBuffer(payload));
    }

    static ByteBuf time(ByteBufAllocator alloc, long epochNanos) {
        ByteBuf b = alloc.buffer(9, 9);
        b.writeByte(TIME);
        b.writeLongLE(epochNanos);
        return b;
    }

    static ByteBuf serviceCallResponse(ByteBufAllocator alloc, int serviceId, int callId, String encoding,
                                       byte[] payload) {
        byte[] enc = encoding.getBytes(StandardCharsets.UTF_8);
        ByteBuf b = alloc.buffer(13 + enc.length + payload.length);
        b.writeByte(SERVICE_CALL_RESPONSE);
        b.writeIntLE(serviceId);
        b.writeIntLE(callId);
        b.writeIntLE(enc.length);
        b.writeBytes(enc);
        b.writeBytes(payload);
        return b;
    }

    static String serviceCallFailure(int serviceId, long callId, String message) {
        ObjectNode o = op("serviceCallFailure");
        o.put("serviceId", serviceId);
        o.put("callId", callId);
        o.put("message", message);
        return text(o);
    }
}
