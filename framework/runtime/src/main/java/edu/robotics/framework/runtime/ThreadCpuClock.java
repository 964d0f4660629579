package edu.robotics.framework.runtime;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;

/**
 * CPU time used by a thread so far, in nanoseconds, or a negative number when it is not known (the
 * thread ended, or the JVM does not measure thread CPU time). The JVM's clock is
 * {@link ThreadMXBean#getThreadCpuTime}; tests give a fake one.
 */
@FunctionalInterface
interface ThreadCpuClock {

    long cpuNanos(long threadId);

    /** The JVM's thread CPU clock, or one that knows nothing where the JVM cannot measure it. */
    static ThreadCpuClock jvm() {
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        if (!threads.isThreadCpuTimeSupported()) {
            return id -> -1;
        }
        try {
            if (!threads.isThreadCpuTimeEnabled()) {
                threads.setThreadCpuTimeEnabled(true);
            }
        } catch (UnsupportedOperationException | SecurityException e) {
            return id -> -1;
        }
        return threads::getThreadCpuTime;
    }
}
