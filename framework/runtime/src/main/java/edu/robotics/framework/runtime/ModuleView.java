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
 * @param threads   names of the live threads the module started itself (its strand and workers are the
 *                  framework's, not listed); see {@code docs/architecture.md} for what can be seen
 */
public record ModuleView(String name, ModuleType type, String className, ModuleState state, double rateHz,
                         long callbacks, long failures, long restarts, String lastError, String origin,
                         List<String> threads) {

    public ModuleView {
        threads = List.copyOf(threads);
    }

    /** A snapshot without thread names (a module that started none, or a listing from an older server). */
    public ModuleView(String name, ModuleType type, String className, ModuleState state, double rateHz,
                      long callbacks, long failures, long restarts, String lastError, String origin) {
        this(name, type, className, state, rateHz, callbacks, failures, restarts, lastError, origin, List.of());
    }

    /** A snapshot of a hosted module now. */
    static ModuleView of(ModuleHost h) {
        ModuleStatistics s = h.stats();
        return new ModuleView(h.name(), h.type(), h.module().getClass().getName(), h.state(), s.recentRateHz(),
                s.callbacks(), s.failures(), s.restarts(), s.lastError(), h.spec().origin(), h.ownThreads());
    }
}
