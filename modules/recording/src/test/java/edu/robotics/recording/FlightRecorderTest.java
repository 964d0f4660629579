package edu.robotics.recording;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.DCS;
import edu.robotics.framework.Key;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.data.DeviceBytes;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.RangeState;
import edu.robotics.framework.data.SonarReadings;
import edu.robotics.framework.data.TaskEvent;
import edu.robotics.mcap.McapMessage;
import edu.robotics.mcap.McapReader;
import edu.robotics.mcap.McapRecord;
import edu.robotics.mcap.MessageFilter;
import edu.robotics.mcap.schema.FoxgloveFrameTransform;
import edu.robotics.mcap.schema.FoxgloveLaserScan;
import edu.robotics.mcap.schema.FoxgloveSceneUpdate;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class FlightRecorderTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    /** The JSON encoding, whose messages these tests read as text. */
    private static final FlightRecorder.Options JSON_OPTIONS = FlightRecorder.Options.DEFAULT.withChannels(
            ChannelCatalogue.Settings.DEFAULT.withEncoding(ChannelCatalogue.Encoding.JSON));

    private final ManualClock clock = new ManualClock();
    private final DCS space = new DCS(clock, 100);

    static LaserRangeScanData scan(long counter, long acquisitionNanos) {
        int[] ranges = new int[361];
        RangeState[] states = new RangeState[361];
        for (int i = 0; i < ranges.length; i++) {
            ranges[i] = 1000 + i;
            states[i] = i == 7 ? RangeState.NO_ECHO : RangeState.VALID;
        }
        ranges[7] = 0;
        return LaserRangeScanData.builder().scanCounter(counter).acquisitionNanos(acquisitionNanos).rangesMm(ranges)
                .states(states).interlaceOffsetNanos(13_320_000).build();
    }

    private List<McapMessage> messages(Path file, String topic) throws Exception {
        List<McapMessage> out = new ArrayList<>();
        try (McapReader r = McapReader.open(file)) {
            for (McapMessage m : r.messages(MessageFilter.all().topics(topic))) {
                out.add(m);
            }
        }
        return out;
    }

    @Test
    void scansAreRecordedAsFoxgloveLaserScansThatDecodeBackExactly() throws Exception {
        Path file = dir.resolve("scans.mcap");
        LaserRangeScanData s = scan(42, 5_000_000);
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, JSON_OPTIONS)) {
            clock.advance(Duration.ofMillis(20));
            space.post("laser", LaserRangeScanData.KEY, s);
        }
        List<McapMessage> m = messages(file, "laser/scan");
        assertThat(m).hasSize(1);
        assertThat(m.get(0).schema().name()).isEqualTo(FoxgloveLaserScan.SCHEMA_NAME);
        assertThat(m.get(0).channel().messageEncoding()).isEqualTo("json");
        assertThat(m.get(0).channel().metadata()).containsEntry("source", "laser");
        assertThat(m.get(0).logTime()).isEqualTo(clock.epochOffsetNanos() + 20_000_000);
        LaserRangeScanData back = ScanMessages.toScan(FoxgloveLaserScan.decode(m.get(0).data()), 0);
        assertThat(back.acquisitionNanos()).isEqualTo(clock.epochOffsetNanos() + 5_000_000);
        assertThat(back.rangesMm()).isEqualTo(s.rangesMm());
        assertThat(back.states()).isEqualTo(s.states());
        assertThat(back.scanCounter()).isEqualTo(42);
    }

    @Test
    void byDefaultScansAreProtobufWithReadingsWithoutADistanceAsRep117Floats() throws Exception {
        Path file = dir.resolve("default.mcap");
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, FlightRecorder.Options.DEFAULT)) {
            space.post("laser", LaserRangeScanData.KEY, scan(1, 0));
        }
        McapMessage m = messages(file, "laser/scan").get(0);
        assertThat(m.channel().messageEncoding()).isEqualTo("protobuf");
        assertThat(m.schema().encoding()).isEqualTo("protobuf");
        var type = edu.robotics.mcap.schema.ProtobufSchemas.descriptor(m.schema().name(), m.schema().data());
        double[] ranges = edu.robotics.mcap.schema.FoxgloveProtobuf.decodeLaserScan(type, m.data()).rangesM();
        assertThat(ranges[7]).as("NO_ECHO").isEqualTo(Double.POSITIVE_INFINITY);
        assertThat(ranges[8]).isEqualTo(1.008);
        assertThat(messages(file, "transforms/laser").get(0).channel().messageEncoding()).isEqualTo("protobuf");
    }

    @Test
    void theLaserMountingIsWrittenOncePerLaserFrame() throws Exception {
        Path file = dir.resolve("mount.mcap");
        FlightRecorder.Options opts = JSON_OPTIONS.withLaserMount(new Pose2D(200, -10, 0.1));
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, opts)) {
            for (int i = 0; i < 3; i++) {
                space.post("laser", LaserRangeScanData.KEY, scan(i, clock.nanos()));
                clock.advance(Duration.ofMillis(200));
            }
        }
        List<McapMessage> mounts = messages(file, "transforms/laser");
        assertThat(mounts).hasSize(1);
        FoxgloveFrameTransform t = FoxgloveFrameTransform.decode(mounts.get(0).data());
        assertThat(t.parentFrameId()).isEqualTo("base_link");
        assertThat(t.childFrameId()).isEqualTo("laser");
        assertThat(ScanMessages.pose(t).xMm()).isCloseTo(200, within(1e-6));
        assertThat(ScanMessages.pose(t).yMm()).isCloseTo(-10, within(1e-6));
        assertThat(t.headingRad()).isCloseTo(0.1, within(1e-9));
        assertThat(messages(file, "laser/scan")).hasSize(3);
    }

    @Test
    void theLaserMountingIsStampedNoLaterThanTheFirstScan() throws Exception {
        Path file = dir.resolve("mount-time.mcap");
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, JSON_OPTIONS)) {
            clock.advance(Duration.ofMillis(500));
            // acquired 220 ms before it is posted, as an LMS200 scan at 9600 Bd can be
            space.post("laser", LaserRangeScanData.KEY, scan(1, clock.nanos() - 220_000_000L));
        }
        FoxgloveFrameTransform mount = FoxgloveFrameTransform.decode(messages(file, "transforms/laser").get(0).data());
        McapMessage scanMessage = messages(file, "laser/scan").get(0);
        long scanStamp = FoxgloveLaserScan.decode(scanMessage.data()).timestampNanos();
        assertThat(mount.timestampNanos()).isLessThanOrEqualTo(scanStamp);
        assertThat(messages(file, "transforms/laser").get(0).logTime()).isLessThanOrEqualTo(scanStamp);
        try (McapReader r = McapReader.open(file)) { // in log-time order the mounting comes first
            List<String> order = new ArrayList<>();
            r.messages(MessageFilter.all().topics("transforms/laser", "laser/scan")).forEach(x -> order.add(x.topic()));
            assertThat(order).containsExactly("transforms/laser", "laser/scan");
        }
    }

    @Test
    void theRobotPoseIsAWorldToBaseLinkTransform() throws Exception {
        Path file = dir.resolve("pose.mcap");
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, JSON_OPTIONS)) {
            space.post("base", Pose2D.ROBOT_POSE, new Pose2D(1500, -250, 1.0));
        }
        List<McapMessage> m = messages(file, "robot/pose");
        assertThat(m.get(0).schema().name()).isEqualTo(FoxgloveFrameTransform.SCHEMA_NAME);
        FoxgloveFrameTransform t = FoxgloveFrameTransform.decode(m.get(0).data());
        assertThat(t.parentFrameId()).isEqualTo("world");
        assertThat(t.childFrameId()).isEqualTo("base_link");
        assertThat(ScanMessages.pose(t).xMm()).isCloseTo(1500, within(1e-6));
        assertThat(t.headingRad()).isCloseTo(1.0, within(1e-9));
    }

    @Test
    void detectedObjectsAreSceneUpdateCylinders() throws Exception {
        Path file = dir.resolve("objects.mcap");
        MapVector v = new MapVector("world", 2.0, 1.0, 0.15, 1.9, 0.9, 0.002, 17, 100, 116, 3, 1_000);
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, FlightRecorder.Options.DEFAULT)) {
            space.post("ObjectSensor", MapVectors.KEY, new MapVectors(List.of(v), 3, 1_000, Pose2D.ORIGIN));
        }
        List<McapMessage> m = messages(file, "objects/vectors");
        assertThat(m.get(0).schema().name()).isEqualTo(FoxgloveSceneUpdate.SCHEMA_NAME);
        assertThat(FoxgloveSceneUpdate.decode(m.get(0).data())).hasSize(1);
        assertThat(ScanMessages.mapVector(FoxgloveSceneUpdate.decode(m.get(0).data()).get(0))).isEqualTo(v);
    }

    @Test
    void recordsAreJsonWithAGeneratedSchemaNamedAfterTheirType() throws Exception {
        Path file = dir.resolve("json.mcap");
        TaskEvent e = new TaskEvent(7, "ObjectAdvisor", "approach", 5, "COMMITTED", "", 123);
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, FlightRecorder.Options.DEFAULT)) {
            space.post("runtime", TaskEvent.KEY, e);
            space.post("lms200", DeviceHealth.key("lms200"),
                    new DeviceHealth("lms200", true, "streaming", 10, 1, 4, 0, Long.MIN_VALUE));
        }
        McapMessage task = messages(file, "runtime/tasks").get(0);
        assertThat(task.schema().name()).isEqualTo(TaskEvent.class.getName());
        JsonNode schema = JSON.readTree(task.schema().data());
        assertThat(schema.at("/properties/task_id/type").asText()).isEqualTo("integer");
        assertThat(schema.at("/properties/adviser/type").asText()).isEqualTo("string");
        JsonNode body = JSON.readTree(task.data());
        assertThat(body.get("task_id").asLong()).isEqualTo(7);
        assertThat(body.get("state").asText()).isEqualTo("COMMITTED");
        assertThat(body.get("time_nanos").asLong()).isEqualTo(123);
        JsonNode health = JSON.readTree(messages(file, "health/lms200").get(0).data());
        assertThat(health.get("bad_checksums").asLong()).isEqualTo(1);
        assertThat(health.get("last_frame_nanos").asLong()).isEqualTo(Long.MIN_VALUE);
    }

    @Test
    void sonarIsRecordedWithItsGeometry() throws Exception {
        Path file = dir.resolve("sonar.mcap");
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, FlightRecorder.Options.DEFAULT)) {
            space.post("P3ATSonar", SonarReadings.KEY, new SonarReadings(new int[] {500, -1},
                    new double[] {69, 114}, new double[] {136, 119}, new double[] {1.57, 0.87}, 9));
        }
        JsonNode body = JSON.readTree(messages(file, "robot/sonar").get(0).data());
        assertThat(body.get("ranges_mm").toString()).isEqualTo("[500,-1]");
        assertThat(body.get("disc_heading_rad").get(1).asDouble()).isEqualTo(0.87);
    }

    @Test
    void deviceBytesGoOnASchemalessChannelAtTheTimeOfTheRead() throws Exception {
        Path file = dir.resolve("raw.mcap");
        byte[] bytes = {0x02, (byte) 0x80, 0x06, 0x00};
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, FlightRecorder.Options.DEFAULT)) {
            clock.advance(Duration.ofMillis(50));
            space.post("lms200", DeviceBytes.key("lms200"), new DeviceBytes("lms200", bytes, 30_000_000));
        }
        McapMessage m = messages(file, "lms200/raw").get(0);
        assertThat(m.schema()).isNull();
        assertThat(m.channel().messageEncoding()).isEqualTo("application/octet-stream");
        assertThat(m.channel().metadata()).containsEntry("device", "lms200");
        assertThat(m.data()).isEqualTo(bytes);
        assertThat(m.logTime()).isEqualTo(clock.epochOffsetNanos() + 30_000_000);
    }

    /** A value whose encoding throws. */
    record Unencodable(int x) {
        @Override
        public int x() {
            throw new IllegalStateException("no");
        }
    }

    @Test
    void aValueThatCannotBeEncodedIsCountedAndSkipped() throws Exception {
        Path file = dir.resolve("bad.mcap");
        FlightRecorder.Stats stats;
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, FlightRecorder.Options.DEFAULT)) {
            space.post("m", Key.of("bad", Unencodable.class), new Unencodable(1));
            space.post("base", Pose2D.ROBOT_POSE, Pose2D.ORIGIN);
            rec.close();
            stats = rec.stats();
        }
        assertThat(stats.encodeFailures()).isEqualTo(1);
        assertThat(stats.recorded()).as("the pose and the trajectory scene it starts").isEqualTo(2);
        assertThat(messages(file, "bad")).isEmpty();
        assertThat(messages(file, "robot/pose")).hasSize(1);
    }

    /** A value whose encoding waits until the test lets it go: stalls the writer thread. */
    record Stall(CountDownLatch entered, CountDownLatch release) {
        @Override
        public CountDownLatch release() {
            entered.countDown();
            try {
                release.await(30, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            return release;
        }
    }

    @Test
    void aStalledWriterNeverBlocksPostersAndCountsTheDroppedPosts() throws Exception {
        Path file = dir.resolve("drops.mcap");
        CountDownLatch entered = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        FlightRecorder rec = FlightRecorder.start(space, clock, file,
                FlightRecorder.Options.DEFAULT.withQueueCapacity(4));
        space.post("m", Key.of("stall", Stall.class), new Stall(entered, release));
        assertThat(entered.await(10, TimeUnit.SECONDS)).isTrue();
        for (int i = 0; i < 100; i++) { // returns although nothing is being written
            space.post("base", Pose2D.ROBOT_POSE, new Pose2D(i, 0, 0));
        }
        FlightRecorder.Stats during = rec.stats();
        release.countDown();
        rec.close();
        assertThat(during.seen()).isEqualTo(101);
        assertThat(during.dropped()).isEqualTo(96);
        assertThat(messages(file, "robot/pose")).hasSize(4);
        try (McapReader r = McapReader.open(file)) {
            Map<String, String> stats = r.metadata().stream().filter(m -> m.name().equals("flight_recorder_stats"))
                    .findFirst().orElseThrow().metadata();
            // the stall, four poses and the trajectory scene of the first (the others moved less than 5 cm)
            assertThat(stats).containsEntry("dropped", "96").containsEntry("recorded", "6");
        }
    }

    @Test
    void theClosedFileIsIndexedWithStatisticsAndTheConfigurationAttached() throws Exception {
        Path file = dir.resolve("indexed.mcap");
        FlightRecorder.Options opts = FlightRecorder.Options.DEFAULT.withMetadata(Map.of("config", "robot.conf"))
                .withAttachment("robot.conf", "IAdviser=edu.robotics.RandomWalkAdviser\n".getBytes());
        try (FlightRecorder rec = FlightRecorder.start(space, clock, file, opts)) {
            for (int i = 0; i < 50; i++) {
                space.post("base", Pose2D.ROBOT_POSE, new Pose2D(i, 0, 0));
                clock.advance(Duration.ofMillis(100));
            }
        }
        try (McapReader r = McapReader.open(file)) {
            assertThat(r.isIndexed()).isTrue();
            assertThat(r.damage()).isEmpty();
            // 50 poses and one trajectory scene (the robot moved 5 cm in all)
            assertThat(r.statistics().orElseThrow().messageCount()).isEqualTo(51);
            assertThat(r.attachments()).extracting(McapRecord.Attachment::name).containsExactly("robot.conf");
            Map<String, String> meta = r.metadata().stream().filter(m -> m.name().equals("flight_recorder"))
                    .findFirst().orElseThrow().metadata();
            assertThat(meta).containsEntry("config", "robot.conf")
                    .containsEntry("clock_epoch_offset_ns", Long.toString(clock.epochOffsetNanos()));
        }
    }

    @Test
    void postsAfterCloseAreNotRecordedAndCloseIsIdempotent() throws Exception {
        Path file = dir.resolve("after.mcap");
        FlightRecorder rec = FlightRecorder.start(space, clock, file, FlightRecorder.Options.DEFAULT);
        space.post("base", Pose2D.ROBOT_POSE, Pose2D.ORIGIN);
        rec.close();
        space.post("base", Pose2D.ROBOT_POSE, Pose2D.ORIGIN);
        rec.close();
        assertThat(messages(file, "robot/pose")).hasSize(1);
    }
}
