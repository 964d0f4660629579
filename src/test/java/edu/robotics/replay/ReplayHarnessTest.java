package edu.robotics.replay;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.ISensor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.Post;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ReplayHarnessTest {

    @TempDir
    Path dir;

    /** A virtual sensor that posts, for every scan, the x of the robot pose it saw at that time. */
    public static final class PoseAtScan implements ISensor {
        static final Key<Double> KEY = Key.of("test/pose_x_at_scan", Double.class);
        private Space space;
        private long lastSeq = -1;

        @Override
        public void configure(ModuleContext context) {
            space = context.space();
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.onPost(LaserRangeScanData.KEY);
        }

        @Override
        public void sense() {
            Post<LaserRangeScanData> scan = space.latest(LaserRangeScanData.KEY).orElseThrow();
            if (scan.sequence() != lastSeq) {
                lastSeq = scan.sequence();
                space.post(KEY, space.latestValue(Pose2D.ROBOT_POSE).map(Pose2D::xMm).orElse(Double.NaN));
            }
        }
    }

    @Test
    void everyRecordedScanReachesTheModulesWithThePoseRecordedBeforeIt() throws Exception {
        Path file = FlightRecordings.straightRun(dir.resolve("run.mcap"), 30);
        ReplayHarness.Result r = ReplayHarness.replay(file).module(new PoseAtScan()).run();
        assertThat(r.replay().state()).isEqualTo("finished");
        assertThat(r.values(LaserRangeScanData.KEY)).hasSize(30);
        List<Double> xs = r.values(PoseAtScan.KEY);
        assertThat(xs).hasSize(30);
        for (int k = 0; k < xs.size(); k++) {
            assertThat(xs.get(k)).isEqualTo(20.0 * k);
        }
        assertThat(r.postsBy("PoseAtScan")).hasSize(30);
    }

    @Test
    void theReplayedAcquisitionTimesKeepTheirRecordedLeadOverThePosts() throws Exception {
        Path file = FlightRecordings.straightRun(dir.resolve("run.mcap"), 5);
        ReplayHarness.Result r = ReplayHarness.replay(file).run();
        for (Post<LaserRangeScanData> p : r.posts(LaserRangeScanData.KEY)) {
            assertThat(p.timeNanos() - p.value().acquisitionNanos()).isBetween(5_000_000L, 6_000_000L);
        }
    }

    @Test
    void twoRunsOfTheSameRecordingPostTheSame() throws Exception {
        Path file = FlightRecordings.straightRun(dir.resolve("run.mcap"), 20);
        ReplayHarness.Result a = ReplayHarness.replay(file).module(new PoseAtScan()).run();
        ReplayHarness.Result b = ReplayHarness.replay(file).module(new PoseAtScan()).run();
        assertThat(b.values(PoseAtScan.KEY)).isEqualTo(a.values(PoseAtScan.KEY));
        assertThat(b.posts(LaserRangeScanData.KEY)).extracting(Post::timeNanos)
                .isEqualTo(a.posts(LaserRangeScanData.KEY).stream().map(Post::timeNanos).toList());
    }

    @Test
    void aLoopingReplayIsStoppedAtTheLimit() throws Exception {
        Path file = FlightRecordings.straightRun(dir.resolve("run.mcap"), 3);
        assertThatThrownBy(() -> ReplayHarness.replay(file).parameter("ScanReplay.loop", "true")
                .limit(java.time.Duration.ofSeconds(5)).run())
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("has not ended");
    }
}
