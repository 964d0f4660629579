package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.Post;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.runtime.StartupException;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.mcap.McapWriter;
import edu.robotics.replay.SyntheticRecording;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ScanReplayTest {

    @TempDir
    Path dir;

    private final List<Post<?>> scans = new ArrayList<>();
    private final List<Post<?>> poses = new ArrayList<>();

    private TestSystem replay(Path file, String... params) throws StartupException {
        TestSystem.Builder b = TestSystem.builder().sensor(new ScanReplay()).parameter("ScanReplay.file", file.toString());
        for (int i = 0; i < params.length; i += 2) {
            b.parameter("ScanReplay." + params[i], params[i + 1]);
        }
        TestSystem sys = b.build();
        sys.space().subscribe(LaserRangeScanData.KEY.name(), scans::add);
        sys.space().subscribe(Pose2D.ROBOT_POSE.name(), poses::add);
        return sys;
    }

    private static LaserRangeScanData scanOf(Post<?> p) {
        return (LaserRangeScanData) p.value();
    }

    private static DeviceHealth health(TestSystem sys) {
        return sys.latest(ScanReplay.HEALTH).orElseThrow();
    }

    @Test
    void atRealTimeScansArePostedAtTheirRecordedPace() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("r.mcap"), 10);
        try (TestSystem sys = replay(file)) {
            sys.advance(Duration.ofMillis(999));
            assertThat(scans).hasSize(5); // at 0, 200, ..., 800 ms after the first tick
            long anchor = scans.get(0).timeNanos();
            for (int k = 0; k < scans.size(); k++) {
                long late = scans.get(k).timeNanos() - (anchor + k * SyntheticRecording.SCAN_PERIOD);
                assertThat(late).as("scan %d posted late by", k).isBetween(0L, 1_000_000L); // within one tick
                assertThat(scanOf(scans.get(k)).scanCounter()).isEqualTo(k);
            }
        }
    }

    @Test
    void recordedAcquisitionTimesAreMappedOntoTheClock() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("r.mcap"), 10);
        try (TestSystem sys = replay(file, "tick_ms", "0.5")) {
            sys.advance(Duration.ofSeconds(1));
            long anchor = scans.get(0).timeNanos(); // the first tick: the recording's start maps to it
            for (int k = 0; k < scans.size(); k++) {
                long expected = anchor + k * SyntheticRecording.SCAN_PERIOD - SyntheticRecording.ACQUISITION_LEAD;
                assertThat(scanOf(scans.get(k)).acquisitionNanos()).isEqualTo(expected);
            }
        }
    }

    @Test
    void atTwiceRealTimeTheRecordingTakesHalfAsLongAndIntervalsHalve() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("r.mcap"), 10);
        try (TestSystem sys = replay(file, "speed", "2")) {
            sys.advance(Duration.ofMillis(999));
            assertThat(scans).hasSize(10);
            assertThat(health(sys).state()).isEqualTo("finished");
            long anchor = scans.get(0).timeNanos();
            assertThat(scanOf(scans.get(3)).acquisitionNanos())
                    .isEqualTo(anchor + 3 * SyntheticRecording.SCAN_PERIOD / 2 - SyntheticRecording.ACQUISITION_LEAD / 2);
        }
    }

    @Test
    void atSpeedZeroEachTickPostsOneScanWithTheMessagesBeforeIt() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("r.mcap"), 20);
        try (TestSystem sys = replay(file, "speed", "0", "tick_ms", "0.1")) {
            long start = sys.clock().nanos();
            sys.advance(Duration.ofNanos(1_050_000)); // ticks at 0.1, 0.2, ..., 1.0 ms
            assertThat(scans).hasSize(10);
            assertThat(poses).hasSize(18); // a tick posts the two poses logged since the previous scan, then a scan
            Post<?> fourth = scans.get(3);
            assertThat(scanOf(fourth).acquisitionNanos()).isEqualTo(fourth.timeNanos()
                    - SyntheticRecording.ACQUISITION_LEAD);
            assertThat(fourth.timeNanos()).isEqualTo(start + 400_000);
        }
    }

    @Test
    void recordedPosesArePostedAsTheRobotPose() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("r.mcap"), 3);
        try (TestSystem sys = replay(file)) {
            sys.advance(Duration.ofMillis(650));
            assertThat(poses).hasSize(6);
            assertThat(((Pose2D) poses.get(5).value()).xMm()).isEqualTo(50);
        }
    }

    @Test
    void aCorruptMessageIsCountedSkippedAndReportedInTheHealth() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("bad.mcap"), 5, 2);
        try (TestSystem sys = replay(file)) {
            sys.advance(Duration.ofSeconds(2));
            assertThat(scans).extracting(p -> scanOf(p).scanCounter()).containsExactly(0L, 1L, 3L, 4L);
            DeviceHealth h = health(sys);
            assertThat(h.badChecksums()).isEqualTo(1);
            assertThat(h.frames()).isEqualTo(4 + 10);
            assertThat(h.state()).isEqualTo("finished");
            assertThat(h.connected()).isFalse();
        }
    }

    @Test
    void withLoopTheRecordingStartsAgainAndTheLoopsAreCounted() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("r.mcap"), 3);
        try (TestSystem sys = replay(file, "loop", "true")) {
            sys.advance(Duration.ofMillis(2_000));
            assertThat(scans.size()).isGreaterThanOrEqualTo(9);
            assertThat(scans).extracting(p -> scanOf(p).scanCounter()).startsWith(0L, 1L, 2L, 0L, 1L, 2L);
            assertThat(health(sys).reconnects()).isGreaterThanOrEqualTo(2);
            assertThat(health(sys).state()).isEqualTo("playing");
        }
    }

    @Test
    void aRos2RecordingIsReplayedFromItsOnlyScanTopic() throws Exception {
        Path file = SyntheticRecording.ros2(dir.resolve("bag.mcap"), 4);
        try (TestSystem sys = replay(file)) {
            sys.advance(Duration.ofSeconds(1));
            assertThat(scans).hasSize(4);
            long anchor = scans.get(0).timeNanos();
            LaserRangeScanData s = scanOf(scans.get(2));
            assertThat(s.rangeMm(10)).isEqualTo(1012);
            assertThat(s.scanCounter()).isEqualTo(2); // the MCAP sequence
            assertThat(s.acquisitionNanos()).isEqualTo(anchor + 2 * SyntheticRecording.SCAN_PERIOD
                    - SyntheticRecording.ACQUISITION_LEAD);
            assertThat(poses).isEmpty();
        }
    }

    @Test
    void aTruncatedRecordingReplaysWhatPrecedesTheDamageAndSaysSo() throws Exception {
        // 4 KiB chunks: about one scan and its poses per chunk
        Path whole = SyntheticRecording.foxglove(dir.resolve("whole.mcap"), 40, -1,
                McapWriter.Options.DEFAULT.withChunkSize(4096));
        byte[] bytes = Files.readAllBytes(whole);
        Path cut = dir.resolve("cut.mcap");
        Files.write(cut, java.util.Arrays.copyOf(bytes, bytes.length / 2));
        try (TestSystem sys = replay(cut, "speed", "0")) {
            sys.advance(Duration.ofMillis(100));
            assertThat(health(sys).state()).isEqualTo("damaged");
            assertThat(scans.size()).isBetween(10, 30);
            assertThat(scans).extracting(p -> scanOf(p).scanCounter()).startsWith(0L, 1L, 2L);
        }
    }

    @Test
    void aMissingFileFailsConfigurationNamingThePath() {
        assertThatThrownBy(() -> replay(dir.resolve("nope.mcap")))
                .isInstanceOf(StartupException.class)
                .hasMessageContaining("ScanReplay.file")
                .hasMessageContaining("nope.mcap");
    }

    @Test
    void aRelativeFileInAConfigurationFileIsTakenFromThatFilesDirectory() throws Exception {
        Path config = Files.createDirectories(dir.resolve("robot/config"));
        SyntheticRecording.foxglove(Files.createDirectories(config.resolve("recordings")).resolve("r.mcap"), 10);
        Path conf = Files.writeString(config.resolve("replay.conf"), "ISensor=edu.robotics.ScanReplay\n"
                + "ScanReplay.file=recordings/r.mcap\nScanReplay.speed=0\n");
        try (TestSystem sys = TestSystem.fromFile(conf, new edu.robotics.framework.ManualClock())) {
            sys.space().subscribe(LaserRangeScanData.KEY.name(), scans::add);
            sys.advance(Duration.ofMillis(50));
            assertThat(scans).hasSize(10);
        }
    }

    @Test
    void aMissingFileInAConfigurationFileNamesItsLineAndTheResolvedPath() throws Exception {
        Path conf = Files.writeString(dir.resolve("replay.conf"), "ISensor=edu.robotics.ScanReplay\n\n"
                + "ScanReplay.file=recordings/none.mcap\n");
        assertThatThrownBy(() -> TestSystem.fromFile(conf, new edu.robotics.framework.ManualClock()))
                .isInstanceOf(StartupException.class)
                .hasMessageContaining("ScanReplay.file (" + conf + ":3): no such recording: "
                        + dir.resolve("recordings/none.mcap").toAbsolutePath());
    }

    @Test
    void aScanTopicTheFileLacksFailsConfigurationListingTheScanTopics() throws Exception {
        Path file = SyntheticRecording.foxglove(dir.resolve("r.mcap"), 1);
        assertThatThrownBy(() -> replay(file, "topic", "/front_scan"))
                .isInstanceOf(StartupException.class)
                .hasMessageContaining("no topic /front_scan")
                .hasMessageContaining("laser/scan");
    }

    @Test
    void aFileWithTwoScanTopicsAndNoTopicFailsConfigurationListingThem() throws Exception {
        Path file = SyntheticRecording.twoScanTopics(dir.resolve("two.mcap"), 3);
        assertThatThrownBy(() -> replay(file))
                .isInstanceOf(StartupException.class)
                .hasMessageContaining("2 laser-scan topics (laser/scan, laser/rear)")
                .hasMessageContaining("name the one");
    }

    @Test
    void theTopicParameterPicksOneOfTwoScanTopics() throws Exception {
        Path file = SyntheticRecording.twoScanTopics(dir.resolve("two.mcap"), 3);
        try (TestSystem sys = replay(file, "topic", "laser/rear", "speed", "0")) {
            sys.advance(Duration.ofMillis(20));
            assertThat(scans).singleElement().satisfies(p -> assertThat(scanOf(p).scanCounter()).isEqualTo(500));
        }
    }

    @Test
    void aScanTopicInAnEncodingThatCannotBeDecodedFailsConfigurationWithTheFileAndWhy() throws Exception {
        Path file = SyntheticRecording.undecodableScans(dir.resolve("cbor.mcap"), "cbor");
        assertThatThrownBy(() -> replay(file))
                .isInstanceOf(StartupException.class)
                .hasMessageContaining("cbor.mcap")
                .hasMessageContaining("cannot decode the scans")
                .hasMessageContaining("message encoding 'cbor'");
    }

    @Test
    void aProtobufScanTopicWithoutDescriptorsFailsConfigurationWithTheFileAndWhy() throws Exception {
        Path file = SyntheticRecording.undecodableScans(dir.resolve("proto.mcap"), "protobuf");
        assertThatThrownBy(() -> replay(file))
                .isInstanceOf(StartupException.class)
                .hasMessageContaining("proto.mcap")
                .hasMessageContaining("FileDescriptorSet");
    }

    @Test
    void aProtobufRecordingReplaysScansAndPoses() throws Exception {
        Path file = SyntheticRecording.protobuf(dir.resolve("pb.mcap"), 4);
        try (TestSystem sys = replay(file, "speed", "0")) {
            sys.advance(Duration.ofMillis(50));
            assertThat(scans).hasSize(4);
            assertThat(scanOf(scans.get(2)).rangeMm(10)).isEqualTo(1012);
            assertThat(scanOf(scans.get(2)).scanCounter()).as("protobuf has no counter: the MCAP sequence")
                    .isEqualTo(2);
            assertThat(((Pose2D) poses.get(3).value()).xMm()).isCloseTo(30, org.assertj.core.data.Offset.offset(1e-6));
        }
    }
}
