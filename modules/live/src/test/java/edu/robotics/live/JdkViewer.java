package edu.robotics.live;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.WebSocket;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;

/**
 * A viewer on the JDK's own WebSocket client ({@code java.net.http}), an implementation independent of
 * the server's Netty: collects the JSON messages and the binary ones (message data, time) it receives.
 */
final class JdkViewer implements AutoCloseable {
    private static final ObjectMapper JSON = new ObjectMapper();

    /** A binary message: its opcode, and for message data the subscription id and time. */
    record Binary(int op, long subscriptionId, long timeNanos, byte[] payload) {
    }

    final BlockingQueue<JsonNode> texts = new LinkedBlockingQueue<>();
    final BlockingQueue<Binary> binaries = new LinkedBlockingQueue<>();
    final CompletableFuture<Integer> closeCode = new CompletableFuture<>();
    private final WebSocket socket;

    JdkViewer(String url) throws Exception {
        this(url, "foxglove.websocket.v1");
    }

    JdkViewer(String url, String subprotocol) throws Exception {
        WebSocket.Builder b = HttpClient.newHttpClient().newWebSocketBuilder();
        if (subprotocol != null) {
            b.subprotocols(subprotocol);
        }
        socket = b.buildAsync(URI.create(url), new WebSocket.Listener() {
            private final StringBuilder text = new StringBuilder();
            private java.io.ByteArrayOutputStream binary = new java.io.ByteArrayOutputStream();

            @Override
            public CompletionStage<?> onText(WebSocket ws, CharSequence data, boolean last) {
                text.append(data);
                if (last) {
                    try {
                        texts.add(JSON.readTree(text.toString()));
                    } catch (Exception e) {
                        throw new IllegalStateException(e);
                    }
                    text.setLength(0);
                }
                ws.request(1);
                return null;
            }

            @Override
            public CompletionStage<?> onBinary(WebSocket ws, ByteBuffer data, boolean last) {
                byte[] chunk = new byte[data.remaining()];
                data.get(chunk);
                binary.writeBytes(chunk);
                if (last) {
                    ByteBuffer b = ByteBuffer.wrap(binary.toByteArray()).order(ByteOrder.LITTLE_ENDIAN);
                    binary = new java.io.ByteArrayOutputStream();
                    int op = b.get() & 0xFF;
                    if (op == 1) {
                        long sub = b.getInt() & 0xFFFFFFFFL;
                        long t = b.getLong();
                        byte[] payload = new byte[b.remaining()];
                        b.get(payload);
                        binaries.add(new Binary(op, sub, t, payload));
                    } else if (op == 2) {
                        binaries.add(new Binary(op, -1, b.getLong(), new byte[0]));
                    } else {
                        byte[] rest = new byte[b.remaining()];
                        b.get(rest);
                        binaries.add(new Binary(op, -1, -1, rest));
                    }
                }
                ws.request(1);
                return null;
            }

            @Override
            public CompletionStage<?> onClose(WebSocket ws, int statusCode, String reason) {
                closeCode.complete(statusCode);
                return null;
            }

            @Override
            public void onError(WebSocket ws, Throwable error) {
                closeCode.complete(-1);
            }
        }).get(10, TimeUnit.SECONDS);
    }

    String subprotocol() {
        return socket.getSubprotocol();
    }

    void send(String json) {
        socket.sendText(json, true).join();
    }

    void send(ByteBuffer binary) {
        // the JDK client masks the payload eight bytes at a time in the buffer's byte order: a little-endian
        // buffer reaches the server with each eight-byte word reversed, so hand it over big-endian
        socket.sendBinary(binary.order(ByteOrder.BIG_ENDIAN), true).join();
    }

    /** The first JSON message with this op (and matching the test) within 10 s, taking those before it. */
    JsonNode await(String op, Predicate<JsonNode> test) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        List<JsonNode> skipped = new ArrayList<>();
        while (true) {
            JsonNode m = texts.poll(Math.max(1, deadline - System.nanoTime()), TimeUnit.NANOSECONDS);
            if (m == null) {
                throw new AssertionError("no " + op + " within 10 s; got " + skipped);
            }
            if (m.path("op").asText().equals(op) && test.test(m)) {
                return m;
            }
            skipped.add(m);
        }
    }

    JsonNode await(String op) throws InterruptedException {
        return await(op, m -> true);
    }

    /** The first binary message with this opcode (and matching the test) within 10 s. */
    Binary awaitBinary(int op, Predicate<Binary> test) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (true) {
            Binary b = binaries.poll(Math.max(1, deadline - System.nanoTime()), TimeUnit.NANOSECONDS);
            if (b == null) {
                throw new AssertionError("no binary op " + op + " within 10 s");
            }
            if (b.op() == op && test.test(b)) {
                return b;
            }
        }
    }

    /** The channel id advertised for a topic (waiting for the advertisement). */
    JsonNode channel(String topic) throws InterruptedException {
        JsonNode ad = await("advertise", m -> {
            for (JsonNode c : m.get("channels")) {
                if (c.get("topic").asText().equals(topic)) {
                    return true;
                }
            }
            return false;
        });
        for (JsonNode c : ad.get("channels")) {
            if (c.get("topic").asText().equals(topic)) {
                return c;
            }
        }
        throw new AssertionError(topic);
    }

    @Override
    public void close() {
        socket.abort();
    }
}
