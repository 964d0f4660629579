package edu.robotics.framework.runtime;

import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.data.ModuleHealth;
import edu.robotics.framework.runtime.schedule.Scheduler;
import edu.robotics.framework.runtime.schedule.Strand;
import java.util.Locale;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The one-line status log every few seconds (modules and states, sensor rates, control rate,
 * committed task) plus module health posts, and — with real threads — the watchdog that reports a
 * module whose callback runs past the bound.
 */
final class StatusReporter {
    private static final Logger STATUS = LoggerFactory.getLogger("robot.status");
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");
    private static final long WATCHDOG_PERIOD = 100_000_000L;

    private final HostedModules modules;
    private final ControlLoop control;
    private final TaskEnvironment tasks;
    private final ICollaborationSpace space;
    private final Scheduler scheduler;
    private final RuntimeSettings settings;
    private final Strand strand;
    private volatile boolean running;
    private volatile boolean stopped;
    private long lastCycles;
    private long lastStatusNanos;

    StatusReporter(HostedModules modules, ControlLoop control, TaskEnvironment tasks, ICollaborationSpace space,
                   Scheduler scheduler, RuntimeSettings settings) {
        this.modules = modules;
        this.control = control;
        this.tasks = tasks;
        this.space = space;
        this.scheduler = scheduler;
        this.settings = settings;
        this.strand = scheduler.strand("status");
    }

    void start() {
        if (stopped) {
            return; // the system began to stop while it was starting
        }
        running = true;
        long now = scheduler.clock().nanos();
        lastStatusNanos = now;
        for (ModuleHost h : modules.all()) {
            h.stats().sampleRate(now);
        }
        long period = settings.statusPeriod().toNanos();
        if (period > 0) {
            strand.schedule(now + period, () -> report(now + period, period));
        }
        if (!scheduler.isManual()) {
            strand.schedule(now + WATCHDOG_PERIOD, () -> watch(now + WATCHDOG_PERIOD));
        }
    }

    /** Stops the status line and the watchdog, for good. */
    void stop() {
        stopped = true;
        running = false;
    }

    private void report(long deadline, long period) {
        if (!running) {
            return;
        }
        long now = scheduler.clock().nanos();
        STATUS.info(line(now));
        postHealth(now);
        strand.schedule(deadline + period, () -> report(deadline + period, period));
    }

    /** Posts each module's health ({@link ModuleHealth#key}). */
    private void postHealth(long now) {
        for (ModuleHost h : modules.all()) {
            ModuleStatistics st = h.stats();
            try {
                space.post("runtime", ModuleHealth.key(h.name()), new ModuleHealth(h.name(), h.type().configName(),
                        h.state().name(), st.callbacks(), st.failures(), st.restarts(), st.recentRateHz(),
                        st.lastError(), now));
            } catch (RuntimeException e) {
                LOG.debug("could not post health of {}: {}", h.name(), e.toString());
            }
        }
    }

    /** The status line, e.g. {@code SickLMS200 ACTIVE 4.7Hz | ObjectSensor ACTIVE 4.7Hz | control 10.0Hz | task: ...}. */
    String line(long now) {
        StringBuilder sb = new StringBuilder();
        for (ModuleHost h : modules.all()) {
            double rate = h.stats().sampleRate(now);
            if (sb.length() > 0) {
                sb.append(" | ");
            }
            sb.append(h.name()).append(' ').append(h.state());
            SensorSchedule s = h.trigger().schedule();
            if (s != null && s.isPassive() && h.state() == ModuleState.ACTIVE) {
                sb.append(String.format(Locale.ROOT, " %.1fHz", rate));
            }
            if (h.stats().failures() > 0) {
                sb.append(" failures=").append(h.stats().failures());
            }
        }
        long cycles = control.cycles();
        double controlHz = now > lastStatusNanos ? (cycles - lastCycles) * 1e9 / (now - lastStatusNanos) : 0;
        lastCycles = cycles;
        lastStatusNanos = now;
        sb.append(String.format(Locale.ROOT, " | control %.1fHz", controlHz));
        String task = tasks.lastCommitted();
        sb.append(" | last committed: ").append(task.isEmpty() ? "none" : task);
        return sb.toString();
    }

    private void watch(long deadline) {
        if (!running) {
            return;
        }
        long now = scheduler.clock().nanos();
        long bound = settings.callbackBound().toNanos();
        for (ModuleHost h : modules.all()) {
            long busy = h.strand().busySinceNanos();
            boolean blocked = busy != Long.MIN_VALUE && now - busy > bound;
            if (blocked && !h.blockedReported()) {
                h.setBlockedReported(true);
                LOG.warn("module {} has been blocked in {} for {} ms (bound {} ms); the other modules keep running",
                        h.name(), h.activity(), (now - busy) / 1_000_000, bound / 1_000_000);
            } else if (!blocked && h.blockedReported() && busy == Long.MIN_VALUE) {
                h.setBlockedReported(false);
                LOG.info("module {} is responsive again", h.name());
            }
        }
        long next = Math.max(deadline + WATCHDOG_PERIOD, now + WATCHDOG_PERIOD / 2);
        strand.schedule(next, () -> watch(next));
    }
}
