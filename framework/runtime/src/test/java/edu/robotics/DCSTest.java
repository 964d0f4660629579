package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.Key;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Post;
import edu.robotics.framework.Subscription;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class DCSTest {
    private static final Key<Integer> A = Key.of("robot/a", Integer.class);
    private static final Key<Integer> B = Key.of("robot/b", Integer.class);
    private static final Key<String> C = Key.of("laser/c", String.class);

    private final ManualClock clock = new ManualClock();
    private final DCS dcs = new DCS(clock, 3);

    @Test
    void latestIsEmptyBeforeTheFirstPost() {
        assertThat(dcs.latest(A)).isEmpty();
        assertThat(dcs.history(A)).isEmpty();
    }

    @Test
    void stampsEveryPostWithTimeSequenceIndexAndSource() {
        clock.advance(Duration.ofMillis(5));
        Post<Integer> p1 = dcs.post("s1", A, 10);
        clock.advance(Duration.ofMillis(5));
        Post<Integer> p2 = dcs.post("s2", B, 20);
        assertThat(p1.timeNanos()).isEqualTo(5_000_000);
        assertThat(p2.timeNanos()).isEqualTo(10_000_000);
        assertThat(p2.sequence()).isGreaterThan(p1.sequence());
        assertThat(p1.keyIndex()).isZero();
        assertThat(p1.source()).isEqualTo("s1");
        assertThat(dcs.latest(B).orElseThrow().value()).isEqualTo(20);
    }

    @Test
    void historyIsBoundedAndOldestFirst() {
        for (int i = 0; i < 5; i++) {
            dcs.post("s", A, i);
        }
        assertThat(dcs.history(A)).extracting(Post::value).containsExactly(2, 3, 4);
        assertThat(dcs.latest(A).orElseThrow().value()).isEqualTo(4);
    }

    @Test
    void newerThanFiltersBySequence() {
        Post<Integer> first = dcs.post("s", A, 1);
        dcs.post("s", B, 2);
        dcs.post("s", A, 3);
        assertThat(dcs.newerThan(A, first.sequence())).extracting(Post::value).containsExactly(3);
    }

    @Test
    void prefixQueryReturnsTheLatestOfEachKeyInSequenceOrder() {
        dcs.post("s", B, 1);
        dcs.post("s", A, 2);
        dcs.post("s", C, "x");
        dcs.post("s", B, 3);
        assertThat(dcs.latestWithPrefix("robot/")).extracting(p -> (Object) p.value()).containsExactly(2, 3);
        assertThat(dcs.keys()).containsExactlyInAnyOrder(A, B, C);
    }

    @Test
    void listenersSeePostsOfTheirPrefixUntilClosed() {
        List<Object> seen = new ArrayList<>();
        Subscription s = dcs.subscribe("robot/", p -> seen.add(p.value()));
        dcs.post("s", A, 1);
        dcs.post("s", C, "not mine");
        s.close();
        dcs.post("s", B, 2);
        assertThat(seen).containsExactly(1);
    }

    @Test
    void aThrowingListenerDoesNotLoseThePostOrStarveOthers() {
        List<Object> seen = new ArrayList<>();
        dcs.subscribe("", p -> {
            throw new IllegalStateException("boom");
        });
        dcs.subscribe("", p -> seen.add(p.value()));
        dcs.post("s", A, 7);
        assertThat(seen).containsExactly(7);
        assertThat(dcs.latest(A).orElseThrow().value()).isEqualTo(7);
        assertThat(dcs.listenerFailures()).isEqualTo(1);
    }

    @Test
    void aNameKeepsTheTypeOfItsFirstPost() {
        dcs.post("s", A, 1);
        Key<String> wrong = Key.of("robot/a", String.class);
        assertThatThrownBy(() -> dcs.post("s", wrong, "x")).hasMessageContaining("holds java.lang.Integer");
        assertThatThrownBy(() -> dcs.latest(wrong)).hasMessageContaining("holds java.lang.Integer");
    }

    @Test
    void refusesNullValues() {
        assertThatThrownBy(() -> dcs.post("s", A, null)).isInstanceOf(NullPointerException.class)
                .hasMessageContaining("robot/a");
    }
}
