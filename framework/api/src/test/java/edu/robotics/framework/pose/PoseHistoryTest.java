package edu.robotics.framework.pose;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.Pose2D;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.LongRange;
import org.junit.jupiter.api.Test;

class PoseHistoryTest {
    private static final long MS = 1_000_000;
    private static final long GAP = 250 * MS;

    private static PoseHistory history(Object... timeAndPose) {
        int n = timeAndPose.length / 2;
        long[] t = new long[n];
        Pose2D[] p = new Pose2D[n];
        for (int i = 0; i < n; i++) {
            t[i] = (Long) timeAndPose[2 * i] * MS;
            p[i] = (Pose2D) timeAndPose[2 * i + 1];
        }
        return PoseHistory.of(t, p, null);
    }

    @Test
    void interpolatesBetweenTheTwoSamplesAroundTheTime() {
        Pose2D p = history(0L, new Pose2D(0, 0, 0), 100L, new Pose2D(100, 50, 0.2)).at(25 * MS, GAP);

        assertThat(p.xMm()).isCloseTo(25, within(1e-9));
        assertThat(p.yMm()).isCloseTo(12.5, within(1e-9));
        assertThat(p.headingRad()).isCloseTo(0.05, within(1e-12));
    }

    @Test
    void headingInterpolatesAcrossPlusMinusPi() {
        Pose2D p = history(0L, new Pose2D(0, 0, 3.1), 100L, new Pose2D(0, 0, -3.1)).at(50 * MS, GAP);

        assertThat(Math.abs(p.headingRad())).isCloseTo(Math.PI, within(1e-9));
    }

    @Test
    void extrapolatesShortlyAfterTheNewestSample() {
        Pose2D p = history(0L, new Pose2D(0, 0, 0), 100L, new Pose2D(50, 0, 0)).at(150 * MS, GAP);

        assertThat(p.xMm()).isCloseTo(75, within(1e-9));
    }

    @Test
    void noPoseLongAfterTheNewestSample() {
        assertThat(history(0L, new Pose2D(0, 0, 0)).at(300 * MS, GAP)).isNull();
    }

    @Test
    void oldestPoseShortlyBeforeTheHistory() {
        Pose2D p = history(100L, new Pose2D(10, 0, 0), 200L, new Pose2D(20, 0, 0)).at(0, GAP);

        assertThat(p.xMm()).isEqualTo(10);
    }

    @Test
    void noPoseInsideALongHoleOfTheHistory() {
        PoseHistory h = history(0L, new Pose2D(0, 0, 0), 2000L, new Pose2D(1000, 0, 0));

        assertThat(h.at(1000 * MS, GAP)).isNull();
        assertThat(h.at(100 * MS, GAP).xMm()).isZero();
    }

    @Test
    void emptyHistoryHasNoPose() {
        assertThat(history().at(0, GAP)).isNull();
        assertThat(history().odometryAt(0, GAP, new double[3])).isFalse();
    }

    @Test
    void findsTheRightIntervalInALongHistory() {
        Object[] h = new Object[40];
        for (int i = 0; i < 20; i++) {
            h[2 * i] = (long) (i * 100);
            h[2 * i + 1] = new Pose2D(i * 10, 0, 0);
        }

        assertThat(history(h).at(1234 * MS, GAP).xMm()).isCloseTo(123.4, within(1e-9));
    }

    @Test
    void refusesSamplesGoingBackInTime() {
        assertThatThrownBy(() -> PoseHistory.of(new long[] {2, 1}, new Pose2D[] {Pose2D.ORIGIN, Pose2D.ORIGIN}, null))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("must not decrease");
    }

    /** On a robot turning at a constant rate, the interpolated heading is the true one at any time. */
    @Property
    void interpolationIsExactForAConstantTurn(@ForAll @DoubleRange(min = -1.5, max = 1.5) double rate,
                                              @ForAll @LongRange(min = 0, max = 900) long atMs) {
        int n = 10;
        long[] t = new long[n];
        Pose2D[] p = new Pose2D[n];
        for (int i = 0; i < n; i++) {
            t[i] = i * 100 * MS;
            p[i] = new Pose2D(0, 0, rate * i * 0.1);
        }
        Pose2D at = PoseHistory.of(t, p, null).at(atMs * MS, GAP);

        assertThat(Pose2D.normalizeAngle(at.headingRad() - rate * atMs / 1000.0)).isCloseTo(0, within(1e-9));
    }

    @Test
    void withoutALocaliserTheFrameIsTheOdometrysWorld() {
        FakeSpace space = new FakeSpace();
        space.add(Pose2D.ROBOT_POSE, new Pose2D(100, 0, 0), 10 * MS);

        PoseHistory h = PoseHistory.of(space);

        assertThat(h.localised()).isFalse();
        assertThat(h.frameId()).isEqualTo("world");
        assertThat(h.at(10 * MS, GAP)).isEqualTo(new Pose2D(100, 0, 0));
    }

    @Test
    void theLocalisersCorrectionPlacesOdometryInTheMap() {
        FakeSpace space = new FakeSpace();
        space.add(Pose2D.ROBOT_POSE, new Pose2D(1000, 0, 0), 10 * MS);
        Pose2D correction = new Pose2D(50, -20, Math.PI / 2);
        space.add(LocalisedPose.KEY, new LocalisedPose(10 * MS, 1, correction.compose(new Pose2D(1000, 0, 0)),
                new Pose2D(1000, 0, 0), correction, LocalisedPose.Covariance.ZERO, LocalisedPose.Quality.MATCHED,
                0.9, 100), 11 * MS);

        PoseHistory h = PoseHistory.of(space);
        Pose2D p = h.at(10 * MS, GAP);

        assertThat(h.frameId()).isEqualTo("map");
        assertThat(p.xMm()).isCloseTo(50, within(1e-9));
        assertThat(p.yMm()).isCloseTo(980, within(1e-9));
        assertThat(p.headingRad()).isCloseTo(Math.PI / 2, within(1e-12));
        assertThat(PoseHistory.current(space).orElseThrow()).isEqualTo(p);
    }

    @Test
    void baseStatesGiveTheTimesTheBaseMeasuredAt() {
        FakeSpace space = new FakeSpace();
        // posted at 100 and 200 ms, measured 50 ms earlier each
        space.add(Pose2D.ROBOT_POSE, new Pose2D(0, 0, 0), 100 * MS);
        space.add(BaseState.KEY, state(new Pose2D(0, 0, 0), 50 * MS), 100 * MS);
        space.add(Pose2D.ROBOT_POSE, new Pose2D(100, 0, 0), 200 * MS);
        space.add(BaseState.KEY, state(new Pose2D(100, 0, 0), 150 * MS), 200 * MS);

        assertThat(PoseHistory.of(space).at(150 * MS, GAP).xMm()).isCloseTo(100, within(1e-9));
        assertThat(PoseHistory.of(space).at(100 * MS, GAP).xMm()).isCloseTo(50, within(1e-9));
    }

    @Test
    void theCurrentPoseIsTheNewestOdometryWithoutALocaliser() {
        FakeSpace space = new FakeSpace();
        assertThat(PoseHistory.current(space)).isEmpty();
        space.add(Pose2D.ROBOT_POSE, new Pose2D(1, 2, 0.3), 0);
        assertThat(PoseHistory.current(space)).contains(new Pose2D(1, 2, 0.3));
    }

    private static BaseState state(Pose2D pose, long t) {
        return new BaseState(pose, 0, 0, 13, false, false, true, t);
    }

    /** The few space reads a pose history makes, over lists. */
    private static final class FakeSpace implements Space {
        private final Map<String, List<Post<?>>> posts = new LinkedHashMap<>();
        private long sequence;

        <T> void add(Key<T> key, T value, long t) {
            List<Post<?>> list = posts.computeIfAbsent(key.name(), k -> new ArrayList<>());
            list.add(new Post<>(key, value, t, sequence++, list.size(), "test"));
        }

        @Override
        public <T> Post<T> post(Key<T> key, T value) {
            throw new UnsupportedOperationException();
        }

        @Override
        @SuppressWarnings("unchecked")
        public <T> Optional<Post<T>> latest(Key<T> key) {
            List<Post<T>> h = history(key);
            return h.isEmpty() ? Optional.empty() : Optional.of(h.get(h.size() - 1));
        }

        @Override
        @SuppressWarnings("unchecked")
        public <T> List<Post<T>> history(Key<T> key) {
            List<Post<T>> out = new ArrayList<>();
            for (Post<?> p : posts.getOrDefault(key.name(), List.of())) {
                out.add((Post<T>) p);
            }
            return out;
        }

        @Override
        public <T> List<Post<T>> newerThan(Key<T> key, long seq) {
            throw new UnsupportedOperationException();
        }

        @Override
        public List<Post<?>> latestWithPrefix(String prefix) {
            throw new UnsupportedOperationException();
        }

        @Override
        public Subscription subscribe(Key<?> key, PostListener listener) {
            throw new UnsupportedOperationException();
        }

        @Override
        public Subscription subscribePrefix(String prefix, PostListener listener) {
            throw new UnsupportedOperationException();
        }
    }
}
