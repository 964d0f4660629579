package edu.robotics.detect;

import edu.robotics.framework.data.LaserRangeScanData;
import java.util.Objects;

/**
 * The paper's laser object detector, as a pure algorithm over a {@link ScanWorkspace}:
 * <ol>
 *   <li>second derivative {@code r[i+1] + r[i-1] - 2 r[i]} over valid neighbours only (paper eq. 4);</li>
 *   <li>adaptive breakpoints (paper eq. 5, {@link AdaptiveBreakpointCriterion}); every invalid
 *       reading forces a break on both sides and never enters a segment;</li>
 *   <li>segments between consecutive breakpoints, gated by point count and chord;</li>
 *   <li>a centred-and-scaled algebraic circle fit refined by Gauss-Newton (or a fixed-radius fit);</li>
 *   <li>validation: radius bounds, RMS residual, convex towards the sensor with the centre behind
 *       the points and inside their bearings, clearly better than a line, not truncated by a
 *       closer object.</li>
 * </ol>
 * The reported position is the fitted centre, never the point centroid (which lies about 0.8 R in
 * front of the axis). {@link #detect} allocates nothing once the workspace is sized.
 *
 * <p>Not thread-safe (it keeps fit scratch state): one detector per thread, like the workspace.
 */
public final class CylinderDetector {
    private static final int REFINE_ITERATIONS = 5;
    /** How far (in beam steps) a fitted silhouette may extend past a visible end next to a closer object. */
    private static final double TRUNCATION_TOLERANCE_STEPS = 2.0;
    /** The centre must lie at least this fraction of the radius behind the mean point range. */
    private static final double CONVEX_MARGIN = 0.25;

    private final DetectorSettings settings;
    private final AdaptiveBreakpointCriterion criterion = new AdaptiveBreakpointCriterion();
    private final CircleFitter fitter = new CircleFitter();

    public CylinderDetector(DetectorSettings settings) {
        this.settings = Objects.requireNonNull(settings, "settings");
    }

    public DetectorSettings settings() {
        return settings;
    }

    /** The breakpoint criterion as configured for the last scan's angular step. */
    public AdaptiveBreakpointCriterion criterion() {
        return criterion;
    }

    /**
     * Loads a scan into the workspace and runs the whole detector on it.
     *
     * @return the number of cylinders found
     * @throws IllegalArgumentException if lambda is not larger than the scan's angular step
     */
    public int detect(LaserRangeScanData scan, ScanWorkspace ws) {
        ws.load(scan);
        return detect(ws);
    }

    /**
     * Runs the detector on the scan already loaded into {@code ws}, overwriting its results.
     *
     * @return the number of cylinders found
     * @throws IllegalArgumentException if lambda is not larger than the scan's angular step
     */
    public int detect(ScanWorkspace ws) {
        criterion.configure(ws.angleStepRad, settings.lambdaRad(), settings.sigmaRM());
        computeSecondDerivative(ws);
        segment(ws);
        ws.objectCount = 0;
        for (int s = 0; s < ws.segmentCount; s++) {
            ws.verdict[s] = classify(ws, s);
            if (ws.verdict[s] == SegmentVerdict.CYLINDER) {
                int k = ws.objectCount++;
                ws.objectX[k] = fitter.centreX();
                ws.objectY[k] = fitter.centreY();
                ws.objectRadius[k] = fitter.radius();
                ws.objectResidual[k] = fitter.rms();
                ws.objectSegment[k] = s;
            }
        }
        return ws.objectCount;
    }

    /** Fills the second-derivative image: defined only where reading i and both neighbours are valid. */
    static void computeSecondDerivative(ScanWorkspace ws) {
        int n = ws.n;
        double[] r = ws.range;
        boolean[] valid = ws.valid;
        double[] d2 = ws.secondDerivative;
        if (n == 0) {
            return;
        }
        d2[0] = Double.NaN;
        d2[n - 1] = Double.NaN;
        for (int i = 1; i < n - 1; i++) {
            d2[i] = valid[i - 1] && valid[i] && valid[i + 1] ? r[i + 1] + r[i - 1] - 2 * r[i] : Double.NaN;
        }
    }

    /** Splits the valid readings into segments at adaptive breakpoints and invalid readings. */
    void segment(ScanWorkspace ws) {
        int n = ws.n;
        double[] r = ws.range;
        boolean[] valid = ws.valid;
        ws.segmentCount = 0;
        ws.breakpointCount = 0;
        int start = -1;
        for (int i = 0; i < n; i++) {
            if (!valid[i]) {
                if (start >= 0) {
                    closeSegment(ws, start, i - 1);
                    start = -1;
                }
                continue;
            }
            if (start < 0) {
                start = i;
            } else if (criterion.isBreak(r[i - 1], r[i])) {
                closeSegment(ws, start, i - 1);
                start = i;
            }
        }
        if (start >= 0) {
            closeSegment(ws, start, n - 1);
        }
    }

    private static void closeSegment(ScanWorkspace ws, int start, int end) {
        int s = ws.segmentCount++;
        ws.segmentStart[s] = start;
        ws.segmentEnd[s] = end;
        ws.verdict[s] = SegmentVerdict.TOO_FEW_POINTS;
        // The ends of a segment are breakpoints unless they are the ends of the scan; a one-reading
        // segment is listed once.
        boolean startListed = start > 0;
        if (startListed) {
            ws.breakpoints[ws.breakpointCount++] = start;
        }
        if (end < ws.n - 1 && !(end == start && startListed)) {
            ws.breakpoints[ws.breakpointCount++] = end;
        }
    }

    private SegmentVerdict classify(ScanWorkspace ws, int s) {
        int from = ws.segmentStart[s];
        int to = ws.segmentEnd[s];
        int count = to - from + 1;
        if (count < settings.minPoints()) {
            return SegmentVerdict.TOO_FEW_POINTS;
        }
        boolean atEdge = from == 0 || to == ws.n - 1;
        if (atEdge && !settings.acceptOccluded()) {
            // the field of view ends here: nothing tells where the object ends
            return SegmentVerdict.OCCLUDED;
        }
        double[] x = ws.x;
        double[] y = ws.y;
        double cdx = x[to] - x[from];
        double cdy = y[to] - y[from];
        double chord2 = cdx * cdx + cdy * cdy;
        double minChord = settings.minChordM();
        double maxChord = settings.maxChordM();
        if (chord2 < minChord * minChord || chord2 > maxChord * maxChord) {
            return SegmentVerdict.CHORD_OUT_OF_RANGE;
        }
        if (settings.hasFixedRadius()) {
            if (!fitter.fitFixedRadius(x, y, from, to, settings.fixedRadiusM(), REFINE_ITERATIONS + 3)) {
                return SegmentVerdict.FIT_FAILED;
            }
        } else {
            if (!fitter.fitAlgebraic(x, y, from, to)) {
                return SegmentVerdict.FIT_FAILED;
            }
            fitter.refine(x, y, from, to, REFINE_ITERATIONS);
            double radius = fitter.radius();
            if (radius < settings.minRadiusM() || radius > settings.maxRadiusM()) {
                return SegmentVerdict.RADIUS_OUT_OF_RANGE;
            }
        }
        double rms = fitter.rms();
        if (rms > settings.maxResidualM()) {
            return SegmentVerdict.RESIDUAL_TOO_LARGE;
        }
        // a side may hide part of the object: the scan edge, or a closer neighbour across the break
        boolean hiddenBefore = from == 0 || ws.valid[from - 1] && ws.range[from - 1] < ws.range[from];
        boolean hiddenAfter = to == ws.n - 1 || ws.valid[to + 1] && ws.range[to + 1] < ws.range[to];
        double cx = fitter.centreX();
        double cy = fitter.centreY();
        double centreRange = Math.sqrt(cx * cx + cy * cy);
        double relative = bearingFrom(ws, from, cx, cy);
        double span = (to - from) * ws.angleStepRad;
        if (!convexTowardsSensor(ws, from, to, centreRange)
                || relative < 0 && !hiddenBefore || relative > span && !hiddenAfter) {
            return SegmentVerdict.NOT_CONVEX;
        }
        double line = CircleFitter.lineResidual(x, y, from, to);
        if (line < settings.lineRatio() * rms || line < settings.minLineResidualM()) {
            return SegmentVerdict.LINE_LIKE;
        }
        if (!settings.acceptOccluded()) {
            // hidden, and the fitted silhouette (centre bearing +- asin(r / |c|)) extends more than a
            // couple of beams past the visible end: part of the object is behind the neighbour
            double half = Math.asin(Math.min(1.0, fitter.radius() / centreRange));
            double tolerance = TRUNCATION_TOLERANCE_STEPS * ws.angleStepRad;
            if (hiddenBefore && relative - half < -tolerance || hiddenAfter && relative + half > span + tolerance) {
                return SegmentVerdict.OCCLUDED;
            }
        }
        return SegmentVerdict.CYLINDER;
    }

    /**
     * A cylinder seen from outside shows its near side: every visible point is closer to the sensor
     * than the centre; the mean range must be at least a quarter radius short of the centre's.
     */
    private boolean convexTowardsSensor(ScanWorkspace ws, int from, int to, double centreRange) {
        double sum = 0;
        for (int i = from; i <= to; i++) {
            sum += ws.range[i];
        }
        double meanRange = sum / (to - from + 1);
        return centreRange - meanRange >= CONVEX_MARGIN * fitter.radius();
    }

    /** Bearing of a point relative to beam {@code from}, in (-pi, pi] (works for scans that cross +-180 deg). */
    private static double bearingFrom(ScanWorkspace ws, int from, double px, double py) {
        double d = Math.atan2(py, px) - ws.angleRad(from);
        d = Math.IEEEremainder(d, 2 * Math.PI);
        return d <= -Math.PI ? d + 2 * Math.PI : d;
    }
}
