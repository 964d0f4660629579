package edu.robotics.framework.runtime;

import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.params.ParameterTable;
import java.util.List;
import java.util.OptionalInt;
import java.util.regex.Pattern;

/**
 * Parameters of the live server (Foxglove WebSocket, docs/live.md), which runs when {@code live.port}
 * is set or {@code robot.jar CONFIG --live PORT} is given. They are the runtime's so that
 * {@code --check} validates them with the rest of the file; the server itself is the artifact
 * {@code robot-live}.
 *
 * @param port          port to listen on (empty: no server unless the command line names one; 0: any free port)
 * @param portOrigin    where the port was set ({@code robot.conf:14}, or {@code default})
 * @param bind          address to bind (an IP address or a host name)
 * @param maxClients    connections served at once; one more is refused
 * @param queuePerTopic messages waiting per client and subscribed channel before the oldest is dropped
 */
public record LiveSettings(OptionalInt port, String portOrigin, String bind, int maxClients, int queuePerTopic) {
    /** Host names (RFC 1123 labels) and IPv4 literals; IPv6 literals are told by their colons. */
    private static final Pattern HOST = Pattern.compile("[A-Za-z0-9]([A-Za-z0-9-]{0,62})(\\.[A-Za-z0-9]([A-Za-z0-9-]{0,62}))*");
    private static final Pattern IPV6 = Pattern.compile("[0-9A-Fa-f:.]+(%[A-Za-z0-9]+)?");

    /** Declares the live server's parameters (full keys). */
    public static void declare(ParameterDeclarations p) {
        p.optionalInteger("live.port", 0, 65535, "TCP port of the live server, Foxglove WebSocket protocol (unset: no"
                + " server unless --live PORT; 0: any free port)");
        p.string("live.bind", "127.0.0.1", "address the live server binds to (0.0.0.0: every interface)");
        p.integer("live.max_clients", 10, 1, 256, "viewers connected at once; one more is refused");
        p.integer("live.queue_per_topic", 8, 1, 10_000, "messages waiting per viewer and subscribed topic before the"
                + " oldest is dropped (a slow viewer never slows the robot)");
    }

    /** Reads the settings from system-wide parameters (full keys). */
    public static LiveSettings from(Parameters p) {
        OptionalInt port = p.optionalInteger("live.port").isPresent()
                ? OptionalInt.of((int) p.optionalInteger("live.port").getAsLong()) : OptionalInt.empty();
        return new LiveSettings(port, p.origin("live.port"), p.string("live.bind").strip(),
                (int) p.integer("live.max_clients"), (int) p.integer("live.queue_per_topic"));
    }

    /** The same settings with the port given on the command line. */
    public LiveSettings withPort(int p, String origin) {
        return new LiveSettings(OptionalInt.of(p), origin, bind, maxClients, queuePerTopic);
    }

    /** Adds an error naming file and line when {@code live.bind} is neither an IP address nor a host name. */
    static void check(ConfigFile config, ParameterTable table, List<ConfigError> errors) {
        ParameterTable.Value bind = table.values().get("live.bind");
        if (bind == null) {
            return;
        }
        String b = bind.text().strip();
        boolean ok = b.indexOf(':') >= 0 ? IPV6.matcher(b).matches() : HOST.matcher(b).matches();
        if (!ok) {
            errors.add(new ConfigError(config.name(), lineOf(config, "live.bind"), "live.bind=" + b
                    + " is not an address to bind: expected an IP address (127.0.0.1, 0.0.0.0, ::1) or a host name"));
        }
    }

    private static int lineOf(ConfigFile config, String key) {
        for (ConfigFile.ParameterLine p : config.parameters()) {
            if (p.key().equals(key)) {
                return p.line();
            }
        }
        return 0;
    }
}
