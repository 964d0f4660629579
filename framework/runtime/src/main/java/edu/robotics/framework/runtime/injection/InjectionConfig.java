package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.Parameters;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Optional;
import java.util.OptionalInt;

/**
 * The injection server's settings, read from the system parameters declared by
 * {@code InjectionSettings}. The server runs only when {@code injection.port} is set.
 *
 * @param port           port to listen on (empty: no server; 0: any free port)
 * @param portOrigin     where the port was set, for messages ({@code robot.conf:14})
 * @param bind           address to bind
 * @param bindOrigin     where it was set ({@code robot.conf:15}, or the default)
 * @param tokenFile      the shared-secret file (empty if not configured)
 * @param maxUploadBytes largest jar accepted
 * @param readTimeout    a request must arrive within this (plus time for the upload, see docs/injection.md)
 */
public record InjectionConfig(OptionalInt port, String portOrigin, String bind, String bindOrigin,
                              Optional<Path> tokenFile,
                              int maxUploadBytes, Duration readTimeout) {

    /** Reads the settings from system-wide parameters (full keys). */
    public static InjectionConfig from(Parameters p) {
        OptionalInt port = p.optionalInteger("injection.port").isPresent()
                ? OptionalInt.of((int) p.optionalInteger("injection.port").getAsLong()) : OptionalInt.empty();
        return new InjectionConfig(port, p.origin("injection.port"), p.string("injection.bind"), p.origin("injection.bind"),
                p.optionalPath("injection.token_file"),
                (int) p.integer("injection.max_upload_bytes"),
                Duration.ofMillis(p.integer("injection.read_timeout_ms")));
    }

    /** Whether the server is to run. */
    public boolean enabled() {
        return port.isPresent();
    }
}
