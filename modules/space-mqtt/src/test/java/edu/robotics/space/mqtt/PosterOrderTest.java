package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.space.mqtt.PosterOrder.Verdict;
import org.junit.jupiter.api.Test;

class PosterOrderTest {

    @Test
    void redeliveryIsADuplicate() {
        PosterOrder o = new PosterOrder();
        assertThat(o.offer("r1", "landmarks/a", 100, 5)).isEqualTo(Verdict.NEW);
        assertThat(o.offer("r1", "landmarks/a", 100, 5)).isEqualTo(Verdict.DUPLICATE);
    }

    @Test
    void anOlderValueArrivingLateDoesNotReplaceANewerOne() {
        PosterOrder o = new PosterOrder();
        assertThat(o.offer("r1", "robot/pose", 100, 9)).isEqualTo(Verdict.NEW);
        assertThat(o.offer("r1", "robot/pose", 100, 8)).isEqualTo(Verdict.OLDER);
        assertThat(o.offer("r1", "robot/pose", 100, 10)).isEqualTo(Verdict.NEW);
    }

    @Test
    void keysAndRobotsAreOrderedSeparately() {
        PosterOrder o = new PosterOrder();
        assertThat(o.offer("r1", "a", 100, 9)).isEqualTo(Verdict.NEW);
        assertThat(o.offer("r1", "b", 100, 3)).isEqualTo(Verdict.NEW);
        // another robot's numbers and epochs have nothing to do with r1's
        assertThat(o.offer("r2", "a", 1, 1)).isEqualTo(Verdict.NEW);
    }

    @Test
    void aRestartedRobotsNewEpochWinsOverItsOldSequenceNumbers() {
        PosterOrder o = new PosterOrder();
        assertThat(o.offer("r1", "a", 100, 5000)).isEqualTo(Verdict.NEW);
        assertThat(o.offer("r1", "a", 200, 2)).isEqualTo(Verdict.NEW);
        assertThat(o.offer("r1", "a", 100, 5001)).isEqualTo(Verdict.OLDER);
    }

    @Test
    void highestSeqIsTheNewestTakenInTheLatestEpoch() {
        PosterOrder o = new PosterOrder();
        o.offer("r1", "a", 100, 50);
        o.offer("r1", "b", 200, 3);
        o.offer("r1", "c", 200, 7);
        o.offer("r10", "a", 300, 99);
        assertThat(o.highestSeq("r1")).isEqualTo(7);
        assertThat(o.highestSeq("nobody")).isZero();
    }
}
