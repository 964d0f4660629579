package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import org.junit.jupiter.api.Test;

class RestartPolicyTest {
    private static final long S = 1_000_000_000L;

    @Test
    void theBackOffDoublesFrom100MillisecondsWithEveryFailureInARow() {
        RestartPolicy p = new RestartPolicy(10);
        assertThat(p.onFailure(1 * S)).contains(Duration.ofMillis(100));
        assertThat(p.onFailure(2 * S)).contains(Duration.ofMillis(200));
        assertThat(p.onFailure(3 * S)).contains(Duration.ofMillis(400));
        assertThat(p.onFailure(4 * S)).contains(Duration.ofMillis(800));
    }

    @Test
    void theBackOffStopsGrowingAtTenSeconds() {
        RestartPolicy p = new RestartPolicy(1000);
        Duration last = Duration.ZERO;
        for (int i = 1; i <= 40; i++) {
            last = p.onFailure(i * S).orElseThrow();
        }
        assertThat(last).isEqualTo(Duration.ofSeconds(10));
    }

    @Test
    void afterTheLimitOfFailuresInARowTheModuleIsGivenUp() {
        RestartPolicy p = new RestartPolicy(2);
        assertThat(p.onFailure(1 * S)).isPresent();
        assertThat(p.onFailure(2 * S)).isPresent();
        assertThat(p.onFailure(3 * S)).isEmpty();
        assertThat(p.consecutiveFailures()).isEqualTo(3);
    }

    @Test
    void failuresMoreThanThirtySecondsApartStartANewSeries() {
        RestartPolicy p = new RestartPolicy(2);
        p.onFailure(1 * S);
        p.onFailure(2 * S);
        assertThat(p.onFailure(33 * S)).contains(Duration.ofMillis(100));
        assertThat(p.consecutiveFailures()).isEqualTo(1);
    }

    /** A thing that fails {@code runNanos} after each restart, {@code n} times from 1 s; returns when it last restarted. */
    private static long failSoonAfterEachRestart(RestartPolicy p, int n, long runNanos) {
        long t = S;
        long restarted = t;
        for (int i = 0; i < n; i++) {
            restarted = t + p.onFailure(t).orElseThrow().toNanos();
            t = restarted + runNanos;
        }
        return restarted;
    }

    @Test
    void aFailureAfterFiveSecondsOfHealthyRunningAfterAShortBackOffStartsANewSeries() {
        RestartPolicy p = new RestartPolicy(100);
        long restarted = failSoonAfterEachRestart(p, 4, S / 10); // back-offs 100, 200, 400, 800 ms
        assertThat(p.consecutiveFailures()).isEqualTo(4);
        assertThat(p.onFailure(restarted + 5 * S)).contains(Duration.ofMillis(100));
        assertThat(p.consecutiveFailures()).isEqualTo(1);
    }

    @Test
    void afterALongBackOffARunMustLastFourBackOffsToCountAsHealthy() {
        RestartPolicy p = new RestartPolicy(100);
        long restarted = failSoonAfterEachRestart(p, 7, S / 10); // the last back-off was 6.4 s
        // 20 s of running is not 4 x 6.4 s: the back-off goes on growing
        assertThat(p.onFailure(restarted + 20 * S)).contains(Duration.ofSeconds(10));
        // after the 10 s back-off, 40 s of running is
        long restartedAgain = restarted + 20 * S + 10 * S;
        assertThat(p.onFailure(restartedAgain + 40 * S)).contains(Duration.ofMillis(100));
    }

    @Test
    void failuresRightAfterEachRestartKeepBackingOffHoweverLongTheBackOffs() {
        RestartPolicy p = new RestartPolicy(100);
        long restarted = failSoonAfterEachRestart(p, 12, S / 100); // 10 ms of running each time, ~1.5 minutes
        assertThat(p.onFailure(restarted + S / 100)).contains(Duration.ofSeconds(10));
        assertThat(p.consecutiveFailures()).isEqualTo(13);
    }

    @Test
    void aLimitOfZeroGivesUpAtTheFirstFailure() {
        assertThat(new RestartPolicy(0).onFailure(S)).isEmpty();
    }
}
