package edu.robotics;

import edu.robotics.detect.BreakpointRule;
import edu.robotics.detect.CylinderDetector;
import edu.robotics.detect.DetectorSettings;
import edu.robotics.detect.MotionCompensation;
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
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.pose.PoseHistory;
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
 *       in the robot's fixed frame when its pose at the scan's time is known, else in the laser frame;
 *       posted for every scan, empty when nothing was found. The fixed frame is the odometry's
 *       {@code world}, or the {@code map} when a localiser corrects the odometry ({@link PoseHistory}).
 *       Each beam is first moved to where the laser was at the scan's reference time (its middle beam),
 *       from the odometry interpolated at the beam's own measuring time ({@link MotionCompensation}),
 *       so a scan taken while turning is one rigid picture; the laser's place on the robot is the
 *       mount the scan carries ({@code lms200.mount}, {@code hokuyo.mount});</li>
 *   <li>{@link ScanFeatures} under {@code objects/features}: breakpoints, segments and the
 *       second-derivative image, for plots and debugging ({@code ObjectSensor.post_features}).</li>
 * </ul>
 * Scans posted faster than it runs are coalesced: the newest is processed, each scan at most once.
 * With a localiser, a scan is placed with the localiser's correction of that same scan ({@link #sense}).
 * The detector itself allocates nothing per scan; the posted values are new immutable objects.
 * Details and parameters: docs/object-detector.md.
 */
public final class ObjectSensor implements ISensor {
    /** A laser's place when neither the scan nor a (deprecated) parameter says: a P3AT's, 160 mm ahead. */
    private static final Pose2D DEFAULT_MOUNT = new Pose2D(160, 0, 0);

    private Key<LaserRangeScanData> scanKey;
    private CylinderDetector detector;
    private final ScanWorkspace workspace = new ScanWorkspace();
    private final MotionCompensation motion = new MotionCompensation();
    private double[] beamX = new double[0];
    private double[] beamY = new double[0];
    private double[] beamHeading = new double[0];
    private final double[] referencePose = new double[3];
    private Space space;
    private Logger log;
    private boolean postFeatures;
    private boolean compensateMotion;
    /** The mount given by the deprecated laser_* keys, which overrides the scans'; null when none is set. */
    private Pose2D mountOverride;
    private long poseMaxGapNanos;
    private long lastSequence = -1;
    /** A scan waiting for the localiser's result of it; null when none is. */
    private LaserRangeScanData waiting;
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
        p.real("laser_x_mm", DEFAULT_MOUNT.xMm(), -10_000, 10_000, "deprecated: set lms200.mount or hokuyo.mount,"
                + " which the scans carry; if set, overrides the scans' mount here: laser forward of the centre, mm");
        p.real("laser_y_mm", 0, -10_000, 10_000, "deprecated (see laser_x_mm): laser left of the centre, mm");
        p.real("laser_heading_deg", 0, -180, 180, "deprecated (see laser_x_mm): laser heading, degrees"
                + " counter-clockwise");
        p.integer("pose_max_gap_ms", 250, 0, 60_000, "how far outside the robot pose history a scan may lie and still"
                + " be placed in the world, ms");
        p.bool("motion_compensation", true, "move every beam to where the laser was at the scan's middle beam, from"
                + " the odometry at each beam's measuring time, before segmenting (false: the points as measured,"
                + " each object placed with the pose at its own middle beam)");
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
        compensateMotion = p.bool("motion_compensation");
        mountOverride = LaserMountAlias.read(p, "ObjectSensor", log);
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
        return SensorSchedule.onPost(scanKey, LocalisedPose.KEY);
    }

    /**
     * A new scan, or a localiser's result. Without a localiser every scan is processed when it comes. With
     * one (once it has posted), a scan waits for the localiser's result of that same scan and is placed
     * with its {@code map -> odom}: the newest correction is the previous scan's, and in a turn blocked
     * by an obstacle the odometry runs ahead of the robot by 20 degrees a second, which one scan's age
     * turns into 4 degrees, 25 cm at 3.5 m. A scan the localiser gives nothing for (it skipped it, or
     * reads another laser) is placed with the newest correction when the next scan comes: nothing is
     * dropped, it is one scan late.
     */
    @Override
    public void sense() {
        Optional<LocalisedPose> localised = space.latestValue(LocalisedPose.KEY);
        if (waiting != null && localised.isPresent() && isResultOf(localised.get(), waiting)) {
            LaserRangeScanData scan = waiting;
            waiting = null;
            process(scan, localised.get().mapToOdom());
        }
        Optional<Post<LaserRangeScanData>> latest = space.latest(scanKey);
        if (latest.isEmpty() || latest.get().sequence() == lastSequence) {
            return;
        }
        lastSequence = latest.get().sequence();
        LaserRangeScanData scan = latest.get().value();
        if (waiting != null) {
            LaserRangeScanData late = waiting;
            waiting = null;
            process(late, null);
        }
        if (localised.isEmpty()) {
            process(scan, null);
        } else if (isResultOf(localised.get(), scan)) {
            process(scan, localised.get().mapToOdom());
        } else {
            waiting = scan;
        }
    }

    /** Whether a localiser's result is of this scan: its counter and its reference time (the middle beam). */
    private static boolean isResultOf(LocalisedPose result, LaserRangeScanData scan) {
        return result.scanCounter() == scan.scanCounter() && result.timeNanos() == scan.middleTimeNanos();
    }

    /** Detects and posts; {@code correction} is the localiser's for this scan, null for the newest there is. */
    private void process(LaserRangeScanData scan, Pose2D correction) {
        PoseHistory poses = PoseHistory.of(space);
        if (correction != null) {
            poses = poses.withCorrection(correction);
        }
        Pose2D mount = mountOverride != null ? mountOverride : scan.mount().orElse(DEFAULT_MOUNT);
        long reference = scan.middleTimeNanos();
        boolean placed = poses.odometryAt(reference, poseMaxGapNanos, referencePose);
        boolean compensated = placed && compensateMotion && prepareMotion(scan, poses, mount, reference);
        try {
            detector.detect(scan, workspace, compensated ? motion : null);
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
        space.post(MapVectors.KEY, vectors(scan, poses, mount, placed, compensated));
    }

    /**
     * The laser's pose at every beam's measuring time relative to its pose at the reference time, from
     * the odometry ({@code poses}) and the mount. False when the scan does not move: all beams share one
     * time, or the odometry did not change across them (nothing to do).
     */
    private boolean prepareMotion(LaserRangeScanData scan, PoseHistory poses, Pose2D mount, long reference) {
        int n = scan.count();
        if (n == 0 || scan.timeIncrementNanos() == 0 && scan.interlaceOffsetNanos() == 0) {
            return false;
        }
        if (beamX.length < n) {
            beamX = new double[n];
            beamY = new double[n];
            beamHeading = new double[n];
        }
        if (!poses.beamMotion(scan, mount, reference, poseMaxGapNanos, beamX, beamY, beamHeading)) {
            return false;
        }
        motion.begin(n);
        for (int i = 0; i < n; i++) {
            motion.set(i, beamX[i], beamY[i], beamHeading[i]);
        }
        return true;
    }

    private MapVectors vectors(LaserRangeScanData scan, PoseHistory poses, Pose2D mount, boolean placed,
                               boolean compensated) {
        int count = workspace.objectCount();
        Pose2D scanPose = placed ? poses.correction().compose(
                new Pose2D(referencePose[0], referencePose[1], referencePose[2])) : null;
        reportPoseAvailability(count == 0 || placed);
        if (count == 0) {
            return new MapVectors(List.of(), scan.scanCounter(), scan.acquisitionNanos(), scanPose);
        }
        List<MapVector> vectors = new ArrayList<>(count);
        for (int k = 0; k < count; k++) {
            double sx = workspace.objectXM(k);
            double sy = workspace.objectYM(k);
            int first = workspace.objectFirstIndex(k);
            int last = workspace.objectLastIndex(k);
            // compensated: every point is in the laser frame at the reference time; else each object is placed
            // with the pose at the time of its own middle beam
            Pose2D pose = !placed ? null : compensated ? scanPose
                    : poses.at(readingTime(scan, (first + last) / 2.0), poseMaxGapNanos);
            String frame = scan.frameId();
            double x = sx;
            double y = sy;
            if (pose != null) {
                frame = poses.frameId();
                Pose2D laser = pose.compose(mount);
                double c = Math.cos(laser.headingRad());
                double s = Math.sin(laser.headingRad());
                x = laser.xMm() / 1000 + c * sx - s * sy;
                y = laser.yMm() / 1000 + s * sx + c * sy;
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
            log.warn("no robot pose within {} ms of the scan time: posting laser-frame object vectors",
                    poseMaxGapNanos / 1_000_000);
        } else if (available && reportedNoPose) {
            reportedNoPose = false;
            log.info("robot pose available again: posting world-frame object vectors");
        }
    }

    @Override
    public void deactivate() {
        log.info("processed {} scans, found {} objects", scans, objects);
    }
}
