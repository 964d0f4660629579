package edu.robotics.app.space;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import edu.robotics.space.mqtt.BadPayloadException;
import edu.robotics.space.mqtt.BrokerAddress;
import edu.robotics.space.mqtt.BrokerConnection;
import edu.robotics.space.mqtt.BrokerLink;
import edu.robotics.space.mqtt.Envelope;
import edu.robotics.space.mqtt.HiveMqLink;
import edu.robotics.space.mqtt.SpaceSettings;
import edu.robotics.space.mqtt.TopicLayout;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Properties;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.Callable;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import javax.net.ssl.TrustManagerFactory;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code robot.jar space --broker URL [--watch]}: prints the shared space on a broker as JSON lines,
 * one per value: {@code {"key":"landmarks/object-1","robot":"robot1","stamp":"2026-12-18T15:04:05.123Z",
 * "stamp_unix_ns":...,"seq":17,"epoch":...,"type":"landmark","retained":true,"value":{...}}}; presence
 * messages have {@code "key":null} and type {@code presence}. Without {@code --watch} it prints what the
 * broker retains (the newest value of every robot's every shared key), sorted by robot and key, and
 * exits; with it, it goes on printing messages as they come until stopped. An observer: it posts
 * nothing and leaves no will. Messages that are not the layout's are reported on standard error and
 * counted, never printed as values. Exit status 0, 1 when the broker cannot be reached within
 * {@code --wait-s}, 2 for bad options.
 */
@Command(name = "space", sortOptions = false, mixinStandardHelpOptions = true,
        description = "Prints the collaboration space shared on an MQTT broker as JSON lines (key, robot, stamp,"
                + " value): what the broker retains, or with --watch everything as it comes.")
public final class SpaceCommand implements Callable<Integer> {
    private static final ObjectMapper JSON = new ObjectMapper();

    @Spec
    private CommandSpec spec;

    @Option(names = "--broker", required = true, paramLabel = "URL",
            description = "the broker: mqtt://HOST[:PORT] or mqtts://HOST[:PORT]")
    private String broker;

    @Option(names = "--watch", description = "keep printing messages as they arrive (until Ctrl-C)")
    private boolean watch;

    @Option(names = "--topic-root", paramLabel = "ROOT", defaultValue = TopicLayout.DEFAULT_ROOT,
            description = "topic root of the shared space (default: ${DEFAULT-VALUE})")
    private String root;

    @Option(names = "--protocol", paramLabel = "VERSION", defaultValue = "5",
            description = "MQTT version: 5, or 3.1.1 for a broker without 5 such as a robot's embedded one"
                    + " (default: ${DEFAULT-VALUE})")
    private String protocol;

    @Option(names = "--ca-file", paramLabel = "PEM", description = "CA certificates to trust for mqtts://")
    private Path caFile;

    @Option(names = "--credentials-file", paramLabel = "FILE", description = "username= and password= lines")
    private Path credentialsFile;

    @Option(names = "--wait-s", paramLabel = "S", defaultValue = "5",
            description = "how long to wait for the broker (default: ${DEFAULT-VALUE})")
    private double waitS;

    @Option(names = "--settle-ms", paramLabel = "MS", defaultValue = "300",
            description = "without --watch: the retained values are taken as complete after this long without a new"
                    + " one (default: ${DEFAULT-VALUE})")
    private long settleMs;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        BrokerAddress address;
        TopicLayout layout;
        TrustManagerFactory trust = null;
        String user = null;
        byte[] password = null;
        try {
            address = BrokerAddress.parse(broker);
            if (address.embedded()) {
                throw new IllegalArgumentException("--broker: name the broker a robot's embedded broker listens on,"
                        + " mqtt://HOST:PORT (with --protocol 3.1.1)");
            }
            layout = new TopicLayout(root);
            if (!protocol.equals("5") && !protocol.equals("3.1.1")) {
                throw new IllegalArgumentException("--protocol: expected 5 or 3.1.1, got '" + protocol + "'");
            }
            if (caFile != null) {
                trust = SpaceSettings.readTrust(caFile);
            }
            if (credentialsFile != null) {
                Properties c = SpaceSettings.readCredentials(credentialsFile);
                user = c.getProperty("username").strip();
                password = c.getProperty("password", "").getBytes(java.nio.charset.StandardCharsets.UTF_8);
            }
        } catch (IllegalArgumentException e) {
            err.println("space: " + e.getMessage());
            err.flush();
            return 2;
        }
        BlockingQueue<BrokerLink.Received> inbox = new LinkedBlockingQueue<>();
        AtomicLong connected = new AtomicLong();
        BrokerConnection connection = new BrokerConnection(address.host(), address.port(), trust, user, password,
                "space-observer-" + ProcessHandle.current().pid(), protocol.equals("5"), Duration.ofSeconds(5),
                16 << 20, Duration.ofMillis(100), Duration.ofSeconds(5), null, null, Map.of(), null);
        HiveMqLink link = new HiveMqLink(connection);
        link.start(new BrokerLink.Listener() {
            @Override
            public void connected() {
                link.subscribe(layout.everyKeyFilter());
                link.subscribe(layout.everyPresenceFilter());
                connected.incrementAndGet();
            }

            @Override
            public void disconnected(String cause) {
                if (connected.get() > 0) {
                    err.println("space: " + address + ": " + cause);
                    err.flush();
                }
            }

            @Override
            public void message(BrokerLink.Received message) {
                inbox.add(message);
            }
        });
        try {
            long deadline = System.nanoTime() + Math.round(waitS * 1e9);
            while (connected.get() == 0 && System.nanoTime() < deadline) {
                Thread.sleep(20);
            }
            if (connected.get() == 0) {
                err.println("space: cannot reach " + address + " within " + waitS + " s");
                err.flush();
                return 1;
            }
            if (watch) {
                while (!Thread.currentThread().isInterrupted()) {
                    print(inbox.take(), layout, out, err);
                }
                return 0;
            }
            List<BrokerLink.Received> retained = new ArrayList<>();
            for (BrokerLink.Received m = inbox.poll(settleMs, TimeUnit.MILLISECONDS); m != null;
                    m = inbox.poll(settleMs, TimeUnit.MILLISECONDS)) {
                retained.add(m);
            }
            retained.sort(Comparator.comparing(BrokerLink.Received::topic));
            for (BrokerLink.Received m : retained) {
                print(m, layout, out, err);
            }
            return 0;
        } finally {
            link.close(500);
        }
    }

    private static void print(BrokerLink.Received m, TopicLayout layout, PrintWriter out, PrintWriter err) {
        Optional<TopicLayout.Address> a = layout.parse(m.topic());
        if (a.isEmpty()) {
            err.println("space: " + m.topic() + ": not a topic of the layout");
            err.flush();
            return;
        }
        Envelope e;
        try {
            e = Envelope.parse(m.payload(), m.payload().length);
        } catch (BadPayloadException ex) {
            err.println("space: " + m.topic() + ": " + ex.getMessage() + " (" + ex.reason() + ")");
            err.flush();
            return;
        }
        ObjectNode line = JSON.createObjectNode();
        line.put("key", a.get().keyName());
        line.put("robot", a.get().robot());
        line.put("stamp", Instant.ofEpochSecond(0, e.stampUnixNanos()).toString());
        line.put("stamp_unix_ns", e.stampUnixNanos());
        line.put("seq", e.seq());
        line.put("epoch", e.epoch());
        line.put("type", e.type());
        line.put("retained", m.retained());
        line.set("value", e.value());
        out.println(line.toString());
        out.flush();
    }
}
