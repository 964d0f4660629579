package edu.robotics;

import edu.robotics.detect.BreakpointRule;
import edu.robotics.detect.CylinderDetector;
import edu.robotics.detect.DetectorSettings;
import edu.robotics.detect.PoseAtTime;
import edu.robotics.detect.RangeAccuracy;
import edu.robotics.detect.ScanFeatures;
import edu.robotics.detect.ScanWorkspace;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.slf4j.Logger;

/**
 * The paper's laser object detector as a passive virtual sensor: whenever a laser scan is posted
 * ({@code ObjectSensor.scan_key}, default {@code laser/scan}) it runs the cylinder detector
 * ({@link CylinderDetector}: second derivative, adaptive breakpoints, segments, circle fits) and
 * posts
 * <ul>
 *   <li>{@link MapVectors} under {@code objects/vectors}: every cylinder's fitted centre and radius,
 *       in the world frame when the robot pose at the scan's time is known ({@code robot/pose}
 *       interpolated to the time the object's beams were measured, composed with the laser mounting
 *       offset), else in the laser frame; posted for every scan, empty when nothing was found;</li>
 *   <li>{@link ScanFeatures} under {@code objects/features}: breakpoints, segments and the
 *       second-derivative image, for plots and debugging ({@code ObjectSensor.post_features}).</li>
 * </ul>
 * Scans posted faster than it runs are coalesced: the newest is processed, each scan at most once.
 * The detector itself allocates nothing per scan; the posted values are new immutable objects.
 * Details and parameters: docs/object-detector.md.
 */
public final class ObjectSensor implements ISensor {

    private Key<LaserRangeScanData> scanKey;
    private CylinderDetector detector;
    private final ScanWorkspace workspace = new ScanWorkspace();
    private Space space;
    private Logger log;
    private boolean postFeatures;
    private double laserXMm;
    private double laserYMm;
    private double laserHeadingRad;
    private long poseMaxGapNanos;
    private long lastSequence = -1;
    private double refusedStepRad = Double.NaN;
    private boolean reportedNoPose;
    private long scans;
    private Parameters parameters;
    private long objects;

    /** Cheap: everything is set up in {@link #configure}. */
    public ObjectSensor() {
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        p.string("scan_key", LaserRangeScanData.KEY.name(), "space key of the laser scans to read");
        p.realAbove("lambda_deg", 10, 0, 89, "worst-case incidence angle lambda of the adaptive breakpoint detector,"
                + " degrees; must exceed the scan's angular step").live();
        p.choice("breakpoints", BreakpointRule.EUCLIDEAN.configName(),
                List.of(BreakpointRule.EUCLIDEAN.configName(), BreakpointRule.SECOND_DERIVATIVE.configName()),
                "breakpoint test: euclidean (Borges-Aldon, distance of consecutive points) or second_derivative"
                        + " (the paper's: |r[i] + r[i-2] - 2 r[i-1]| against the same adaptive threshold, i-1 recorded)");
        p.choice("range_accuracy", "auto", List.of("auto", "lms200_mm", "lms200_cm", "urg_04lx"),
                "range noise model from the device's datasheet; auto chooses it from the scan's maximum range"
                        + " (5 mm for devices it does not know)");
        p.optionalReal("sigma_r_m", 0, 0.5, "a constant range noise sigma_r (1 sigma), metres, instead of the"
                + " datasheet model");
        p.integer("bridge_beams", DetectorSettings.DEFAULT_BRIDGE_BEAMS, 0, DetectorSettings.MAX_BRIDGE_BEAMS,
                "consecutive missing or single-beam outlier readings a segment may bridge (0: every invalid reading"
                        + " breaks, no outlier repair, as in the paper)");
        p.integer("min_points", 4, 3, 10_000, "fewest usable readings on a cylinder");
        p.realAbove("min_radius_m", 0.05, 0, 10, "smallest cylinder radius reported, metres");
        p.realAbove("max_radius_m", 0.30, 0, 10, "largest cylinder radius reported, metres");
        p.optionalReal("radius_m", 0.001, 10, "known radius of every cylinder, metres: fit the centre only");
        p.optionalReal("max_residual_m", 0.0001, 1, "largest RMS distance of the points from the circle, metres"
                + " (default 3 sigma_r)");
        p.real("line_ratio", 2, 1, 1000, "how many times worse a straight-line fit must be than the circle fit");
        p.bool("accept_occluded", true, "report cylinders partly hidden by a closer object or the edge of the"
                + " field of view (flagged partly_hidden, with the fraction seen); false: drop them");
        p.real("min_visible_fraction", 0.5, 0, 1, "smallest fraction of a partly hidden cylinder's silhouette that"
                + " must be seen for it to be reported");
        p.real("laser_x_mm", 160, -10_000, 10_000, "laser position on the robot, forward of the centre, mm"
                + " (P3AT: 160)");
        p.real("laser_y_mm", 0, -10_000, 10_000, "laser position on the robot, left of the centre, mm");
        p.real("laser_heading_deg", 0, -180, 180, "laser heading on the robot, counter-clockwise, degrees");
        p.integer("pose_max_gap_ms", 250, 0, 60_000, "how far outside the robot/pose history a scan may lie and still"
                + " be placed in the world, ms");
        p.bool("post_features", true, "post breakpoints, segments and second derivative of every scan under"
                + " objects/features");
    }

    @Override
    public void configure(ModuleContext context) {
        Parameters p = context.parameters();
        parameters = p;
        scanKey = Key.of(p.string("scan_key"), LaserRangeScanData.class);
        detector = buildDetector(p);
        space = context.space();
        log = context.logger();
        postFeatures = p.bool("post_features");
        laserXMm = p.real("laser_x_mm");
        laserYMm = p.real("laser_y_mm");
        laserHeadingRad = Math.toRadians(p.real("laser_heading_deg"));
        poseMaxGapNanos = p.integer("pose_max_gap_ms") * 1_000_000L;
        log.info("detecting cylinders in {} with {}", scanKey.name(), detector.settings());
    }

    /** lambda_deg is live: the next scan is segmented with the new value. */
    @Override
    public void parametersChanged(java.util.Set<String> keys) {
        detector = buildDetector(parameters);
        refusedStepRad = Double.NaN;
        log.info("detector settings changed ({}): {}", String.join(", ", keys), detector.settings());
    }

    private static CylinderDetector buildDetector(Parameters p) {
        String accuracy = p.string("range_accuracy");
        DetectorSettings.Builder settings = DetectorSettings.builder()
                .lambdaDeg(p.real("lambda_deg"))
                .accuracy(accuracy.equals("auto") ? null : RangeAccuracy.named(accuracy))
                .breakpoints(BreakpointRule.parse(p.string("breakpoints")))
                .bridgeBeams((int) p.integer("bridge_beams"))
                .minPoints((int) p.integer("min_points"))
                .radiusBoundsM(p.real("min_radius_m"), p.real("max_radius_m"))
                .lineRatio(p.real("line_ratio"))
                .acceptOccluded(p.bool("accept_occluded"))
                .minVisibleFraction(p.real("min_visible_fraction"));
        p.optionalReal("sigma_r_m").ifPresent(settings::sigmaRM);
        p.optionalReal("radius_m").ifPresent(settings::fixedRadiusM);
        p.optionalReal("max_residual_m").ifPresent(settings::maxResidualM);
        try {
            return new CylinderDetector(settings.build());
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("ObjectSensor parameters (min_radius_m " + p.origin("min_radius_m")
                    + ", max_radius_m " + p.origin("max_radius_m") + "): " + e.getMessage(), e);
        }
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
        try {
            detector.detect(scan, workspace);
        } catch (IllegalArgumentException e) {
            if (scan.angleStepRad() != refusedStepRad) {
                refusedStepRad = scan.angleStepRad();
                log.error("cannot segment {} scans: {} (set ObjectSensor.lambda_deg above the step)",
                        scanKey.name(), e.getMessage());
            }
            return;
        }
        refusedStepRad = Double.NaN;
        scans++;
        objects += workspace.objectCount();
        if (postFeatures) {
            space.post(ScanFeatures.KEY, ScanFeatures.of(workspace));
        }
        space.post(MapVectors.KEY, vectors(scan));
    }

    private MapVectors vectors(LaserRangeScanData scan) {
        int count = workspace.objectCount();
        if (count == 0) {
            return new MapVectors(List.of(), scan.scanCounter(), scan.acquisitionNanos(), null);
        }
        List<Post<Pose2D>> poses = space.history(Pose2D.ROBOT_POSE);
        int n = scan.count();
        Pose2D scanPose = PoseAtTime.at(poses, readingTime(scan, (n - 1) / 2.0), poseMaxGapNanos);
        reportPoseAvailability(scanPose != null);
        List<MapVector> vectors = new ArrayList<>(count);
        for (int k = 0; k < count; k++) {
            double sx = workspace.objectXM(k);
            double sy = workspace.objectYM(k);
            int first = workspace.objectFirstIndex(k);
            int last = workspace.objectLastIndex(k);
            Pose2D pose = scanPose == null ? null
                    : PoseAtTime.at(poses, readingTime(scan, (first + last) / 2.0), poseMaxGapNanos);
            String frame = scan.frameId();
            double x = sx;
            double y = sy;
            if (pose != null) {
                frame = "world";
                double c = Math.cos(pose.headingRad());
                double s = Math.sin(pose.headingRad());
                double lx = pose.xMm() + c * laserXMm - s * laserYMm;
                double ly = pose.yMm() + s * laserXMm + c * laserYMm;
                double h = pose.headingRad() + laserHeadingRad;
                double ch = Math.cos(h);
                double sh = Math.sin(h);
                x = (lx + 1000 * (ch * sx - sh * sy)) / 1000;
                y = (ly + 1000 * (sh * sx + ch * sy)) / 1000;
            }
            vectors.add(new MapVector(frame, x, y, workspace.objectRadiusM(k), sx, sy, workspace.objectResidualM(k),
                    workspace.objectPoints(k), first, last, scan.scanCounter(), scan.acquisitionNanos(),
                    workspace.objectPartlyHidden(k), workspace.objectVisibleFraction(k)));
        }
        return new MapVectors(vectors, scan.scanCounter(), scan.acquisitionNanos(), scanPose);
    }

    /**
     * When a (possibly fractional) beam index was measured: the scan's acquisition time plus the
     * per-reading increment, plus half the interlace offset (interlaced halves straddle it).
     */
    private static long readingTime(LaserRangeScanData scan, double index) {
        return scan.acquisitionNanos() + Math.round(index * scan.timeIncrementNanos())
                + scan.interlaceOffsetNanos() / 2;
    }

    private void reportPoseAvailability(boolean available) {
        if (!available && !reportedNoPose) {
            reportedNoPose = true;
            log.warn("no {} within {} ms of the scan time: posting laser-frame object vectors",
                    Pose2D.ROBOT_POSE.name(), poseMaxGapNanos / 1_000_000);
        } else if (available && reportedNoPose) {
            reportedNoPose = false;
            log.info("{} available again: posting world-frame object vectors", Pose2D.ROBOT_POSE.name());
        }
    }

    @Override
    public void deactivate() {
        log.info("processed {} scans, found {} objects", scans, objects);
    }
}
