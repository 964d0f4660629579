package edu.robotics.framework.runtime;

import edu.robotics.framework.ParameterDeclarations;

/** Parameters of the network module-injection server, which is off unless {@code injection.port} is set. */
public final class InjectionSettings {
    private InjectionSettings() {
    }

    /** Declares the injection parameters (full keys). */
    public static void declare(ParameterDeclarations p) {
        p.optionalInteger("injection.port", 0, 65535, "TCP port of the module-injection server (unset: no server; 0: any free port)");
        p.string("injection.bind", "127.0.0.1", "address the injection server binds to");
        p.string("injection.token_file", null, "file holding the shared secret clients must present (required with injection.port)");
        p.integer("injection.max_upload_bytes", 16L * 1024 * 1024, 1024, 1L << 30, "largest module jar accepted, bytes");
        p.integer("injection.read_timeout_ms", 10_000, 100, 600_000, "a client that sends nothing for this long is dropped, ms");
    }
}
