package edu.robotics.localise;

import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.OccupancyGrid;
import edu.robotics.framework.data.Pose2D;

/**
 * The localiser without the framework: fed, scan by scan, the odometric pose at the scan's reference
 * time and the scan's points in the robot frame at that time (already motion-compensated), it keeps
 * the pose estimate in the map frame with its covariance, matches each scan against the local map
 * ({@link CorrelativeMatcher} on a {@link DistanceMap}) and adds the scan to the map when the robot has
 * moved far enough since the last one it added (a keyframe).
 *
 * <p>Each update: predict the pose from the odometry's motion since the last scan, its covariance grown
 * by the odometry error model; search a window of three standard deviations (bounded) around it; fuse
 * the match with the prediction (information form: a direction the scan says nothing about keeps the
 * prediction); classify the result. The map frame starts where the odometry frame did: the first scan
 * is placed at its odometric pose.
 *
 * <p>Units: the public side speaks {@link Pose2D} (mm, rad); the inside metres. Not thread-safe.
 */
public final class ScanLocaliser {

    /**
     * The localiser's parameters (docs/localiser.md has the reasoning for each default).
     *
     * @param resolutionM        fine map cell, m
     * @param mapSizeM           side of the local map's window, m
     * @param truncationM        the distance field's cap, m
     * @param pointSpacingM      points used for matching are at least this far apart along the scan, m
     * @param pointSigmaM        noise of one point's distance to the map, m
     * @param inlierDistanceM    a point this close to the map counts as matched, m
     * @param minWindowM         smallest half-width of the translational search, m
     * @param maxWindowM         largest, m
     * @param minWindowRad       smallest half-width of the angular search, rad
     * @param maxWindowRad       largest, rad
     * @param keyframeDistanceM  motion after which a scan is added to the map, m
     * @param keyframeHeadingRad turn after which a scan is added to the map, rad
     * @param distanceError      odometry distance error, fraction of the distance
     * @param turnError          odometry turn error, fraction of the turn
     * @param driftRadPerM       odometry heading drift, rad per m driven
     * @param degenerateSigmaM   a match whose weakest direction is less certain than this is DEGENERATE, m
     * @param minInliers         fewest matched points, as a fraction, for a match to count
     */
    public record Settings(double resolutionM, double mapSizeM, double truncationM, double pointSpacingM,
                           double pointSigmaM, double inlierDistanceM, double minWindowM, double maxWindowM,
                           double minWindowRad, double maxWindowRad, double keyframeDistanceM,
                           double keyframeHeadingRad, double distanceError, double turnError, double driftRadPerM,
                           double degenerateSigmaM, double minInliers) {
        /** The defaults (a P3AT with an LMS200 indoors). */
        public static final Settings DEFAULT = new Settings(0.02, 30, 0.2, 0.04, 0.03, 0.06, 0.1, 0.6,
                Math.toRadians(3), Math.toRadians(20), 0.1, Math.toRadians(5), 0.05, 0.15, Math.toRadians(2), 0.05,
                0.4);
    }

    private final Settings settings;
    private final DistanceMap map;
    private final CorrelativeMatcher matcher = new CorrelativeMatcher();
    private double[] matchX = new double[0];
    private double[] matchY = new double[0];
    private double[] mapX = new double[0];
    private double[] mapY = new double[0];
    private boolean[] joinedToPrevious = new boolean[0];
    private double[] tangentX = new double[0];
    private double[] tangentY = new double[0];

    private boolean started;
    /** The estimate: base in the map, m and rad, and its covariance. */
    private final double[] pose = new double[3];
    private double[] covariance = Matrix3.zero();
    private Pose2D lastOdometry;
    private final double[] keyframe = new double[3];
    private long keyframes;

    public ScanLocaliser(Settings settings) {
        this.settings = settings;
        this.map = new DistanceMap(settings.resolutionM(), settings.mapSizeM(), settings.truncationM(),
                settings.pointSigmaM());
    }

    public Settings settings() {
        return settings;
    }

    /** Scans added to the map so far. */
    public long keyframes() {
        return keyframes;
    }

    /**
     * One scan.
     *
     * @param timeNanos   the scan's reference time
     * @param scanCounter the scan's counter
     * @param odometry    the odometric pose at that time (mm, rad)
     * @param xs          the scan's points in the robot frame at that time, m
     * @param ys          the same, y
     * @param n           number of points
     * @return the estimate after this scan
     */
    public LocalisedPose update(long timeNanos, long scanCounter, Pose2D odometry, double[] xs, double[] ys, int n) {
        int m = decimate(xs, ys, n);
        if (!started) {
            started = true;
            pose[0] = odometry.xMm() / 1000;
            pose[1] = odometry.yMm() / 1000;
            pose[2] = odometry.headingRad();
            covariance = Matrix3.diagonal(1e-6, 1e-6, 1e-6);
            lastOdometry = odometry;
            addToMap(xs, ys, n);
            return result(timeNanos, scanCounter, odometry, LocalisedPose.Quality.INITIALISING, 1, m);
        }
        predict(odometry);
        lastOdometry = odometry;
        double[] priorInfo = Matrix3.inverse(covariance);
        if (priorInfo == null || m < 10) {
            return result(timeNanos, scanCounter, odometry, LocalisedPose.Quality.LOST, 0, m);
        }
        double sx = Math.sqrt(Math.max(covariance[0], covariance[4]));
        double window = clamp(3 * sx, settings.minWindowM(), settings.maxWindowM());
        double windowH = clamp(3 * Math.sqrt(covariance[8]), settings.minWindowRad(), settings.maxWindowRad());
        CorrelativeMatcher.Result r = matcher.match(map, matchX, matchY, m, pose.clone(), priorInfo, window, windowH,
                settings.pointSigmaM(), settings.inlierDistanceM());
        if (r.inliers() < settings.minInliers()) {
            return result(timeNanos, scanCounter, odometry, LocalisedPose.Quality.LOST, r.score(), m);
        }
        double[] posteriorCov = Matrix3.inverse(r.posteriorInformation());
        if (posteriorCov == null) {
            return result(timeNanos, scanCounter, odometry, LocalisedPose.Quality.LOST, r.score(), m);
        }
        double[] weak = Matrix3.weakestPositionInformation(r.dataInformation());
        boolean degenerate = weak[0] < 1 / (settings.degenerateSigmaM() * settings.degenerateSigmaM())
                || r.dataInformation()[8] <= 0;
        double[] predicted = pose.clone();
        double[] predictedCovariance = covariance;
        pose[0] = r.x();
        pose[1] = r.y();
        pose[2] = r.heading();
        covariance = Matrix3.symmetric(posteriorCov);
        if (degenerate) {
            // along the direction the scan cannot see (a corridor's length) the match is whatever the search
            // drifted to: keep the prediction there, and its uncertainty
            double ux = weak[1];
            double uy = weak[2];
            double along = (pose[0] - predicted[0]) * ux + (pose[1] - predicted[1]) * uy;
            pose[0] -= along * ux;
            pose[1] -= along * uy;
            double before = quadratic(predictedCovariance, ux, uy);
            double after = quadratic(covariance, ux, uy);
            double add = Math.max(0, before - after);
            covariance[0] += add * ux * ux;
            covariance[1] += add * ux * uy;
            covariance[3] += add * ux * uy;
            covariance[4] += add * uy * uy;
        }
        if (movedSinceKeyframe()) {
            addToMap(xs, ys, n);
        }
        return result(timeNanos, scanCounter, odometry,
                degenerate ? LocalisedPose.Quality.DEGENERATE : LocalisedPose.Quality.MATCHED, r.score(), m);
    }

    /** The local map (for the matcher's tests). */
    DistanceMap map() {
        return map;
    }

    /** The map as it is, for viewers. */
    public OccupancyGrid snapshot(long timeNanos, double cellM) {
        return map.snapshot(LocalisedPose.MAP_FRAME, timeNanos, cellM);
    }

    /** The estimate grows by the odometry's motion and error since the last scan (an EKF prediction). */
    private void predict(Pose2D odometry) {
        Pose2D u = lastOdometry.inverse().compose(odometry);
        double ux = u.xMm() / 1000;
        double uy = u.yMm() / 1000;
        double d = Math.hypot(ux, uy);
        double turn = Math.abs(u.headingRad());
        double c = Math.cos(pose[2]);
        double s = Math.sin(pose[2]);
        // the motion applied in the map
        pose[0] += c * ux - s * uy;
        pose[1] += s * ux + c * uy;
        pose[2] = CorrelativeMatcher.normalize(pose[2] + u.headingRad());
        double[] f = {1, 0, -(s * ux + c * uy), 0, 1, c * ux - s * uy, 0, 0, 1};
        double sd = settings.distanceError() * d + 0.002;
        double sh = settings.turnError() * turn + settings.driftRadPerM() * d + Math.toRadians(0.05);
        // the motion's noise, in the robot frame, turned into the map
        double[] q = {c * c * sd * sd + s * s * sd * sd, 0, 0, 0, s * s * sd * sd + c * c * sd * sd, 0, 0, 0, sh * sh};
        covariance = Matrix3.symmetric(Matrix3.add(Matrix3.multiply(Matrix3.multiply(f, covariance),
                Matrix3.transpose(f)), q));
    }

    private boolean movedSinceKeyframe() {
        double d = Math.hypot(pose[0] - keyframe[0], pose[1] - keyframe[1]);
        double h = Math.abs(CorrelativeMatcher.normalize(pose[2] - keyframe[2]));
        return d >= settings.keyframeDistanceM() || h >= settings.keyframeHeadingRad();
    }

    /**
     * Adds a scan to the map at the current estimate: its points, and between two consecutive points close
     * enough to lie on one surface, the surface itself (points one cell apart). A wall seen at a grazing
     * angle gets returns tens of centimetres apart; as dots, its distance field would have hollows between
     * them that pull a later scan's points along the wall (a corridor would seem to have features along
     * its length).
     */
    private void addToMap(double[] xs, double[] ys, int n) {
        double c = Math.cos(pose[2]);
        double s = Math.sin(pose[2]);
        double step = settings.resolutionM();
        int count = 0;
        for (int i = 0; i < n; i++) {
            double x = pose[0] + c * xs[i] - s * ys[i];
            double y = pose[1] + s * xs[i] + c * ys[i];
            boolean joined = false;
            if (i > 0) {
                double gap = Math.hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1]);
                double range = Math.hypot(xs[i], ys[i]);
                joined = gap <= Math.max(3 * step, Math.min(SURFACE_GAP_M, SURFACE_GAP_PER_M * range));
                if (joined && gap > step) {
                    int k = (int) Math.ceil(gap / step);
                    double px = mapX[count - 1];
                    double py = mapY[count - 1];
                    for (int j = 1; j < k; j++) {
                        count = put(count, px + (x - px) * j / k, py + (y - py) * j / k, true);
                    }
                }
            }
            count = put(count, x, y, joined);
        }
        // the surface's direction at every point: the chord between the joined points about 5 cm before and
        // after it (neighbouring returns can be 1 cm apart with 5 mm of noise: their chord points anywhere)
        if (tangentX.length < count) {
            tangentX = new double[mapX.length];
            tangentY = new double[mapX.length];
        }
        int keep = 0;
        for (int k = 0; k < count; k++) {
            int back = k;
            while (back > 0 && joinedToPrevious[back] && Math.hypot(mapX[k] - mapX[back - 1], mapY[k] - mapY[back - 1])
                    <= TANGENT_CHORD_M) {
                back--;
            }
            if (back > 0 && joinedToPrevious[back]) {
                back--;
            }
            int ahead = k;
            while (ahead + 1 < count && joinedToPrevious[ahead + 1]
                    && Math.hypot(mapX[ahead + 1] - mapX[k], mapY[ahead + 1] - mapY[k]) <= TANGENT_CHORD_M) {
                ahead++;
            }
            if (ahead + 1 < count && joinedToPrevious[ahead + 1]) {
                ahead++;
            }
            double dx = mapX[ahead] - mapX[back];
            double dy = mapY[ahead] - mapY[back];
            double len = Math.hypot(dx, dy);
            if (len < TANGENT_CHORD_M && Math.hypot(mapX[k] - pose[0], mapY[k] - pose[1]) > LONE_RETURN_RANGE_M) {
                // a lone return far away: a grazing wall's sparse returns, not a thing of its own; as a dot in
                // the map it would pull later scans along the wall
                continue;
            }
            mapX[keep] = mapX[k];
            mapY[keep] = mapY[k];
            joinedToPrevious[keep] = joinedToPrevious[k];
            tangentX[keep] = len >= TANGENT_CHORD_M ? dx / len : 0;
            tangentY[keep] = len >= TANGENT_CHORD_M ? dy / len : 0;
            keep++;
        }
        count = keep;
        map.follow(pose[0], pose[1]);
        map.insert(mapX, mapY, tangentX, tangentY, count, pose[0], pose[1]);
        keyframe[0] = pose[0];
        keyframe[1] = pose[1];
        keyframe[2] = pose[2];
        keyframes++;
    }

    /** The surface's direction at a return is taken over a chord this long, m. */
    private static final double TANGENT_CHORD_M = 0.05;
    /** Returns with no surface around them are mapped only this near (legs, posts), m. */
    private static final double LONE_RETURN_RANGE_M = 4.0;
    /** Farthest apart two consecutive returns may be and still be joined as one surface, m... */
    private static final double SURFACE_GAP_M = 0.3;
    /** ... and per metre of range (the beams' spread). */
    private static final double SURFACE_GAP_PER_M = 0.08;

    private int put(int count, double x, double y, boolean joined) {
        if (count == mapX.length) {
            mapX = java.util.Arrays.copyOf(mapX, Math.max(1024, 2 * count));
            mapY = java.util.Arrays.copyOf(mapY, mapX.length);
            joinedToPrevious = java.util.Arrays.copyOf(joinedToPrevious, mapX.length);
        }
        mapX[count] = x;
        mapY[count] = y;
        joinedToPrevious[count] = joined;
        return count + 1;
    }

    /** The points used for matching: along the scan, each at least the spacing from the previous one kept. */
    private int decimate(double[] xs, double[] ys, int n) {
        if (matchX.length < n) {
            matchX = new double[n];
            matchY = new double[n];
        }
        double spacing2 = settings.pointSpacingM() * settings.pointSpacingM();
        int m = 0;
        for (int i = 0; i < n; i++) {
            if (m > 0) {
                double dx = xs[i] - matchX[m - 1];
                double dy = ys[i] - matchY[m - 1];
                if (dx * dx + dy * dy < spacing2) {
                    continue;
                }
            }
            matchX[m] = xs[i];
            matchY[m] = ys[i];
            m++;
        }
        return m;
    }

    private LocalisedPose result(long timeNanos, long scanCounter, Pose2D odometry, LocalisedPose.Quality quality,
                                 double score, int points) {
        Pose2D mapPose = new Pose2D(pose[0] * 1000, pose[1] * 1000, pose[2]);
        Pose2D mapToOdom = mapPose.compose(odometry.inverse());
        double[] c = covariance;
        LocalisedPose.Covariance cov = new LocalisedPose.Covariance(c[0] * 1e6, c[1] * 1e6, c[4] * 1e6, c[2] * 1e3,
                c[5] * 1e3, c[8]);
        return new LocalisedPose(timeNanos, scanCounter, mapPose, odometry, mapToOdom, cov, quality,
                Math.max(0, Math.min(1, score)), points);
    }

    /** {@code u^T P u} for the position part of a covariance and a unit direction. */
    private static double quadratic(double[] p, double ux, double uy) {
        return p[0] * ux * ux + 2 * p[1] * ux * uy + p[4] * uy * uy;
    }

    private static double clamp(double v, double lo, double hi) {
        return Math.max(lo, Math.min(hi, v));
    }
}
