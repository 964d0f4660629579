package edu.robotics.bench;

import edu.robotics.ObjectAdvisor;
import edu.robotics.ObjectSensor;
import edu.robotics.ScanReplay;
import edu.robotics.detect.synthetic.LaserSimulator;
import edu.robotics.detect.synthetic.SyntheticCylinderWorld;
import edu.robotics.detect.synthetic.SyntheticScene;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.mcap.McapWriter;
import edu.robotics.framework.Post;
import edu.robotics.recording.CatalogueWriter;
import edu.robotics.recording.ChannelCatalogue;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.framework.IModule;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.SystemPlan;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;

/**
 * The replay path's figure, measured directly: {@code replay_scans_per_s}, scans per second of wall
 * time from an MCAP file through {@link ScanReplay} (read, zstd, message decode, post), ObjectSensor
 * (detection, world transform) and ObjectAdvisor (tracking, confirmation, approach proposals) with
 * one control cycle per scan, on the real runtime driven by a manual clock (the replay runs at
 * speed 0, one scan per 1 ms tick, control loop at 1000 Hz), single-threaded.
 *
 * <p>The recording: scenes of the detector's synthetic benchmark world (seed 2008), 25 noisy scans
 * of each (5 mm sigma) from a fixed pose, a new scene 20 m further along x every 25 scans, robot
 * poses at the scan times, written as {@code robot.jar --record} writes (the flight recorder's channel
 * catalogue): {@code replay_scans_per_s} in protobuf, the recorder's default, and
 * {@code replay_json_scans_per_s} in JSON. Target: at least 10,000 scans/s (the LMS200 makes at most 75).
 */
public final class ReplayFigures implements FigureSource {
    private static final int SCANS_PER_SCENE = 25;
    private static final int WARMUPS = 2;
    private static final int RUNS = 3;

    @Override
    public String name() {
        return "replay";
    }

    @Override
    public List<Figure> measure(boolean quick) throws Exception {
        int scans = quick ? 1_000 : 20_000;
        Path file = Files.createTempFile("replay-bench-", ".mcap");
        try {
            List<Figure> out = new ArrayList<>();
            // protobuf first: the recorder's default encoding, and the headline figure
            for (ChannelCatalogue.Encoding encoding : List.of(ChannelCatalogue.Encoding.PROTOBUF,
                    ChannelCatalogue.Encoding.JSON)) {
                writeRecording(file, scans, encoding);
                // two warm-up replays (class loading, then the JIT's second tier: the profile shows the
                // third replay about twice as fast as the second), then the median of three
                double[] rates = new double[WARMUPS + RUNS];
                for (int r = 0; r < rates.length; r++) {
                    long t0 = System.nanoTime();
                    int replayed = replay(file);
                    rates[r] = replayed / ((System.nanoTime() - t0) / 1e9);
                    if (replayed != scans) {
                        throw new IllegalStateException("ObjectSensor processed " + replayed + " of " + scans + " scans");
                    }
                }
                double[] measured = Arrays.copyOfRange(rates, WARMUPS, rates.length);
                Arrays.sort(measured);
                String name = encoding == ChannelCatalogue.Encoding.PROTOBUF ? "replay_scans_per_s"
                        : "replay_json_scans_per_s";
                out.add(new Figure(name, measured[measured.length / 2], "scans/s"));
                if (encoding == ChannelCatalogue.Encoding.PROTOBUF) {
                    out.addAll(threaded(file, scans));
                }
            }
            return out;
        } finally {
            Files.deleteIfExists(file);
        }
    }

    /**
     * {@code replay_threaded_scans_per_s}: the same replay on the threaded runtime (every module on its
     * own thread, the system clock, ScanReplay at speed 0 with its shortest tick, 0.1 ms, so at most
     * 10,000 scans a second are offered), scans ObjectSensor processed per second of wall time, the
     * median of three after two warm-ups; and {@code replay_threaded_skipped_pct}, the share of the
     * offered scans ObjectSensor did not get to (it takes the latest scan, as it does from a laser, so
     * a detector slower than the offer skips scans rather than queueing them).
     */
    private static List<Figure> threaded(Path file, int scans) throws Exception {
        double[] rates = new double[WARMUPS + RUNS];
        double[] skipped = new double[WARMUPS + RUNS];
        for (int r = 0; r < rates.length; r++) {
            long[] result = replayThreaded(file);
            rates[r] = result[0] / (result[1] / 1e9);
            skipped[r] = 100.0 * (scans - result[0]) / scans;
        }
        double[] measured = Arrays.copyOfRange(rates, WARMUPS, rates.length);
        double[] skips = Arrays.copyOfRange(skipped, WARMUPS, skipped.length);
        Arrays.sort(measured);
        Arrays.sort(skips);
        return List.of(new Figure("replay_threaded_scans_per_s", measured[measured.length / 2], "scans/s"),
                new Figure("replay_threaded_skipped_pct", skips[skips.length / 2], "%"));
    }

    /** Replays the file on the threaded runtime; returns {scans ObjectSensor processed, wall nanoseconds}. */
    static long[] replayThreaded(Path file) throws Exception {
        List<ModuleSpec> specs = new ArrayList<>();
        for (IModule m : new IModule[] {new DCS(), new DfltExecutor(), new DfltArbiter(), new ScanReplay(),
                new ObjectSensor(), new ObjectAdvisor()}) {
            specs.add(new ModuleSpec(ModuleType.of(m).orElseThrow(), m.getClass().getSimpleName(), m, "bench",
                    Optional.empty()));
        }
        List<ConfigFile.ParameterLine> lines = List.of(
                new ConfigFile.ParameterLine(1, "ScanReplay.file", file.toString()),
                new ConfigFile.ParameterLine(2, "ScanReplay.speed", "0"),
                new ConfigFile.ParameterLine(3, "ScanReplay.tick_ms", "0.1"),
                new ConfigFile.ParameterLine(4, "control.rate_hz", "100"),
                new ConfigFile.ParameterLine(5, "status.period_s", "0"));
        SystemPlan plan = new SystemAssembler().planFor("bench", specs, lines);
        RobotSystem sys = new RobotSystem(plan, new ThreadScheduler());
        sys.provideActuator(Resource.DRIVE, DriveActuator.class, new IdleDrive());
        AtomicLong processed = new AtomicLong();
        sys.space().subscribe(MapVectors.KEY.name(), p -> processed.incrementAndGet());
        long t0 = System.nanoTime();
        sys.start();
        try {
            long deadline = t0 + TimeUnit.MINUTES.toNanos(5);
            while (sys.space().latest(ScanReplay.HEALTH).map(p -> p.value().connected()).orElse(true)) {
                if (System.nanoTime() > deadline) {
                    throw new IllegalStateException("the threaded replay did not finish within 5 minutes");
                }
                Thread.sleep(5);
            }
            long wall = System.nanoTime() - t0;
            // the last scans may still be in ObjectSensor's hands
            Thread.sleep(50);
            return new long[] {processed.get(), wall};
        } finally {
            sys.stop();
        }
    }

    /** Replays the whole file; returns the number of scans ObjectSensor processed. */
    static int replay(Path file) throws Exception {
        int[] processed = {0};
        try (TestSystem sys = TestSystem.builder().sensor(new ScanReplay())
                .parameter("ScanReplay.file", file.toString())
                .parameter("ScanReplay.speed", "0")
                .parameter("ScanReplay.tick_ms", "1")
                .parameter("control.rate_hz", "1000")
                .parameter("status.period_s", "0")
                .sensor(new ObjectSensor())
                .actuator(Resource.DRIVE, DriveActuator.class, new IdleDrive())
                .adviser(new ObjectAdvisor())
                .build()) {
            sys.space().subscribe(MapVectors.KEY.name(), p -> processed[0]++);
            while (sys.latest(ScanReplay.HEALTH).map(DeviceHealth::connected).orElse(true)) {
                sys.advance(Duration.ofMillis(100));
            }
        }
        return processed[0];
    }

    /**
     * Writes the benchmark's recording as {@code robot.jar --record} does: the posts (pose, then the
     * scan) through the flight recorder's {@link ChannelCatalogue} and the MCAP writer's defaults.
     */
    static void writeRecording(Path file, int scans, ChannelCatalogue.Encoding encoding) throws IOException {
        SyntheticCylinderWorld world = new SyntheticCylinderWorld(DetectorBenchmark.SEED);
        LaserSimulator laser = world.laser();
        Random noise = new Random(DetectorBenchmark.SEED);
        ChannelCatalogue catalogue = new ChannelCatalogue(ChannelCatalogue.Settings.DEFAULT.withEncoding(encoding),
                1_700_000_000_000_000_000L);
        try (McapWriter w = McapWriter.create(file, McapWriter.Options.DEFAULT.withProfile(catalogue.profile()))) {
            CatalogueWriter writer = new CatalogueWriter(w);
            long t = 1_000_000_000L;
            long seq = 0;
            SyntheticScene scene = null;
            for (int k = 0; k < scans; k++, t += 26_640_000L) {
                if (k % SCANS_PER_SCENE == 0) {
                    scene = world.next();
                }
                Pose2D pose = new Pose2D(20_000.0 * (k / SCANS_PER_SCENE), 0, 0);
                List<Post<?>> posts = List.of(new Post<>(Pose2D.ROBOT_POSE, pose, t, seq++, k, "P3ATSonar"),
                        new Post<>(LaserRangeScanData.KEY, laser.scan(scene.shapes(), noise, k, t), t, seq++, k,
                                "SickLMS200"));
                for (Post<?> p : posts) {
                    for (ChannelCatalogue.Message m : catalogue.translate(p)) {
                        writer.write(m);
                    }
                }
            }
        }
    }

    /** Accepts every command and goes nowhere (the replayed poses do not follow it). */
    private static final class IdleDrive implements DriveActuator {
        @Override
        public void setVelocity(double velocityMmS, double turnRateRadS) {
        }

        @Override
        public void stop() {
        }

        @Override
        public DriveLimits limits() {
            return new DriveLimits(700, 2.0);
        }
    }
}
