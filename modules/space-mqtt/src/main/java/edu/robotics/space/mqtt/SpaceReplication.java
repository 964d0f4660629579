package edu.robotics.space.mqtt;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import edu.robotics.framework.Clock;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.fleet.RobotPresence;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The replication between the local space and the broker, independent of the MQTT client: this
 * robot's posts under shared keys go out (each with the next sequence number, retained), the other
 * robots' messages come in under {@code fleet/<robot>/<key>}, and presence is kept.
 *
 * <p>Out: the newest post of every shared key is kept (at most {@code maxSharedKeys} keys) and sent
 * again after every (re)connection, in post order. So posts made while the broker is unreachable
 * are sent when it is back (per key the newest one: the space shares state, not an event log),
 * and a broker that restarted empty gets every robot's state back. In: each message is checked
 * (size, JSON, envelope, topic, value) and dropped with a count when it is bad; {@link PosterOrder}
 * drops redeliveries and values older than one already taken; nothing a remote robot sends can
 * throw into the caller. Thread-safe: posts come from module threads, messages from the link's.
 */
public final class SpaceReplication implements BrokerLink.Listener {
    private static final Logger LOG = LoggerFactory.getLogger(SpaceReplication.class);
    private static final JsonNodeFactory JSON = JsonNodeFactory.instance;

    /** Everything the replication is configured with. */
    public record Settings(String robot, TopicLayout layout, SharedKeys shared, SharedFrame frame,
                           int maxPayloadBytes, int maxSharedKeys, long staleAfterNanos) {
    }

    /** One value as it goes out (and out again after a reconnect). */
    private record Outgoing(String topic, byte[] payload, String contentType, Map<String, String> properties) {
    }

    private final Settings settings;
    private final ICollaborationSpace local;
    private final Clock clock;
    private final ValueCodecs codecs;
    private final ValueContext context;
    private final long epoch;
    private final PosterOrder order = new PosterOrder();
    private final Presences presences;
    private volatile BrokerLink link;

    private final Object outLock = new Object();
    private long seq;
    private long lastValueSeq;
    private final LinkedHashMap<String, Outgoing> latest = new LinkedHashMap<>();

    private final AtomicLong connects = new AtomicLong();
    private final AtomicLong failedAttempts = new AtomicLong();
    private final AtomicLong published = new AtomicLong();
    private final AtomicLong republished = new AtomicLong();
    private final AtomicLong received = new AtomicLong();
    private final AtomicLong taken = new AtomicLong();
    private final AtomicLong duplicates = new AtomicLong();
    private final AtomicLong older = new AtomicLong();
    private final AtomicLong notShareable = new AtomicLong();
    private final AtomicLong evicted = new AtomicLong();
    private final Map<BadPayloadReason, AtomicLong> bad = new EnumMap<>(BadPayloadReason.class);
    private final AtomicLong badLogged = new AtomicLong();
    private final Set<String> reportedTypes = ConcurrentHashMap.newKeySet();
    private volatile boolean reportedImpostor;
    private volatile String broker = "";

    /**
     * @param local the local store; remote values are posted into it with the robot's name as source
     * @param epoch this robot's epoch: its start time, ms of its own wall clock
     */
    public SpaceReplication(Settings settings, ICollaborationSpace local, Clock clock, long epoch) {
        this.settings = settings;
        this.local = local;
        this.clock = clock;
        this.codecs = ValueCodecs.standard();
        this.context = new ValueContext(settings.frame(), clock.epochOffsetNanos());
        this.epoch = epoch;
        this.presences = new Presences(settings.staleAfterNanos());
        for (BadPayloadReason r : BadPayloadReason.values()) {
            bad.put(r, new AtomicLong());
        }
        this.seq = 1; // seq 1 is the will's (presence "offline"), made before anything else
    }

    /** Attaches the link (before it starts) and names the broker for the status. */
    public void attach(BrokerLink link, String brokerDescription) {
        this.link = link;
        this.broker = brokerDescription;
    }

    /** This robot's epoch. */
    public long epoch() {
        return epoch;
    }

    /** The will: presence {@code offline}, retained; the broker publishes it if this robot vanishes. */
    public Envelope will() {
        return presence("offline", 1);
    }

    private Envelope presence(String state, long n) {
        return new Envelope(settings.robot(), epoch, n, clock.epochNanos(), null, Envelope.PRESENCE_TYPE,
                JSON.objectNode().put("state", state));
    }

    /** The content type of presence messages. */
    public static String presenceContentType() {
        return "application/vnd.robot-space.presence.v1+json";
    }

    /** Whether posts under this key leave the robot. */
    public boolean shares(String keyName) {
        return settings.shared().shares(keyName);
    }

    // ------------------------------------------------------------------ out

    /** Sends a local post if its key is shared (called right after it was stored locally). */
    public void offer(Post<?> post) {
        String name = post.key().name();
        if (!settings.shared().shares(name)) {
            return;
        }
        Optional<? extends ValueCodec<?>> codec = codecs.forClass(post.key().type());
        if (codec.isEmpty()) {
            notShareable.incrementAndGet();
            if (reportedTypes.add(name)) {
                LOG.warn("key '{}' is shared (space.share) but holds {}, which has no shared form (types: {});"
                        + " its posts stay local", name, post.key().type().getName(), codecs.types());
            }
            return;
        }
        JsonNode value;
        try {
            value = encode(codec.get(), post.value());
        } catch (RuntimeException e) {
            notShareable.incrementAndGet();
            if (reportedTypes.add(name + "\u0000value")) {
                LOG.warn("a post under shared key '{}' cannot be shared ({}); it stays local", name, e.getMessage());
            }
            return;
        }
        synchronized (outLock) {
            long n = ++seq;
            Envelope env = new Envelope(settings.robot(), epoch, n, context.toUnix(post.timeNanos()), name,
                    codec.get().type(), value);
            Outgoing out = new Outgoing(settings.layout().keyTopic(settings.robot(), name), env.toBytes(),
                    codec.get().contentType(), env.userProperties());
            latest.remove(name);
            latest.put(name, out);
            lastValueSeq = n;
            if (latest.size() > settings.maxSharedKeys()) {
                Iterator<Map.Entry<String, Outgoing>> it = latest.entrySet().iterator();
                String dropped = it.next().getKey();
                it.remove();
                if (evicted.incrementAndGet() == 1) {
                    LOG.warn("more than {} shared keys (space.max_shared_keys): '{}' and further old keys will not be"
                            + " re-sent after a broker restart", settings.maxSharedKeys(), dropped);
                }
            }
            send(out);
        }
    }

    @SuppressWarnings("unchecked")
    private <T> JsonNode encode(ValueCodec<T> codec, Object value) {
        return codec.encode((T) value, context, JSON);
    }

    private void send(Outgoing out) {
        BrokerLink l = link;
        if (l != null && l.connected()) {
            l.publish(out.topic(), out.payload(), true, out.contentType(), out.properties());
            published.incrementAndGet();
        }
    }

    @Override
    public void connected() {
        BrokerLink l = link;
        connects.incrementAndGet();
        failedAttempts.set(0);
        l.subscribe(settings.layout().everyKeyFilter());
        l.subscribe(settings.layout().everyPresenceFilter());
        int count;
        synchronized (outLock) {
            publishPresence(l, "online");
            List<Outgoing> all = new ArrayList<>(latest.values());
            for (Outgoing o : all) {
                l.publish(o.topic(), o.payload(), true, o.contentType(), o.properties());
            }
            count = all.size();
            published.addAndGet(count);
            republished.addAndGet(count);
        }
        LOG.info("connected to {} (MQTT {}) as robot {}; sent this robot's {} shared values", broker, l.protocol(),
                settings.robot(), count);
        postStatus();
    }

    private void publishPresence(BrokerLink l, String state) {
        Envelope env = presence(state, ++seq);
        l.publish(settings.layout().presenceTopic(settings.robot()), env.toBytes(), true, presenceContentType(),
                env.userProperties());
        published.incrementAndGet();
    }

    @Override
    public void disconnected(String cause) {
        long failed = failedAttempts.getAndIncrement();
        // the first failure after a connection, then about once a minute at the longest back-off
        if (failed % 12 == 0) {
            LOG.warn("broker {} unreachable ({}); working on the local space, posts are kept for re-sending", broker, cause);
        }
        postStatus();
    }

    /** Every heartbeat: say this robot is alive, mark silent robots stale, post the status when it changed. */
    public void heartbeat() {
        BrokerLink l = link;
        if (l != null && l.connected()) {
            synchronized (outLock) {
                publishPresence(l, "online");
            }
        }
        for (RobotPresence p : presences.check(clock.nanos())) {
            LOG.warn("robot {} is stale: {}; its last values stay in the space", p.robot(), p.detail());
            local.post(settings.robot(), RobotPresence.key(p.robot()), p);
        }
        postStatus();
    }

    /** Posts the status locally when it differs from the last one posted. */
    private void postStatus() {
        SharedSpaceStatus s = status();
        if (!local.latest(SharedSpaceStatus.KEY).map(Post::value).map(s::equals).orElse(false)) {
            local.post(settings.robot(), SharedSpaceStatus.KEY, s);
        }
    }

    /** Says goodbye: presence {@code offline}, retained (the caller closes the link after it). */
    public void goodbye() {
        BrokerLink l = link;
        if (l != null && l.connected()) {
            synchronized (outLock) {
                publishPresence(l, "offline");
            }
        }
    }

    // ------------------------------------------------------------------ in

    @Override
    public void message(BrokerLink.Received m) {
        try {
            take(m);
        } catch (BadPayloadException e) {
            countBad(e.reason(), m.topic(), e.getMessage());
        } catch (RuntimeException e) {
            // whatever a remote robot sends must not reach the caller (the MQTT client's thread)
            countBad(BadPayloadReason.BAD_VALUE, m.topic(), e.toString());
        }
    }

    private void take(BrokerLink.Received m) throws BadPayloadException {
        Optional<TopicLayout.Address> address = settings.layout().parse(m.topic());
        if (address.isEmpty()) {
            throw new BadPayloadException(BadPayloadReason.BAD_TOPIC, "not a topic of the layout");
        }
        TopicLayout.Address a = address.get();
        if (a.robot().equals(settings.robot())) {
            ownEcho(m);
            return;
        }
        received.incrementAndGet();
        Envelope env = Envelope.parse(m.payload(), settings.maxPayloadBytes());
        if (!env.robot().equals(a.robot())) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "robot '" + env.robot()
                    + "' in a message on robot " + a.robot() + "'s topic");
        }
        env.checkProperties(m.userProperties());
        long now = clock.nanos();
        if (a.isPresence()) {
            if (!Envelope.PRESENCE_TYPE.equals(env.type()) || !env.value().isObject()
                    || !env.value().path("state").isTextual()) {
                throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "a presence message needs type presence"
                        + " and a value {\"state\": \"online\" | \"offline\"}");
            }
            String state = env.value().get("state").textValue();
            if (!state.equals("online") && !state.equals("offline")) {
                throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "presence state '" + state + "'");
            }
            notePresence(a.robot(), now, m.retained(), state.equals("offline"));
            return;
        }
        if (env.key() != null && !env.key().equals(a.keyName())) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "key '" + env.key() + "' on the topic of key '"
                    + a.keyName() + "'");
        }
        ValueCodec<?> codec = codecs.forType(env.type()).orElseThrow(() -> new BadPayloadException(
                BadPayloadReason.UNKNOWN_TYPE, "unknown value type '" + env.type() + "' (known: " + codecs.types() + ")"));
        if (m.contentType() != null && !m.contentType().equals(codec.contentType())) {
            throw new BadPayloadException(BadPayloadReason.BAD_ENVELOPE, "content type " + m.contentType()
                    + " for a value of type " + env.type() + " (expected " + codec.contentType() + ")");
        }
        Object value = codec.decode(env.value(), context);
        notePresence(a.robot(), now, m.retained(), false);
        switch (order.offer(a.robot(), a.keyName(), env.epoch(), env.seq())) {
            case DUPLICATE -> duplicates.incrementAndGet();
            case OLDER -> older.incrementAndGet();
            case NEW -> {
                postRemote(a.robot(), a.keyName(), codec, value);
                taken.incrementAndGet();
            }
        }
    }

    @SuppressWarnings("unchecked")
    private <T> void postRemote(String robot, String keyName, ValueCodec<T> codec, Object value)
            throws BadPayloadException {
        Key<T> key = Key.of(Fleet.remoteKeyName(robot, keyName), codec.javaType());
        try {
            local.post(robot, key, (T) value);
        } catch (IllegalArgumentException | ClassCastException e) {
            throw new BadPayloadException(BadPayloadReason.WRONG_TYPE_FOR_KEY, e.getMessage());
        }
    }

    private void notePresence(String robot, long now, boolean retained, boolean offline) {
        presences.heard(robot, now, retained, offline).ifPresent(p -> {
            if (p.state() == RobotPresence.State.LIVE) {
                LOG.info("robot {} is live", robot);
            } else if (p.state() == RobotPresence.State.OFFLINE) {
                LOG.info("robot {} is offline ({})", robot, p.detail());
            }
            local.post(settings.robot(), RobotPresence.key(robot), p);
        });
    }

    private void ownEcho(BrokerLink.Received m) {
        // our own messages come back through the subscription; another process using our name does not
        try {
            Envelope env = Envelope.parse(m.payload(), settings.maxPayloadBytes());
            if (env.epoch() != epoch && !m.retained() && !reportedImpostor) {
                reportedImpostor = true;
                LOG.error("another process posts as robot '{}' (epoch {}, ours {}): every robot needs its own"
                        + " space.robot name", settings.robot(), env.epoch(), epoch);
            }
        } catch (BadPayloadException e) {
            countBad(e.reason(), m.topic(), e.getMessage());
        }
    }

    private void countBad(BadPayloadReason reason, String topic, String detail) {
        long n = bad.get(reason).incrementAndGet();
        long logged = badLogged.incrementAndGet();
        if (logged <= 10 || logged % 1000 == 0) {
            LOG.warn("dropped a message on {}: {} ({}; {} of this kind so far)", topic, detail, reason, n);
        }
    }

    // ------------------------------------------------------------------ views

    /** The counters and link state now. */
    public SharedSpaceStatus status() {
        Map<String, Long> b = new LinkedHashMap<>();
        bad.forEach((r, n) -> {
            if (n.get() > 0) {
                b.put(r.name(), n.get());
            }
        });
        BrokerLink l = link;
        return new SharedSpaceStatus(settings.robot(), broker, l == null ? "" : l.protocol(), l != null && l.connected(),
                connects.get(), published.get(), republished.get(), received.get(), taken.get(), duplicates.get(),
                older.get(), b, notShareable.get(), evicted.get());
    }

    /** The highest sequence number taken from a robot (for tests and tools waiting on replication). */
    public long highestSeqFrom(String robot) {
        return order.highestSeq(robot);
    }

    /** The sequence number of this robot's newest shared value. */
    public long lastSeq() {
        synchronized (outLock) {
            return lastValueSeq;
        }
    }

    /** The other robots as this robot sees them. */
    public List<RobotPresence> presences() {
        return presences.all();
    }
}
