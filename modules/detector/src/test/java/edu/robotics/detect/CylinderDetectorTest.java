package edu.robotics.detect;

import static edu.robotics.detect.ScanFixtures.circleRange;
import static edu.robotics.detect.ScanFixtures.lmsAngle;
import static edu.robotics.detect.ScanFixtures.lmsScan;
import static edu.robotics.detect.ScanFixtures.segments;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import java.util.function.IntToDoubleFunction;
import org.junit.jupiter.api.Test;

class CylinderDetectorTest {

    /** A 0.2 m cylinder at 2 m whose left part (bearings 0.85..3.15 deg) a 2 cm pole at 1 m hides. */
    private static final IntToDoubleFunction CYLINDER_BEHIND_POLE =
            nearest(cylinder(2, 0, 0.2), cylinder(1, Math.tan(Math.toRadians(2)), 0.02));

    private final CylinderDetector detector = new CylinderDetector(DetectorSettings.defaults());

    private ScanWorkspace detect(CylinderDetector d, IntToDoubleFunction ranges) {
        ScanWorkspace ws = lmsScan(ranges);
        d.detect(ws);
        return ws;
    }

    private ScanWorkspace detect(IntToDoubleFunction ranges) {
        return detect(detector, ranges);
    }

    /** The nearest of several shapes along each beam (NaN where none is hit). */
    private static IntToDoubleFunction nearest(IntToDoubleFunction... shapes) {
        return i -> {
            double best = Double.NaN;
            for (IntToDoubleFunction s : shapes) {
                double r = s.applyAsDouble(i);
                if (!Double.isNaN(r) && (Double.isNaN(best) || r < best)) {
                    best = r;
                }
            }
            return best;
        };
    }

    private static IntToDoubleFunction cylinder(double cx, double cy, double r) {
        return i -> circleRange(i, cx, cy, r);
    }

    /** A wall x = distance (in front of the laser), limited to |y| <= halfWidth. */
    private static IntToDoubleFunction frontWall(double distance, double halfWidth) {
        return i -> {
            double c = Math.cos(lmsAngle(i));
            if (c <= 0) {
                return Double.NaN;
            }
            double r = distance / c;
            return Math.abs(r * Math.sin(lmsAngle(i))) <= halfWidth ? r : Double.NaN;
        };
    }

    private static double noisy(double r, Random random) {
        return noisy(r, random, 0.005);
    }

    private static double noisy(double r, Random random, double sigma) {
        return Double.isNaN(r) ? r : r + sigma * random.nextGaussian();
    }

    /** A right-angle corner pointing at the laser, apex at (d, 0), faces {@code face} long. */
    private static IntToDoubleFunction corner(double d, double face) {
        return i -> {
            double a = lmsAngle(i);
            double dx = Math.cos(a);
            double dy = Math.sin(a);
            double best = Double.NaN;
            for (double t : new double[] {d / (dx + dy), d / (dx - dy)}) {
                if (t > 0) {
                    double px = t * dx;
                    if (d - px >= 0 && d - px <= face / Math.sqrt(2) && (Double.isNaN(best) || t < best)) {
                        best = t;
                    }
                }
            }
            return best;
        };
    }

    /** An axis-aligned square of side {@code side} centred at (cx, cy): the nearest of its four faces. */
    private static IntToDoubleFunction square(double cx, double cy, double side) {
        double h = side / 2;
        return i -> {
            double a = lmsAngle(i);
            double dx = Math.cos(a);
            double dy = Math.sin(a);
            double best = Double.NaN;
            // faces x = cx +- h (|y - cy| <= h) and y = cy +- h (|x - cx| <= h)
            for (double fx : new double[] {cx - h, cx + h}) {
                double t = fx / dx;
                if (dx != 0 && t > 0 && Math.abs(t * dy - cy) <= h && (Double.isNaN(best) || t < best)) {
                    best = t;
                }
            }
            for (double fy : new double[] {cy - h, cy + h}) {
                double t = fy / dy;
                if (dy != 0 && t > 0 && Math.abs(t * dx - cx) <= h && (Double.isNaN(best) || t < best)) {
                    best = t;
                }
            }
            return best;
        };
    }

    @Test
    void noiseFreeCylinderGivesSeventeenHitsAndTheExactCentre() {
        ScanWorkspace ws = detect(cylinder(2, 0, 0.15));

        assertThat(segments(ws)).isEqualTo("[172-188]");
        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectXM(0)).isCloseTo(2.0, within(1e-6));
        assertThat(ws.objectYM(0)).isCloseTo(0.0, within(1e-6));
        assertThat(ws.objectRadiusM(0)).isCloseTo(0.15, within(1e-6));
        assertThat(ws.objectFirstIndex(0)).isEqualTo(172);
        assertThat(ws.objectLastIndex(0)).isEqualTo(188);
    }

    @Test
    void reportedPositionIsTheFittedCentreNotTheCentroid() {
        ScanWorkspace ws = detect(cylinder(2, 0, 0.15));
        double mean = 0;
        for (int i = 172; i <= 188; i++) {
            mean += ws.pointXM(i);
        }
        mean /= 17;

        // the centroid lies about 0.8 R in front of the axis; the detector reports the axis
        assertThat(2.0 - mean).isCloseTo(0.123, within(0.002));
        assertThat(ws.objectXM(0)).isCloseTo(2.0, within(1e-6));
    }

    @Test
    void noisyCylinderCentreIsWithinThreeCentimetres() {
        Random random = new Random(5);
        int found = 0;
        for (int t = 0; t < 100; t++) {
            ScanWorkspace ws = detect(i -> {
                double r = circleRange(i, 2, 0.3, 0.15);
                return Double.isNaN(r) ? r : r + 0.005 * random.nextGaussian();
            });
            if (ws.objectCount() == 1) {
                found++;
                assertThat(Math.hypot(ws.objectXM(0) - 2, ws.objectYM(0) - 0.3)).isLessThan(0.03);
            }
        }
        assertThat(found).isGreaterThanOrEqualTo(98);
    }

    @Test
    void cylinderInFrontOfAWallIsFoundAndTheWallIsNot() {
        ScanWorkspace ws = detect(nearest(cylinder(2, 0.5, 0.15), frontWall(4, 3)));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectXM(0)).isCloseTo(2.0, within(1e-4));
        assertThat(ws.objectYM(0)).isCloseTo(0.5, within(1e-4));
    }

    @Test
    void noisyShortWallPiecesAreNeverCylinders() {
        // 30 cm of wall at 3 m passes the chord gate but is straight
        Random random = new Random(9);
        IntToDoubleFunction wall = frontWall(3, 0.15);
        for (int t = 0; t < 200; t++) {
            ScanWorkspace ws = detect(i -> wall.applyAsDouble(i) + 0.005 * random.nextGaussian());

            assertThat(ws.objectCount()).as("trial %d", t).isZero();
        }
    }

    @Test
    void noiseFreeStraightPieceIsLineLikeBeforeAnyFit() {
        // (the algebraic fit would be singular on it: the chord test answers first)
        ScanWorkspace ws = detect(frontWall(3, 0.15));

        assertThat(ws.segmentVerdict(0)).isEqualTo(SegmentVerdict.LINE_LIKE);
    }

    @Test
    void shallowArcIsRejectedAsLineLike() {
        // 15 cm of a 0.28 m radius bump: an allowed radius, but only 10 mm of sagitta
        double half = Math.toRadians(1.4);
        ScanWorkspace ws = detect(i -> Math.abs(lmsAngle(i)) <= half ? circleRange(i, 3.28, 0, 0.28) : Double.NaN);

        assertThat(ws.segmentCount()).isEqualTo(1);
        assertThat(ws.segmentVerdict(0)).isEqualTo(SegmentVerdict.LINE_LIKE);
    }

    @Test
    void longWallIsRejectedByTheChordGate() {
        ScanWorkspace ws = detect(frontWall(3, 2));

        assertThat(ws.segmentVerdict(0)).isEqualTo(SegmentVerdict.CHORD_OUT_OF_RANGE);
    }

    @Test
    void concaveArcIsRejected() {
        // the inside of a 0.2 m pipe whose far wall the laser sees through an opening: a concave arc
        ScanWorkspace ws = detect(i -> {
            double a = lmsAngle(i);
            double dx = Math.cos(a);
            double dy = Math.sin(a);
            double cx = 2.0;
            double b = dx * cx;
            double disc = b * b - (cx * cx - 0.04);
            return disc < 0 ? Double.NaN : b + Math.sqrt(disc);
        });

        assertThat(ws.objectCount()).isZero();
        assertThat(ws.segmentVerdict(0)).isEqualTo(SegmentVerdict.NOT_CONVEX);
    }

    @Test
    void rightAngleBoxCornerWithManyPointsIsRejected() {
        // a 0.4 m box corner pointing at the laser from 1.5 m
        ScanWorkspace ws = detect(corner(1.5, 0.4));

        assertThat(ws.objectCount()).isZero();
    }

    @Test
    void cylinderPartlyHiddenByACloserPoleIsReportedAndFlagged() {
        ScanWorkspace ws = detect(CYLINDER_BEHIND_POLE);

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectPartlyHidden(0)).isTrue();
        // the pole hides bearings 0.85..3.15 deg of the silhouette's -2.87..+2.87 deg: about 0.65 is seen
        assertThat(ws.objectVisibleFraction(0)).isBetween(0.55, 0.75);
        assertThat(Math.hypot(ws.objectXM(0) - 2, ws.objectYM(0))).isLessThan(0.01);
    }

    @Test
    void partlyHiddenCylinderIsDroppedWhenOcclusionIsNotAccepted() {
        CylinderDetector strict = new CylinderDetector(DetectorSettings.builder().acceptOccluded(false).build());

        ScanWorkspace ws = detect(strict, CYLINDER_BEHIND_POLE);

        assertThat(ws.objectCount()).isZero();
        boolean occluded = false;
        for (int s = 0; s < ws.segmentCount(); s++) {
            occluded |= ws.segmentVerdict(s) == SegmentVerdict.OCCLUDED;
        }
        assertThat(occluded).isTrue();
    }

    @Test
    void cylinderMostlyHiddenIsNotReported() {
        // a pole at 1 m covers all but the right quarter of a 0.2 m cylinder at 2 m
        IntToDoubleFunction scene = nearest(cylinder(2, 0, 0.2), cylinder(1, Math.tan(Math.toRadians(1.4)), 0.035));

        ScanWorkspace ws = detect(scene);

        for (int k = 0; k < ws.objectCount(); k++) {
            assertThat(ws.objectVisibleFraction(k)).isGreaterThanOrEqualTo(0.5);
        }
    }

    @Test
    void fullyVisibleCylinderIsNotFlagged() {
        ScanWorkspace ws = detect(cylinder(2.5, 0.4, 0.12));

        assertThat(ws.objectPartlyHidden(0)).isFalse();
        assertThat(ws.objectVisibleFraction(0)).isGreaterThan(0.85);
    }

    @Test
    void fullyVisibleCylinderBesideACloserObjectIsNotOccluded() {
        // the closer box edge lies next to the cylinder's silhouette without covering it
        double half = Math.asin(0.15 / 3);
        double edge = half + Math.toRadians(0.6);
        IntToDoubleFunction screen = i -> lmsAngle(i) > edge && lmsAngle(i) < edge + 0.2 ? 1.5 : Double.NaN;

        ScanWorkspace ws = detect(nearest(cylinder(3, 0, 0.15), screen));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectXM(0)).isCloseTo(3, within(1e-3));
    }

    @Test
    void cylinderHalfOutsideTheFieldOfViewIsNotReported() {
        // centre beyond -90 deg: less than half of it lies inside the scan, too little to place it
        double bearing = -Math.PI / 2 - 0.4 * Math.asin(0.15 / 2);
        ScanWorkspace ws = detect(cylinder(2 * Math.cos(bearing), 2 * Math.sin(bearing), 0.15));

        assertThat(ws.objectCount()).isZero();
    }

    @Test
    void cylinderCutByTheFieldOfViewIsReportedFlagged() {
        // a third of the silhouette lies beyond -90 deg
        double bearing = -Math.PI / 2 + Math.asin(0.15 / 2) / 3;
        ScanWorkspace ws = detect(cylinder(2 * Math.cos(bearing), 2 * Math.sin(bearing), 0.15));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectPartlyHidden(0)).isTrue();
        assertThat(ws.objectVisibleFraction(0)).isBetween(0.55, 0.8);
    }

    @Test
    void cylinderReachingTheEdgeOfTheFieldOfViewIsFlaggedPartlyHidden() {
        // the silhouette ends a third of a step beyond -90 deg: its fit barely passes beam 0, yet the
        // scan cannot tell whether more of the object lies beyond the edge
        double bearing = -Math.PI / 2 + Math.asin(0.15 / 2) - ScanFixtures.LMS_STEP / 3;
        ScanWorkspace ws = detect(cylinder(2 * Math.cos(bearing), 2 * Math.sin(bearing), 0.15));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectFirstIndex(0)).isZero();
        assertThat(ws.objectPartlyHidden(0)).isTrue();
    }

    @Test
    void cylinderReachingTheFarEdgeOfTheFieldOfViewIsFlaggedPartlyHidden() {
        double bearing = Math.PI / 2 - Math.asin(0.15 / 2) + ScanFixtures.LMS_STEP / 3;
        ScanWorkspace ws = detect(cylinder(2 * Math.cos(bearing), 2 * Math.sin(bearing), 0.15));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectLastIndex(0)).isEqualTo(360);
        assertThat(ws.objectPartlyHidden(0)).isTrue();
    }

    @Test
    void strayReadingInsideAnArcIsLeftOutOfTheFit() {
        // 8 cm behind the surface: too little for the breakpoint test at 2 m (about 12 cm), too much
        // for the residual bound with it in the fit
        IntToDoubleFunction clean = cylinder(2, 0, 0.15);
        IntToDoubleFunction stray = i -> i == 180 ? clean.applyAsDouble(i) + 0.08 : clean.applyAsDouble(i);

        ScanWorkspace ws = detect(stray);

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectPoints(0)).isEqualTo(ws.objectLastFittedBeam(0) - ws.objectFirstFittedBeam(0));
        assertThat(Math.hypot(ws.objectXM(0) - 2, ws.objectYM(0))).isLessThan(1e-3);
    }

    @Test
    void overlappingCirclesAreOneCylinderReportedOnce() {
        ScanWorkspace ws = new ScanWorkspace(361);
        ws.load(new double[] {1, 1, 1}, null, 3, 0, 0.01, 10);
        ws.objectCount = 2;
        ws.objectX[0] = 2.00;
        ws.objectY[0] = 0;
        ws.objectRadius[0] = 0.15;
        ws.objectPoints[0] = 6;
        ws.objectSegment[0] = 0;
        ws.objectX[1] = 2.05;
        ws.objectY[1] = 0.1;
        ws.objectRadius[1] = 0.15;
        ws.objectPoints[1] = 9;
        ws.objectSegment[1] = 1;

        CylinderDetector.dropDuplicates(ws);

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectXM(0)).isEqualTo(2.05);
        assertThat(ws.segmentVerdict(0)).isEqualTo(SegmentVerdict.DUPLICATE);
    }

    @Test
    void fixedRadiusModeReportsTheKnownRadius() {
        CylinderDetector fixed = new CylinderDetector(DetectorSettings.builder().fixedRadiusM(0.15).build());

        ScanWorkspace ws = detect(fixed, cylinder(2.5, -0.4, 0.15));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectRadiusM(0)).isEqualTo(0.15);
        assertThat(ws.objectXM(0)).isCloseTo(2.5, within(1e-5));
        assertThat(ws.objectYM(0)).isCloseTo(-0.4, within(1e-5));
    }

    @Test
    void cylinderOutsideTheRadiusBoundsIsRejected() {
        ScanWorkspace ws = detect(cylinder(2.5, 0, 0.45));

        assertThat(ws.objectCount()).isZero();
    }

    @Test
    void farSmallCylinderWithFourHitsIsFound() {
        // 20 cm at 5.5 m: about four beams
        ScanWorkspace ws = detect(cylinder(5.5, 0.2, 0.1));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectPoints(0)).isBetween(3, 5);
        assertThat(Math.hypot(ws.objectXM(0) - 5.5, ws.objectYM(0) - 0.2)).isLessThan(1e-4);
    }

    @Test
    void missingReadingInsideAnArcIsBridgedAndLeftOutOfTheFit() {
        // a cylinder with one "no return" reading in its middle: one segment, fitted to the other 16
        ScanWorkspace ws = detect(i -> i == 180 ? 81.91 : circleRange(i, 2, 0, 0.15));

        assertThat(segments(ws)).isEqualTo("[172-188]");
        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectPoints(0)).isEqualTo(16);
        assertThat(ws.objectXM(0)).isCloseTo(2.0, within(1e-6));
    }

    @Test
    void invalidReadingsSplitTheArcUnderThePapersRule() {
        ScanWorkspace ws = detect(new CylinderDetector(DetectorSettings.paper()),
                i -> i == 180 ? 81.91 : circleRange(i, 2, 0, 0.15));

        assertThat(segments(ws)).isEqualTo("[172-179] [181-188]");
        for (int k = 0; k < ws.objectCount(); k++) {
            assertThat(ws.objectFirstIndex(k) > 180 || ws.objectLastIndex(k) < 180).isTrue();
        }
    }

    @Test
    void spuriousShortReturnInsideAnArcIsRepairedAndTheCentreStaysExact() {
        ScanWorkspace ws = detect(i -> i == 178 ? 0.8 : circleRange(i, 2, 0, 0.15));

        assertThat(segments(ws)).isEqualTo("[172-188]");
        assertThat(ws.repairedCopy()).containsExactly(178);
        assertThat(ws.objectPoints(0)).isEqualTo(16);
        assertThat(ws.objectXM(0)).isCloseTo(2.0, within(1e-6));
        assertThat(ws.objectYM(0)).isCloseTo(0.0, within(1e-6));
    }

    @Test
    void mixedPixelAtTheEdgeOfACylinderIsTrimmedBeforeTheFinalFit() {
        // a 0.25 m cylinder at 3 m in front of a wall at 5 m: the beam just past its edge straddles it and
        // returns a range 16 cm behind the first point on the cylinder, between the two surfaces: close
        // enough to join the segment, 25 mm off the circle
        double edge = circleRange(171, 3, 0, 0.25);
        IntToDoubleFunction scene = nearest(cylinder(3, 0, 0.25), frontWall(5, 4));
        ScanWorkspace ws = detect(i -> i == 170 ? edge + 0.16 : scene.applyAsDouble(i));

        assertThat(ws.objectCount()).isEqualTo(1);
        assertThat(ws.objectFirstIndex(0)).isEqualTo(170);
        assertThat(ws.objectFirstFittedBeam(0)).isEqualTo(171);
        assertThat(Math.hypot(ws.objectXM(0) - 3, ws.objectYM(0))).isLessThan(1e-4);
    }

    @Test
    void boxCornersSeenWithNoiseAreNeverCylinders() {
        Random random = new Random(21);
        for (int t = 0; t < 200; t++) {
            double d = 1 + 4 * random.nextDouble();
            double face = 0.2 + 0.3 * random.nextDouble();
            IntToDoubleFunction corner = corner(d, face);
            ScanWorkspace ws = detect(i -> noisy(corner.applyAsDouble(i), random));

            assertThat(ws.objectCount()).as("corner of %.2f m faces at %.2f m", face, d).isZero();
        }
    }

    @Test
    void chairLegsAreNeverCylinders() {
        // four square legs of 35 mm on a 0.45 m square, 1-3 m away, in front of a wall at 5 m
        Random random = new Random(23);
        for (int t = 0; t < 100; t++) {
            double d = 1 + 2 * random.nextDouble();
            double y = -0.5 + random.nextDouble();
            IntToDoubleFunction chair = nearest(square(d, y, 0.035), square(d, y + 0.45, 0.035),
                    square(d + 0.45, y, 0.035), square(d + 0.45, y + 0.45, 0.035), frontWall(5, 5));
            ScanWorkspace ws = detect(i -> noisy(chair.applyAsDouble(i), random));

            assertThat(ws.objectCount()).as("chair at %.2f m", d).isZero();
        }
    }

    @Test
    void gaussNewtonRemovesTheAlgebraicFitsRadiusBiasOnShortNoisyArcs() {
        // a 0.25 m cylinder at 4 m seen with 8 mm noise: the Kasa fit alone underestimates the radius
        // by several millimetres on such arcs; the geometric refinement brings the mean error under 2 mm
        Random random = new Random(31);
        double sum = 0;
        int found = 0;
        for (int t = 0; t < 400; t++) {
            ScanWorkspace ws = detect(i -> noisy(circleRange(i, 4, 0.5, 0.25), random, 0.008));
            if (ws.objectCount() == 1) {
                found++;
                sum += ws.objectRadiusM(0) - 0.25;
            }
        }
        assertThat(found).isGreaterThan(350);
        assertThat(sum / found).isCloseTo(0.0, within(0.002));
    }

    @Test
    void workspaceIsReusedAcrossScansOfDifferentSizes() {
        ScanWorkspace ws = lmsScan(cylinder(2, 0, 0.15));
        detector.detect(ws);
        ws.load(new double[] {1, 1, 1}, null, 3, 0, Math.toRadians(1), 10);
        detector.detect(ws);

        assertThat(ws.segmentCount()).isEqualTo(1);
        assertThat(ws.objectCount()).isZero();
        assertThat(ws.readingCount()).isEqualTo(3);
    }
}
