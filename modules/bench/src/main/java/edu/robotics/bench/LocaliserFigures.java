package edu.robotics.bench;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.world.DrivenRun;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import edu.robotics.framework.testkit.world.Worlds;
import edu.robotics.localise.ScanLocaliser;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * The localiser's figures, on a synthetic run with a known truth (the emulator runs in real time only, so
 * a 10-minute run of it would take 10 minutes): a robot drives the test kit's IED-course tour
 * ({@link Worlds#course}, {@link Worlds#COURSE_TOUR}) at 0.3 m/s, turning in place at 0.5 rad/s, for ten
 * minutes; an LMS200 (361 beams, 5 mm noise) scans every 213 ms; the odometry errs as the emulator's
 * {@code p3at} profile does (0.75 % distance, 5 % turn, 0.5 deg/m drift, 1 % noise), or as the issue's
 * stress case (3 %, 10 %, 2 deg/m).
 * <ul>
 *   <li>{@code localiser_ms_per_scan} (median) and {@code localiser_ms_per_scan_p99}: wall time of
 *       {@link ScanLocaliser#update} per scan (prediction, the correlative search, the refinement, the
 *       fusion, and the map insertion of keyframes), timed one scan at a time after a warm-up run;</li>
 *   <li>{@code localiser_drift_pct}: the localised position's distance from the truth at the end, in per
 *       cent of the distance driven (and the odometry's own, {@code odometry_drift_pct}, for
 *       comparison); {@code localiser_drift_stress_pct} with the stress odometry.</li>
 * </ul>
 */
public final class LocaliserFigures implements FigureSource {
    private static final long SCAN_NANOS = 213_120_000L;

    @Override
    public String name() {
        return "localiser";
    }

    @Override
    public List<Figure> measure(boolean quick) {
        long duration = quick ? 60_000_000_000L : 600_000_000_000L;
        MovingLaserSimulator laser = Worlds.course(0.005);
        DrivenRun p3at = new DrivenRun(Worlds.COURSE_TOUR, 0.3, 0.5, duration,
                new DrivenRun.OdometryErrors(0.0075, 0.05, Math.toRadians(0.5), 0.01), 1);
        run(p3at, laser, null); // warm-up
        long[] times = new long[(int) (duration / SCAN_NANOS) + 2];
        double[] p3atErrors = run(p3at, laser, times);
        int n = (int) (duration / SCAN_NANOS) + 1;
        Percentiles ms = new Percentiles(times, n);
        DrivenRun stress = new DrivenRun(Worlds.COURSE_TOUR, 0.3, 0.5, duration,
                new DrivenRun.OdometryErrors(0.03, 0.10, Math.toRadians(2), 0.01), 2);
        double[] stressErrors = run(stress, laser, null);
        List<Figure> out = new ArrayList<>();
        out.add(new Figure("localiser_ms_per_scan", ms.at(50) / 1e6, "ms"));
        out.add(new Figure("localiser_ms_per_scan_p99", ms.at(99) / 1e6, "ms"));
        out.add(new Figure("localiser_drift_pct", 100 * p3atErrors[0] / p3at.travelledM(), "%"));
        out.add(new Figure("odometry_drift_pct", 100 * p3atErrors[1] / p3at.travelledM(), "%"));
        out.add(new Figure("localiser_drift_stress_pct", 100 * stressErrors[0] / stress.travelledM(), "%"));
        out.add(new Figure("localiser_run_m", p3at.travelledM(), "m"));
        return out;
    }

    /** Localises the whole run; {final localised error m, final odometry error m}; times each update if asked. */
    private static double[] run(DrivenRun run, MovingLaserSimulator laser, long[] times) {
        ScanLocaliser localiser = new ScanLocaliser(ScanLocaliser.Settings.DEFAULT);
        Random noise = new Random(3);
        double[] xs = new double[361];
        double[] ys = new double[361];
        LocalisedPose last = null;
        int k = 0;
        for (long t = 0; t <= run.durationNanos(); t += SCAN_NANOS) {
            Pose2D truth = run.truth(t);
            LaserRangeScanData scan = laser.scan(x -> truth, 0, k, noise);
            int n = 0;
            for (int i = 0; i < scan.count(); i++) {
                if (scan.isValid(i)) {
                    double r = scan.rangeMm(i);
                    double[] p = Worlds.P3AT_LMS200.transformPoint(r * Math.cos(scan.angleRad(i)),
                            r * Math.sin(scan.angleRad(i)));
                    xs[n] = p[0] / 1000;
                    ys[n] = p[1] / 1000;
                    n++;
                }
            }
            Pose2D odometry = run.odometry(t);
            long t0 = System.nanoTime();
            last = localiser.update(t, k, odometry, xs, ys, n);
            if (times != null) {
                times[k] = System.nanoTime() - t0;
            }
            k++;
        }
        Pose2D truth = run.truth(last.timeNanos());
        Pose2D localised = run.start().compose(last.mapPose());
        Pose2D odometry = run.start().compose(last.odomPose());
        return new double[] {Math.hypot(localised.xMm() - truth.xMm(), localised.yMm() - truth.yMm()) / 1000,
                Math.hypot(odometry.xMm() - truth.xMm(), odometry.yMm() - truth.yMm()) / 1000};
    }
}
