package edu.robotics.framework.runtime;

import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.runtime.schedule.Strand;
import edu.robotics.framework.task.ActiveTask;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;

/**
 * What a live view (the Foxglove WebSocket server, docs/live.md) may read and change of a running
 * system: the modules with their state, rate, failures and, for advisers, whether they are enabled
 * and which tasks they have running; switching an adviser on or off; every declared parameter, and
 * setting the live ones. Thread-safe; the changing calls block for at most a few control-call bounds
 * (run them off any latency-sensitive thread). Who may change what (the injection token) is the
 * caller's business: this class checks only that the change is valid.
 */
public final class LiveControls {

    /**
     * A task an adviser has running.
     *
     * @param id             executor-wide id
     * @param name           the task's name
     * @param priority       its priority
     * @param state          {@code COMMITTED} or {@code RUNNING}
     * @param committedNanos clock time of the commit
     */
    public record RunningTask(long id, String name, int priority, String state, long committedNanos) {
        static RunningTask of(ActiveTask t) {
            return new RunningTask(t.id(), t.task().name(), t.priority(), t.state().name(), t.committedNanos());
        }
    }

    /**
     * One module as a live view lists it.
     *
     * @param module  the runtime's snapshot (name, type, class, state, rate, counters, last error)
     * @param enabled false only for an adviser switched off at run time
     * @param tasks   for an adviser, the tasks it has running (as of the last control cycle); else empty
     */
    public record ModuleStatus(ModuleView module, boolean enabled, List<RunningTask> tasks) {
    }

    /**
     * A declared parameter and its value now.
     *
     * @param spec   the declaration (type, range, default, whether it is live)
     * @param value  the value in effect as text, or {@code null} for an optional parameter without one
     * @param origin {@code robot.conf:12}, {@code default}, or who set it live
     */
    public record Parameter(ParameterSpec spec, String value, String origin) {
        public String key() {
            return spec.key();
        }
    }

    /** A change that was refused; the message says why (and what would be valid). Nothing changed. */
    public static final class RefusedException extends Exception {
        public RefusedException(String message) {
            super(message);
        }
    }

    private final HostedModules modules;
    private final ControlLoop control;
    private final Strand controlStrand;
    private final AdviserSwitches switches;
    private final LiveParameters parameters;
    private final Duration bound;

    LiveControls(HostedModules modules, ControlLoop control, Strand controlStrand, AdviserSwitches switches,
                 RuntimeSettings settings) {
        this.modules = modules;
        this.control = control;
        this.controlStrand = controlStrand;
        this.switches = switches;
        this.bound = settings.controlCallBound().plus(settings.callbackBound());
        this.parameters = new LiveParameters(modules, bound);
    }

    /** Every module, in start order. */
    public List<ModuleStatus> modules() {
        List<ActiveTask> running = control.runningTasks();
        List<ModuleStatus> out = new ArrayList<>();
        for (ModuleHost h : modules.all()) {
            List<RunningTask> tasks = new ArrayList<>();
            if (h.type() == ModuleType.ADVISER) {
                for (ActiveTask t : running) {
                    if (t.adviser().equals(h.name())) {
                        tasks.add(RunningTask.of(t));
                    }
                }
            }
            out.add(new ModuleStatus(ModuleView.of(h), h.type() != ModuleType.ADVISER || switches.isEnabled(h.name()),
                    List.copyOf(tasks)));
        }
        return out;
    }

    /** The control loop's configured rate, Hz. */
    public double controlRateHz() {
        return control.periodHz();
    }

    /**
     * Switches an adviser on or off. Off: the control loop no longer asks it to advise, and the tasks
     * it has running are interrupted (they end at the executor's next step, as {@code INTERRUPTED}
     * with the reason "NAME was disabled"). On: it advises again from the next cycle.
     *
     * @return the tasks that were interrupted
     * @throws RefusedException when there is no such module, it is no adviser, or the system is not running
     */
    public List<RunningTask> setAdviserEnabled(String name, boolean enabled) throws RefusedException {
        ModuleHost h = modules.named(name);
        if (h == null) {
            throw new RefusedException("no module named " + name + " (modules: " + modules.names() + ")");
        }
        if (h.type() != ModuleType.ADVISER) {
            throw new RefusedException(name + " is an " + h.type().configName() + ", not an IAdviser: only advisers"
                    + " can be enabled or disabled");
        }
        try {
            List<RunningTask> out = new ArrayList<>();
            for (ActiveTask t : switches.set(name, enabled, controlStrand, modules.single(ModuleType.EXECUTOR), bound)) {
                out.add(RunningTask.of(t));
            }
            return out;
        } catch (Exception e) {
            throw new RefusedException("switched " + name + (enabled ? " on" : " off") + ", but its tasks could not be"
                    + " interrupted: " + e);
        }
    }

    /** Whether an adviser is enabled (true for any other name). */
    public boolean isEnabled(String adviser) {
        return switches.isEnabled(adviser);
    }

    /** Every declared parameter (the runtime's, the devices', the modules'), in declaration order. */
    public List<Parameter> parameters() {
        return parameters.all();
    }

    /** One parameter by full key. */
    public Optional<Parameter> parameter(String key) {
        return parameters.get(key);
    }

    /**
     * Sets a live parameter, validated like the configuration file; the modules reading it see the new
     * value on their own strands ({@code IModule.parametersChanged}).
     *
     * @param origin who set it, e.g. {@code "live from 127.0.0.1:53412"}
     * @throws RefusedException unknown, not live, or invalid (the message says what would be valid)
     */
    public Parameter setParameter(String key, String text, String origin) throws RefusedException {
        return parameters.set(key, text, origin);
    }

    /** Calls {@code listener} after every accepted parameter change, on the thread that set it. */
    public Subscription onParameterChange(Consumer<Parameter> listener) {
        return parameters.onChange(listener);
    }
}
