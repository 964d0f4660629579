package edu.robotics.framework.runtime;

import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import java.time.Duration;

/**
 * The runtime's own parameters (they live in the configuration file beside the modules'):
 * control-loop rate, status period, fault policy bounds, plugin directory, injection server.
 *
 * @param controlPeriod     period of the control loop
 * @param controlCallBound  longest an adviser, the arbiter or the executor may take in one cycle
 * @param callbackBound     a module callback running longer than this is reported as blocked
 * @param configureBound    longest configure() or activate() may take
 * @param shutdownBound     whole shutdown budget
 * @param statusPeriod      period of the status line (zero: off)
 * @param restartLimit      restarts after failures before a module is marked FAILED
 */
public record RuntimeSettings(Duration controlPeriod, Duration controlCallBound, Duration callbackBound,
                              Duration configureBound, Duration shutdownBound, Duration statusPeriod,
                              int restartLimit) {

    /** Declares the runtime parameters (full keys). */
    public static void declare(ParameterDeclarations p) {
        p.path("modules.dir", null,
                "directory of plugins (module jars, or directories of a plugin's jars), relative to the configuration file");
        p.realAbove("control.rate_hz", 10, 0, 1000, "control loop rate (advisers, arbiter, executor), Hz");
        p.integer("control.call_bound_ms", 250, 1, 60_000,
                "longest an adviser, the arbiter or the executor may take in one control cycle, ms");
        p.real("status.period_s", 5, 0, 86_400, "period of the one-line status log, s (0: off)");
        p.integer("runtime.restart_limit", 5, 0, 1000, "restarts after failures before a module is marked FAILED");
        p.integer("runtime.callback_bound_ms", 1000, 10, 3_600_000,
                "a module callback running longer than this is reported as blocked, ms");
        p.integer("runtime.configure_bound_ms", 30_000, 10, 3_600_000, "longest configure() or activate() may take, ms");
        p.integer("runtime.shutdown_bound_ms", 1000, 50, 60_000, "budget for the whole shutdown, ms");
        InjectionSettings.declare(p);
        LiveSettings.declare(p);
    }

    /** Reads the settings from the system parameters. */
    public static RuntimeSettings from(Parameters p) {
        return new RuntimeSettings(
                Duration.ofNanos(Math.round(1e9 / p.real("control.rate_hz"))),
                Duration.ofMillis(p.integer("control.call_bound_ms")),
                Duration.ofMillis(p.integer("runtime.callback_bound_ms")),
                Duration.ofMillis(p.integer("runtime.configure_bound_ms")),
                Duration.ofMillis(p.integer("runtime.shutdown_bound_ms")),
                Duration.ofMillis(Math.round(p.real("status.period_s") * 1000)),
                (int) p.integer("runtime.restart_limit"));
    }
}
