package edu.robotics.bench;

import edu.robotics.arcos.Command;
import edu.robotics.bench.devices.BenchLms200;
import edu.robotics.bench.devices.BenchP3at;
import edu.robotics.bench.devices.DeviceEnd;
import edu.robotics.bench.devices.PtyDeviceEnd;
import edu.robotics.bench.devices.TcpDeviceEnd;
import edu.robotics.detect.synthetic.SyntheticCylinderWorld;
import edu.robotics.detect.synthetic.SyntheticScene;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import edu.robotics.io.ByteLink;
import edu.robotics.io.ByteLinks;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;

/**
 * End-to-end latencies through the real drivers and the real runtime, with the devices played by
 * in-process fakes ({@code edu.robotics.bench.devices}) on loopback TCP and on a Linux
 * pseudo-terminal, so both ends of every latency are read from this process's
 * {@code System.nanoTime}:
 *
 * <ul>
 *   <li>{@code latency_link_only_*}: the baseline, the platform's share: the same telegrams through the
 *       same kind of link to a bare reader thread (no driver, no framework).</li>
 *   <li>{@code latency_telegram_to_mapvector_*}: the fake LMS200 writes a B0h telegram (361 beams,
 *       a scene of the detector's synthetic benchmark world) to the moment {@code ObjectSensor}
 *       posts that scan's {@code MapVectors}: the link, the driver loop and telegram parser, the
 *       hand-over to {@code SickLMS200}'s strand, the post, {@code ObjectSensor}'s strand and the
 *       detector. One telegram at a time, at the scanner's 75 Hz pace.</li>
 *   <li>{@code latency_scan_to_command_*}: with {@code RandomWalkAdviser} on a forward leg, a scan
 *       that shows an obstacle 400 mm ahead, to the first VEL/RVEL/STOP the fake P3AT reads that
 *       ends the forward motion: the laser path, the wait for the next control cycle (the wanderer
 *       watches only the bumpers, so it looks at the laser at the loop's rate), the cycle (adviser,
 *       arbiter, executor), the drive task, and the P3AT driver's writer. The scan comes at a random
 *       moment of the control period, as an obstacle would.</li>
 *   <li>{@code latency_bumper_to_stop_*}: during a forward leg, a SIP with a front bumper bit, to the
 *       first command that ends the forward motion (the wanderer backs away: VEL &lt;= 0 or STOP).</li>
 * </ul>
 *
 * Each figure is printed per transport ({@code _on_tcp}, {@code _on_pty}); the pty ones are skipped,
 * with a message, where no pty can be made (not Linux, or JNA cannot load the C library).
 */
public final class LatencyFigures implements FigureSource {
    /** The LMS200's rotation: 75 scans per second. */
    private static final long SCAN_PERIOD_NANOS = 13_320_000L;
    private static final int BEAMS = 361;
    private static final int FAR_MM = 3000;
    private static final int OBSTACLE_MM = 400;
    private static final int FRONT_BUMPER_SEGMENT_0 = 1 << 9;
    /** The control loop's period at the default {@code control.rate_hz} of 10. */
    private static final int CONTROL_PERIOD_MS = 100;

    private final PrintStream progress;

    public LatencyFigures() {
        this(System.err);
    }

    LatencyFigures(PrintStream progress) {
        this.progress = progress;
    }

    @Override
    public String name() {
        return "latency";
    }

    @Override
    public List<Figure> measure(boolean quick) throws Exception {
        List<Figure> out = new ArrayList<>();
        int telegrams = quick ? 150 : 1500;
        int reactions = quick ? 8 : 60;
        int bumps = quick ? 4 : 30;
        out.addAll(measureOn("tcp", TcpDeviceEnd::new, telegrams, reactions, bumps));
        String noPty = PtyDeviceEnd.unavailableReason();
        if (noPty != null) {
            progress.println("bench: latency on a pty skipped: " + noPty);
        } else {
            out.addAll(measureOn("pty", PtyDeviceEnd::new, telegrams, reactions, bumps));
        }
        return out;
    }

    /** Makes the device's end of a link. */
    @FunctionalInterface
    interface Transport {
        DeviceEnd open() throws IOException;
    }

    /** The figures of one transport ({@code "tcp"}, {@code "pty"}), from these many samples. */
    List<Figure> measureOn(String transport, Transport ends, int telegrams, int reactions, int bumps)
            throws Exception {
        List<Figure> out = new ArrayList<>();
        String suffix = "_on_" + transport;
        long[] link = linkOnly(ends, telegrams);
        Percentiles l = new Percentiles(link, link.length);
        out.add(new Figure("latency_link_only_p50_ms" + suffix, l.at(50) / 1e6, "ms"));
        out.add(new Figure("latency_link_only_p99_ms" + suffix, l.at(99) / 1e6, "ms"));
        long[] t = telegramToMapVectors(ends, telegrams);
        Percentiles p = new Percentiles(t, t.length);
        out.add(new Figure("latency_telegram_to_mapvector_p50_ms" + suffix, p.at(50) / 1e6, "ms"));
        out.add(new Figure("latency_telegram_to_mapvector_p99_ms" + suffix, p.at(99) / 1e6, "ms"));
        Reactions r = reactions(ends, reactions, bumps);
        Percentiles s = new Percentiles(r.scan, r.scan.length);
        out.add(new Figure("latency_scan_to_command_p50_ms" + suffix, s.at(50) / 1e6, "ms"));
        out.add(new Figure("latency_scan_to_command_p99_ms" + suffix, s.at(99) / 1e6, "ms"));
        Percentiles b = new Percentiles(r.bump, r.bump.length);
        out.add(new Figure("latency_bumper_to_stop_p50_ms" + suffix, b.at(50) / 1e6, "ms"));
        out.add(new Figure("latency_bumper_to_stop_p99_ms" + suffix, b.at(99) / 1e6, "ms"));
        return out;
    }

    // ------------------------------------------------------------------ the link alone

    /**
     * The platform's share, as a baseline: the same telegrams at the same pace through the same kind
     * of link ({@code ByteLinks.open}, as the driver opens it), to a bare thread that only counts
     * bytes: no driver, no framework. Nanoseconds from the last byte written to the read that
     * completed the telegram.
     */
    private static long[] linkOnly(Transport ends, int n) throws Exception {
        int warmup = Math.max(50, n / 10);
        byte[] telegram = BenchLms200.scanTelegram(Motion.CLEAR);
        BlockingQueue<Long> completed = new ArrayBlockingQueue<>(4);
        try (DeviceEnd end = ends.open(); ByteLink link = ByteLinks.open(end.endpoint(), 38400)) {
            byte[] probe = new byte[16];
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
            while (!end.connected() && System.nanoTime() < deadline) {
                end.read(probe, 10); // a TCP end accepts the connection here
            }
            Thread reader = new Thread(() -> {
                byte[] buf = new byte[4096];
                long got = 0;
                try {
                    while (!Thread.currentThread().isInterrupted()) {
                        int r = link.read(buf, 0, buf.length, Duration.ofMillis(200));
                        got += r;
                        if (r > 0 && got % telegram.length == 0) {
                            completed.offer(System.nanoTime());
                        }
                    }
                } catch (IOException e) {
                    // the link closed: the measurement is over
                }
            }, "bench-link-reader");
            reader.setDaemon(true);
            reader.start();
            long[] lat = new long[n];
            long next = System.nanoTime();
            for (int k = 0; k < warmup + n; k++) {
                waitUntil(next);
                end.write(telegram);
                long sent = System.nanoTime();
                next = sent + SCAN_PERIOD_NANOS;
                Long at = completed.poll(2, TimeUnit.SECONDS);
                if (at == null) {
                    throw new IllegalStateException("the bare reader did not get telegram " + k + " within 2 s");
                }
                if (k >= warmup) {
                    lat[k - warmup] = at - sent;
                }
            }
            reader.interrupt();
            return lat;
        }
    }

    // ------------------------------------------------------------------ telegram -> MapVectors

    /** Latencies in ns, after a tenth (at least 50) of warm-up telegrams. */
    private long[] telegramToMapVectors(Transport ends, int n) throws Exception {
        int warmup = Math.max(50, n / 10);
        int[][] scenes = sceneRanges(64);
        BlockingQueue<Long> posted = new ArrayBlockingQueue<>(4);
        try (BenchLms200 lms = new BenchLms200(ends.open());
             RobotSystem sys = system(String.join("\n",
                     "ICollaborationSpace=edu.robotics.DCS",
                     "ITaskExecutor=edu.robotics.DfltExecutor",
                     "IArbiter=edu.robotics.DfltArbiter",
                     "ISensor=edu.robotics.SickLMS200",
                     "ISensor=edu.robotics.ObjectSensor",
                     "lms200.port=" + lms.endpoint(),
                     "lms200.baud=38400",
                     "lms200.variant=180/0.5",
                     "status.period_s=0"))) {
            sys.space().subscribe(MapVectors.KEY.name(), post -> posted.offer(System.nanoTime()));
            sys.start();
            if (!lms.awaitStreaming(20_000)) {
                throw new IllegalStateException("the LMS200 driver did not start the stream on " + lms.endpoint());
            }
            long[] lat = new long[n];
            long next = System.nanoTime();
            for (int k = 0; k < warmup + n; k++) {
                waitUntil(next);
                posted.clear();
                long sent = lms.sendScan(scenes[k % scenes.length]);
                next = sent + SCAN_PERIOD_NANOS;
                Long at = posted.poll(2, TimeUnit.SECONDS);
                if (at == null) {
                    throw new IllegalStateException("no MapVectors within 2 s of telegram " + k);
                }
                if (k >= warmup) {
                    lat[k - warmup] = at - sent;
                }
            }
            return lat;
        }
    }

    /** Ranges of the first {@code count} scenes of the detector's benchmark world, as B0h values (mm). */
    private static int[][] sceneRanges(int count) {
        SyntheticCylinderWorld world = new SyntheticCylinderWorld(DetectorBenchmark.SEED);
        Random noise = new Random(DetectorBenchmark.SEED);
        int[][] out = new int[count][];
        for (int k = 0; k < count; k++) {
            SyntheticScene scene = world.next();
            LaserRangeScanData scan = world.laser().scan(scene.shapes(), noise, k, 0);
            int[] r = new int[scan.count()];
            for (int i = 0; i < r.length; i++) {
                // 8183 (1FF7h): no echo in the 8 m mode
                r[i] = scan.isValid(i) ? Math.min(scan.rangeMm(i), 8182) : 8183;
            }
            out[k] = r;
        }
        return out;
    }

    // ------------------------------------------------------------------ reactions on the base

    private record Reactions(long[] scan, long[] bump) {
    }

    private Reactions reactions(Transport ends, int scanSamples, int bumpSamples) throws Exception {
        try (BenchLms200 lms = new BenchLms200(ends.open());
             BenchP3at base = new BenchP3at(ends.open());
             RobotSystem sys = system(String.join("\n",
                     "ICollaborationSpace=edu.robotics.DCS",
                     "ITaskExecutor=edu.robotics.DfltExecutor",
                     "IArbiter=edu.robotics.DfltArbiter",
                     "IAdviser=edu.robotics.RandomWalkAdviser",
                     "ISensor=edu.robotics.P3ATSonar",
                     "ISensor=edu.robotics.P3ATBump",
                     "ISensor=edu.robotics.SickLMS200",
                     "lms200.port=" + lms.endpoint(),
                     "lms200.baud=38400",
                     "lms200.variant=180/0.5",
                     "p3at.port=" + base.endpoint(),
                     "RandomWalkAdviser.seed=18",
                     "RandomWalkAdviser.min_leg_s=0.5",
                     "RandomWalkAdviser.max_leg_s=0.5",
                     "RandomWalkAdviser.obstacle_mm=600",
                     "status.period_s=0"))) {
            sys.start();
            if (!lms.awaitStreaming(20_000)) {
                throw new IllegalStateException("the LMS200 driver did not start the stream on " + lms.endpoint());
            }
            Motion motion = new Motion(base, lms);
            // an obstacle appears at any moment of the control loop's period, not in step with it: each
            // sample waits a random part of the period after the forward leg began
            Random phase = new Random(18);
            long[] scan = new long[scanSamples];
            for (int k = 0; k < scanSamples; k++) {
                motion.awaitForwardLeg();
                motion.idle(phase.nextInt(CONTROL_PERIOD_MS));
                long sent = lms.sendScan(Motion.OBSTACLE);
                scan[k] = motion.awaitForwardEnd(sent) - sent;
            }
            long[] bump = new long[bumpSamples];
            for (int k = 0; k < bumpSamples; k++) {
                motion.awaitForwardLeg();
                motion.idle(phase.nextInt(CONTROL_PERIOD_MS));
                long sent = base.sendSip(FRONT_BUMPER_SEGMENT_0);
                bump[k] = motion.awaitForwardEnd(sent) - sent;
            }
            return new Reactions(scan, bump);
        }
    }

    /**
     * Follows the motion commands the fake base reads (the newest VEL and RVEL), keeping the laser's
     * scans coming at the scanner's pace while it waits: clear ones unless told otherwise.
     */
    private static final class Motion {
        static final int[] CLEAR = fill(FAR_MM, -1);
        static final int[] OBSTACLE = fill(FAR_MM, OBSTACLE_MM);

        private final BenchP3at base;
        private final BenchLms200 lms;
        private int vel;
        private int rvel;
        private long nextScan = System.nanoTime();

        Motion(BenchP3at base, BenchLms200 lms) {
            this.base = base;
            this.lms = lms;
        }

        /** A scan at FAR_MM everywhere, or with {@code frontMm} in the front 40 degrees. */
        static int[] fill(int farMm, int frontMm) {
            int[] r = new int[BEAMS];
            for (int i = 0; i < BEAMS; i++) {
                double deg = -90 + i * 0.5;
                r[i] = frontMm > 0 && Math.abs(deg) <= 20 ? frontMm : farMm;
            }
            return r;
        }

        /** Waits, sending clear scans, until a forward leg has just been commanded (VEL > 0, RVEL 0). */
        void awaitForwardLeg() throws Exception {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            while (!(vel > 0 && rvel == 0) || !drained()) {
                if (System.nanoTime() > deadline) {
                    throw new IllegalStateException("RandomWalkAdviser started no forward leg within 60 s (vel " + vel
                            + ", rvel " + rvel + ", base open " + base.open() + ")");
                }
                step(CLEAR, 5);
            }
        }

        /** Keeps clear scans coming for {@code ms}, following the commands. */
        void idle(long ms) throws Exception {
            long end = System.nanoTime() + ms * 1_000_000L;
            while (System.nanoTime() - end < 0) {
                step(CLEAR, 1);
            }
        }

        /** Whether no command is waiting (the forward command was the last one sent). */
        private boolean drained() throws InterruptedException {
            BenchP3at.Received r = base.nextCommand(0);
            if (r == null) {
                return true;
            }
            apply(r);
            return false;
        }

        /**
         * Waits for the first command after {@code since} that ends the forward motion (VEL &lt;= 0,
         * RVEL != 0, STOP), sending obstacle scans meanwhile (the robot still sees it); its read time.
         */
        long awaitForwardEnd(long since) throws Exception {
            long deadline = since + TimeUnit.SECONDS.toNanos(5);
            while (System.nanoTime() < deadline) {
                BenchP3at.Received r = base.nextCommand(1);
                if (r == null) {
                    sendDue(OBSTACLE);
                    continue;
                }
                apply(r);
                if (r.isMotion() && r.nanos() - since > 0 && !(vel > 0 && rvel == 0)) {
                    return r.nanos();
                }
            }
            throw new IllegalStateException("no reaction within 5 s (vel " + vel + ", rvel " + rvel + ")");
        }

        private void step(int[] scan, long waitMs) throws Exception {
            BenchP3at.Received r = base.nextCommand(waitMs);
            if (r != null) {
                apply(r);
            }
            sendDue(scan);
        }

        private void sendDue(int[] scan) throws IOException {
            if (System.nanoTime() - nextScan >= 0) {
                nextScan = lms.sendScan(scan) + SCAN_PERIOD_NANOS;
            }
        }

        private void apply(BenchP3at.Received r) {
            if (r.command().is(Command.VEL)) {
                vel = r.command().value();
            } else if (r.command().is(Command.RVEL)) {
                rvel = r.command().value();
            } else if (r.command().is(Command.STOP) || r.command().is(Command.ESTOP)) {
                vel = 0;
                rvel = 0;
            }
        }
    }

    // ------------------------------------------------------------------ helpers

    private static RobotSystem system(String config) throws Exception {
        ConfigFile file = ConfigFile.parse("latency-bench.conf", Path.of("."), config + "\n");
        return new RobotSystem(new SystemAssembler(LatencyFigures.class.getClassLoader()).assemble(file),
                new ThreadScheduler());
    }

    private static void waitUntil(long deadline) {
        long left;
        while ((left = deadline - System.nanoTime()) > 0) {
            LockSupport.parkNanos(left);
        }
    }
}
