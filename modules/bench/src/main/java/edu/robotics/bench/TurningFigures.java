package edu.robotics.bench;

import edu.robotics.ObjectSensor;
import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import edu.robotics.framework.testkit.world.MovingLaserSimulator.Cylinder;
import edu.robotics.framework.testkit.world.Worlds;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Random;

/**
 * How far from the truth ObjectSensor places cylinders seen while the robot turns in place at 0.5 rad/s
 * (exact odometry): the robot turns among five cylinders 2.5-4 m away; the base reports its pose every
 * 100 ms, measured 52 ms before it arrives (a SIP's wire time at 9600 Bd); the LMS200 (0.5 deg, two
 * interlaced rotations 13.32 ms apart, every beam cast at its own time, {@link MovingLaserSimulator})
 * delivers a scan every 213 ms, 200 ms after its first beam. ObjectSensor runs in the real runtime on a
 * manual clock.
 * <ul>
 *   <li>{@code detector_turning_error_median_cm}, {@code _p90_cm}: this release (poses stamped when the
 *       base measured them, every beam motion-compensated);</li>
 *   <li>{@code detector_turning_error_uncompensated_median_cm}, {@code _p90_cm}: the previous pipeline
 *       (poses stamped when they arrive, each object placed with the pose at its middle beam, no
 *       per-beam compensation), on the same scans.</li>
 * </ul>
 */
public final class TurningFigures implements FigureSource {
    private static final double RATE = 0.5;
    private static final long SIP_WIRE_NANOS = 52_000_000L;

    @Override
    public String name() {
        return "turning";
    }

    @Override
    public List<Figure> measure(boolean quick) throws Exception {
        long duration = quick ? 15_000_000_000L : 60_000_000_000L;
        double[] now = errors(true, duration);
        double[] before = errors(false, duration);
        return List.of(new Figure("detector_turning_error_median_cm", 100 * percentile(now, 50), "cm"),
                new Figure("detector_turning_error_p90_cm", 100 * percentile(now, 90), "cm"),
                new Figure("detector_turning_detections", now.length, "detections"),
                new Figure("detector_turning_error_uncompensated_median_cm", 100 * percentile(before, 50), "cm"),
                new Figure("detector_turning_error_uncompensated_p90_cm", 100 * percentile(before, 90), "cm"),
                new Figure("detector_turning_uncompensated_detections", before.length, "detections"));
    }

    /** Every detection's distance from the nearest true axis, m. */
    static double[] errors(boolean thisRelease, long duration) throws Exception {
        List<Cylinder> cylinders = List.of(new Cylinder(3, 0, 0.15), new Cylinder(0, 2.5, 0.12),
                new Cylinder(-3.5, 1, 0.2), new Cylinder(-1, -3.2, 0.15), new Cylinder(2.5, -2.5, 0.1));
        MovingLaserSimulator laser = new MovingLaserSimulator(cylinders, List.of(), Worlds.P3AT_LMS200, 0.005);
        Random noise = new Random(7);
        List<Double> errors = new ArrayList<>();
        try (TestSystem sys = TestSystem.builder().sensor(new ObjectSensor())
                .parameter("ObjectSensor.motion_compensation", Boolean.toString(thisRelease)).build()) {
            long start = sys.clock().nanos();
            List<long[]> events = new ArrayList<>(); // {due, kind (0 pose, 1 scan), measured}
            for (long t = 0; t < duration + 500_000_000L; t += 100_000_000L) {
                events.add(new long[] {t + SIP_WIRE_NANOS, 0, t});
            }
            for (long t = 300_000_000L; t < duration; t += 213_120_000L) {
                events.add(new long[] {t + 200_000_000L, 1, t});
            }
            events.sort(Comparator.comparingLong(e -> e[0]));
            long counter = 0;
            for (long[] e : events) {
                long due = start + e[0];
                if (due > sys.clock().nanos()) {
                    sys.advance(Duration.ofNanos(due - sys.clock().nanos()));
                }
                if (e[1] == 0) {
                    Pose2D p = new Pose2D(0, 0, RATE * e[2] / 1e9);
                    sys.post(Pose2D.ROBOT_POSE, p);
                    if (thisRelease) {
                        sys.post(BaseState.KEY, new BaseState(p, 0, RATE, 13, false, false, true, start + e[2]));
                    }
                    continue;
                }
                LaserRangeScanData s = laser.scan(t -> new Pose2D(0, 0, RATE * (t - start) / 1e9), start + e[2],
                        counter++, noise);
                sys.post(LaserRangeScanData.KEY, s);
                MapVectors v = sys.latest(MapVectors.KEY).orElse(null);
                if (v == null || v.scanCounter() != s.scanCounter()) {
                    continue;
                }
                for (MapVector o : v.vectors()) {
                    double best = Double.POSITIVE_INFINITY;
                    for (Cylinder c : cylinders) {
                        best = Math.min(best, Math.hypot(o.xM() - c.x(), o.yM() - c.y()));
                    }
                    errors.add(best);
                }
            }
        }
        return errors.stream().mapToDouble(Double::doubleValue).toArray();
    }

    private static double percentile(double[] values, double p) {
        if (values.length == 0) {
            return Double.NaN;
        }
        double[] s = values.clone();
        Arrays.sort(s);
        return s[Math.max(0, Math.min(s.length - 1, (int) Math.ceil(p / 100 * s.length) - 1))];
    }
}
