package edu.robotics.live;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import edu.robotics.framework.runtime.LiveControls;
import edu.robotics.recording.ChannelCatalogue;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.ByteBufUtil;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.handler.codec.TooLongFrameException;
import io.netty.handler.codec.http.websocketx.BinaryWebSocketFrame;
import io.netty.handler.codec.http.websocketx.TextWebSocketFrame;
import io.netty.handler.codec.http.websocketx.WebSocketCloseStatus;
import io.netty.handler.codec.http.websocketx.WebSocketServerProtocolHandler;
import io.netty.util.ReferenceCountUtil;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One connection's Foxglove protocol, after Netty's WebSocket handshake: admits the viewer (the
 * {@code foxglove.websocket.v1} subprotocol, a free slot), sends {@code serverInfo}, the channels and
 * the services, the server time every {@code timePeriod}, and answers the client's messages. Every
 * request that cannot be honoured gets an error {@code status} saying why; nothing a client sends can
 * disturb the robot or other viewers (bounded queues, one services thread, size limits). Runs on the
 * connection's event loop.
 */
final class ProtocolHandler extends ChannelInboundHandlerAdapter {
    private static final Logger LOG = LoggerFactory.getLogger("robot.live");
    private static final long MAX_ID = 0xFFFF_FFFFL;

    private final LiveServer server;
    private ClientSession session;
    private ScheduledFuture<?> timeTicks;

    ProtocolHandler(LiveServer server) {
        this.server = server;
    }

    @Override
    public void userEventTriggered(ChannelHandlerContext ctx, Object evt) throws Exception {
        if (evt instanceof WebSocketServerProtocolHandler.HandshakeComplete hs) {
            String peer = peer(ctx);
            ClientSession s = new ClientSession(ctx.channel(), peer, server.options().queuePerTopic());
            if (!Wire.SUBPROTOCOL.equals(hs.selectedSubprotocol())) {
                server.refuse();
                LOG.info("live: {} did not offer the subprotocol {}; closing", peer, Wire.SUBPROTOCOL);
                s.close(WebSocketCloseStatus.PROTOCOL_ERROR, "this server speaks " + Wire.SUBPROTOCOL + " only");
                return;
            }
            if (!server.admit()) {
                LOG.warn("live: refusing {}: {} viewers are connected (live.max_clients)", peer,
                        server.options().maxClients());
                s.status(Wire.ERROR, "this robot serves at most " + server.options().maxClients()
                        + " viewers at once (live.max_clients); try again later");
                s.close(WebSocketCloseStatus.TRY_AGAIN_LATER, "too many viewers");
                return;
            }
            session = s;
            s.sendText(serverInfo());
            s.sendText(LiveServices.advertisement());
            server.feed().join(s);
            long period = server.options().timePeriod().toNanos();
            timeTicks = ctx.channel().eventLoop().scheduleAtFixedRate(
                    () -> s.sendTime(server.clock().epochNanos()), 0, period, TimeUnit.NANOSECONDS);
            LOG.info("live: viewer {} connected ({} of at most {})", peer, server.clients(),
                    server.options().maxClients());
            return;
        }
        super.userEventTriggered(ctx, evt);
    }

    private static String peer(ChannelHandlerContext ctx) {
        if (ctx.channel().remoteAddress() instanceof InetSocketAddress a) {
            return a.getAddress().getHostAddress() + ":" + a.getPort();
        }
        return String.valueOf(ctx.channel().remoteAddress());
    }

    private String serverInfo() {
        ObjectNode o = Wire.op("serverInfo");
        o.put("name", server.options().name());
        ArrayNode caps = o.putArray("capabilities");
        caps.add("time").add("services").add("parameters").add("parametersSubscribe");
        o.putArray("supportedEncodings").add("json");
        ObjectNode meta = o.putObject("metadata");
        ChannelCatalogue.Settings c = server.options().channels();
        meta.put("format", c.format().name().toLowerCase(java.util.Locale.ROOT));
        meta.put("encoding", c.format() == ChannelCatalogue.Format.ROS2 ? "cdr"
                : c.encoding().name().toLowerCase(java.util.Locale.ROOT));
        meta.put("api_version", edu.robotics.framework.ApiVersion.CURRENT.toString());
        meta.put("max_message_bytes", Integer.toString(server.options().maxMessageBytes()));
        meta.put("changes", server.options().token().isPresent() ? "with the injection token" : "off (no token)");
        o.put("sessionId", server.sessionId());
        return Wire.text(o);
    }

    @Override
    public void channelRead(ChannelHandlerContext ctx, Object msg) {
        try {
            if (session == null) {
                return; // refused, or before the handshake (Netty answers plain HTTP itself)
            }
            if (msg instanceof TextWebSocketFrame t) {
                if (tooLarge(t.content().readableBytes())) {
                    return;
                }
                text(t.content().toString(StandardCharsets.UTF_8));
            } else if (msg instanceof BinaryWebSocketFrame b) {
                if (tooLarge(b.content().readableBytes())) {
                    return;
                }
                binary(b.content());
            }
        } finally {
            ReferenceCountUtil.release(msg);
        }
    }

    private boolean tooLarge(int bytes) {
        if (bytes <= server.options().maxMessageBytes()) {
            return false;
        }
        error("a message of " + bytes + " bytes exceeds this server's limit of " + server.options().maxMessageBytes()
                + " bytes; ignored");
        return true;
    }

    private void error(String message) {
        server.countProtocolError();
        session.status(Wire.ERROR, message);
    }

    private void warning(String message) {
        server.countProtocolError();
        session.status(Wire.WARNING, message);
    }

    // ---- JSON ------------------------------------------------------------------------------------------

    private void text(String text) {
        JsonNode m;
        try {
            m = Wire.JSON.readTree(text);
        } catch (java.io.IOException e) {
            error("not a JSON message: " + abbreviate(e.getMessage().split("\n")[0]));
            return;
        }
        if (m == null || !m.isObject() || !m.path("op").isTextual()) {
            error("a JSON message must be an object with a string field \"op\"");
            return;
        }
        String op = m.get("op").asText();
        switch (op) {
            case "subscribe" -> subscribe(m.path("subscriptions"));
            case "unsubscribe" -> unsubscribe(m.path("subscriptionIds"));
            case "getParameters" -> getParameters(m);
            case "setParameters" -> setParameters(m);
            case "subscribeParameterUpdates" -> subscribeParameters(m.path("parameterNames"), true);
            case "unsubscribeParameterUpdates" -> subscribeParameters(m.path("parameterNames"), false);
            case "advertise", "unadvertise" -> error("op '" + op + "': this server does not take data from clients"
                    + " (no clientPublish capability)");
            case "subscribeConnectionGraph", "unsubscribeConnectionGraph" -> error("op '" + op + "': this server has"
                    + " no connectionGraph capability");
            case "fetchAsset" -> error("op 'fetchAsset': this server has no assets capability");
            default -> error("unknown op '" + abbreviate(op) + "'");
        }
    }

    private static String abbreviate(String s) {
        return s.length() <= 200 ? s : s.substring(0, 200) + "...";
    }

    private static Optional<Long> id(JsonNode n) {
        if (n == null || !n.isIntegralNumber() || n.asLong() < 0 || n.asLong() > MAX_ID) {
            return Optional.empty();
        }
        return Optional.of(n.asLong());
    }

    private void subscribe(JsonNode subscriptions) {
        if (!subscriptions.isArray()) {
            error("subscribe: expected \"subscriptions\": [{\"id\": N, \"channelId\": N}, ...]");
            return;
        }
        for (JsonNode s : subscriptions) {
            Optional<Long> id = id(s.get("id"));
            Optional<Long> channelId = id(s.get("channelId"));
            if (id.isEmpty() || channelId.isEmpty()) {
                error("subscribe: each subscription needs \"id\" and \"channelId\", integers in [0, 4294967295]: "
                        + abbreviate(s.toString()));
                continue;
            }
            int sub = (int) (long) id.get();
            Optional<ChannelCatalogue.Channel> c = channelId.get() > Integer.MAX_VALUE ? Optional.empty()
                    : server.feed().channel((int) (long) channelId.get());
            if (c.isEmpty()) {
                error("subscribe: there is no channel " + channelId.get());
                continue;
            }
            if (session.hasSubscription(sub)) {
                error("subscribe: subscription id " + id.get() + " is in use; unsubscribe it first");
                continue;
            }
            if (session.isSubscribedTo(c.get().id())) {
                error("subscribe: channel " + c.get().id() + " (" + c.get().topic() + ") is subscribed already");
                continue;
            }
            session.subscribe(sub, c.get().id());
            server.feed().latest(c.get().id()).ifPresent(session::offer);
        }
    }

    private void unsubscribe(JsonNode ids) {
        if (!ids.isArray()) {
            error("unsubscribe: expected \"subscriptionIds\": [N, ...]");
            return;
        }
        for (JsonNode n : ids) {
            Optional<Long> id = id(n);
            if (id.isEmpty() || !session.unsubscribe((int) (long) id.get())) {
                warning("unsubscribe: no subscription " + abbreviate(n.toString()));
            }
        }
    }

    private static List<String> names(JsonNode names) {
        List<String> out = new ArrayList<>();
        if (names.isArray()) {
            for (JsonNode n : names) {
                if (n.isTextual()) {
                    out.add(n.asText());
                }
            }
        }
        return out;
    }

    private static String requestId(JsonNode m) {
        return m.path("id").isTextual() ? m.get("id").asText() : null;
    }

    private void getParameters(JsonNode m) {
        JsonNode names = m.path("parameterNames");
        if (!names.isArray() && !names.isMissingNode()) {
            error("getParameters: expected \"parameterNames\": [NAME, ...]");
            return;
        }
        List<String> unknown = new ArrayList<>();
        List<LiveControls.Parameter> values = server.services().parameters(names(names), unknown);
        if (!unknown.isEmpty()) {
            warning("getParameters: no such parameters: " + abbreviate(String.join(", ", unknown)));
        }
        session.sendText(LiveServices.parameterValues(values, requestId(m)));
    }

    private void setParameters(JsonNode m) {
        JsonNode parameters = m.path("parameters");
        if (!parameters.isArray()) {
            error("setParameters: expected \"parameters\": [{\"name\": NAME, \"value\": V}, ...]");
            return;
        }
        ClientSession s = session;
        String id = requestId(m);
        if (!server.services().submit(() -> {
            List<String> refusals = new ArrayList<>();
            List<LiveControls.Parameter> after = server.services().setParameters(s, parameters, refusals);
            for (String r : refusals) {
                server.countProtocolError();
                s.status(Wire.ERROR, r);
            }
            s.sendText(LiveServices.parameterValues(after, id));
        })) {
            error("setParameters: the server is busy (64 requests wait); try again");
        }
    }

    private void subscribeParameters(JsonNode names, boolean subscribe) {
        List<String> list = names(names);
        if (list.isEmpty()) {
            if (subscribe) {
                for (LiveControls.Parameter p : server.services().parameters(List.of(), new ArrayList<>())) {
                    session.parameterSubscriptions().add(p.key());
                }
            } else {
                session.parameterSubscriptions().clear();
            }
            return;
        }
        if (subscribe) {
            session.parameterSubscriptions().addAll(list);
        } else {
            list.forEach(session.parameterSubscriptions()::remove);
        }
    }

    // ---- binary ----------------------------------------------------------------------------------------

    private void binary(ByteBuf b) {
        if (b.readableBytes() < 1) {
            error("an empty binary message");
            return;
        }
        byte op = b.readByte();
        if (op == Wire.CLIENT_MESSAGE_DATA) {
            error("binary op 0x01 (client message data): this server does not take data from clients");
            return;
        }
        if (op != Wire.SERVICE_CALL_REQUEST) {
            error("unknown binary op 0x" + String.format("%02x", op & 0xFF));
            return;
        }
        if (b.readableBytes() < 12) {
            error("a service call request needs service id, call id and encoding length (12 bytes after the op),"
                    + " got " + b.readableBytes());
            return;
        }
        int serviceId = b.readIntLE();
        int callId = b.readIntLE();
        long encodingLength = b.readUnsignedIntLE();
        if (encodingLength > b.readableBytes()) {
            error("service call " + Integer.toUnsignedString(callId) + ": encoding length " + encodingLength
                    + " exceeds the message");
            return;
        }
        String encoding = b.readCharSequence((int) encodingLength, StandardCharsets.UTF_8).toString();
        byte[] payload = ByteBufUtil.getBytes(b);
        ClientSession s = session;
        if (!server.services().submit(() -> {
            try {
                byte[] response = server.services().call(s, serviceId, encoding, payload);
                s.sendBinary(Wire.serviceCallResponse(io.netty.buffer.ByteBufAllocator.DEFAULT, serviceId, callId,
                        encoding, response));
            } catch (LiveServices.ServiceFailure f) {
                server.countProtocolError();
                s.sendText(Wire.serviceCallFailure(serviceId, Integer.toUnsignedLong(callId), f.getMessage()));
            } catch (RuntimeException e) {
                LOG.warn("live: service {} failed", serviceId, e);
                s.sendText(Wire.serviceCallFailure(serviceId, Integer.toUnsignedLong(callId), "internal error: " + e));
            }
        })) {
            s.sendText(Wire.serviceCallFailure(serviceId, Integer.toUnsignedLong(callId),
                    "the server is busy (64 requests wait); try again"));
        }
    }

    // ---- connection events -----------------------------------------------------------------------------

    @Override
    public void channelWritabilityChanged(ChannelHandlerContext ctx) throws Exception {
        if (session != null && ctx.channel().isWritable()) {
            session.drain();
        }
        super.channelWritabilityChanged(ctx);
    }

    @Override
    public void channelInactive(ChannelHandlerContext ctx) throws Exception {
        if (timeTicks != null) {
            timeTicks.cancel(false);
        }
        if (session != null) {
            server.feed().leave(session);
            session.released();
            server.release(session);
            LOG.info("live: viewer {} disconnected ({} sent, {} dropped)", session.peer(), session.sent(),
                    session.dropped());
            session = null;
        }
        super.channelInactive(ctx);
    }

    @Override
    public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
        if (cause instanceof TooLongFrameException) {
            LOG.info("live: {} sent a message over {} bytes; closing", peer(ctx), server.options().maxMessageBytes() * 16);
            ctx.close();
            return;
        }
        LOG.debug("live: connection {} failed: {}", peer(ctx), cause.toString());
        ctx.close();
    }
}
