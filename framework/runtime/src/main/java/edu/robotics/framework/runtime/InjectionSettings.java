package edu.robotics.framework.runtime;

import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.injection.SharedSecret;
import edu.robotics.framework.runtime.params.ParameterTable;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * Parameters of the network module-injection server, which is off unless {@code injection.port} is
 * set (see docs/injection.md), and their file-level checks: a server needs a readable, non-empty
 * token file, and a relative token file is resolved against the configuration file's directory.
 */
public final class InjectionSettings {
    private InjectionSettings() {
    }

    /** Declares the injection parameters (full keys). */
    public static void declare(ParameterDeclarations p) {
        p.optionalInteger("injection.port", 0, 65535, "TCP port of the module-injection server (unset: no server; 0: any free port)");
        p.string("injection.bind", "127.0.0.1", "address the injection server binds to");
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
