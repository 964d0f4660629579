package edu.robotics.live;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.runtime.LiveControls;
import edu.robotics.framework.runtime.injection.SharedSecret;
import edu.robotics.recording.ChannelCatalogue;
import io.netty.bootstrap.ServerBootstrap;
import io.netty.channel.Channel;
import io.netty.channel.ChannelInitializer;
import io.netty.channel.ChannelOption;
import io.netty.channel.EventLoopGroup;
import io.netty.channel.MultiThreadIoEventLoopGroup;
import io.netty.channel.WriteBufferWaterMark;
import io.netty.channel.nio.NioIoHandler;
import io.netty.channel.socket.SocketChannel;
import io.netty.channel.socket.nio.NioServerSocketChannel;
import io.netty.handler.codec.http.HttpObjectAggregator;
import io.netty.handler.codec.http.HttpServerCodec;
import io.netty.handler.codec.http.websocketx.WebSocketFrameAggregator;
import io.netty.handler.codec.http.websocketx.WebSocketServerProtocolConfig;
import io.netty.handler.codec.http.websocketx.WebSocketServerProtocolHandler;
import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The running robot over the Foxglove WebSocket protocol ({@code foxglove.websocket.v1}; docs/live.md):
 * Foxglove or Lichtblick connect to {@code ws://HOST:PORT} and see every topic the flight recorder
 * writes, with the same schemas and bytes; they call the services {@code modules},
 * {@code set_adviser_enabled} and {@code authenticate}, and read and set parameters.
 *
 * <p>On Netty (the WebSocket handshake, framing, masking, close codes and the subprotocol are the
 * library's; the Foxglove protocol on top is this package's). Nothing here can slow the robot: posts
 * are handed over to a bounded queue, each viewer has bounded queues that drop their oldest message,
 * and at most {@link Options#maxClients()} viewers are served.
 */
public final class LiveServer implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger("robot.live");

    /**
     * How the server runs.
     *
     * @param bind             address to bind
     * @param port             port (0: any free one)
     * @param maxClients       viewers served at once
     * @param queuePerTopic    messages waiting per viewer and channel before the oldest is dropped
     * @param channels         format and encoding of the channels (the recorder's settings)
     * @param token            the injection token that changes need; empty: no changes over this server
     * @param maxMessageBytes  largest request handled; larger ones (up to 16 times this) get an error status,
     *                         still larger frames close the connection (1009)
     * @param timePeriod       how often the server time is sent
     * @param healthPeriod     how often {@link LiveServerHealth} and the {@link ModuleTable} are posted (zero: never)
     * @param writeBufferBytes bytes Netty buffers per connection before the viewer counts as slow
     * @param feedCapacity     posts waiting for the encoder before new ones are dropped
     * @param name             the server's name in {@code serverInfo}
     */
    public record Options(String bind, int port, int maxClients, int queuePerTopic, ChannelCatalogue.Settings channels,
                          Optional<SharedSecret> token, int maxMessageBytes, Duration timePeriod, Duration healthPeriod,
                          int writeBufferBytes, int feedCapacity, String name) {
        /** Loopback, any port, 10 viewers, 8 messages per channel, the recorder's default channels, no token. */
        public static final Options DEFAULT = new Options("127.0.0.1", 0, 10, 8, ChannelCatalogue.Settings.DEFAULT,
                Optional.empty(), 64 * 1024, Duration.ofMillis(100), Duration.ofSeconds(1), 256 * 1024, 16_384,
                "robot");

        public Options {
            Objects.requireNonNull(bind, "bind");
            Objects.requireNonNull(channels, "channels");
            Objects.requireNonNull(token, "token");
            if (maxClients < 1 || queuePerTopic < 1 || maxMessageBytes < 1024 || feedCapacity < 1) {
                throw new IllegalArgumentException("live server options out of range");
            }
        }

        public Options withBind(String v) {
            return new Options(v, port, maxClients, queuePerTopic, channels, token, maxMessageBytes, timePeriod,
                    healthPeriod, writeBufferBytes, feedCapacity, name);
        }

        public Options withPort(int v) {
            return new Options(bind, v, maxClients, queuePerTopic, channels, token, maxMessageBytes, timePeriod,
                    healthPeriod, writeBufferBytes, feedCapacity, name);
        }

        public Options withMaxClients(int v) {
            return new Options(bind, port, v, queuePerTopic, channels, token, maxMessageBytes, timePeriod,
                    healthPeriod, writeBufferBytes, feedCapacity, name);
        }

        public Options withQueuePerTopic(int v) {
            return new Options(bind, port, maxClients, v, channels, token, maxMessageBytes, timePeriod,
                    healthPeriod, writeBufferBytes, feedCapacity, name);
        }

        public Options withChannels(ChannelCatalogue.Settings v) {
            return new Options(bind, port, maxClients, queuePerTopic, v, token, maxMessageBytes, timePeriod,
                    healthPeriod, writeBufferBytes, feedCapacity, name);
        }

        public Options withToken(Optional<SharedSecret> v) {
            return new Options(bind, port, maxClients, queuePerTopic, channels, v, maxMessageBytes, timePeriod,
                    healthPeriod, writeBufferBytes, feedCapacity, name);
        }

        public Options withWriteBufferBytes(int v) {
            return new Options(bind, port, maxClients, queuePerTopic, channels, token, maxMessageBytes, timePeriod,
                    healthPeriod, v, feedCapacity, name);
        }

        public Options withHealthPeriod(Duration v) {
            return new Options(bind, port, maxClients, queuePerTopic, channels, token, maxMessageBytes, timePeriod,
                    v, writeBufferBytes, feedCapacity, name);
        }

        public Options withName(String v) {
            return new Options(bind, port, maxClients, queuePerTopic, channels, token, maxMessageBytes, timePeriod,
                    healthPeriod, writeBufferBytes, feedCapacity, v);
        }
    }

    private final Options options;
    private final ICollaborationSpace space;
    private final Clock clock;
    private final ChannelFeed feed;
    private final LiveControls controls;
    private final LiveServices services;
    private final EventLoopGroup boss;
    private final EventLoopGroup workers;
    private final Channel listener;
    private final AtomicInteger clients = new AtomicInteger();
    private final AtomicLong refused = new AtomicLong();
    private final AtomicLong protocolErrors = new AtomicLong();
    private final String sessionId = Long.toString(System.currentTimeMillis());
    private final ScheduledFuture<?> health;
    private final edu.robotics.framework.Subscription parameterUpdates;

    private LiveServer(Options options, ICollaborationSpace space, Clock clock, LiveControls controls)
            throws IOException {
        this.options = options;
        this.space = space;
        this.clock = clock;
        this.controls = controls;
        InetAddress address = InetAddress.getByName(options.bind());
        this.boss = new MultiThreadIoEventLoopGroup(1, NioIoHandler.newFactory());
        this.workers = new MultiThreadIoEventLoopGroup(1, NioIoHandler.newFactory());
        this.feed = new ChannelFeed(space, new ChannelCatalogue(options.channels(), clock.epochOffsetNanos()),
                options.feedCapacity());
        this.services = new LiveServices(controls, options.token(), feed, this::clients);
        this.parameterUpdates = controls.onParameterChange(p -> {
            String update = LiveServices.parameterValues(List.of(p), null);
            for (ClientSession s : feed.sessions()) {
                if (s.parameterSubscriptions().contains(p.key())) {
                    s.sendText(update);
                }
            }
        });
        int hardLimit = options.maxMessageBytes() * 16;
        WebSocketServerProtocolConfig ws = WebSocketServerProtocolConfig.newBuilder()
                .websocketPath("/").checkStartsWith(true).subprotocols(Wire.SUBPROTOCOL)
                .maxFramePayloadLength(hardLimit).handshakeTimeoutMillis(10_000).dropPongFrames(true).build();
        ServerBootstrap b = new ServerBootstrap().group(boss, workers).channel(NioServerSocketChannel.class)
                .childOption(ChannelOption.TCP_NODELAY, true)
                .childOption(ChannelOption.WRITE_BUFFER_WATER_MARK,
                        new WriteBufferWaterMark(options.writeBufferBytes() / 4, options.writeBufferBytes()))
                .childHandler(new ChannelInitializer<SocketChannel>() {
                    @Override
                    protected void initChannel(SocketChannel ch) {
                        ch.pipeline().addLast(new HttpServerCodec(), new HttpObjectAggregator(16 * 1024),
                                new WebSocketServerProtocolHandler(ws), new WebSocketFrameAggregator(hardLimit),
                                new ProtocolHandler(LiveServer.this));
                    }
                });
        try {
            this.listener = b.bind(new InetSocketAddress(address, options.port())).syncUninterruptibly().channel();
        } catch (RuntimeException e) {
            shutdownGroups();
            parameterUpdates.close();
            feed.close();
            services.close();
            throw new IOException("cannot listen on " + options.bind() + ":" + options.port() + ": " + e.getMessage(), e);
        }
        long period = options.healthPeriod().toNanos();
        this.health = period > 0
                ? workers.scheduleAtFixedRate(this::postHealth, period, period, TimeUnit.NANOSECONDS) : null;
        LOG.info("live server: Foxglove WebSocket on {} (open it in Foxglove or Lichtblick: Open connection ->"
                + " Foxglove WebSocket -> {})", address(), url());
    }

    /**
     * Starts serving the space's posts and the system's controls.
     *
     * @param controls the running system's controls ({@code RobotSystem.live()})
     * @throws IOException when the address cannot be bound (in use, not local)
     */
    public static LiveServer start(Options options, ICollaborationSpace space, Clock clock, LiveControls controls)
            throws IOException {
        return new LiveServer(Objects.requireNonNull(options, "options"), Objects.requireNonNull(space, "space"),
                Objects.requireNonNull(clock, "clock"), Objects.requireNonNull(controls, "controls"));
    }

    /** Where the server listens (the actual port when 0 was asked for). */
    public InetSocketAddress address() {
        return (InetSocketAddress) listener.localAddress();
    }

    /** The URL to open in Foxglove: {@code ws://127.0.0.1:8765} (a wildcard bind is shown as localhost). */
    public String url() {
        InetSocketAddress a = address();
        String host = a.getAddress().isAnyLocalAddress() ? "localhost" : a.getAddress().getHostAddress();
        if (host.indexOf(':') >= 0) {
            host = "[" + host + "]";
        }
        return "ws://" + host + ":" + a.getPort();
    }

    /** Whether changes (services, parameters) can be made: an injection token is configured. */
    public boolean acceptsChanges() {
        return options.token().isPresent();
    }

    /** The health now (also posted under {@code health/live}). */
    public LiveServerHealth health() {
        List<LiveServerHealth.Viewer> viewers = new ArrayList<>();
        long sent = 0;
        long dropped = 0;
        for (ClientSession s : feed.sessions()) {
            viewers.add(new LiveServerHealth.Viewer(s.peer(), s.subscriptions(), s.sent(), s.dropped()));
            sent += s.sent();
            dropped += s.dropped();
        }
        return new LiveServerHealth(clients.get(), refused.get(), feed.seen(), feed.dropped(), feed.encodeFailures(),
                sent + retiredSent.get(), dropped + retiredDropped.get(), protocolErrors.get(), viewers, clock.nanos());
    }

    private final AtomicLong retiredSent = new AtomicLong();
    private final java.util.concurrent.atomic.AtomicBoolean closed = new java.util.concurrent.atomic.AtomicBoolean();
    private final AtomicLong retiredDropped = new AtomicLong();

    private void postHealth() {
        try {
            space.post("live", LiveServerHealth.KEY, health());
            space.post("live", ModuleTable.KEY, ModuleTable.of(controls, clock.nanos()));
        } catch (RuntimeException e) {
            LOG.debug("could not post the live server's health: {}", e.toString());
        }
    }

    // ---- for the connection handlers ------------------------------------------------------------------

    Options options() {
        return options;
    }

    Clock clock() {
        return clock;
    }

    ChannelFeed feed() {
        return feed;
    }

    LiveServices services() {
        return services;
    }

    String sessionId() {
        return sessionId;
    }

    int clients() {
        return clients.get();
    }

    /** Takes a viewer slot; false (and counted as refused) when every slot is taken. */
    boolean admit() {
        if (clients.incrementAndGet() > options.maxClients()) {
            clients.decrementAndGet();
            refused.incrementAndGet();
            return false;
        }
        return true;
    }

    void refuse() {
        refused.incrementAndGet();
    }

    /** Gives back the slot of a viewer that was admitted. */
    void release(ClientSession s) {
        clients.decrementAndGet();
        retiredSent.addAndGet(s.sent());
        retiredDropped.addAndGet(s.dropped());
    }

    void countProtocolError() {
        protocolErrors.incrementAndGet();
    }

    /** Stops listening, disconnects every viewer and stops the feed. Idempotent. */
    @Override
    public void close() {
        if (closed.getAndSet(true)) {
            return;
        }
        if (health != null) {
            health.cancel(false);
        }
        listener.close().syncUninterruptibly();
        parameterUpdates.close();
        feed.close();
        services.close();
        shutdownGroups();
    }

    private void shutdownGroups() {
        boss.shutdownGracefully(0, 1, TimeUnit.SECONDS);
        workers.shutdownGracefully(0, 1, TimeUnit.SECONDS).syncUninterruptibly();
    }
}
