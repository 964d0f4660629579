package edu.robotics.framework.runtime;

import java.util.HashMap;
import java.util.Map;

/**
 * One owner's share of CPU time (a module: its strand and workers; the control loop; a device)
 * between two samples, in percent of one core (top's convention: a module busy on two threads can
 * show more than 100 %). Sampled by the status reporter only.
 */
final class ThreadCpuMeter {
    private final ThreadCpuClock clock;
    private Map<Long, Long> last = new HashMap<>();
    private long lastWallNanos = Long.MIN_VALUE;

    ThreadCpuMeter(ThreadCpuClock clock) {
        this.clock = clock;
    }

    /**
     * The CPU time the given threads used since the previous sample, over the wall time since then, in
     * percent of one core; NaN on the first sample and when no thread's CPU time is known. A thread
     * seen for the first time counts with all it used (it started within the interval); one that
     * ended since the previous sample counts for nothing more.
     *
     * @param wallNanos the wall (system) clock now
     * @param threadIds the owner's threads now; negative ids (no thread) are ignored
     */
    double sample(long wallNanos, long[] threadIds) {
        Map<Long, Long> now = new HashMap<>();
        long used = 0;
        boolean known = false;
        for (long id : threadIds) {
            if (id < 0) {
                continue;
            }
            long cpu = clock.cpuNanos(id);
            if (cpu < 0) {
                continue;
            }
            known = true;
            now.put(id, cpu);
            Long before = last.get(id);
            used += Math.max(0, before == null ? cpu : cpu - before);
        }
        boolean first = lastWallNanos == Long.MIN_VALUE;
        long wall = wallNanos - lastWallNanos;
        last = now;
        lastWallNanos = wallNanos;
        if (first || !known || wall <= 0) {
            return Double.NaN;
        }
        return 100.0 * used / wall;
    }
}
