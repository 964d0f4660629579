package edu.robotics.framework.runtime;

import edu.robotics.framework.ModuleState;
import edu.robotics.framework.SensorSchedule;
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

    private final RobotSystem system;
    private final Scheduler scheduler;
    private final RuntimeSettings settings;
    private final Strand strand;
    private volatile boolean running;
    private long lastCycles;
    private long lastStatusNanos;

    StatusReporter(RobotSystem system, Scheduler scheduler, RuntimeSettings settings) {
        this.system = system;
        this.scheduler = scheduler;
        this.settings = settings;
        this.strand = scheduler.strand("status");
    }

    void start() {
        running = true;
        long now = scheduler.clock().nanos();
        lastStatusNanos = now;
        for (ModuleHost h : system.hosts()) {
            h.sampleRate(now);
        }
        long period = settings.statusPeriod().toNanos();
        if (period > 0) {
            strand.schedule(now + period, () -> report(now + period, period));
        }
        if (!scheduler.isManual()) {
            strand.schedule(now + WATCHDOG_PERIOD, () -> watch(now + WATCHDOG_PERIOD));
        }
    }

    void stop() {
        running = false;
    }

    private void report(long deadline, long period) {
        if (!running) {
            return;
        }
        long now = scheduler.clock().nanos();
        STATUS.info(line(now));
        system.postHealth(now);
        strand.schedule(deadline + period, () -> report(deadline + period, period));
    }

    /** The status line, e.g. {@code SickLMS200 ACTIVE 4.7Hz | ObjectSensor ACTIVE 4.7Hz | control 10.0Hz | task: ...}. */
    String line(long now) {
        StringBuilder sb = new StringBuilder();
        for (ModuleHost h : system.hosts()) {
            double rate = h.sampleRate(now);
            if (sb.length() > 0) {
                sb.append(" | ");
            }
            sb.append(h.name()).append(' ').append(h.state());
            SensorSchedule s = h.schedule();
            if (s != null && s.isPassive() && h.state() == ModuleState.ACTIVE) {
                sb.append(String.format(Locale.ROOT, " %.1fHz", rate));
            }
            if (h.failures() > 0) {
                sb.append(" failures=").append(h.failures());
            }
        }
        long cycles = system.controlLoop().cycles();
        double controlHz = now > lastStatusNanos ? (cycles - lastCycles) * 1e9 / (now - lastStatusNanos) : 0;
        lastCycles = cycles;
        lastStatusNanos = now;
        sb.append(String.format(Locale.ROOT, " | control %.1fHz", controlHz));
        String task = system.lastCommitted();
        sb.append(" | last committed: ").append(task.isEmpty() ? "none" : task);
        return sb.toString();
    }

    private void watch(long deadline) {
        if (!running) {
            return;
        }
        long now = scheduler.clock().nanos();
        long bound = settings.callbackBound().toNanos();
        for (ModuleHost h : system.hosts()) {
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
