package edu.robotics;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.lms200.MeasuringMode;
import edu.robotics.replay.RecordedScans;
import edu.robotics.replay.ReplayTimeline;
import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.slf4j.Logger;

/**
 * A passive sensor that replays a recording into the space, so that a whole system runs on
 * recorded data: the laser scans (posted under {@code laser/scan} like a live laser) and the robot
 * pose (as {@link Pose2D} under {@code robot/pose}). Reads our flight recordings (foxglove JSON or
 * protobuf, ros2), {@code tools import-carmen} output, Foxglove SDK files ({@code foxglove.LaserScan}
 * protobuf) and ROS 2 rosbag2 MCAP files ({@code sensor_msgs/msg/LaserScan} CDR). A file with several
 * scan topics needs {@code topic}; a scan topic that cannot be decoded at all fails configuration with
 * the file and the reason.
 *
 * <p>Timing follows {@link ReplayTimeline}: at {@code speed} 1 messages are posted at their recorded
 * pace on the system clock (on a manual clock in tests: as the test advances it), at 0 one scan per
 * tick; a scan's acquisition time is the recorded one mapped onto the clock. Every {@code tick_ms}
 * the module posts what is due.
 *
 * <p>Messages that do not decode are counted and skipped; progress and the counts are posted as
 * {@link DeviceHealth} under {@code health/replay} (frames = messages posted, bad_checksums = corrupt
 * messages or rejected telegrams, junk_bytes = raw bytes outside intact telegrams, reconnects =
 * completed loops; state {@code playing}, then {@code finished} or {@code damaged}).
 *
 * <p>With {@code source=raw} the scans come from the recorded LMS200 bytes ({@code lms200/raw}) through
 * the driver's own parser and converter (measuring mode 00h), so a replay exercises the real
 * parser, corrupt bytes and all.
 */
public final class ScanReplay implements ISensor {

    /** Device name of the health posts. */
    public static final String DEVICE = "replay";
    /** Health key. */
    public static final Key<DeviceHealth> HEALTH = DeviceHealth.key(DEVICE);

    private Space space;
    private Clock clock;
    private Logger log;
    private RecordedScans recording;
    private ReplayTimeline timeline;
    private Key<LaserRangeScanData> scanKey;
    private Duration tick;
    private long healthPeriodNanos;
    private boolean loop;

    private RecordedScans.Event pending;
    private boolean finished;
    private String state = "playing";
    private long posted;
    private long scansPosted;
    private long loops;
    private long lastPostNanos = Long.MIN_VALUE;
    private long nextHealthNanos;
    private long reportedCorrupt;

    /** Cheap: the recording is opened in {@link #configure}. */
    public ScanReplay() {
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        p.requiredPath("file", "the recording to replay (MCAP); a relative path is taken from the configuration"
                + " file's directory");
        p.real("speed", 1.0, 0, 1000, "replay speed: 1 = real time, 2 = twice as fast, 0 = as fast as possible"
                + " (one scan per tick)");
        p.bool("loop", false, "start again from the beginning at the end of the recording");
        p.choice("source", "scans", List.of("scans", "raw"), "what to replay: decoded scans (foxglove.LaserScan or"
                + " sensor_msgs/msg/LaserScan), or the raw LMS200 bytes through the driver's parser");
        p.string("raw_topic", "lms200/raw", "topic of the raw LMS200 bytes (source raw)");
        p.integer("raw_baud", 38400, 9600, 500_000, "line rate the raw bytes were recorded at, Bd (source raw: for"
                + " the acquisition times)");
        p.string("topic", "", "topic of the scans in the recording (empty: the file's only laser-scan topic; a file"
                + " with several must name one); checked against the file, which lists its scan topics otherwise");
        p.string("pose_topic", Pose2D.ROBOT_POSE.name(), "topic of the robot pose in the recording (foxglove"
                + " FrameTransform(s)/PoseInFrame, geometry_msgs PoseStamped, tf2_msgs TFMessage); empty or absent"
                + " from the file: no poses");
        p.string("scan_key", LaserRangeScanData.KEY.name(), "space key the scans are posted under");
        p.realAbove("tick_ms", 1, 0.099, 1000, "how often due messages are posted, ms (at speed 0: one scan per"
                + " tick)");
        p.realAbove("health_period_s", 1, 0, 3600, "period of the health/replay posts, s");
    }

    @Override
    public void configure(ModuleContext context) throws IOException {
        Parameters p = context.parameters();
        space = context.space();
        clock = context.clock();
        log = context.logger();
        loop = p.bool("loop");
        timeline = new ReplayTimeline(p.real("speed"));
        scanKey = Key.of(p.string("scan_key"), LaserRangeScanData.class);
        tick = Duration.ofNanos(Math.round(p.real("tick_ms") * 1e6));
        healthPeriodNanos = Math.round(p.real("health_period_s") * 1e9);
        Path file = p.path("file");
        try {
            recording = p.string("source").equals("raw")
                    ? RecordedScans.openRaw(file, p.string("raw_topic"), p.string("pose_topic"),
                            new RecordedScans.RawSettings("laser", (int) p.integer("raw_baud"), MeasuringMode.MODE_00))
                    : RecordedScans.open(file, p.string("topic"), p.string("pose_topic"));
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException("ScanReplay.file (" + p.origin("file") + "): no such recording: "
                    + file.toAbsolutePath() + " (a relative path in a configuration file is taken from the file's"
                    + " directory)", e);
        } catch (IllegalArgumentException e) {
            String origin = p.isSet("topic") ? p.origin("topic") : p.origin("file");
            throw new IllegalArgumentException("ScanReplay (" + origin + "): " + e.getMessage(), e);
        } catch (IOException e) {
            throw new IOException("ScanReplay.file (" + p.origin("file") + "): cannot read " + file + ": "
                    + e.getMessage(), e);
        }
        if (p.isSet("pose_topic") && !p.string("pose_topic").isEmpty() && recording.poseTopic().isEmpty()) {
            log.warn("{} has no topic {}: replaying scans without poses (topics: {})", file, p.string("pose_topic"),
                    recording.describeTopics());
        }
        log.info("replaying {}{} from {}{} at {}", recording.scanTopic(),
                recording.isRaw() ? " (raw LMS200 bytes through the driver's parser)" : "", file,
                recording.poseTopic().isEmpty() ? "" : " with poses from " + recording.poseTopic(),
                timeline.asFastAsPossible() ? "full speed" : timeline.speed() + "x real time");
    }

    @Override
    public SensorSchedule schedule() {
        return SensorSchedule.every(tick);
    }

    @Override
    public void activate() {
        pending = recording.next();
        nextHealthNanos = clock.nanos();
    }

    @Override
    public void sense() {
        long now = clock.nanos();
        if (!finished) {
            if (timeline.asFastAsPossible()) {
                postUpToOneScan(now);
            } else {
                postDue(now);
            }
            if (pending == null) {
                endOfRecording(now);
            }
        }
        if (now >= nextHealthNanos || recording.corrupt() != reportedCorrupt) {
            postHealth(now);
        }
    }

    private void postDue(long now) {
        while (pending != null) {
            if (!timeline.isAnchored()) {
                timeline.anchor(pending.logTime(), now);
            }
            if (timeline.due(pending.logTime()) > now) {
                return;
            }
            post(pending);
            pending = recording.next();
        }
    }

    private void postUpToOneScan(long now) {
        while (pending != null) {
            timeline.anchor(pending.logTime(), now);
            boolean scan = pending instanceof RecordedScans.ScanEvent;
            post(pending);
            pending = recording.next();
            if (scan) {
                return;
            }
        }
    }

    private void post(RecordedScans.Event event) {
        if (event instanceof RecordedScans.ScanEvent s) {
            LaserRangeScanData scan = s.scan();
            long acquisition = timeline.toClock(scan.acquisitionNanos(), s.logTime());
            space.post(scanKey, withAcquisition(scan, acquisition));
            scansPosted++;
        } else if (event instanceof RecordedScans.PoseEvent pose) {
            space.post(Pose2D.ROBOT_POSE, pose.pose());
        }
        posted++;
        lastPostNanos = clock.nanos();
    }

    /** The same scan with another acquisition time. */
    static LaserRangeScanData withAcquisition(LaserRangeScanData s, long acquisitionNanos) {
        return LaserRangeScanData.builder().frameId(s.frameId()).scanCounter(s.scanCounter())
                .acquisitionNanos(acquisitionNanos).startAngleRad(s.startAngleRad()).angleStepRad(s.angleStepRad())
                .rangesMm(s.rangesMm()).states(s.states()).maxRangeMm(s.maxRangeMm())
                .timeIncrementNanos(s.timeIncrementNanos()).interlaceOffsetNanos(s.interlaceOffsetNanos()).build();
    }

    private void endOfRecording(long now) {
        if (recording.damage().isPresent()) {
            state = "damaged";
            log.error("{} is damaged after {} messages: {}", recording.file(), posted, recording.damage().get());
        } else if (loop && scansPosted > 0) {
            loops++;
            recording.rewind();
            timeline.reset();
            pending = recording.next();
            log.info("end of {}: loop {} starts", recording.file(), loops + 1);
            postHealth(now);
            return;
        } else {
            state = "finished";
            log.info("end of {}: {} scans and {} messages replayed, {} corrupt messages skipped", recording.file(),
                    scansPosted, posted, recording.corrupt());
        }
        finished = true;
        postHealth(now);
    }

    private void postHealth(long now) {
        if (recording.corrupt() != reportedCorrupt) {
            log.warn("{} corrupt messages skipped so far; last: {}", recording.corrupt(), recording.lastCorruption());
        }
        reportedCorrupt = recording.corrupt();
        space.post(HEALTH, new DeviceHealth(DEVICE, !finished, state, posted, recording.corrupt(), recording.junkBytes(),
                loops,
                lastPostNanos));
        nextHealthNanos = now + healthPeriodNanos;
    }

    @Override
    public void close() throws IOException {
        if (recording != null) {
            recording.close();
        }
    }
}
