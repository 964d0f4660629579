package edu.robotics;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.Workers;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.fleet.RobotPresence;
import edu.robotics.space.mqtt.BrokerConnection;
import edu.robotics.space.mqtt.BrokerLink;
import edu.robotics.space.mqtt.EmbeddedBroker;
import edu.robotics.space.mqtt.Envelope;
import edu.robotics.space.mqtt.HiveMqLink;
import edu.robotics.space.mqtt.SharedSpaceStatus;
import edu.robotics.space.mqtt.SpaceReplication;
import edu.robotics.space.mqtt.SpaceSettings;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.slf4j.Logger;

/**
 * A collaboration space shared between robots over MQTT ({@code ICollaborationSpace=edu.robotics.MqttSpace},
 * docs/shared-space.md). Locally it is the default space ({@link DCS}: same semantics, same speed,
 * and it keeps working with the broker gone); posts under the keys of {@code space.share} also go to
 * the broker, and what the other robots share appears here under {@code fleet/<robot>/<key>} with
 * the robot's name as the post's source ({@link Fleet}), their liveness under
 * {@code presence/<robot>} ({@link RobotPresence}).
 *
 * <p>A space module rather than a bridge module beside the DCS, because only the space itself can
 * stamp a post with another robot's name (a module's posts carry the module's name), and because it
 * sees every post as it is made, on the poster's thread, with no delivery queue in between.
 */
public final class MqttSpace implements ICollaborationSpace {
    private static final Duration CLOSE_WAIT = Duration.ofMillis(500);

    private final DCS local = new DCS();
    private SpaceReplication replication;
    private BrokerLink link;
    private EmbeddedBroker embedded;
    private SpaceSettings settings;
    private Workers.WorkerHandle heartbeat;
    private ModuleContext context;
    private Logger log;

    /** Cheap: everything is set up in {@link #configure}. */
    public MqttSpace() {
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        SpaceSettings.declare(p);
        p.integer("history", 100, 1, 1_000_000, "posts kept per key (older ones are dropped)");
    }

    @Override
    public void configure(ModuleContext ctx) throws Exception {
        this.context = ctx;
        this.log = ctx.logger();
        settings = SpaceSettings.from(ctx.parameters());
        Clock clock = ctx.clock();
        // configured in place, not replaced: what subscribed before configure (the flight recorder, which
        // starts before the modules) stays subscribed
        local.configure(ctx);
        // the epoch tells this run of the robot from its earlier ones: the machine's real wall clock, not the
        // framework clock (a test's manual clock starts at the same time on every run)
        replication = new SpaceReplication(new SpaceReplication.Settings(settings.robot(), settings.layout(),
                settings.shared(), settings.frame(), settings.maxPayloadBytes(), settings.maxSharedKeys(),
                settings.staleAfter().toNanos()), local, clock, System.currentTimeMillis());
        String host;
        int port;
        String description;
        if (settings.broker().embedded()) {
            embedded = EmbeddedBroker.start(settings.embeddedListen().host(), settings.embeddedListen().port());
            host = embedded.host();
            port = embedded.port();
            description = "embedded broker on " + host + ":" + port;
        } else {
            host = settings.broker().host();
            port = settings.broker().port();
            description = settings.broker().toString();
        }
        Envelope will = replication.will();
        BrokerConnection connection = new BrokerConnection(host, port, settings.trust(), settings.username(),
                settings.password(), settings.robot() + "-" + replication.epoch(), settings.mqtt5(), settings.keepAlive(),
                settings.maxPayloadBytes() + 65_536, Duration.ofMillis(100), settings.reconnectMax(),
                settings.layout().presenceTopic(settings.robot()), will.toBytes(), will.userProperties(),
                SpaceReplication.presenceContentType());
        link = new HiveMqLink(connection);
        replication.attach(link, description);
        log.info("robot {} shares {} through {} (MQTT {}, topics {}/{}/..., frame origin {})", settings.robot(),
                settings.shared(), description, link.protocol(), settings.layout().root(), settings.robot(),
                settings.frame());
        // connect now, so the other robots' retained state is likely here before the advisers run
        link.start(replication);
    }

    @Override
    public void activate() {
        long period = settings.heartbeat().toNanos();
        heartbeat = context.workers().start("space heartbeat", control -> {
            while (!control.stopRequested()) {
                control.pause(Duration.ofNanos(period));
                replication.heartbeat();
            }
        });
    }

    @Override
    public void deactivate() {
        if (heartbeat != null) {
            heartbeat.stop(CLOSE_WAIT);
            heartbeat = null;
        }
    }

    @Override
    public void close() {
        if (replication != null) {
            replication.goodbye();
        }
        if (link != null) {
            link.close(CLOSE_WAIT.toMillis());
            link = null;
        }
        if (embedded != null) {
            embedded.close();
            embedded = null;
        }
    }

    @Override
    public <T> Post<T> post(String source, Key<T> key, T value) {
        String name = key.name();
        if (name.startsWith(Fleet.PREFIX) || name.startsWith(RobotPresence.PREFIX)) {
            throw new IllegalArgumentException("key '" + name + "': keys under " + Fleet.PREFIX + " and "
                    + RobotPresence.PREFIX + " hold what other robots shared; only the shared space posts there");
        }
        Post<T> post = local.post(source, key, value);
        SpaceReplication r = replication;
        if (r != null) {
            r.offer(post);
        }
        return post;
    }

    @Override
    public <T> Optional<Post<T>> latest(Key<T> key) {
        return local.latest(key);
    }

    @Override
    public <T> List<Post<T>> history(Key<T> key) {
        return local.history(key);
    }

    @Override
    public <T> List<Post<T>> newerThan(Key<T> key, long sequence) {
        return local.newerThan(key, sequence);
    }

    @Override
    public List<Post<?>> latestWithPrefix(String prefix) {
        return local.latestWithPrefix(prefix);
    }

    @Override
    public Set<Key<?>> keys() {
        return local.keys();
    }

    @Override
    public Subscription subscribe(String prefix, PostListener listener) {
        return local.subscribe(prefix, listener);
    }

    /** This robot's name. */
    public String robot() {
        return settings.robot();
    }

    /** The link and its counters now. */
    public SharedSpaceStatus status() {
        return replication.status();
    }

    /** The other robots as this robot sees them. */
    public List<RobotPresence> presences() {
        return replication.presences();
    }

    /** The highest sequence number taken from another robot's values. */
    public long highestSeqFrom(String robot) {
        return replication.highestSeqFrom(robot);
    }

    /** The sequence number of this robot's newest shared value (0: none yet). */
    public long lastSeq() {
        return replication.lastSeq();
    }

    /** The embedded broker's port, if this space runs one. */
    public Optional<Integer> embeddedBrokerPort() {
        return Optional.ofNullable(embedded).map(EmbeddedBroker::port);
    }
}
