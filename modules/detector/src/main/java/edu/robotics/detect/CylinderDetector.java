package edu.robotics.detect;

import edu.robotics.framework.data.LaserRangeScanData;
import java.util.Objects;

/**
 * The paper's laser object detector, as a pure algorithm over a {@link ScanWorkspace}. One scan goes
 * through these stages, in this order (each is one method below):
 * <ol>
 *   <li>{@link #project points}: Cartesian point of every valid reading, and the second derivative
 *       {@code r[i+1] + r[i-1] - 2 r[i]} over valid neighbours (paper eq. 4). A per-beam pose
 *       correction (motion compensation) belongs right after this stage: everything after it works on
 *       the points {@code ws.x, ws.y} and the ranges;</li>
 *   <li>{@link #markJumps jumps}: the Borges-Aldon adaptive test (paper eq. 5) between every pair of
 *       consecutive readings, with sigma_r from the device's range accuracy ({@link RangeAccuracy});</li>
 *   <li>{@link #repairSingleBeams repair}: a single reading much nearer or farther than both neighbours,
 *       which agree with each other, is an outlier (dust, a reflection, a mixed pixel in front of a
 *       surface) and is left out rather than allowed to split an arc;</li>
 *   <li>{@link #segment segmentation}: breakpoints by the configured {@link BreakpointRule} (the
 *       Euclidean form or the paper's second-derivative form), segments between them; up to
 *       {@link DetectorSettings#bridgeBeams()} missing or repaired readings are bridged when the readings
 *       on both sides pass the test across the gap, more always break;</li>
 *   <li>{@link #classify classification} per segment: point count and chord gates; a centred-and-scaled
 *       algebraic circle fit refined by Gauss-Newton (or a fixed-radius fit); mixed pixels at the
 *       segment's ends (readings between a foreground and a background surface) trimmed and the circle
 *       fitted again; radius, residual, convex towards the sensor, clearly better than a line, not a
 *       corner of two straight pieces; and visibility: a cylinder partly hidden by a closer object or
 *       the field-of-view edge is reported flagged, with the fraction of its silhouette seen.</li>
 * </ol>
 * The reported position is the fitted centre, never the point centroid (which lies about 0.8 R in
 * front of the axis). {@link #detect} allocates nothing once the workspace is sized.
 *
 * <p>Not thread-safe (it keeps fit scratch state): one detector per thread, like the workspace.
 */
public final class CylinderDetector {
    /**
     * Gauss-Newton steps after the algebraic fit. On both benchmark worlds two give the same recall,
     * precision and centre error as three (measured), at 4 % less time per CSAIL scan.
     */
    private static final int REFINE_ITERATIONS = 2;
    /** An algebraic fit this many times over the residual bound is not refined: refinement would not rescue it. */
    private static final double GIVE_UP_RESIDUALS = 3.0;
    /** How far (in beam steps) a fitted silhouette may extend past a visible end next to a closer object. */
    private static final double TRUNCATION_TOLERANCE_STEPS = 2.0;
    /** The centre must lie at least this fraction of the radius behind the mean point range (about 0.8 for a cylinder). */
    private static final double CONVEX_MARGIN = 0.25;
    /** An end reading this many sigma_r off the circle fitted to the other readings is a mixed pixel and is trimmed. */
    private static final double MIXED_PIXEL_SIGMAS = 3.0;
    /** An end reading this many sigma_r off the circle fitted with it is suspected and checked by a refit without it. */
    private static final double SUSPECT_SIGMAS = 1.5;
    /**
     * A segment is a corner when two lines meeting at its farthest-from-chord reading leave a sum of
     * squared residuals smaller than the circle's by more than this many sigma_r squared: the two-line
     * model has one parameter more, which buys about one sigma_r squared on any arc; 4 is the 95 %
     * point of chi-square with one degree of freedom.
     */
    private static final double CORNER_SIGNIFICANCE = 4.0;
    /** Fewest readings for the corner test: on fewer, noise decides between corner and arc. */
    private static final int CORNER_MIN_POINTS = 6;
    /**
     * Relative margin on the radius bounds: a fitted radius is uncertain by several percent on short
     * noisy arcs, so a cylinder at the configured bound is not lost to its own fit noise.
     */
    private static final double RADIUS_MARGIN = 0.1;

    private final DetectorSettings settings;
    private final AdaptiveBreakpointCriterion criterion = new AdaptiveBreakpointCriterion();
    private final CircleFitter fitter = new CircleFitter();

    /** Per scan: the accuracy model and the adaptive factors for gaps of 1..bridge+1 steps (NaN: lambda too small). */
    private RangeAccuracy accuracy;
    private final double[] gapFactor = new double[DetectorSettings.MAX_BRIDGE_BEAMS + 2];
    private double nearNoise;
    private double farNoise;
    private double noiseBreak;
    private double proportionalNoise;

    public CylinderDetector(DetectorSettings settings) {
        this.settings = Objects.requireNonNull(settings, "settings");
    }

    public DetectorSettings settings() {
        return settings;
    }

    /** The breakpoint criterion as configured for the last scan's angular step (sigma_r at 1 m). */
    public AdaptiveBreakpointCriterion criterion() {
        return criterion;
    }

    /** The range accuracy model used for the last scan. */
    public RangeAccuracy accuracy() {
        return accuracy;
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
     * Loads a scan and runs the detector with every beam's point first moved into the laser frame at one
     * reference time ({@link MotionCompensation}); the reported centres are in that frame.
     *
     * @param motion the per-beam laser poses, or null: the points as measured
     * @return the number of cylinders found
     */
    public int detect(LaserRangeScanData scan, ScanWorkspace ws, MotionCompensation motion) {
        ws.load(scan);
        return detect(ws, motion);
    }

    /**
     * Runs the detector on the scan already loaded into {@code ws}, overwriting its results.
     *
     * @return the number of cylinders found
     * @throws IllegalArgumentException if lambda is not larger than the scan's angular step
     */
    public int detect(ScanWorkspace ws) {
        return detect(ws, null);
    }

    /**
     * Runs the detector on the scan already loaded into {@code ws}, with the per-beam motion
     * compensation applied right after the points stage (null: none).
     *
     * @return the number of cylinders found
     */
    public int detect(ScanWorkspace ws, MotionCompensation motion) {
        configure(ws);
        project(ws);
        // the per-beam pose correction of ws.x, ws.y (motion compensation)
        if (motion != null) {
            motion.apply(ws);
        }
        markJumps(ws);
        repairSingleBeams(ws);
        segment(ws);
        ws.objectCount = 0;
        for (int s = 0; s < ws.segmentCount; s++) {
            ws.verdict[s] = classify(ws, s);
        }
        return ws.objectCount;
    }

    /** Sets up the breakpoint constants for this scan's step and the range accuracy for its device. */
    private void configure(ScanWorkspace ws) {
        RangeAccuracy a = settings.accuracyFor(ws.maxRangeM);
        criterion.configure(ws.angleStepRad, settings.lambdaRad(), a.sigmaM(1.0));
        if (a != accuracy) {
            accuracy = a;
            nearNoise = 3 * a.nearSigmaM();
            farNoise = 3 * a.farSigmaM();
            noiseBreak = a.breakM();
            proportionalNoise = 3 * a.proportional();
        }
        double step = ws.angleStepRad;
        double lambda = settings.lambdaRad();
        for (int k = 1; k < gapFactor.length; k++) {
            gapFactor[k] = lambda > k * step ? Math.sin(k * step) / Math.sin(lambda - k * step) : Double.NaN;
        }
    }

    /** The noise term 3 sigma_r of the breakpoint threshold at a range. */
    private double noise(double r) {
        // plain comparisons rather than Math.max (whose NaN and -0.0 rules cost branches in the
        // per-beam loops; a NaN range gives the step value, and the jump test then fails anyway)
        double stepped = r > noiseBreak ? farNoise : nearNoise;
        double proportional = proportionalNoise * r;
        return proportional > stepped ? proportional : stepped;
    }

    /** Stage 1: the point of every reading (NaN where invalid) and the second-derivative image. */
    void project(ScanWorkspace ws) {
        int n = ws.n;
        if (n == 0) {
            return;
        }
        double[] r = ws.range;
        double[] x = ws.x;
        double[] y = ws.y;
        double[] cos = ws.cos;
        double[] sin = ws.sin;
        double[] d2 = ws.secondDerivative;
        x[0] = r[0] * cos[0];
        y[0] = r[0] * sin[0];
        d2[0] = Double.NaN;
        d2[n - 1] = Double.NaN;
        for (int i = 1; i < n; i++) {
            x[i] = r[i] * cos[i];
            y[i] = r[i] * sin[i];
            // paper eq. 4 at i - 1; invalid ranges are NaN, so an invalid neighbour gives NaN
            if (i >= 2) {
                d2[i - 1] = r[i] + r[i - 2] - 2 * r[i - 1];
            }
        }
    }

    /**
     * Stage 2: {@code jump[i]} when the adaptive test separates readings i-1 and i: the distance of
     * their points exceeds {@code r[i-1] * sin(dphi) / sin(lambda - dphi) + 3 sigma_r(r[i-1])}, squared
     * lengths compared. An invalid reading on either side makes NaN, which counts as a jump. On the way
     * it starts the usable mask (valid readings) and lists the readings separated from both
     * neighbours, the only candidates the repair step looks at.
     */
    void markJumps(ScanWorkspace ws) {
        int n = ws.n;
        double[] r = ws.range;
        double[] x = ws.x;
        double[] y = ws.y;
        boolean[] jump = ws.jump;
        boolean[] valid = ws.valid;
        boolean[] usable = ws.usable;
        int[] candidates = ws.repaired;
        int candidateCount = 0;
        double factor = gapFactor[1];
        System.arraycopy(valid, 0, usable, 0, n);
        if (n > 0) {
            jump[0] = true;
        }
        boolean previousJump = true;
        for (int i = 1; i < n; i++) {
            double dx = x[i] - x[i - 1];
            double dy = y[i] - y[i - 1];
            double p = r[i - 1];
            double t = p * factor + noise(p);
            boolean j = !(dx * dx + dy * dy <= t * t);
            jump[i] = j;
            // (a run of invalid readings jumps everywhere: only valid readings are candidates)
            if (j & previousJump & valid[i - 1]) {
                candidates[candidateCount++] = i - 1;
            }
            previousJump = j;
        }
        ws.repairedCount = candidateCount;
    }

    /** Whether the adaptive test separates usable readings {@code a < b} that are {@code b - a} steps apart. */
    private boolean separated(ScanWorkspace ws, int a, int b) {
        double factor = gapFactor[b - a];
        if (Double.isNaN(factor)) {
            return true;
        }
        double dx = ws.x[b] - ws.x[a];
        double dy = ws.y[b] - ws.y[a];
        double p = ws.range[a];
        double t = p * factor + noise(p);
        return !(dx * dx + dy * dy <= t * t);
    }

    /**
     * Stage 3: takes single-beam outliers out of the readings segments are made of ({@code usable}): a
     * valid reading separated from both valid neighbours, nearer or farther than both, while the
     * neighbours pass the test across it (two steps). Off with {@code bridgeBeams = 0}. Looks only at
     * the candidates {@link #markJumps} listed and leaves the repaired ones in their place.
     */
    void repairSingleBeams(ScanWorkspace ws) {
        int candidates = ws.repairedCount;
        ws.repairedCount = 0;
        if (settings.bridgeBeams() == 0) {
            return;
        }
        int n = ws.n;
        boolean[] valid = ws.valid;
        double[] r = ws.range;
        for (int c = 0; c < candidates; c++) {
            int i = ws.repaired[c];
            if (i < 1 || i >= n - 1 || !valid[i] || !valid[i - 1] || !valid[i + 1]) {
                continue;
            }
            double before = r[i - 1];
            double after = r[i + 1];
            boolean beyondBoth = r[i] < before && r[i] < after || r[i] > before && r[i] > after;
            if (beyondBoth && !separated(ws, i - 1, i + 1)) {
                ws.usable[i] = false;
                ws.repaired[ws.repairedCount++] = i;
            }
        }
    }

    /**
     * Stage 4: splits the usable readings into segments at breakpoints, bridging short gaps of
     * missing or repaired readings whose two sides pass the adaptive test across the gap.
     */
    void segment(ScanWorkspace ws) {
        ws.segmentCount = 0;
        ws.breakpointCount = 0;
        if (settings.breakpointRule() == BreakpointRule.EUCLIDEAN) {
            segmentEuclidean(ws);
        } else {
            segmentSecondDerivative(ws);
        }
    }

    /** Whether usable readings {@code previous < current} belong to one chain: adjacent, or a bridgeable gap. */
    private boolean linked(ScanWorkspace ws, int previous, int current) {
        int gap = current - previous - 1;
        return gap == 0 || gap <= settings.bridgeBeams() && !separated(ws, previous, current);
    }

    private void segmentEuclidean(ScanWorkspace ws) {
        int n = ws.n;
        boolean[] usable = ws.usable;
        boolean[] jump = ws.jump;
        int bridge = settings.bridgeBeams();
        int start = -1;
        int previous = -1;
        for (int i = 0; i < n; i++) {
            if (!usable[i]) {
                continue;
            }
            if (start >= 0) {
                int gap = i - previous - 1;
                boolean breaks = gap == 0 ? jump[i] : gap > bridge || separated(ws, previous, i);
                if (breaks) {
                    closeSegment(ws, start, previous);
                    start = i;
                }
            } else {
                start = i;
            }
            previous = i;
        }
        if (start >= 0) {
            closeSegment(ws, start, previous);
        }
    }

    /**
     * The paper's rule: reading {@code j} (with chain neighbours {@code p} and {@code q}) is a breakpoint
     * when {@code |r[q] + r[p] - 2 r[j]| > r[j] * sin(dphi) / sin(lambda - dphi) + 3 sigma_r(r[j])}; a
     * breakpoint that is not the first reading of the current segment closes it (pairing in succession).
     */
    private void segmentSecondDerivative(ScanWorkspace ws) {
        int n = ws.n;
        boolean[] usable = ws.usable;
        double[] r = ws.range;
        double factor = gapFactor[1];
        int start = -1;
        int previous = -1;
        int beforePrevious = -1;
        for (int i = 0; i < n; i++) {
            if (!usable[i]) {
                continue;
            }
            if (start < 0 || !linked(ws, previous, i)) {
                // a chain ends at a missing run too long to bridge or a gap that fails the test
                if (start >= 0) {
                    closeSegment(ws, start, previous);
                }
                start = i;
                beforePrevious = -1;
            } else if (beforePrevious >= 0 && previous != start) {
                double rj = r[previous];
                double d2 = r[i] + r[beforePrevious] - 2 * rj;
                if (Math.abs(d2) > rj * factor + noise(rj)) {
                    closeSegment(ws, start, previous);
                    start = i;
                }
                beforePrevious = previous;
            } else {
                beforePrevious = previous;
            }
            previous = i;
        }
        if (start >= 0) {
            closeSegment(ws, start, previous);
        }
    }

    private static void closeSegment(ScanWorkspace ws, int start, int end) {
        int s = ws.segmentCount++;
        ws.segmentStart[s] = start;
        ws.segmentEnd[s] = end;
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

    /**
     * Stage 5 for one segment: the checks, cheapest first; the first that fails is the verdict. An
     * accepted cylinder is appended to the workspace's objects.
     */
    private SegmentVerdict classify(ScanWorkspace ws, int s) {
        int from = ws.segmentStart[s];
        int to = ws.segmentEnd[s];
        if (to - from + 1 < settings.minPoints()) {
            return SegmentVerdict.TOO_FEW_POINTS;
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
        // the segment's usable points, compact, for the fits
        double[] px = ws.fitX;
        double[] py = ws.fitY;
        double[] pr = ws.fitRange;
        int[] beam = ws.fitBeam;
        int m = 0;
        for (int i = from; i <= to; i++) {
            if (ws.usable[i]) {
                px[m] = x[i];
                py[m] = y[i];
                pr[m] = ws.range[i];
                beam[m] = i;
                m++;
            }
        }
        if (m < settings.minPoints()) {
            return SegmentVerdict.TOO_FEW_POINTS;
        }
        // what lies across each end: a closer reading hides part of the object, so does the scan's edge
        boolean hiddenBefore = hiddenAcross(ws, from, -1);
        boolean hiddenAfter = hiddenAcross(ws, to, +1);
        int lo = 0;
        int hi = m - 1;
        SegmentVerdict shape = shape(ws, lo, hi, hiddenBefore, hiddenAfter);
        // mixed pixels: an end reading next to a break (not the scan's edge) that lies well off the circle
        // fitted to the other readings lies between two surfaces and is trimmed. Tried where it matters and
        // is cheap: when the circle was accepted or only just failed the residual bound, on the end that
        // lies farther off it (if more than 1.5 sigma_r); the refit without it is kept when it is a
        // cylinder that the end lies clearly (3 sigma_r) off
        boolean nearMiss = shape == SegmentVerdict.RESIDUAL_TOO_LARGE
                && fitter.rms() < 2 * settings.maxResidualM(accuracy.sigmaM(mean(pr, lo, hi)));
        if (nearMiss && hi - lo + 1 >= CORNER_MIN_POINTS
                && cornerLike(px, py, lo, hi, fitter.rms(), accuracy.sigmaM(mean(pr, lo, hi)))) {
            // the residual is high because this is a corner, not because of a stray end: trimming an end
            // would leave too few readings to tell the corner from an arc
            return SegmentVerdict.CORNER_LIKE;
        }
        if (shape == SegmentVerdict.CYLINDER || nearMiss) {
            double offLo = from > 0 ? offCircle(px[lo], py[lo]) / accuracy.sigmaM(pr[lo]) : 0;
            double offHi = to < ws.n - 1 ? offCircle(px[hi], py[hi]) / accuracy.sigmaM(pr[hi]) : 0;
            if (Math.max(offLo, offHi) > SUSPECT_SIGMAS) {
                int end = offLo >= offHi ? lo : hi;
                int a = end == lo ? lo + 1 : lo;
                int b = end == hi ? hi - 1 : hi;
                if (CircleFitter.lineResidual(px, py, a, b) < settings.minLineResidualM(accuracy.sigmaM(mean(pr, a, b)))) {
                    // a straight piece whose stray end reading alone made it look curved
                    return SegmentVerdict.LINE_LIKE;
                }
                SegmentVerdict trimmed = b - a + 1 >= settings.minPoints() ? shape(ws, a, b, hiddenBefore, hiddenAfter)
                        : SegmentVerdict.TOO_FEW_POINTS;
                if (trimmed == SegmentVerdict.CYLINDER
                        && offCircle(px[end], py[end]) > MIXED_PIXEL_SIGMAS * accuracy.sigmaM(pr[end])) {
                    lo = a;
                    hi = b;
                    shape = trimmed;
                } else if (shape == SegmentVerdict.CYLINDER) {
                    // no mixed pixel after all: back to the circle of every reading
                    shape = shape(ws, lo, hi, hiddenBefore, hiddenAfter);
                }
            }
        }
        if (shape != SegmentVerdict.CYLINDER) {
            return shape;
        }
        int count = hi - lo + 1;
        double rms = fitter.rms();
        double radius = fitter.radius();
        double cx = fitter.centreX();
        double cy = fitter.centreY();
        double centreRange = Math.sqrt(cx * cx + cy * cy);
        int first = beam[lo];
        int last = beam[hi];
        // visibility: the silhouette (centre bearing +- asin(r / |c|)) against the beams that saw it
        double half = Math.asin(Math.min(1.0, radius / centreRange));
        double relative = bearingFrom(ws, first, cx, cy);
        double span = (last - first) * ws.angleStepRad;
        double tolerance = TRUNCATION_TOLERANCE_STEPS * ws.angleStepRad;
        boolean partial = hiddenBefore && relative - half < -tolerance || hiddenAfter && relative + half > span + tolerance;
        double seenFrom = Math.max(relative - half, -0.5 * ws.angleStepRad);
        double seenTo = Math.min(relative + half, span + 0.5 * ws.angleStepRad);
        double fraction = Math.max(0, Math.min(1, (seenTo - seenFrom) / (2 * half)));
        if (partial && (!settings.acceptOccluded() || fraction < settings.minVisibleFraction())) {
            return SegmentVerdict.OCCLUDED;
        }
        if (hiddenBefore && hiddenAfter && count < CORNER_MIN_POINTS) {
            // a few readings seen through a gap between two closer objects: a piece of whatever lies
            // behind (usually a wall) fits a small circle as well as a cylinder would
            return SegmentVerdict.OCCLUDED;
        }
        int k = ws.objectCount++;
        ws.objectX[k] = cx;
        ws.objectY[k] = cy;
        ws.objectRadius[k] = radius;
        ws.objectResidual[k] = rms;
        ws.objectSegment[k] = s;
        ws.objectPoints[k] = count;
        ws.objectFirstBeam[k] = first;
        ws.objectLastBeam[k] = last;
        ws.objectPartial[k] = partial;
        ws.objectVisibleFraction[k] = fraction;
        return SegmentVerdict.CYLINDER;
    }

    /**
     * Fits the circle to the segment's compact points {@code [lo..hi]} and runs the shape checks:
     * residual, convex towards the sensor with the centre inside the bearings (unless that side is
     * hidden), clearly better than a line, not a corner of two straight pieces.
     *
     * @return {@link SegmentVerdict#CYLINDER} when all pass (the fitter holds the circle), else the first failure
     */
    private SegmentVerdict shape(ScanWorkspace ws, int lo, int hi, boolean hiddenBefore, boolean hiddenAfter) {
        double[] px = ws.fitX;
        double[] py = ws.fitY;
        double[] pr = ws.fitRange;
        double meanRange = mean(pr, lo, hi);
        double sigma = accuracy.sigmaM(meanRange);
        SegmentVerdict fit = fit(px, py, lo, hi, sigma);
        if (fit != null) {
            return fit;
        }
        int count = hi - lo + 1;
        double rms = fitter.rms();
        if (rms > settings.maxResidualM(sigma)) {
            return SegmentVerdict.RESIDUAL_TOO_LARGE;
        }
        double cx = fitter.centreX();
        double cy = fitter.centreY();
        int first = ws.fitBeam[lo];
        int last = ws.fitBeam[hi];
        // seen from outside, every visible point of a circle is closer than its centre, and the
        // centre's bearing lies between the first and last beam (cross products: no trigonometry)
        boolean afterFirst = ws.cos[first] * cy - ws.sin[first] * cx >= 0;
        boolean beforeLast = cx * ws.sin[last] - cy * ws.cos[last] >= 0;
        if (Math.sqrt(cx * cx + cy * cy) - meanRange < CONVEX_MARGIN * fitter.radius()
                || !afterFirst && !hiddenBefore || !beforeLast && !hiddenAfter) {
            return SegmentVerdict.NOT_CONVEX;
        }
        if (fitter.lineResidual() < settings.lineRatio() * rms) {
            return SegmentVerdict.LINE_LIKE;
        }
        if (count >= CORNER_MIN_POINTS && cornerLike(px, py, lo, hi, rms, sigma)) {
            return SegmentVerdict.CORNER_LIKE;
        }
        return SegmentVerdict.CYLINDER;
    }

    /**
     * Whether two straight pieces explain the points {@code [lo..hi]} significantly better than the
     * circle with RMS residual {@code rms} does (the noise is the larger of the datasheet's sigma and
     * what the circle leaves: a noisier laser than its datasheet says must not turn every arc into a
     * corner).
     */
    private static boolean cornerLike(double[] px, double[] py, int lo, int hi, double rms, double sigma) {
        int count = hi - lo + 1;
        double twoLines = twoLineSquares(px, py, lo, hi);
        double noise2 = Math.max(sigma * sigma, rms * rms);
        return rms * rms * count - twoLines > CORNER_SIGNIFICANCE * noise2;
    }

    /** Whether compact point {@code k} is a trimmable end that lies suspiciously far off the current circle. */
    private boolean suspect(ScanWorkspace ws, int k, boolean nextToABreak) {
        return nextToABreak && offCircle(ws.fitX[k], ws.fitY[k]) > SUSPECT_SIGMAS * accuracy.sigmaM(ws.fitRange[k]);
    }

    /**
     * Fits the circle to {@code px/py[lo..hi]}: algebraic, straightness, radius plausibility, then
     * Gauss-Newton (or the fixed-radius fit) and the radius bounds.
     *
     * @return null when the fit stands (the fitter holds it), else the verdict that rejects it
     */
    private SegmentVerdict fit(double[] px, double[] py, int lo, int hi, double sigma) {
        if (!fitter.fitAlgebraicCircle(px, py, lo, hi)) {
            return SegmentVerdict.FIT_FAILED;
        }
        if (fitter.lineResidual() < settings.minLineResidualM(sigma)) {
            return SegmentVerdict.LINE_LIKE;
        }
        if (settings.hasFixedRadius()) {
            if (!fitter.fitFixedRadius(px, py, lo, hi, settings.fixedRadiusM(), REFINE_ITERATIONS + 3)) {
                return SegmentVerdict.FIT_FAILED;
            }
            return null;
        }
        // far outside the bounds no refinement brings it back: spare the iterations
        double algebraic = fitter.radius();
        if (algebraic > 2 * settings.maxRadiusM() || algebraic < 0.5 * settings.minRadiusM()) {
            return SegmentVerdict.RADIUS_OUT_OF_RANGE;
        }
        int iterations = settings.refine() ? REFINE_ITERATIONS : 0;
        // give up after the first pass when the algebraic circle is far worse than either bound it must
        // meet: the residual bound, or a line's residual over the line ratio (refinement lowers the
        // residual by a few percent on such arcs, never by half)
        double giveUp = Math.min(GIVE_UP_RESIDUALS * settings.maxResidualM(sigma),
                2 * fitter.lineResidual() / settings.lineRatio());
        fitter.refine(px, py, lo, hi, iterations, giveUp);
        double radius = fitter.radius();
        if (radius < (1 - RADIUS_MARGIN) * settings.minRadiusM() || radius > (1 + RADIUS_MARGIN) * settings.maxRadiusM()) {
            return SegmentVerdict.RADIUS_OUT_OF_RANGE;
        }
        return null;
    }

    /** Distance of a point from the fitter's current circle, m. */
    private double offCircle(double px, double py) {
        double dx = px - fitter.centreX();
        double dy = py - fitter.centreY();
        return Math.abs(Math.sqrt(dx * dx + dy * dy) - fitter.radius());
    }

    /**
     * Whether what lies across the end {@code end} of a segment (direction -1: before it, +1: after
     * it) can hide part of the object: the edge of the field of view, or the first valid reading within
     * the bridge distance being closer. A missing reading alone hides nothing.
     */
    private boolean hiddenAcross(ScanWorkspace ws, int end, int direction) {
        int reach = settings.bridgeBeams() + 1;
        for (int k = 1; k <= reach; k++) {
            int i = end + direction * k;
            if (i < 0 || i >= ws.n) {
                return true;
            }
            if (ws.valid[i]) {
                return ws.range[i] < ws.range[end];
            }
        }
        return false;
    }

    /**
     * Sum of squared residuals of the two-line model that meets at the reading farthest from the chord:
     * each line a total-least-squares fit of one side (the apex in both), m^2. Infinite without an
     * interior reading.
     */
    static double twoLineSquares(double[] px, double[] py, int lo, int hi) {
        double cx = px[hi] - px[lo];
        double cy = py[hi] - py[lo];
        int apex = -1;
        double farthest = -1;
        for (int i = lo + 1; i < hi; i++) {
            double d = Math.abs(cx * (py[i] - py[lo]) - cy * (px[i] - px[lo]));
            if (d > farthest) {
                farthest = d;
                apex = i;
            }
        }
        if (apex < 0) {
            return Double.POSITIVE_INFINITY;
        }
        double left = CircleFitter.lineResidual(px, py, lo, apex);
        double right = CircleFitter.lineResidual(px, py, apex, hi);
        return left * left * (apex - lo + 1) + right * right * (hi - apex + 1);
    }

    private static double mean(double[] v, int lo, int hi) {
        double sum = 0;
        for (int i = lo; i <= hi; i++) {
            sum += v[i];
        }
        return sum / (hi - lo + 1);
    }

    /** Bearing of a point relative to beam {@code from}, in (-pi, pi] (works for scans that cross +-180 deg). */
    private static double bearingFrom(ScanWorkspace ws, int from, double px, double py) {
        double d = Math.atan2(py, px) - ws.angleRad(from);
        while (d > Math.PI) {
            d -= 2 * Math.PI;
        }
        while (d <= -Math.PI) {
            d += 2 * Math.PI;
        }
        return d;
    }
}
