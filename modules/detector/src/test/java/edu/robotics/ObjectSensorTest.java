package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.detect.ScanFeatures;
import edu.robotics.detect.SegmentVerdict;
import edu.robotics.detect.synthetic.LaserSimulator;
import edu.robotics.detect.synthetic.Shape;
import edu.robotics.framework.Key;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import java.time.Duration;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** ObjectSensor in a whole system on a manual clock. */
class ObjectSensorTest {
    private static final LaserSimulator LASER = LaserSimulator.lms200(0);

    private TestSystem sys;

    private TestSystem start(String... parameters) throws Exception {
        TestSystem.Builder b = TestSystem.builder().sensor(new ObjectSensor());
        for (int i = 0; i < parameters.length; i += 2) {
            b.parameter(parameters[i], parameters[i + 1]);
        }
        sys = b.build();
        return sys;
    }

    @AfterEach
    void stop() {
        if (sys != null) {
            sys.close();
        }
    }

    /** A noise-free scan of shapes, acquired now. */
    private LaserRangeScanData scan(long counter, Shape... shapes) {
        return LASER.scan(List.of(shapes), new Random(0), counter, sys.clock().nanos());
    }

    private MapVectors vectors() {
        return sys.latest(MapVectors.KEY).orElseThrow();
    }

    @Test
    void cylinderIsPostedInTheWorldUsingThePoseAndTheLaserOffset() throws Exception {
        start();
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(1000, 2000, Math.PI / 2));

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)));

        MapVectors v = vectors();
        assertThat(v.scanCounter()).isEqualTo(1);
        assertThat(v.robotPose()).isEqualTo(new Pose2D(1000, 2000, Math.PI / 2));
        MapVector o = v.vectors().get(0);
        assertThat(o.isWorld()).isTrue();
        // robot at (1, 2) facing +y, laser 0.16 m ahead of the centre, cylinder 2 m ahead of the laser
        assertThat(o.xM()).isCloseTo(1.0, within(1e-3));
        assertThat(o.yM()).isCloseTo(4.16, within(1e-3));
        assertThat(o.radiusM()).isCloseTo(0.15, within(1e-3));
        assertThat(o.sensorXM()).isCloseTo(2.0, within(1e-3));
        assertThat(o.sensorYM()).isCloseTo(0.0, within(1e-3));
        assertThat(o.points()).isEqualTo(o.lastIndex() - o.firstIndex() + 1);
    }

    @Test
    void poseIsInterpolatedToTheScanTime() throws Exception {
        start();
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(0, 0, 0));
        sys.advance(Duration.ofMillis(50));
        LaserRangeScanData scan = scan(1, new Shape.Circle(2, 0, 0.15));
        sys.advance(Duration.ofMillis(50));
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(100, 0, 0));

        sys.post(LaserRangeScanData.KEY, scan);

        // acquired half-way between the poses: the robot was at x = 50 mm
        assertThat(vectors().vectors().get(0).xM()).isCloseTo(0.05 + 0.16 + 2.0, within(1e-3));
    }

    @Test
    void laserMountingIsConfigurable() throws Exception {
        start("ObjectSensor.laser_x_mm", "0", "ObjectSensor.laser_heading_deg", "90");
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(0, 0, 0));

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)));

        MapVector o = vectors().vectors().get(0);
        assertThat(o.xM()).isCloseTo(0, within(1e-3));
        assertThat(o.yM()).isCloseTo(2, within(1e-3));
    }

    @Test
    void withoutAPoseVectorsAreInTheLaserFrame() throws Exception {
        start();

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(3, 1, 0.2)));

        MapVectors v = vectors();
        assertThat(v.robotPose()).isNull();
        MapVector o = v.vectors().get(0);
        assertThat(o.isWorld()).isFalse();
        assertThat(o.frameId()).isEqualTo("laser");
        assertThat(o.xM()).isCloseTo(3, within(1e-3));
        assertThat(o.yM()).isCloseTo(1, within(1e-3));
    }

    @Test
    void stalePoseIsNotUsed() throws Exception {
        start();
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(5000, 0, 0));
        sys.advance(Duration.ofSeconds(2));

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(3, 1, 0.2)));

        assertThat(vectors().vectors().get(0).isWorld()).isFalse();
    }

    @Test
    void scanWithoutObjectsPostsEmptyVectorsAndItsFeatures() throws Exception {
        start();

        sys.post(LaserRangeScanData.KEY, scan(4, new Shape.Wall(3, -5, 3, 5)));

        assertThat(vectors().vectors()).isEmpty();
        assertThat(vectors().scanCounter()).isEqualTo(4);
        ScanFeatures f = sys.latest(ScanFeatures.KEY).orElseThrow();
        assertThat(f.scanCounter()).isEqualTo(4);
        assertThat(f.readingCount()).isEqualTo(361);
        assertThat(f.segmentCount()).isEqualTo(1);
        assertThat(f.segmentVerdict(0)).isEqualTo(SegmentVerdict.CHORD_OUT_OF_RANGE);
    }

    @Test
    void featuresCarryTheBreakpointsAndSecondDerivative() throws Exception {
        start();

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15), new Shape.Wall(4, -8, 4, 8)));

        ScanFeatures f = sys.latest(ScanFeatures.KEY).orElseThrow();
        // the wall's ends (beyond 8.183 m the readings are invalid) and both sides of both jumps
        assertThat(f.breakpoints()).containsExactly(59, 171, 172, 188, 189, 301);
        // the wall-to-cylinder jump (4 m to 2 m): spikes of about -2 m and +2 m on its two sides
        assertThat(f.secondDerivativeM(171)).isLessThan(-1.5);
        assertThat(f.secondDerivativeM(172)).isGreaterThan(1.5);
        assertThat(f.secondDerivativeM(58)).isNaN();
    }

    @Test
    void featuresCanBeSwitchedOff() throws Exception {
        start("ObjectSensor.post_features", "false");

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)));

        assertThat(sys.latest(ScanFeatures.KEY)).isEmpty();
        assertThat(vectors().vectors()).hasSize(1);
    }

    @Test
    void scanKeyIsConfigurable() throws Exception {
        start("ObjectSensor.scan_key", "laser/front");
        Key<LaserRangeScanData> front = Key.of("laser/front", LaserRangeScanData.class);

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)));
        assertThat(sys.latest(MapVectors.KEY)).isEmpty();
        sys.post(front, scan(2, new Shape.Circle(2, 0, 0.15)));

        assertThat(vectors().scanCounter()).isEqualTo(2);
    }

    @Test
    void lambdaNotAboveTheScanStepPostsNothingAndKeepsRunning() throws Exception {
        start("ObjectSensor.lambda_deg", "0.5");

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)));
        sys.advance(Duration.ofSeconds(1));

        assertThat(sys.latest(MapVectors.KEY)).isEmpty();
        assertThat(sys.module("ObjectSensor").state().name()).isEqualTo("ACTIVE");
    }

    @Test
    void partlyHiddenCylinderIsPostedWithItsVisibility() throws Exception {
        start();
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(0, 0, 0));

        // a 0.2 m cylinder at 2 m, its left part behind a 2 cm pole at 1 m; a second one in full view
        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.2),
                new Shape.Circle(1, Math.tan(Math.toRadians(2)), 0.02), new Shape.Circle(3, -1.5, 0.15)));

        List<MapVector> v = vectors().vectors();
        MapVector hidden = v.stream().filter(o -> Math.abs(o.sensorYM()) < 0.1).findFirst().orElseThrow();
        MapVector whole = v.stream().filter(o -> o.sensorYM() < -1).findFirst().orElseThrow();
        assertThat(hidden.partlyHidden()).isTrue();
        assertThat(hidden.visibleFraction()).isBetween(0.5, 0.8);
        assertThat(whole.partlyHidden()).isFalse();
        assertThat(whole.visibleFraction()).isGreaterThan(0.85);
    }

    @Test
    void partlyHiddenCylindersCanBeDropped() throws Exception {
        start("ObjectSensor.accept_occluded", "false");

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.2),
                new Shape.Circle(1, Math.tan(Math.toRadians(2)), 0.02)));

        assertThat(vectors().vectors()).isEmpty();
    }

    @Test
    void secondDerivativeBreakpointsFindTheCylinderToo() throws Exception {
        start("ObjectSensor.breakpoints", "second_derivative");

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0.3, 0.15), new Shape.Wall(4, -8, 4, 8)));

        MapVector o = vectors().vectors().get(0);
        assertThat(o.xM()).isCloseTo(2, within(1e-3));
        assertThat(o.yM()).isCloseTo(0.3, within(1e-3));
    }

    @Test
    void theDatasheetModelSplitsTheSameStep() throws Exception {
        start();

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Wall(2, -0.3, 2, 0), new Shape.Wall(2.15, 0, 2.15, 0.3)));

        assertThat(sys.latest(ScanFeatures.KEY).orElseThrow().segmentCount()).isEqualTo(2);
    }

    @Test
    void unknownBreakpointRuleIsRefusedAtStartUp() {
        assertThatThrownBy(() -> start("ObjectSensor.breakpoints", "curvature")).hasMessageContaining("breakpoints");
    }

    @Test
    void unknownRangeAccuracyIsRefusedAtStartUp() {
        assertThatThrownBy(() -> start("ObjectSensor.range_accuracy", "utm_30lx")).hasMessageContaining("range_accuracy");
    }

    @Test
    void constantSigmaOverridesTheDatasheetModel() throws Exception {
        // a 0.15 m step at 2 m: beyond 2 m x 0.0529 + 3 x 5 mm = 0.121 m, within 0.106 m + 3 x 25 mm
        start("ObjectSensor.sigma_r_m", "0.025");

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Wall(2, -0.3, 2, 0), new Shape.Wall(2.15, 0, 2.15, 0.3)));

        assertThat(sys.latest(ScanFeatures.KEY).orElseThrow().segmentCount()).isEqualTo(1);
    }

    @Test
    void contradictoryRadiusBoundsAreRefusedAtStartUp() {
        assertThatThrownBy(() -> start("ObjectSensor.min_radius_m", "0.4", "ObjectSensor.max_radius_m", "0.2"))
                .hasMessageContaining("radius");
    }

    @Test
    void theMountTheScanCarriesPlacesTheCylinder() throws Exception {
        start();
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(0, 0, 0));

        // a laser 100 mm to the left of the centre, looking left
        LaserRangeScanData s = scan(1, new Shape.Circle(2, 0, 0.15)).toBuilder()
                .mount(new Pose2D(0, 100, Math.PI / 2)).build();
        sys.post(LaserRangeScanData.KEY, s);

        MapVector o = vectors().vectors().get(0);
        assertThat(o.xM()).isCloseTo(0, within(1e-3));
        assertThat(o.yM()).isCloseTo(2.1, within(1e-3));
    }

    @Test
    void aDeprecatedMountKeyOverridesTheScansMount() throws Exception {
        start("ObjectSensor.laser_x_mm", "500");
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(0, 0, 0));

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)).toBuilder()
                .mount(new Pose2D(160, 0, 0)).build());

        assertThat(vectors().vectors().get(0).xM()).isCloseTo(2.5, within(1e-3));
    }

    /** What a localiser posts for a scan: the odometry at its middle beam, corrected. */
    private static LocalisedPose localised(LaserRangeScanData scan, Pose2D odometry, Pose2D correction) {
        return new LocalisedPose(scan.middleTimeNanos(), scan.scanCounter(), correction.compose(odometry), odometry,
                correction, LocalisedPose.Covariance.ZERO, LocalisedPose.Quality.MATCHED, 1, 100);
    }

    @Test
    void withALocaliserTheCylinderIsPlacedInTheMapWithTheCorrectionOfItsOwnScan() throws Exception {
        start();
        Pose2D odometry = new Pose2D(1000, 0, 0);
        sys.post(Pose2D.ROBOT_POSE, odometry);
        LaserRangeScanData earlier = scan(0, new Shape.Circle(2, 0, 0.15));
        sys.post(LocalisedPose.KEY, localised(earlier, odometry, new Pose2D(0, 0, 0.3)));
        LaserRangeScanData s = scan(1, new Shape.Circle(2, 0, 0.15));
        sys.post(LaserRangeScanData.KEY, s);
        // it waits for the localiser's result of this scan rather than place it with the previous one's
        assertThat(sys.latest(MapVectors.KEY)).isEmpty();

        Pose2D correction = new Pose2D(0, 500, Math.PI / 2);
        sys.post(LocalisedPose.KEY, localised(s, odometry, correction));

        MapVectors v = vectors();
        assertThat(v.scanCounter()).isEqualTo(1);
        MapVector o = v.vectors().get(0);
        // odometry: the cylinder at (3.16, 0); the map turns that a quarter and shifts it 0.5 m north
        assertThat(o.frameId()).isEqualTo("map");
        assertThat(o.isWorld()).isTrue();
        assertThat(o.xM()).isCloseTo(0, within(1e-3));
        assertThat(o.yM()).isCloseTo(3.66, within(1e-3));
        assertThat(v.robotPose().yMm()).isCloseTo(1500, within(1e-6));
    }

    @Test
    void aScanTheLocaliserGivesNothingForIsPlacedWithTheNewestCorrectionWhenTheNextScanComes() throws Exception {
        start();
        Pose2D odometry = new Pose2D(1000, 0, 0);
        sys.post(Pose2D.ROBOT_POSE, odometry);
        Pose2D correction = new Pose2D(0, 500, Math.PI / 2);
        sys.post(LocalisedPose.KEY, localised(scan(0, new Shape.Circle(2, 0, 0.15)), odometry, correction));
        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)));

        sys.post(LaserRangeScanData.KEY, scan(2, new Shape.Circle(2, 0, 0.15)));

        MapVectors v = vectors();
        assertThat(v.scanCounter()).isEqualTo(1);
        assertThat(v.vectors().get(0).frameId()).isEqualTo("map");
        assertThat(v.vectors().get(0).yM()).isCloseTo(3.66, within(1e-3));
    }

    @Test
    void withoutALocaliserEveryScanIsPlacedWhenItComes() throws Exception {
        start();
        sys.post(Pose2D.ROBOT_POSE, new Pose2D(1000, 0, 0));

        sys.post(LaserRangeScanData.KEY, scan(1, new Shape.Circle(2, 0, 0.15)));

        MapVectors v = vectors();
        assertThat(v.scanCounter()).isEqualTo(1);
        assertThat(v.vectors().get(0).frameId()).isEqualTo("world");
    }

    @Test
    void scansTakenWhileTurningAtHalfARadianASecondArePlacedWithinTwoCentimetres() throws Exception {
        start();
        List<Double> errors = turningErrors(0.5);

        assertThat(errors).hasSizeGreaterThan(40);
        assertThat(median(errors)).isLessThan(0.02);
    }

    @Test
    void withoutMotionCompensationTheSameTurnScattersTheDetections() throws Exception {
        start();
        double compensated = median(turningErrors(0.5));
        sys.close();
        start("ObjectSensor.motion_compensation", "false");
        List<Double> raw = turningErrors(0.5);

        // the interlaced halves are 13.32 ms apart: 0.38 deg of the turn, 2 cm at 3 m (measured: 7.8 mm
        // median against 3.8 mm, the scans and noise being the same)
        assertThat(median(raw)).isGreaterThan(1.5 * compensated);
    }

    /**
     * The robot turns in place at {@code rate} rad/s among five cylinders 2.5-4 m away; the base reports
     * its pose every 100 ms (stamped when measured, posted 50 ms later, like a SIP at 9600 Bd), the laser a
     * scan every 213 ms (posted 200 ms after its first beam). The distance of every detection from the
     * nearest true axis, m.
     */
    private List<Double> turningErrors(double rate) {
        java.util.function.LongFunction<Pose2D> truth = t -> new Pose2D(0, 0, rate * t / 1e9);
        List<MovingLaserSimulator.Cylinder> cylinders = List.of(
                new MovingLaserSimulator.Cylinder(3, 0, 0.15),
                new MovingLaserSimulator.Cylinder(0, 2.5, 0.12),
                new MovingLaserSimulator.Cylinder(-3.5, 1, 0.2),
                new MovingLaserSimulator.Cylinder(-1, -3.2, 0.15),
                new MovingLaserSimulator.Cylinder(2.5, -2.5, 0.1));
        MovingLaserSimulator laser = new MovingLaserSimulator(cylinders, List.of(), new Pose2D(160, 0, 0), 0.005);
        Random noise = new Random(7);
        long start = sys.clock().nanos();
        List<long[]> events = new java.util.ArrayList<>(); // {due, kind, time}: kind 0 pose, 1 scan
        for (long t = 0; t < 8_000_000_000L; t += 100_000_000L) {
            events.add(new long[] {t + 50_000_000L, 0, t});
        }
        for (long t = 300_000_000L; t < 7_500_000_000L; t += 213_120_000L) {
            events.add(new long[] {t + 200_000_000L, 1, t});
        }
        events.sort(java.util.Comparator.comparingLong(e -> e[0]));
        List<Double> errors = new java.util.ArrayList<>();
        long counter = 0;
        for (long[] e : events) {
            long due = start + e[0];
            if (due > sys.clock().nanos()) {
                sys.advance(Duration.ofNanos(due - sys.clock().nanos()));
            }
            long when = start + e[2];
            if (e[1] == 0) {
                Pose2D p = truth.apply(e[2]);
                sys.post(Pose2D.ROBOT_POSE, p);
                sys.post(edu.robotics.framework.data.BaseState.KEY,
                        new edu.robotics.framework.data.BaseState(p, 0, rate, 13, false, false, true, when));
            } else {
                long acquisition = when;
                LaserRangeScanData s = laser.scan(t -> truth.apply(t - start), acquisition, counter++, noise);
                sys.post(LaserRangeScanData.KEY, s);
                MapVectors v = vectors();
                if (v.scanCounter() != s.scanCounter()) {
                    continue;
                }
                for (MapVector o : v.vectors()) {
                    double best = Double.POSITIVE_INFINITY;
                    for (var c : cylinders) {
                        best = Math.min(best, Math.hypot(o.xM() - c.x(), o.yM() - c.y()));
                    }
                    errors.add(best);
                }
            }
        }
        return errors;
    }

    private static double median(List<Double> values) {
        List<Double> sorted = new java.util.ArrayList<>(values);
        java.util.Collections.sort(sorted);
        return sorted.get(sorted.size() / 2);
    }
}
