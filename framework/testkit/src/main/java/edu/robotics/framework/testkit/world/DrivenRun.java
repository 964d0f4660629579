package edu.robotics.framework.testkit.world;

import edu.robotics.framework.data.Pose2D;
import java.util.List;
import java.util.Random;

/**
 * A robot driving a tour through waypoints, again and again, for a given time: straight legs at a
 * constant speed, turns in place at a constant rate between them; its true pose at any time, and
 * what a wheel odometry with given errors reports (integrated from the true motion with a distance
 * scale error, a turn error, a heading drift per metre and random noise, in its own frame that starts
 * at the origin, as ARCOS's does). For tests and benchmarks of localisation and motion compensation;
 * sampled every 5 ms and interpolated between. Immutable once built.
 */
public final class DrivenRun {
    private static final long STEP_NANOS = 5_000_000L;

    /**
     * The odometry's errors.
     *
     * @param scale       distances read {@code 1 + scale} times the true ones
     * @param turn        turns read {@code 1 + turn} times the true ones
     * @param driftRadPerM the heading creeps this much left per metre forward
     * @param noise       random error: sigma {@code noise * sqrt(d / 1 m)} m and rad per step of d metres or radians
     */
    public record OdometryErrors(double scale, double turn, double driftRadPerM, double noise) {
        /** Exact odometry. */
        public static final OdometryErrors NONE = new OdometryErrors(0, 0, 0, 0);
    }

    private final long[] times;
    private final double[][] truth;
    private final double[][] odometry;
    private final double travelled;

    /**
     * @param waypoints    the tour, world metres {x, y}; the robot starts at the first facing the second
     * @param speedMS      speed on the legs, m/s
     * @param turnRadS     turn rate in place, rad/s
     * @param durationNanos how long it drives
     * @param errors       the odometry's errors
     * @param seed         for the odometry noise
     */
    public DrivenRun(List<double[]> waypoints, double speedMS, double turnRadS, long durationNanos,
                     OdometryErrors errors, long seed) {
        int steps = (int) (durationNanos / STEP_NANOS) + 1;
        times = new long[steps];
        truth = new double[steps][];
        odometry = new double[steps][];
        Random noise = new Random(seed);
        double[] p0 = waypoints.get(0);
        double[] p1 = waypoints.get(1);
        double x = p0[0];
        double y = p0[1];
        double h = Math.atan2(p1[1] - p0[1], p1[0] - p0[0]);
        double ox = 0;
        double oy = 0;
        double oh = 0;
        int target = 1;
        double dt = STEP_NANOS / 1e9;
        double path = 0;
        for (int k = 0; k < steps; k++) {
            times[k] = k * STEP_NANOS;
            truth[k] = new double[] {x, y, h};
            odometry[k] = new double[] {ox, oy, oh};
            double[] goal = waypoints.get(target);
            double dx = goal[0] - x;
            double dy = goal[1] - y;
            double dist = Math.hypot(dx, dy);
            double err = Pose2D.normalizeAngle(Math.atan2(dy, dx) - h);
            double dd = 0;
            double dh = 0;
            if (dist < 1e-3) {
                target = (target + 1) % waypoints.size();
            } else if (Math.abs(err) > 1e-4) {
                dh = Math.copySign(Math.min(Math.abs(err), turnRadS * dt), err);
            } else {
                dd = Math.min(dist, speedMS * dt);
            }
            // the true motion
            x += dd * Math.cos(h);
            y += dd * Math.sin(h);
            h += dh;
            path += dd;
            // what the wheels report
            double rd = dd * (1 + errors.scale()) + errors.noise() * Math.sqrt(dd) * noise.nextGaussian();
            double rh = dh * (1 + errors.turn()) + errors.driftRadPerM() * dd
                    + errors.noise() * Math.sqrt(Math.abs(dh) + dd) * noise.nextGaussian();
            ox += rd * Math.cos(oh + rh / 2);
            oy += rd * Math.sin(oh + rh / 2);
            oh += rh;
        }
        travelled = path;
    }

    /** How long the run is, ns. */
    public long durationNanos() {
        return times[times.length - 1];
    }

    /** The true distance driven over the whole run, m. */
    public double travelledM() {
        return travelled;
    }

    /** The true pose at a time since the start (world, mm and rad). */
    public Pose2D truth(long nanos) {
        return at(truth, nanos);
    }

    /** The odometry at a time since the start (its own frame, starting at the origin; mm and rad). */
    public Pose2D odometry(long nanos) {
        return at(odometry, nanos);
    }

    /** The true start pose (world, mm and rad): where the odometry frame's origin lies. */
    public Pose2D start() {
        return truth(0);
    }

    private Pose2D at(double[][] track, long nanos) {
        long t = Math.max(0, Math.min(nanos, durationNanos()));
        int k = (int) Math.min(times.length - 2, t / STEP_NANOS);
        double f = (double) (t - times[k]) / STEP_NANOS;
        double[] a = track[k];
        double[] b = track[k + 1];
        return new Pose2D((a[0] + (b[0] - a[0]) * f) * 1000,
                (a[1] + (b[1] - a[1]) * f) * 1000, a[2] + Pose2D.normalizeAngle(b[2] - a[2]) * f);
    }
}
