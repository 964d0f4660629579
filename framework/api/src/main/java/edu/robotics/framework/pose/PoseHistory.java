package edu.robotics.framework.pose;

import edu.robotics.framework.Post;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.Pose2D;
import java.util.List;

/**
 * The robot's pose at a given clock time, for placing what a sensor measured then: the odometry
 * interpolated between its samples, and, when a localiser runs, placed in the {@code map} frame with
 * the newest {@code map -> odom} correction ({@link LocalisedPose}). Without a localiser the frame is
 * the odometry's, called {@code world}, and the poses are the odometry's, as in the paper.
 *
 * <p>Samples and their times: the base's {@link BaseState} posts, stamped with when the base measured
 * them (the P3AT driver takes a SIP's wire time off its arrival), when there are any; otherwise the
 * {@code robot/pose} posts, stamped with their post time (a replay, a test). Between two samples the
 * pose is interpolated linearly (heading along the shorter arc); up to a caller's bound after the
 * newest it is extrapolated with the velocity of the last two; up to that bound before the oldest it is
 * the oldest. Beyond the bound there is no pose: an old pose on a moving robot misplaces what it
 * places.
 *
 * <p>A snapshot: {@link #of(Space)} copies the retained samples into arrays once, then every lookup is
 * allocation-free with {@link #odometryAt(long, long, double[])} (a detector asks for hundreds per
 * scan). Not thread-safe; cheap to make.
 */
public final class PoseHistory {
    /** The name of the odometry frame when no localiser corrects it (what the paper's system has). */
    public static final String WORLD_FRAME = "world";

    private final long[] times;
    private final double[] xs;
    private final double[] ys;
    private final double[] headings;
    private final int n;
    private final Pose2D correction;

    private PoseHistory(long[] times, double[] xs, double[] ys, double[] headings, int n, Pose2D correction) {
        this.times = times;
        this.xs = xs;
        this.ys = ys;
        this.headings = headings;
        this.n = n;
        this.correction = correction;
    }

    /** The pose history a module sees in the space now: odometry samples and the newest correction. */
    public static PoseHistory of(Space space) {
        Pose2D correction = space.latestValue(LocalisedPose.KEY).map(LocalisedPose::mapToOdom).orElse(null);
        List<Post<BaseState>> states = space.history(BaseState.KEY);
        if (!states.isEmpty()) {
            int n = states.size();
            long[] t = new long[n];
            double[] x = new double[n];
            double[] y = new double[n];
            double[] h = new double[n];
            int k = 0;
            for (Post<BaseState> p : states) {
                BaseState s = p.value();
                if (k > 0 && s.timeNanos() < t[k - 1]) {
                    continue; // a base that restarted its clock, or stamps out of order: keep time increasing
                }
                t[k] = s.timeNanos();
                x[k] = s.pose().xMm();
                y[k] = s.pose().yMm();
                h[k] = s.pose().headingRad();
                k++;
            }
            return new PoseHistory(t, x, y, h, k, correction);
        }
        List<Post<Pose2D>> poses = space.history(Pose2D.ROBOT_POSE);
        int n = poses.size();
        long[] t = new long[n];
        double[] x = new double[n];
        double[] y = new double[n];
        double[] h = new double[n];
        for (int k = 0; k < n; k++) {
            Post<Pose2D> p = poses.get(k);
            t[k] = p.timeNanos();
            x[k] = p.value().xMm();
            y[k] = p.value().yMm();
            h[k] = p.value().headingRad();
        }
        return new PoseHistory(t, x, y, h, n, correction);
    }

    /**
     * A history of given samples (tests, tools, a replay).
     *
     * @param times      sample times, non-decreasing
     * @param odometry   the odometric pose at each time
     * @param correction {@code map -> odom}, or null: no localiser
     */
    public static PoseHistory of(long[] times, Pose2D[] odometry, Pose2D correction) {
        int n = times.length;
        if (odometry.length != n) {
            throw new IllegalArgumentException(n + " times for " + odometry.length + " poses");
        }
        double[] x = new double[n];
        double[] y = new double[n];
        double[] h = new double[n];
        for (int k = 0; k < n; k++) {
            if (k > 0 && times[k] < times[k - 1]) {
                throw new IllegalArgumentException("sample times must not decrease: " + times[k - 1] + ", " + times[k]);
            }
            x[k] = odometry[k].xMm();
            y[k] = odometry[k].yMm();
            h[k] = odometry[k].headingRad();
        }
        return new PoseHistory(times.clone(), x, y, h, n, correction);
    }

    /**
     * The same odometry with another {@code map -> odom} correction: the one a localiser made of a given
     * scan, for placing that scan. The newest correction in the space can be a scan older or newer, and
     * while the odometry errs fast (a turn blocked by an obstacle: the wheels slip, the odometry turns,
     * the robot does not) a correction one scan old is degrees off.
     *
     * @param correction {@code map -> odom}, or null: the odometry's own frame
     */
    public PoseHistory withCorrection(Pose2D correction) {
        return new PoseHistory(times, xs, ys, headings, n, correction);
    }

    /**
     * The best pose of the robot now, for driving: the newest odometry sample, in the map frame when a
     * localiser runs. Reads only the newest posts (cheap enough for every control cycle).
     */
    public static java.util.Optional<Pose2D> current(Space space) {
        java.util.Optional<Pose2D> odometry = space.latestValue(Pose2D.ROBOT_POSE);
        if (odometry.isEmpty()) {
            return odometry;
        }
        return java.util.Optional.of(space.latestValue(LocalisedPose.KEY)
                .map(l -> l.mapToOdom().compose(odometry.get())).orElse(odometry.get()));
    }

    /** The name of the frame {@link #at} answers in: {@code map} when corrected, else {@code world}. */
    public String frameId() {
        return correction == null ? WORLD_FRAME : LocalisedPose.MAP_FRAME;
    }

    /** Whether a localiser's correction is applied. */
    public boolean localised() {
        return correction != null;
    }

    /** The {@code map -> odom} correction applied, the identity without a localiser. */
    public Pose2D correction() {
        return correction == null ? Pose2D.ORIGIN : correction;
    }

    /** Number of odometry samples. */
    public int size() {
        return n;
    }

    /** Time of the newest sample; {@link Long#MIN_VALUE} when there is none. */
    public long newestTimeNanos() {
        return n == 0 ? Long.MIN_VALUE : times[n - 1];
    }

    /**
     * The robot's pose at a time in {@link #frameId()}: odometry at that time, corrected.
     *
     * @param maxGapNanos how far outside the sampled interval (or across a hole in it) the answer may reach
     * @return the pose, or null when no sample is close enough in time
     */
    public Pose2D at(long timeNanos, long maxGapNanos) {
        Pose2D odometry = odometryAt(timeNanos, maxGapNanos);
        if (odometry == null || correction == null) {
            return odometry;
        }
        return correction.compose(odometry);
    }

    /** The odometric pose at a time, or null (see {@link #at}). */
    public Pose2D odometryAt(long timeNanos, long maxGapNanos) {
        double[] out = new double[3];
        return odometryAt(timeNanos, maxGapNanos, out) ? new Pose2D(out[0], out[1], out[2]) : null;
    }

    /**
     * The odometric pose at a time into {@code out} (x mm, y mm, heading rad, the heading not wrapped),
     * without allocating.
     *
     * @return false (and {@code out} untouched) when no sample is close enough in time
     */
    public boolean odometryAt(long timeNanos, long maxGapNanos, double[] out) {
        if (n == 0) {
            return false;
        }
        int last = n - 1;
        if (timeNanos >= times[last]) {
            long ahead = timeNanos - times[last];
            if (ahead > maxGapNanos) {
                return false;
            }
            if (ahead == 0 || n == 1) {
                return copy(last, out);
            }
            long span = times[last] - times[last - 1];
            if (span <= 0 || span > maxGapNanos) {
                return copy(last, out);
            }
            return blend(last - 1, last, 1.0 + (double) ahead / span, out);
        }
        if (timeNanos <= times[0]) {
            return times[0] - timeNanos <= maxGapNanos && copy(0, out);
        }
        int lo = 0;
        int hi = last;
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (times[mid] <= timeNanos) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        long span = times[hi] - times[lo];
        if (span <= 0) {
            return copy(hi, out);
        }
        if (span > 2 * maxGapNanos) {
            // a hole in the samples: the nearer end if it is close enough
            long toLo = timeNanos - times[lo];
            long toHi = times[hi] - timeNanos;
            if (Math.min(toLo, toHi) > maxGapNanos) {
                return false;
            }
            return copy(toLo <= toHi ? lo : hi, out);
        }
        return blend(lo, hi, (double) (timeNanos - times[lo]) / span, out);
    }

    /**
     * Where the laser was when each beam of a scan was measured, relative to where it was at a reference
     * time: for beam {@code i}, the pose of the laser at {@code scan.readingTimeNanos(i)} in the laser's
     * frame at {@code referenceNanos} ({@code xM[i]}, {@code yM[i]} in metres, {@code headingRad[i]}), from
     * the odometry and the laser's mount. This is what moves every beam of a scan taken while the robot
     * moves into one frame (motion compensation, "de-skewing"). A beam whose time lies outside the
     * history gets the reference pose (zero motion). Allocation-free.
     *
     * @param mount the laser on the robot ({@code base_link -> laser}, mm and rad)
     * @return false when there is no odometry at the reference time (the arrays are then untouched), or
     *         the robot did not move across the scan's beams (all zero)
     */
    public boolean beamMotion(LaserRangeScanData scan, Pose2D mount, long referenceNanos, long maxGapNanos,
                              double[] xM, double[] yM, double[] headingRad) {
        double[] ref = new double[3];
        if (!odometryAt(referenceNanos, maxGapNanos, ref)) {
            return false;
        }
        int n = scan.count();
        double mc = Math.cos(mount.headingRad());
        double ms = Math.sin(mount.headingRad());
        // the reference laser pose in the odometry frame
        double c0 = Math.cos(ref[2]);
        double s0 = Math.sin(ref[2]);
        double rx = ref[0] + c0 * mount.xMm() - s0 * mount.yMm();
        double ry = ref[1] + s0 * mount.xMm() + c0 * mount.yMm();
        double rh = ref[2] + mount.headingRad();
        double rc = Math.cos(rh);
        double rs = Math.sin(rh);
        boolean moved = false;
        double[] beam = new double[3];
        for (int i = 0; i < n; i++) {
            if (!odometryAt(scan.readingTimeNanos(i), maxGapNanos, beam)) {
                beam[0] = ref[0];
                beam[1] = ref[1];
                beam[2] = ref[2];
            }
            double c = Math.cos(beam[2]);
            double s = Math.sin(beam[2]);
            double wx = beam[0] + c * mount.xMm() - s * mount.yMm() - rx;
            double wy = beam[1] + s * mount.xMm() + c * mount.yMm() - ry;
            double lc = c * mc - s * ms;
            double ls = s * mc + c * ms;
            xM[i] = (rc * wx + rs * wy) / 1000;
            yM[i] = (-rs * wx + rc * wy) / 1000;
            headingRad[i] = Math.atan2(rc * ls - rs * lc, rc * lc + rs * ls);
            moved |= xM[i] != 0 || yM[i] != 0 || headingRad[i] != 0;
        }
        return moved;
    }

    private boolean copy(int k, double[] out) {
        out[0] = xs[k];
        out[1] = ys[k];
        out[2] = headings[k];
        return true;
    }

    private boolean blend(int a, int b, double t, double[] out) {
        out[0] = xs[a] + (xs[b] - xs[a]) * t;
        out[1] = ys[a] + (ys[b] - ys[a]) * t;
        out[2] = headings[a] + Pose2D.normalizeAngle(headings[b] - headings[a]) * t;
        return true;
    }
}
