package edu.robotics.space.mqtt;

import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.security.GeneralSecurityException;
import java.security.KeyStore;
import java.security.cert.Certificate;
import java.security.cert.CertificateFactory;
import java.time.Duration;
import java.util.Collection;
import java.util.List;
import java.util.Optional;
import java.util.Properties;
import java.util.Set;
import javax.net.ssl.TrustManagerFactory;

/**
 * The {@code space.*} parameters of the shared space, declared, read and checked together: every
 * problem is an {@link IllegalArgumentException} whose message names the parameter and where it was
 * set ({@code robot.conf:12}), so a bad line stops start-up before anything moves. Immutable.
 *
 * @param broker          where the broker is
 * @param embeddedListen  where the embedded broker listens (with {@code space.broker=embedded})
 * @param mqtt5           whether to speak MQTT 5 (else 3.1.1)
 * @param robot           this robot's name
 * @param shared          which keys leave the robot
 * @param layout          the topic layout
 * @param frame           this robot's frame in the shared frame
 * @param trust           trusted CAs for {@code mqtts://} ({@code null}: the JVM's default trust store)
 * @param username        user name from the credentials file, or {@code null}
 * @param password        password from the credentials file, or {@code null}
 * @param heartbeat       presence period
 * @param staleAfter      silence after which another robot is stale
 * @param keepAlive       MQTT keep-alive
 * @param reconnectMax    longest reconnect delay
 * @param maxPayloadBytes largest accepted payload
 * @param maxSharedKeys   most keys kept for re-sending
 */
public record SpaceSettings(BrokerAddress broker, BrokerAddress embeddedListen, boolean mqtt5, String robot,
                            SharedKeys shared, TopicLayout layout, SharedFrame frame, TrustManagerFactory trust,
                            String username, byte[] password, Duration heartbeat, Duration staleAfter,
                            Duration keepAlive, Duration reconnectMax, int maxPayloadBytes, int maxSharedKeys) {

    public static final String BROKER = "space.broker";
    public static final String ROBOT = "space.robot";
    public static final String SHARE = "space.share";
    public static final String TOPIC_ROOT = "space.topic_root";
    public static final String ORIGIN = "space.origin";
    public static final String CA_FILE = "space.ca_file";
    public static final String CREDENTIALS_FILE = "space.credentials_file";
    public static final String PROTOCOL = "space.protocol";
    public static final String EMBEDDED_LISTEN = "space.embedded_listen";
    public static final String HEARTBEAT = "space.heartbeat_s";
    public static final String STALE_AFTER = "space.stale_after_s";
    public static final String KEEPALIVE = "space.keepalive_s";
    public static final String RECONNECT_MAX = "space.reconnect_max_s";
    public static final String MAX_PAYLOAD = "space.max_payload_bytes";
    public static final String MAX_SHARED_KEYS = "space.max_shared_keys";

    /** Declares every {@code space.*} parameter. */
    public static void declare(ParameterDeclarations p) {
        p.string(BROKER, "embedded", "the broker: embedded (a broker in this process), mqtt://HOST[:PORT] or"
                + " mqtts://HOST[:PORT]");
        p.requiredString(ROBOT, "this robot's name, unique among the robots sharing the broker (letters, digits, - _ .)");
        p.string(SHARE, SharedKeys.DEFAULT, "keys shared with the other robots, comma separated; an entry ending in /"
                + " is a subtree, others one key and its subtree; every other key stays local");
        p.string(TOPIC_ROOT, TopicLayout.DEFAULT_ROOT, "topic prefix of the shared space on the broker");
        p.string(ORIGIN, "0,0,0", "where this robot's odometry frame starts in the shared frame: X_M,Y_M,HEADING_DEG"
                + " (its start pose on the course)");
        p.string(CA_FILE, null, "PEM file of the CA certificates to trust for mqtts:// (default: the JVM's trust store)");
        p.string(CREDENTIALS_FILE, null, "file with username=NAME and password=SECRET lines for the broker");
        p.choice(PROTOCOL, "auto", List.of("auto", "5", "3.1.1"), "MQTT version: auto is 5 for mqtt(s):// brokers and"
                + " 3.1.1 for the embedded one (Moquette 0.17 has no MQTT 5)");
        p.string(EMBEDDED_LISTEN, "127.0.0.1:1883", "where the embedded broker listens, HOST:PORT (port 0: any free one)");
        p.realAbove(HEARTBEAT, 1, 0, 3600, "period of this robot's presence message, s");
        p.realAbove(STALE_AFTER, 3, 0, 86_400, "another robot not heard from for this long is stale, s");
        p.integer(KEEPALIVE, 5, 1, 3600, "MQTT keep-alive: a silent broker connection is dropped after 1.5 times this, s");
        p.realAbove(RECONNECT_MAX, 5, 0, 3600, "the reconnect delay doubles from 0.1 s up to this, s");
        p.integer(MAX_PAYLOAD, 65_536, 256, 16 << 20, "received payloads larger than this are dropped (counted), bytes");
        p.integer(MAX_SHARED_KEYS, 10_000, 1, 10_000_000, "most shared keys kept for re-sending after a reconnect");
    }

    /** Reads and checks the parameters; the message of a failure names the line. */
    public static SpaceSettings from(Parameters p) {
        BrokerAddress broker = parse(p, BROKER, BrokerAddress::parse);
        BrokerAddress listen = parse(p, EMBEDDED_LISTEN, BrokerAddress::embeddedListener);
        String robot = p.string(ROBOT).strip();
        String robotProblem = TopicLayout.robotProblem(robot);
        if (robotProblem != null) {
            throw problem(p, ROBOT, robotProblem);
        }
        SharedKeys shared = parse(p, SHARE, SharedKeys::parse);
        TopicLayout layout = parse(p, TOPIC_ROOT, t -> new TopicLayout(t.strip()));
        SharedFrame frame = parse(p, ORIGIN, SharedFrame::parse);
        String protocol = p.string(PROTOCOL);
        boolean mqtt5 = protocol.equals("auto") ? !broker.embedded() : protocol.equals("5");
        if (broker.embedded() && mqtt5) {
            throw problem(p, PROTOCOL, "the embedded broker (Moquette 0.17) speaks MQTT 3.1.1 only: use auto or 3.1.1,"
                    + " or a broker with MQTT 5 (Mosquitto) in " + BROKER);
        }
        TrustManagerFactory trust = null;
        Optional<String> ca = p.optionalString(CA_FILE).map(String::strip).filter(s -> !s.isEmpty());
        if (ca.isPresent()) {
            if (!broker.tls()) {
                throw problem(p, CA_FILE, "a CA file is set but " + BROKER + " (" + p.origin(BROKER) + ") is not mqtts://");
            }
            try {
                trust = readTrust(Path.of(ca.get()));
            } catch (IllegalArgumentException e) {
                throw problem(p, CA_FILE, e.getMessage());
            }
        }
        String username = null;
        byte[] password = null;
        Optional<String> cred = p.optionalString(CREDENTIALS_FILE).map(String::strip).filter(s -> !s.isEmpty());
        if (cred.isPresent()) {
            if (broker.embedded()) {
                throw problem(p, CREDENTIALS_FILE, "the embedded broker takes no credentials (it is anonymous, on "
                        + EMBEDDED_LISTEN + ")");
            }
            Properties c;
            try {
                c = readCredentials(Path.of(cred.get()));
            } catch (IllegalArgumentException e) {
                throw problem(p, CREDENTIALS_FILE, e.getMessage());
            }
            username = c.getProperty("username").strip();
            password = c.getProperty("password", "").getBytes(StandardCharsets.UTF_8);
        }
        Duration heartbeat = seconds(p.real(HEARTBEAT));
        Duration stale = seconds(p.real(STALE_AFTER));
        if (stale.compareTo(heartbeat.multipliedBy(2)) < 0) {
            throw problem(p, STALE_AFTER, "must be at least twice " + HEARTBEAT + " (" + p.origin(HEARTBEAT) + ", "
                    + p.real(HEARTBEAT) + " s): one late heartbeat must not make a robot stale");
        }
        return new SpaceSettings(broker, listen, mqtt5, robot, shared, layout, frame, trust, username, password,
                heartbeat, stale, Duration.ofSeconds(p.integer(KEEPALIVE)), seconds(p.real(RECONNECT_MAX)),
                (int) p.integer(MAX_PAYLOAD), (int) p.integer(MAX_SHARED_KEYS));
    }

    private interface Parser<T> {
        T parse(String text);
    }

    private static <T> T parse(Parameters p, String key, Parser<T> parser) {
        try {
            return parser.parse(p.string(key));
        } catch (IllegalArgumentException e) {
            throw problem(p, key, e.getMessage());
        }
    }

    private static IllegalArgumentException problem(Parameters p, String key, String message) {
        return new IllegalArgumentException(key + " (" + p.origin(key) + "): " + message);
    }

    private static Duration seconds(double s) {
        return Duration.ofNanos(Math.round(s * 1e9));
    }

    /** The CAs of a PEM file as a trust manager factory; {@link IllegalArgumentException} says what is wrong. */
    public static TrustManagerFactory readTrust(Path file) {
        try (InputStream in = Files.newInputStream(file)) {
            Collection<? extends Certificate> certs = CertificateFactory.getInstance("X.509").generateCertificates(in);
            if (certs.isEmpty()) {
                throw new IllegalArgumentException(file + " holds no certificate (expected PEM: -----BEGIN CERTIFICATE-----)");
            }
            KeyStore store = KeyStore.getInstance(KeyStore.getDefaultType());
            store.load(null, null);
            int i = 0;
            for (Certificate c : certs) {
                store.setCertificateEntry("ca-" + i++, c);
            }
            TrustManagerFactory tmf = TrustManagerFactory.getInstance(TrustManagerFactory.getDefaultAlgorithm());
            tmf.init(store);
            return tmf;
        } catch (IOException e) {
            throw new IllegalArgumentException("cannot read " + file.toAbsolutePath() + ": " + e.getMessage());
        } catch (GeneralSecurityException e) {
            throw new IllegalArgumentException(file + " is not a PEM file of certificates: " + e.getMessage());
        }
    }

    /** {@code username=} and {@code password=} from a file; {@link IllegalArgumentException} says what is wrong. */
    public static Properties readCredentials(Path file) {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new IllegalArgumentException("cannot read " + file.toAbsolutePath() + ": " + e.getMessage());
        }
        Properties c = new Properties();
        try {
            c.load(new StringReader(text));
        } catch (IOException | IllegalArgumentException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage());
        }
        if (c.getProperty("username") == null || c.getProperty("username").isBlank()) {
            throw new IllegalArgumentException(file + " has no username=NAME line (and a password=SECRET line)");
        }
        for (String k : c.stringPropertyNames()) {
            if (!k.equals("username") && !k.equals("password")) {
                throw new IllegalArgumentException(file + ": unknown entry '" + k + "' (only username and password)");
            }
        }
        warnIfReadableByOthers(file);
        return c;
    }

    private static void warnIfReadableByOthers(Path file) {
        try {
            Set<PosixFilePermission> perms = Files.getPosixFilePermissions(file);
            if (perms.contains(PosixFilePermission.OTHERS_READ) || perms.contains(PosixFilePermission.GROUP_READ)) {
                org.slf4j.LoggerFactory.getLogger(SpaceSettings.class).warn("{} holds the broker password and can be"
                        + " read by other users: chmod 600 it", file);
            }
        } catch (IOException | UnsupportedOperationException e) {
            // not a POSIX file system: nothing to check
        }
    }
}
