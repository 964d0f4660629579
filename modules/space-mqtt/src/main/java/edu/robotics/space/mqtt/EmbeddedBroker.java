package edu.robotics.space.mqtt;

import io.moquette.broker.Server;
import io.moquette.broker.config.MemoryConfig;
import java.io.IOException;
import java.time.Duration;
import java.util.Properties;

/**
 * An MQTT broker inside this JVM (Moquette 0.17), for {@code space.broker=embedded}: one machine,
 * nothing installed. Moquette 0.17 speaks MQTT 3.1.1 only, so the space talks 3.1.1 to it: the
 * payload carries the whole header (docs/shared-space.md), only the v5 content type and user
 * properties are missing. Retained values live in memory and go with the process (the robots re-send
 * theirs when it is back). Anonymous, no TLS: it listens on the loopback interface unless told
 * otherwise. Telemetry (Moquette reports usage to its authors by default) is switched off.
 */
public final class EmbeddedBroker implements AutoCloseable {
    /** Largest message the embedded broker accepts, bytes (Moquette's default is 8092). */
    static final int MAX_MESSAGE_BYTES = 1 << 20;
    private static final Duration BIND_WAIT = Duration.ofSeconds(10);

    private final Server server;
    private final String host;
    private final int port;

    /** Commands a session may have queued in the broker (see {@link #start}). */
    static final int SESSION_QUEUE = 65_536;

    private EmbeddedBroker(Server server, String host, int port) {
        this.server = server;
        this.host = host;
        this.port = port;
    }

    /** Starts a broker on {@code host:port} (port 0: a free one, see {@link #port()}). */
    public static EmbeddedBroker start(String host, int port) throws IOException {
        Properties p = new Properties();
        p.setProperty("host", host);
        p.setProperty("port", Integer.toString(port));
        p.setProperty("allow_anonymous", "true");
        p.setProperty("persistence_enabled", "false");
        p.setProperty("telemetry_enabled", "false");
        p.setProperty("netty.epoll", "false");
        p.setProperty("websocket_port", "disabled");
        p.setProperty("netty.mqtt.message_size", Integer.toString(MAX_MESSAGE_BYTES));
        // Moquette queues each session's commands in a bounded queue (1024 by default) and drops a QoS 1
        // publish it cannot queue ("Session command queue ... is full"); the client resends it only on
        // a reconnect. A burst of shared posts (a robot reconnecting with what it buffered, the space
        // benchmark's 20,000 landmarks) overflowed it and lost values until then.
        p.setProperty("session_queue_size", Integer.toString(SESSION_QUEUE));
        Server server = new Server();
        try {
            server.startServer(new MemoryConfig(p));
        } catch (RuntimeException e) {
            throw new IOException("cannot start the embedded MQTT broker on " + host + ":" + port + ": " + e.getMessage(), e);
        }
        return new EmbeddedBroker(server, host, boundPort(server, host, port));
    }

    /**
     * The port the broker listens on. Moquette learns it from a listener that Netty may run on its
     * event loop after {@code startServer} has returned (0 until then), so for port 0 this waits for it.
     */
    private static int boundPort(Server server, String host, int asked) throws IOException {
        long deadline = System.nanoTime() + BIND_WAIT.toNanos();
        int bound = server.getPort();
        while (bound == 0 && System.nanoTime() < deadline) {
            try {
                Thread.sleep(5);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
            bound = server.getPort();
        }
        if (bound == 0) {
            server.stopServer();
            throw new IOException("the embedded MQTT broker on " + host + ":" + asked + " did not report its port");
        }
        return bound;
    }

    public String host() {
        return host;
    }

    /** The port it listens on. */
    public int port() {
        return port;
    }

    @Override
    public void close() {
        server.stopServer();
    }
}
