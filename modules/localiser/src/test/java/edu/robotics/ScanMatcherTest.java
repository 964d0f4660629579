package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.OccupancyGrid;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.framework.testkit.world.DrivenRun;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import edu.robotics.framework.testkit.world.MovingLaserSimulator.Cylinder;
import edu.robotics.framework.testkit.world.MovingLaserSimulator.Wall;
import java.time.Duration;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The localiser module in a system on a manual clock: odometry and scans in, corrected poses and a map out. */
class ScanMatcherTest {
    private static final MovingLaserSimulator ROOM = new MovingLaserSimulator(List.of(new Cylinder(2, 1.5, 0.15)),
            List.of(new Wall(-1, -2, 6, -2), new Wall(6, -2, 6, 3), new Wall(6, 3, -1, 3), new Wall(-1, 3, -1, -2),
                    new Wall(2.5, -2, 2.5, -0.8)), new Pose2D(160, 0, 0), 0.005);

    @Test
    void postsTheCorrectedPoseTheCorrectionAndTheMap() throws Exception {
        // a drive and turn with an odometry that reads turns 10 % long and distances 3 % long
        DrivenRun run = new DrivenRun(List.of(new double[] {0, 0}, new double[] {4, 0}, new double[] {4, 2},
                new double[] {0, 2}), 0.3, 0.5, 40_000_000_000L,
                new DrivenRun.OdometryErrors(0.03, 0.10, 0, 0), 1);
        try (TestSystem sys = TestSystem.builder().sensor(new ScanMatcher())
                .parameter("ScanMatcher.map_period_s", "1").build()) {
            long start = sys.clock().nanos();
            Random noise = new Random(2);
            long nextScan = 0;
            long counter = 0;
            for (long t = 0; t <= run.durationNanos(); t += 100_000_000L) {
                long at = start + t;
                sys.advance(Duration.ofNanos(at - sys.clock().nanos()));
                Pose2D odometry = run.odometry(t);
                sys.post(Pose2D.ROBOT_POSE, odometry);
                sys.post(BaseState.KEY, new BaseState(odometry, 0, 0, 13, false, false, true, at));
                if (t >= nextScan) {
                    nextScan += 200_000_000L;
                    long acquisition = at - 20_000_000L;
                    LaserRangeScanData scan = ROOM.scan(time -> run.truth(time - start), acquisition, counter++, noise);
                    sys.post(LaserRangeScanData.KEY, scan);
                }
            }
            LocalisedPose last = sys.latest(LocalisedPose.KEY).orElseThrow();
            Pose2D truth = run.truth(last.timeNanos() - start);
            Pose2D odometryInWorld = run.start().compose(last.odomPose());
            Pose2D localised = run.start().compose(last.mapPose());
            assertThat(distance(odometryInWorld, truth)).as("odometry alone, mm").isGreaterThan(150);
            assertThat(distance(localised, truth)).as("localised, mm").isLessThan(40);
            assertThat(last.mapToOdom().compose(last.odomPose()).xMm()).isCloseTo(last.mapPose().xMm(),
                    org.assertj.core.api.Assertions.within(1e-6));
            OccupancyGrid map = sys.latest(OccupancyGrid.KEY).orElseThrow();
            assertThat(map.frameId()).isEqualTo("map");
            assertThat(map.columns() * map.resolutionMm()).as("the map spans the room, mm").isGreaterThan(6000);
            assertThat(sys.space().history(LocalisedPose.KEY).stream()
                    .filter(p -> p.value().quality() == LocalisedPose.Quality.LOST)).isEmpty();
        }
    }

    @Test
    void withoutOdometryItPostsNothing() throws Exception {
        try (TestSystem sys = TestSystem.builder().sensor(new ScanMatcher()).build()) {
            sys.post(LaserRangeScanData.KEY, ROOM.scan(t -> Pose2D.ORIGIN, sys.clock().nanos(), 0, new Random(1)));
            sys.advance(Duration.ofMillis(100));
            assertThat(sys.latest(LocalisedPose.KEY)).isEmpty();
        }
    }

    @Test
    void contradictoryWindowsAreRefusedAtStartUp() {
        assertThatThrownBy(() -> TestSystem.builder().sensor(new ScanMatcher())
                .parameter("ScanMatcher.min_window_m", "0.5").parameter("ScanMatcher.max_window_m", "0.2").build())
                .hasMessageContaining("min_window_m");
    }

    private static double distance(Pose2D a, Pose2D b) {
        return Math.hypot(a.xMm() - b.xMm(), a.yMm() - b.yMm());
    }
}
