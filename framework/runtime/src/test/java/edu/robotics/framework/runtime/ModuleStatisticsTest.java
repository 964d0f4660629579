package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.framework.ManualClock;
import java.time.Duration;
import org.junit.jupiter.api.Test;

/** The rate of the status line and the health posts, sampled on a manual clock. */
class ModuleStatisticsTest {
    private final ManualClock clock = new ManualClock();
    private final ModuleStatistics stats = new ModuleStatistics();

    @Test
    void aSensorWhoseFirstSenseFallsInTheWindowIsRatedByItsSenseCalls() {
        clock.advance(Duration.ofSeconds(1));
        for (int i = 0; i < 7; i++) {
            stats.countCallback(); // configure, activate, listener deliveries before the device streams
        }
        stats.sampleRate(clock.nanos());
        clock.advance(Duration.ofSeconds(1));
        for (int i = 0; i < 3; i++) {
            stats.countCallback();
            stats.countSense(); // the first scans: "LMS200 streaming"
        }
        assertThat(stats.sampleRate(clock.nanos())).isCloseTo(3.0, within(1e-9));
    }

    @Test
    void aSensorIsRatedBySenseCallsNotByItsOtherCallbacks() {
        clock.advance(Duration.ofSeconds(1));
        stats.countSense();
        stats.sampleRate(clock.nanos());
        clock.advance(Duration.ofSeconds(2));
        for (int i = 0; i < 10; i++) {
            stats.countSense();
            stats.countCallback();
            stats.countCallback();
        }
        assertThat(stats.sampleRate(clock.nanos())).isCloseTo(5.0, within(1e-9));
    }

    @Test
    void aModuleThatNeverSensesIsRatedByItsCallbacks() {
        clock.advance(Duration.ofSeconds(1));
        stats.sampleRate(clock.nanos());
        clock.advance(Duration.ofMillis(500));
        for (int i = 0; i < 5; i++) {
            stats.countCallback();
        }
        assertThat(stats.sampleRate(clock.nanos())).isCloseTo(10.0, within(1e-9));
        assertThat(stats.recentRateHz()).isCloseTo(10.0, within(1e-9));
    }
}
