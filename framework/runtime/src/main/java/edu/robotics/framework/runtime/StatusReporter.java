package edu.robotics.framework.runtime;

import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.data.ModuleHealth;
import edu.robotics.framework.runtime.schedule.Scheduler;
import edu.robotics.framework.runtime.schedule.Strand;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The one-line status log every few seconds (modules and states, sensor rates, CPU shares, control
 * rate, committed task) plus module health posts, and — with real threads — the watchdog that
 * reports a module whose callback runs past the bound. A CPU share is the thread CPU time of the
 * module's strand and workers (of the control loop's strand, of a device's strand and workers) over
 * the status interval, in percent of one core, so a user sees which module is expensive.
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
    // sampled on the status strand only
    private final ThreadCpuClock cpuClock;
    private Map<Object, ThreadCpuMeter> cpuMeters = new IdentityHashMap<>();
    private final Map<String, ThreadCpuMeter> deviceMeters = new HashMap<>();

    StatusReporter(HostedModules modules, ControlLoop control, TaskEnvironment tasks, ICollaborationSpace space,
                   Scheduler scheduler, RuntimeSettings settings) {
        this(modules, control, tasks, space, scheduler, settings, ThreadCpuClock.jvm());
    }

    StatusReporter(HostedModules modules, ControlLoop control, TaskEnvironment tasks, ICollaborationSpace space,
                   Scheduler scheduler, RuntimeSettings settings, ThreadCpuClock cpuClock) {
        this.cpuClock = cpuClock;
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
        sampleCpu(now);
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

    /**
     * The status line, e.g. {@code SickLMS200 ACTIVE 4.7Hz cpu 0.4% | ObjectSensor ACTIVE 4.7Hz cpu 0.1% |
     * control 10.0Hz cpu 0.1% | device p3at cpu 0.3% | last committed: ...} (no CPU shares where threads'
     * CPU time is not measured, e.g. on a manual clock).
     */
    String line(long now) {
        CpuSample cpu = sampleCpu(now);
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
            appendCpu(sb, cpu.modules.getOrDefault(h, Double.NaN));
            if (h.stats().failures() > 0) {
                sb.append(" failures=").append(h.stats().failures());
            }
        }
        long cycles = control.cycles();
        double controlHz = now > lastStatusNanos ? (cycles - lastCycles) * 1e9 / (now - lastStatusNanos) : 0;
        lastCycles = cycles;
        lastStatusNanos = now;
        sb.append(String.format(Locale.ROOT, " | control %.1fHz", controlHz));
        appendCpu(sb, cpu.control);
        for (Map.Entry<String, Double> d : cpu.devices.entrySet()) {
            if (!Double.isNaN(d.getValue())) {
                sb.append(" | device ").append(d.getKey());
                appendCpu(sb, d.getValue());
            }
        }
        String task = tasks.lastCommitted();
        sb.append(" | last committed: ").append(task.isEmpty() ? "none" : task);
        return sb.toString();
    }

    /** CPU shares over the interval since the previous sample (NaN where unknown). */
    private record CpuSample(Map<ModuleHost, Double> modules, double control, Map<String, Double> devices) {
    }

    /** Samples every module's, the control loop's and every device's CPU share; modules also keep theirs. */
    private CpuSample sampleCpu(long now) {
        Map<Object, ThreadCpuMeter> meters = new IdentityHashMap<>();
        Map<ModuleHost, Double> byModule = new IdentityHashMap<>();
        for (ModuleHost h : modules.all()) {
            ThreadCpuMeter m = cpuMeters.getOrDefault(h, new ThreadCpuMeter(cpuClock));
            meters.put(h, m);
            double share = m.sample(now, h.threadIds());
            h.stats().setRecentCpuPercent(share);
            byModule.put(h, share);
        }
        ThreadCpuMeter c = cpuMeters.getOrDefault(control, new ThreadCpuMeter(cpuClock));
        meters.put(control, c);
        double controlShare = c.sample(now, new long[] {control.strand().threadId()});
        cpuMeters = meters; // modules removed since the last sample are forgotten
        Map<String, Double> byDevice = new LinkedHashMap<>();
        Map<String, long[]> devices = modules.devices().threadIds();
        deviceMeters.keySet().retainAll(devices.keySet());
        for (Map.Entry<String, long[]> d : devices.entrySet()) {
            byDevice.put(d.getKey(), deviceMeters.computeIfAbsent(d.getKey(), k -> new ThreadCpuMeter(cpuClock))
                    .sample(now, d.getValue()));
        }
        return new CpuSample(byModule, controlShare, byDevice);
    }

    /** Appends {@code " cpu 1.2%"}, or nothing when the share is unknown. */
    static void appendCpu(StringBuilder sb, double percent) {
        if (!Double.isNaN(percent)) {
            sb.append(String.format(Locale.ROOT, " cpu %.1f%%", percent));
        }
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
