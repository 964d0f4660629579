package edu.robotics;

import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.OccupancyGrid;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.pose.Localiser;
import edu.robotics.framework.pose.PoseHistory;
import edu.robotics.localise.ScanLocaliser;
import java.util.EnumMap;
import java.util.Map;
import java.util.Optional;
import org.slf4j.Logger;

/**
 * The localiser, a passive sensor: it corrects the odometry by matching every laser scan against a
 * local map built from the scans before it (correlative scan matching, then a Gauss-Newton refinement on
 * the map's distance field; {@link ScanLocaliser}, docs/localiser.md), and posts the result under
 * {@code localiser/pose} ({@link LocalisedPose}: the robot in the {@code map} frame, the
 * {@code map -> odom} correction, the covariance and how good the match was) and, every
 * {@code map_period_s}, the map under {@code localiser/map} ({@link OccupancyGrid}). With it in a
 * configuration every module that asks {@link PoseHistory} (the detector, the approach behaviour, the
 * drive tasks) works in the map frame; without it they work on odometry, as in the paper.
 *
 * <p>Each scan's points are first moved to where the robot was at the scan's middle beam, from the
 * odometry at every beam's measuring time, and placed on the robot with the laser's mount the scan
 * carries ({@code lms200.mount}, {@code hokuyo.mount}). Odometry comes from the base's timed states
 * ({@code robot/state}) or {@code robot/pose}.
 */
public final class ScanMatcher implements Localiser {
    /** A laser's place when the scan does not carry one: a P3AT's, 160 mm ahead. */
    private static final Pose2D DEFAULT_MOUNT = new Pose2D(160, 0, 0);

    private Key<LaserRangeScanData> scanKey;
    private ScanLocaliser localiser;
    private Space space;
    private Logger log;
    private long poseMaxGapNanos;
    private double minRangeMm;
    private double maxRangeMm;
    private long mapPeriodNanos;
    private double mapCellM;
    private long lastMapNanos = Long.MIN_VALUE;
    private long lastSequence = -1;
    private boolean reportedNoOdometry;
    private LocalisedPose.Quality lastQuality;
    private final Map<LocalisedPose.Quality, Long> counts = new EnumMap<>(LocalisedPose.Quality.class);
    private double[] beamX = new double[0];
    private double[] beamY = new double[0];
    private double[] beamHeading = new double[0];
    private double[] pointX = new double[0];
    private double[] pointY = new double[0];

    /** Cheap: everything is set up in {@link #configure}. */
    public ScanMatcher() {
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        ScanLocaliser.Settings d = ScanLocaliser.Settings.DEFAULT;
        p.string("scan_key", LaserRangeScanData.KEY.name(), "space key of the laser scans to match");
        p.realAbove("resolution_m", d.resolutionM(), 0.005, 0.2, "cell of the local map, metres");
        p.realAbove("map_size_m", d.mapSizeM(), 4, 200, "side of the square window of the local map around the robot,"
                + " metres (it moves with the robot; what falls outside is kept and comes back)");
        p.realAbove("truncation_m", d.truncationM(), 0.05, 2, "the map's distance field is capped here, metres");
        p.realAbove("point_spacing_m", d.pointSpacingM(), 0, 1, "points matched are at least this far apart along the"
                + " scan, metres");
        p.realAbove("point_sigma_m", d.pointSigmaM(), 0, 1, "noise of one point's distance to the map, metres: how"
                + " much the scan counts against the odometry");
        p.realAbove("inlier_distance_m", d.inlierDistanceM(), 0, 1, "a point this close to the map counts as matched,"
                + " metres");
        p.realAbove("min_window_m", d.minWindowM(), 0, 5, "smallest half-width of the search around the prediction,"
                + " metres");
        p.realAbove("max_window_m", d.maxWindowM(), 0, 5, "largest half-width of the search, metres");
        p.realAbove("min_window_deg", Math.toDegrees(d.minWindowRad()), 0, 90, "smallest angular half-width of the"
                + " search, degrees");
        p.realAbove("max_window_deg", Math.toDegrees(d.maxWindowRad()), 0, 90, "largest angular half-width, degrees");
        p.realAbove("keyframe_distance_m", d.keyframeDistanceM(), 0, 10, "a scan is added to the map after the robot"
                + " moved this far since the last one added, metres");
        p.realAbove("keyframe_heading_deg", Math.toDegrees(d.keyframeHeadingRad()), 0, 180, "... or turned this much,"
                + " degrees");
        p.real("odom_distance_error", d.distanceError(), 0, 1, "odometry distance error the prediction allows, fraction"
                + " of the distance");
        p.real("odom_turn_error", d.turnError(), 0, 1, "odometry turn error the prediction allows, fraction of the"
                + " turn (skid steering: large)");
        p.real("odom_drift_deg_per_m", Math.toDegrees(d.driftRadPerM()), 0, 90, "odometry heading drift the prediction"
                + " allows, degrees per metre");
        p.realAbove("degenerate_sigma_m", d.degenerateSigmaM(), 0, 10, "a match leaving a direction less certain than"
                + " this is reported DEGENERATE (a corridor), metres");
        p.real("min_inliers", d.minInliers(), 0, 1, "fewest matched points, a fraction, for a match to count (else"
                + " LOST: odometry only)");
        p.real("min_range_m", 0.1, 0, 100, "nearer readings are not used, metres");
        p.realAbove("max_range_m", 8.0, 0, 100, "farther readings are not used, metres");
        p.integer("pose_max_gap_ms", 250, 0, 60_000, "how far outside the odometry history a scan may lie, ms");
        p.real("map_period_s", 2, 0, 3600, "seconds between posts of the map under localiser/map; 0: never");
        p.realAbove("map_post_resolution_m", 0.05, 0.005, 1, "cell of the posted map, metres");
    }

    @Override
    public void configure(ModuleContext context) {
        Parameters p = context.parameters();
        scanKey = Key.of(p.string("scan_key"), LaserRangeScanData.class);
        if (p.real("min_window_m") > p.real("max_window_m") || p.real("min_window_deg") > p.real("max_window_deg")) {
            throw new IllegalArgumentException("ScanMatcher: min_window_m/min_window_deg (" + p.origin("min_window_m")
                    + ", " + p.origin("min_window_deg") + ") must not exceed max_window_m/max_window_deg");
        }
        ScanLocaliser.Settings settings = new ScanLocaliser.Settings(p.real("resolution_m"), p.real("map_size_m"),
                p.real("truncation_m"), p.real("point_spacing_m"), p.real("point_sigma_m"), p.real("inlier_distance_m"),
                p.real("min_window_m"), p.real("max_window_m"), Math.toRadians(p.real("min_window_deg")),
                Math.toRadians(p.real("max_window_deg")), p.real("keyframe_distance_m"),
                Math.toRadians(p.real("keyframe_heading_deg")), p.real("odom_distance_error"),
                p.real("odom_turn_error"), Math.toRadians(p.real("odom_drift_deg_per_m")),
                p.real("degenerate_sigma_m"), p.real("min_inliers"));
        localiser = new ScanLocaliser(settings);
        space = context.space();
        log = context.logger();
        poseMaxGapNanos = p.integer("pose_max_gap_ms") * 1_000_000L;
        minRangeMm = p.real("min_range_m") * 1000;
        maxRangeMm = p.real("max_range_m") * 1000;
        mapPeriodNanos = Math.round(p.real("map_period_s") * 1e9);
        mapCellM = p.real("map_post_resolution_m");
        log.info("localising on {}: map cells {} m, window {}x{} m", scanKey.name(), settings.resolutionM(),
                settings.mapSizeM(), settings.mapSizeM());
    }

    @Override
    public SensorSchedule schedule() {
        return SensorSchedule.onPost(scanKey);
    }

    @Override
    public void sense() {
        Optional<Post<LaserRangeScanData>> latest = space.latest(scanKey);
        if (latest.isEmpty() || latest.get().sequence() == lastSequence) {
            return;
        }
        lastSequence = latest.get().sequence();
        LaserRangeScanData scan = latest.get().value();
        PoseHistory poses = PoseHistory.of(space);
        long reference = scan.middleTimeNanos();
        Pose2D odometry = poses.odometryAt(reference, poseMaxGapNanos);
        if (odometry == null) {
            if (!reportedNoOdometry) {
                reportedNoOdometry = true;
                log.warn("no odometry within {} ms of the scan time: not localising until it comes",
                        poseMaxGapNanos / 1_000_000);
            }
            return;
        }
        if (reportedNoOdometry) {
            reportedNoOdometry = false;
            log.info("odometry available again: localising");
        }
        int n = points(scan, poses, scan.mount().orElse(DEFAULT_MOUNT), reference);
        LocalisedPose result = localiser.update(reference, scan.scanCounter(), odometry, pointX, pointY, n);
        space.post(LocalisedPose.KEY, result);
        counts.merge(result.quality(), 1L, Long::sum);
        if (result.quality() != lastQuality) {
            if (result.quality() == LocalisedPose.Quality.LOST) {
                log.warn("scan {} did not match the map ({} points, score {}): following the odometry",
                        scan.scanCounter(), result.points(), String.format(java.util.Locale.ROOT, "%.2f",
                                result.matchScore()));
            } else if (lastQuality == LocalisedPose.Quality.LOST) {
                log.info("scan {} matched the map again ({})", scan.scanCounter(), result.quality());
            }
            lastQuality = result.quality();
        }
        long now = latest.get().timeNanos();
        if (mapPeriodNanos > 0 && (lastMapNanos == Long.MIN_VALUE || now - lastMapNanos >= mapPeriodNanos)) {
            lastMapNanos = now;
            space.post(OccupancyGrid.KEY, localiser.snapshot(now, mapCellM));
        }
    }

    /** The scan's usable points in the robot frame at the reference time, motion-compensated, in pointX/Y. */
    private int points(LaserRangeScanData scan, PoseHistory poses, Pose2D mount, long reference) {
        int count = scan.count();
        if (beamX.length < count) {
            beamX = new double[count];
            beamY = new double[count];
            beamHeading = new double[count];
            pointX = new double[count];
            pointY = new double[count];
        }
        boolean moved = (scan.timeIncrementNanos() != 0 || scan.interlaceOffsetNanos() != 0)
                && poses.beamMotion(scan, mount, reference, poseMaxGapNanos, beamX, beamY, beamHeading);
        double mc = Math.cos(mount.headingRad());
        double ms = Math.sin(mount.headingRad());
        double mx = mount.xMm() / 1000;
        double my = mount.yMm() / 1000;
        int n = 0;
        for (int i = 0; i < count; i++) {
            int r = scan.rangeMm(i);
            if (!scan.isValid(i) || r < minRangeMm || r > maxRangeMm || r >= scan.maxRangeMm()) {
                continue;
            }
            double a = scan.angleRad(i);
            double lx = r * Math.cos(a) / 1000;
            double ly = r * Math.sin(a) / 1000;
            if (moved) {
                double c = Math.cos(beamHeading[i]);
                double s = Math.sin(beamHeading[i]);
                double tx = beamX[i] + c * lx - s * ly;
                ly = beamY[i] + s * lx + c * ly;
                lx = tx;
            }
            pointX[n] = mx + mc * lx - ms * ly;
            pointY[n] = my + ms * lx + mc * ly;
            n++;
        }
        return n;
    }

    @Override
    public void deactivate() {
        log.info("localised {} scans ({}), {} added to the map", counts.values().stream().mapToLong(Long::longValue)
                .sum(), counts, localiser.keyframes());
    }
}
