package edu.robotics.framework.runtime;

import edu.robotics.framework.ModuleState;
import java.util.List;

/**
 * A snapshot of one module for status lines, the injection server's listing and tests.
 *
 * @param name      instance name
 * @param type      role
 * @param className implementation class
 * @param state     lifecycle state
 * @param rateHz    recent callback rate (sense rate for sensors), Hz
 * @param callbacks callbacks run
 * @param failures  callbacks that threw
 * @param restarts  restarts after failures
 * @param lastError the last failure, or ""
 * @param origin    file:line, "default", or "injected from PEER"
 * @param cpuPercent the module's CPU share over the last status interval (its strand and workers), percent
 *                  of one core; NaN when not measured (no status line yet, {@code status.period_s=0}, a
 *                  manual clock, or a server that does not report it)
 * @param threads   names of the live threads the module started itself (its strand and workers are the
 *                  framework's, not listed); see {@code docs/architecture.md} for what can be seen
 */
public record ModuleView(String name, ModuleType type, String className, ModuleState state, double rateHz,
                         long callbacks, long failures, long restarts, String lastError, String origin,
                         double cpuPercent, List<String> threads) {

    public ModuleView {
        threads = List.copyOf(threads);
    }

    /** A snapshot with a CPU share and no thread names of the module's own. */
    public ModuleView(String name, ModuleType type, String className, ModuleState state, double rateHz,
                      long callbacks, long failures, long restarts, String lastError, String origin,
                      double cpuPercent) {
        this(name, type, className, state, rateHz, callbacks, failures, restarts, lastError, origin, cpuPercent,
                List.of());
    }

    /** A snapshot without a CPU share or thread names (a listing from an older server). */
    public ModuleView(String name, ModuleType type, String className, ModuleState state, double rateHz,
                      long callbacks, long failures, long restarts, String lastError, String origin) {
        this(name, type, className, state, rateHz, callbacks, failures, restarts, lastError, origin, Double.NaN);
    }

    /** A snapshot of a hosted module now. */
    static ModuleView of(ModuleHost h) {
        ModuleStatistics s = h.stats();
        return new ModuleView(h.name(), h.type(), h.module().getClass().getName(), h.state(), s.recentRateHz(),
                s.callbacks(), s.failures(), s.restarts(), s.lastError(), h.spec().origin(), s.recentCpuPercent(),
                h.ownThreads());
    }
}
