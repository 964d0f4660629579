package edu.robotics.framework.runtime;

import edu.robotics.framework.HostSyntax;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.injection.SharedSecret;
import edu.robotics.framework.runtime.params.ParameterTable;
import java.io.IOException;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.file.Path;
import java.util.List;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Parameters of the network module-injection server, which is off unless {@code injection.port} is
 * set (see docs/injection.md), and their file-level checks: a server needs a readable, non-empty
 * token file, and a relative token file is resolved against the configuration file's directory. The
 * syntax of {@code injection.bind} is checked with the other values; whether a host name in it
 * resolves is only a warning here (the network may not be up when the configuration is checked),
 * and an error naming the line when the server starts.
 */
public final class InjectionSettings {
    private static final Logger LOG = LoggerFactory.getLogger("robot.config");

    private InjectionSettings() {
    }

    /** Declares the injection parameters (full keys). */
    public static void declare(ParameterDeclarations p) {
        p.optionalInteger("injection.port", 0, 65535, "TCP port of the module-injection server (unset: no server; 0: any free port)");
        p.string("injection.bind", "127.0.0.1", "address the injection server binds to (an IP address or a host"
                + " name)").check("injection.bind", HostSyntax.CHECK);
        p.path("injection.token_file", null, "file holding the shared secret clients must present (required with"
                + " injection.port; relative to the configuration file)");
        p.integer("injection.max_upload_bytes", 16L * 1024 * 1024, 1024, 1L << 30, "largest module jar accepted, bytes");
        p.integer("injection.read_timeout_ms", 10_000, 100, 600_000, "each request must arrive completely within this"
                + " (a jar gets 1 s more per 64 KiB); a client that is slower is dropped, ms");
    }

    /**
     * Checks a configuration file's injection settings: with {@code injection.port} set, the token
     * file must be named and hold a token. Adds an error naming file and line for each problem. (A
     * relative {@code injection.token_file} is already resolved against the configuration file's
     * directory in {@code table}: it is a path parameter.)
     */
    static void check(ConfigFile config, ParameterTable table, List<ConfigError> errors) {
        ParameterTable.Value port = table.values().get("injection.port");
        ParameterTable.Value token = table.values().get("injection.token_file");
        if (port == null) {
            return;
        }
        if (token == null) {
            errors.add(new ConfigError(config.name(), lineOf(config, "injection.port").line(), "injection.port="
                    + port.text() + " needs injection.token_file=...: the injection server refuses to run without a"
                    + " shared secret (a file holding a long random token, readable only by the robot's user)"));
            return;
        }
        Path file = Path.of(token.text());
        ConfigFile.ParameterLine line = lineOf(config, "injection.token_file");
        try {
            SharedSecret.readToken(file);
        } catch (IOException e) {
            String written = line.value().strip();
            errors.add(new ConfigError(config.name(), line.line(), "injection.token_file=" + written
                    + (written.equals(file.toString()) ? "" : " (" + file + ")") + ": " + e.getMessage()));
        }
        warnIfUnresolvable(config, table);
    }

    /** A bind name that does not resolve now is reported, with its line, as a warning. */
    private static void warnIfUnresolvable(ConfigFile config, ParameterTable table) {
        ParameterTable.Value bind = table.values().get("injection.bind");
        if (bind == null || !HostSyntax.valid(bind.text().strip()) || isLiteral(bind.text().strip())) {
            return; // the default, a literal, or already an error
        }
        try {
            InetAddress.getByName(bind.text().strip());
        } catch (UnknownHostException e) {
            LOG.warn("{}:{}: warning: injection.bind={}: the name does not resolve on this machine now; the injection"
                    + " server cannot start unless it does when the system runs", config.name(),
                    lineOf(config, "injection.bind").line(), bind.text().strip());
        }
    }

    private static boolean isLiteral(String host) {
        return host.contains(":") || host.chars().allMatch(c -> c == '.' || Character.isDigit(c));
    }

    private static ConfigFile.ParameterLine lineOf(ConfigFile config, String key) {
        for (ConfigFile.ParameterLine p : config.parameters()) {
            if (p.key().equals(key)) {
                return p;
            }
        }
        return new ConfigFile.ParameterLine(0, key, "");
    }
}
