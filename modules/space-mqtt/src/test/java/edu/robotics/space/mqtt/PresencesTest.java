package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.fleet.RobotPresence;
import edu.robotics.framework.fleet.RobotPresence.State;
import org.junit.jupiter.api.Test;

class PresencesTest {
    private static final long S = 1_000_000_000L;

    @Test
    void aRobotHeardFromIsLiveAndStaleAfterTheTimeout() {
        Presences p = new Presences(3 * S);
        assertThat(p.heard("r2", 10 * S, false, false)).map(RobotPresence::state).contains(State.LIVE);
        assertThat(p.heard("r2", 11 * S, false, false)).isEmpty();
        assertThat(p.check(13 * S)).isEmpty();
        assertThat(p.check(14 * S + 1)).singleElement().satisfies(r -> {
            assertThat(r.state()).isEqualTo(State.STALE);
            assertThat(r.lastHeardNanos()).isEqualTo(11 * S);
        });
        assertThat(p.check(20 * S)).isEmpty();
        assertThat(p.heard("r2", 21 * S, false, false)).map(RobotPresence::state).contains(State.LIVE);
    }

    @Test
    void retainedStateMakesARobotKnownButNotLive() {
        Presences p = new Presences(3 * S);
        assertThat(p.heard("r2", 10 * S, true, false)).map(RobotPresence::state).contains(State.STALE);
        assertThat(p.heard("r2", 10 * S, false, false)).map(RobotPresence::state).contains(State.LIVE);
        // a retained message later (after a reconnect) does not change what live messages said
        assertThat(p.heard("r2", 11 * S, true, false)).isEmpty();
    }

    @Test
    void offlineWinsOverEverything() {
        Presences p = new Presences(3 * S);
        p.heard("r2", 10 * S, false, false);
        assertThat(p.heard("r2", 11 * S, false, true)).map(RobotPresence::state).contains(State.OFFLINE);
        assertThat(p.check(100 * S)).isEmpty();
    }
}
