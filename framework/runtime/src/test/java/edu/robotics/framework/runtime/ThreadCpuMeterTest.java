package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** A module's CPU share from its threads' CPU time, on a fake CPU clock (no timing involved). */
class ThreadCpuMeterTest {
    private static final long MS = 1_000_000L;
    private final Map<Long, Long> cpu = new HashMap<>();
    private final ThreadCpuMeter meter = new ThreadCpuMeter(id -> cpu.getOrDefault(id, -1L));

    @Test
    void theFirstSampleHasNoIntervalYet() {
        cpu.put(1L, 50 * MS);
        assertThat(meter.sample(1000 * MS, new long[] {1})).isNaN();
    }

    @Test
    void theShareIsTheCpuTimeOfAllItsThreadsOverTheWallTime() {
        cpu.put(1L, 100 * MS);
        cpu.put(2L, 10 * MS);
        meter.sample(0, new long[] {1, 2});
        cpu.put(1L, 150 * MS); // strand: 50 ms
        cpu.put(2L, 40 * MS);  // worker: 30 ms
        assertThat(meter.sample(1000 * MS, new long[] {1, 2})).isCloseTo(8.0, within(1e-9));
    }

    @Test
    void twoBusyThreadsShowMoreThanOneCore() {
        meter.sample(0, new long[] {1, 2});
        cpu.put(1L, 900 * MS);
        cpu.put(2L, 800 * MS);
        assertThat(meter.sample(1000 * MS, new long[] {1, 2})).isCloseTo(170.0, within(1e-9));
    }

    @Test
    void aWorkerStartedWithinTheIntervalCountsWithAllItUsed() {
        cpu.put(1L, 0L);
        meter.sample(0, new long[] {1});
        cpu.put(7L, 20 * MS);
        assertThat(meter.sample(500 * MS, new long[] {1, 7})).isCloseTo(4.0, within(1e-9));
    }

    @Test
    void aThreadThatEndedCountsForNothingAndNeverMakesTheShareNegative() {
        cpu.put(1L, 300 * MS);
        cpu.put(2L, 300 * MS);
        meter.sample(0, new long[] {1, 2});
        cpu.remove(2L); // the worker ended: the JVM no longer knows its CPU time
        cpu.put(1L, 310 * MS);
        assertThat(meter.sample(100 * MS, new long[] {1, 2})).isCloseTo(10.0, within(1e-9));
    }

    @Test
    void noKnownThreadMeansUnknownNotZero() {
        meter.sample(0, new long[] {-1});
        assertThat(meter.sample(1000 * MS, new long[] {-1})).isNaN();
        assertThat(meter.sample(2000 * MS, new long[] {42})).isNaN();
    }

    @Test
    void eachIntervalIsMeasuredOnItsOwn() {
        cpu.put(1L, 0L);
        meter.sample(0, new long[] {1});
        cpu.put(1L, 100 * MS);
        assertThat(meter.sample(1000 * MS, new long[] {1})).isCloseTo(10.0, within(1e-9));
        cpu.put(1L, 100 * MS);
        assertThat(meter.sample(2000 * MS, new long[] {1})).isCloseTo(0.0, within(1e-9));
    }
}
