package edu.robotics.detect;

import java.util.Objects;

/**
 * Stage 5 of the detector: decides for each segment whether it is a cylinder, and where. The tests
 * measure against the device's range noise sigma_r (from {@link RangeAccuracy}, at the segment's mean
 * range), cheapest first; the first that fails is the segment's {@link SegmentVerdict}:
 * <ol>
 *   <li>enough readings ({@code min_points}: three points always lie on a circle) and a chord within
 *       the radius bounds;</li>
 *   <li>curvature at all: the best line must leave at least {@code min_line_residual_m} (RMS);</li>
 *   <li>the radius: the algebraic circle (centred and scaled Kasa fit) refined by Gauss-Newton; the
 *       silhouette bounds it independently: n beams on a cylinder at distance d mean an angular width
 *       between (n - 1) and (n + 1) steps (the lower bound always, the upper bound only when both ends
 *       are free, no closer object and no field-of-view edge across them), so the radius lies between
 *       {@code d sin((n - 1) dphi / 2)} and {@code d sin((n + 1) dphi / 2)}. Thin poles and chair legs
 *       (too narrow for the radius bound) and pillars (too wide) fail here whatever the noisy fit says;
 *       a fit outside the silhouette's bounds is refitted with the radius at the nearer bound;</li>
 *   <li>interior outliers: a reading more than {@link #OUTLIER_SIGMAS} sigma_r off the circle, away
 *       from the segment's ends (a spurious return the breakpoint test did not separate, a heavy noise
 *       tail), is left out of the fit, at most {@link #MAX_OUTLIERS} of them;</li>
 *   <li>the RMS residual at most {@code max_residual_m} (3 sigma_r);</li>
 *   <li>convex towards the sensor: the centre behind the points and inside their bearings (unless
 *       that side is hidden);</li>
 *   <li>better than a line: the line's RMS residual at least {@code line_ratio} times the circle's;</li>
 *   <li>not a corner: with six or more readings, two lines meeting at the reading farthest from the
 *       chord must not leave a sum of squares smaller than the circle's by more than
 *       {@link #CORNER_SIGNIFICANCE} noise squared (the 95 % point of chi-square with one degree of
 *       freedom; noise the larger of sigma_r and the circle's RMS).</li>
 * </ol>
 * Then the segment's end readings: a mixed pixel (a beam across a depth edge returns a range between
 * the surfaces, Ye and Borenstein 2002) next to a break is trimmed when the segment without it is a
 * cylinder the reading lies clearly off. Last, visibility: a cylinder that a closer object or the field
 * of view partly hides is flagged with the fraction of its silhouette seen; one whose readings reach
 * the edge of the field of view is always flagged (it may go on beyond the edge).
 *
 * <p>Not thread-safe; allocates nothing per scan.
 */
final class SegmentClassifier {
    /** Gauss-Newton steps after the algebraic fit (two gave the same quality as three on both benchmark worlds). */
    static final int REFINE_ITERATIONS = 2;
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
    /** Corner test: the 95 % point of chi-square, one degree of freedom. */
    static final double CORNER_SIGNIFICANCE = 4.0;
    /** Fewest readings for the corner test: on fewer, two lines and an arc cannot be told apart. */
    static final int CORNER_MIN_POINTS = 6;
    /** An interior reading this many sigma_r off the circle is an outlier and is left out of the fit. */
    static final double OUTLIER_SIGMAS = 4.0;
    /** Most interior outliers left out of one segment's fit. */
    static final int MAX_OUTLIERS = 2;
    /**
     * Relative margin on the radius bounds: a fitted radius is uncertain by several percent on short
     * noisy arcs, so a cylinder at the configured bound is not lost to its own fit noise.
     */
    static final double RADIUS_MARGIN = 0.1;

    private final DetectorSettings settings;
    private final CircleFitter fitter = new CircleFitter();
    private RangeAccuracy accuracy;

    /** Readings the last {@link #shape} fitted (its range less the interior outliers). */
    private int fitted;

    SegmentClassifier(DetectorSettings settings) {
        this.settings = Objects.requireNonNull(settings, "settings");
    }

    /** Sets the range accuracy for the next scan's segments. */
    void configure(RangeAccuracy accuracy) {
        this.accuracy = accuracy;
    }

    /**
     * Classifies segment {@code s} of the workspace; an accepted cylinder is appended to the
     * workspace's objects.
     */
    SegmentVerdict classify(ScanWorkspace ws, int s) {
        int from = ws.segmentStart[s];
        int to = ws.segmentEnd[s];
        if (to - from + 1 < settings.minPoints()) {
            return SegmentVerdict.TOO_FEW_POINTS;
        }
        double cdx = ws.x[to] - ws.x[from];
        double cdy = ws.y[to] - ws.y[from];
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
                px[m] = ws.x[i];
                py[m] = ws.y[i];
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
        SegmentVerdict shape = shape(ws, lo, hi, hiddenBefore, hiddenAfter, CORNER_MIN_POINTS);
        // mixed pixels: an end reading next to a break (not the scan's edge) that lies well off the circle
        // fitted to the other readings lies between two surfaces and is trimmed. Tried when the circle was
        // accepted, or failed on what such a reading causes (a residual just too large, a corner, a
        // radius): on the end that lies farther off the circle (if more than 1.5 sigma_r); the refit
        // without it is kept when it is a cylinder that the end lies clearly (3 sigma_r) off
        if (trimmable(shape, ws, lo, hi)) {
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
                // (the corner test still applies to a trimmed segment that had enough readings for it)
                SegmentVerdict trimmed = b - a + 1 >= settings.minPoints()
                        ? shape(ws, a, b, hiddenBefore, hiddenAfter, CORNER_MIN_POINTS - 1) : SegmentVerdict.TOO_FEW_POINTS;
                if (trimmed == SegmentVerdict.CYLINDER
                        && offCircle(px[end], py[end]) > MIXED_PIXEL_SIGMAS * accuracy.sigmaM(pr[end])) {
                    lo = a;
                    hi = b;
                    shape = trimmed;
                } else if (shape == SegmentVerdict.CYLINDER) {
                    // no mixed pixel after all: back to the circle of every reading
                    shape = shape(ws, lo, hi, hiddenBefore, hiddenAfter, CORNER_MIN_POINTS);
                }
            }
        }
        if (shape != SegmentVerdict.CYLINDER) {
            return shape;
        }
        return visibility(ws, s, lo, hi, hiddenBefore, hiddenAfter);
    }

    /** Whether a verdict may come from a mixed pixel at an end, and a circle is there to measure the ends against. */
    private boolean trimmable(SegmentVerdict shape, ScanWorkspace ws, int lo, int hi) {
        switch (shape) {
            case CYLINDER:
                return fitter.radius() > 0;
            case RESIDUAL_TOO_LARGE:
                return fitter.rms() < 2 * settings.maxResidualM(accuracy.sigmaM(mean(ws.fitRange, lo, hi)));
            default:
                return false;
        }
    }

    /**
     * The accepted circle of the readings {@code [lo..hi]} against the beams that saw it: flags it
     * partly hidden, with the seen fraction of its silhouette, or drops it as {@code OCCLUDED}; appends
     * the cylinder to the workspace.
     */
    private SegmentVerdict visibility(ScanWorkspace ws, int s, int lo, int hi, boolean hiddenBefore, boolean hiddenAfter) {
        int count = fitted;
        double rms = fitter.rms();
        double radius = fitter.radius();
        double cx = fitter.centreX();
        double cy = fitter.centreY();
        double centreRange = Math.sqrt(cx * cx + cy * cy);
        int first = ws.fitBeam[lo];
        int last = ws.fitBeam[hi];
        // the silhouette (centre bearing +- asin(r / |c|)) against the beams that saw it
        double half = Math.asin(Math.min(1.0, radius / centreRange));
        double relative = bearingFrom(ws, first, cx, cy);
        double span = (last - first) * ws.angleStepRad;
        double tolerance = TRUNCATION_TOLERANCE_STEPS * ws.angleStepRad;
        // an object whose readings reach the edge of the field of view may go on beyond it: whatever the
        // fitted silhouette says, the scan cannot show that it ends there
        boolean cutByEdge = reachesEdge(ws, ws.segmentStart[s], -1) || reachesEdge(ws, ws.segmentEnd[s], +1);
        boolean partial = cutByEdge || hiddenBefore && relative - half < -tolerance
                || hiddenAfter && relative + half > span + tolerance;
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
     * Fits the circle to the segment's compact points {@code [lo..hi]} (less interior outliers) and
     * runs the shape tests; the corner test runs on {@code cornerMinPoints} readings or more.
     *
     * @return {@link SegmentVerdict#CYLINDER} when all pass (the fitter holds the circle), else the first failure
     */
    private SegmentVerdict shape(ScanWorkspace ws, int lo, int hi, boolean hiddenBefore, boolean hiddenAfter,
                                 int cornerMinPoints) {
        // the points go to scratch arrays, where interior outliers can be dropped
        double[] qx = ws.scratchX;
        double[] qy = ws.scratchY;
        int count = hi - lo + 1;
        System.arraycopy(ws.fitX, lo, qx, 0, count);
        System.arraycopy(ws.fitY, lo, qy, 0, count);
        fitted = count;
        double meanRange = mean(ws.fitRange, lo, hi);
        double sigma = accuracy.sigmaM(meanRange);
        double s2 = sigma * sigma;
        boolean bothFree = !hiddenBefore && !hiddenAfter;
        double minLineResidual = settings.minLineResidualM(sigma);
        if (chordResidual(qx, qy, count) < minLineResidual) {
            // the line through the end points already fits this well, so the best line fits better:
            // LINE_LIKE without the circle fit (a third of the segments that get this far, on real scans)
            return SegmentVerdict.LINE_LIKE;
        }
        if (!fitter.fitAlgebraicCircle(qx, qy, 0, count - 1)) {
            return SegmentVerdict.FIT_FAILED;
        }
        if (fitter.lineResidual() < minLineResidual) {
            // too straight for any circle to matter
            return SegmentVerdict.LINE_LIKE;
        }
        int first = ws.fitBeam[lo];
        int last = ws.fitBeam[hi];
        double lowest;
        double highest;
        if (settings.hasFixedRadius()) {
            lowest = settings.fixedRadiusM();
            highest = lowest;
        } else {
            double algebraic = fitter.radius();
            if (algebraic > 2 * settings.maxRadiusM() || algebraic < 0.5 * settings.minRadiusM()) {
                // far outside the bounds no refinement brings it back: spare the iterations
                return SegmentVerdict.RADIUS_OUT_OF_RANGE;
            }
            // the silhouette: n beams on it mean an angular width between (n - 1) and (n + 1) steps
            lowest = (1 - RADIUS_MARGIN) * settings.minRadiusM();
            highest = (1 + RADIUS_MARGIN) * settings.maxRadiusM();
            int beams = last - first + 1;
            double halfStep = 0.5 * ws.angleStepRad;
            double centreRange = Math.hypot(fitter.centreX(), fitter.centreY());
            lowest = Math.max(lowest, centreRange * Math.sin((beams - 1) * halfStep));
            if (bothFree) {
                highest = Math.min(highest, centreRange * Math.sin((beams + 1) * halfStep));
            }
            if (lowest > highest) {
                return SegmentVerdict.RADIUS_OUT_OF_RANGE;
            }
            // give up after the first pass when the algebraic circle is far worse than either bound it
            // must meet: the residual bound, or a line's residual over the line ratio (refinement lowers
            // the residual by a few percent on such arcs, never by half)
            fitter.refine(qx, qy, 0, count - 1, settings.refine() ? REFINE_ITERATIONS : 0,
                    Math.min(GIVE_UP_RESIDUALS * settings.maxResidualM(sigma),
                            2 * fitter.lineResidual() / settings.lineRatio()));
        }
        if (fitter.rms() > settings.maxResidualM(sigma)) {
            if (!outliersCouldExplain(qx, qy, count, sigma)) {
                // rejected either way, and too far over the bound for a mixed pixel to be trimmed
                return SegmentVerdict.RESIDUAL_TOO_LARGE;
            }
            if (count >= cornerMinPoints && cornerLike(qx, qy, count, s2)) {
                // a corner's apex lies far off the circle too; it is no stray reading to leave out
                return SegmentVerdict.CORNER_LIKE;
            }
            // a stray reading inside the arc (a spurious return the breakpoint test let through, a noise
            // tail) spoils the fit: leave it out rather than lose the arc
            count = dropInteriorOutliers(qx, qy, count, sigma);
        }
        double radius = fitter.radius();
        if (settings.hasFixedRadius()) {
            if (!fitter.fitFixedRadius(qx, qy, 0, count - 1, settings.fixedRadiusM(), REFINE_ITERATIONS + 3)) {
                return SegmentVerdict.FIT_FAILED;
            }
        } else if (radius < lowest || radius > highest) {
            if (radius < (1 - RADIUS_MARGIN) * settings.minRadiusM() || radius > (1 + RADIUS_MARGIN) * settings.maxRadiusM()) {
                return SegmentVerdict.RADIUS_OUT_OF_RANGE;
            }
            // the silhouette knows the radius better than the noisy fit: the centre for the nearer bound
            if (!fitter.fitFixedRadius(qx, qy, 0, count - 1, Math.max(lowest, Math.min(highest, radius)),
                    REFINE_ITERATIONS + 3)) {
                return SegmentVerdict.FIT_FAILED;
            }
        }
        double rms = fitter.rms();
        if (rms > settings.maxResidualM(sigma)) {
            return SegmentVerdict.RESIDUAL_TOO_LARGE;
        }
        double cx = fitter.centreX();
        double cy = fitter.centreY();
        // seen from outside, every visible point of a circle is closer than its centre, and the
        // centre's bearing lies between the first and last beam (cross products: no trigonometry)
        boolean afterFirst = ws.cos[first] * cy - ws.sin[first] * cx >= 0;
        boolean beforeLast = cx * ws.sin[last] - cy * ws.cos[last] >= 0;
        if (Math.sqrt(cx * cx + cy * cy) - meanRange < CONVEX_MARGIN * fitter.radius()
                || !afterFirst && !hiddenBefore || !beforeLast && !hiddenAfter) {
            return SegmentVerdict.NOT_CONVEX;
        }
        if (CircleFitter.lineResidual(qx, qy, 0, count - 1) < settings.lineRatio() * rms) {
            return SegmentVerdict.LINE_LIKE;
        }
        if (count >= cornerMinPoints && cornerLike(qx, qy, count, s2)) {
            // box corners and board ends are two straight pieces; three points on a right angle lie on a
            // circle, so the fit alone cannot tell
            return SegmentVerdict.CORNER_LIKE;
        }
        return SegmentVerdict.CYLINDER;
    }

    /**
     * Whether two lines meeting at the reading farthest from the chord leave a sum of squares smaller
     * than the fitter's circle does by more than the corner significance (noise squared: the larger of
     * sigma_r squared and the circle's mean squared residual).
     */
    private boolean cornerLike(double[] qx, double[] qy, int count, double s2) {
        double rms = fitter.rms();
        return squares(rms, count) - twoLineSquares(qx, qy, 0, count - 1) > CORNER_SIGNIFICANCE * Math.max(s2, rms * rms);
    }

    /**
     * Leaves out of {@code q[0..count-1]} the interior readings (not the two ends) that lie more than
     * {@link #OUTLIER_SIGMAS} sigma_r off the fitter's circle, worst first, refitting after each, while
     * at least {@code min_points} readings remain.
     *
     * @return the number of readings left
     */
    private int dropInteriorOutliers(double[] qx, double[] qy, int count, double sigma) {
        double giveUp = GIVE_UP_RESIDUALS * settings.maxResidualM(sigma);
        for (int dropped = 0; dropped < MAX_OUTLIERS && count - 1 >= settings.minPoints(); dropped++) {
            int worst = -1;
            double off = OUTLIER_SIGMAS * sigma;
            for (int i = 1; i < count - 1; i++) {
                double e = offCircle(qx[i], qy[i]);
                if (e > off) {
                    off = e;
                    worst = i;
                }
            }
            if (worst < 0) {
                break;
            }
            System.arraycopy(qx, worst + 1, qx, worst, count - worst - 1);
            System.arraycopy(qy, worst + 1, qy, worst, count - worst - 1);
            count--;
            if (!fitter.fitAlgebraicCircle(qx, qy, 0, count - 1)) {
                break;
            }
            fitter.refine(qx, qy, 0, count - 1, settings.refine() ? REFINE_ITERATIONS : 0, giveUp);
        }
        fitted = count;
        return count;
    }

    /**
     * Whether leaving out the {@link #MAX_OUTLIERS} (two) interior readings farthest off the fitter's
     * circle could bring it near the residual bound: false when the other readings alone still leave
     * more than the refinement's give-up factor times the bound (RMS), which no refit rescues.
     */
    private boolean outliersCouldExplain(double[] qx, double[] qy, int count, double sigma) {
        double total = 0;
        double worst1 = 0;
        double worst2 = 0;
        for (int i = 0; i < count; i++) {
            double e = offCircle(qx[i], qy[i]);
            double e2 = e * e;
            total += e2;
            if (i == 0 || i == count - 1) {
                continue;
            }
            if (e2 > worst1) {
                worst2 = worst1;
                worst1 = e2;
            } else if (e2 > worst2) {
                worst2 = e2;
            }
        }
        double giveUp = GIVE_UP_RESIDUALS * settings.maxResidualM(sigma);
        return total - worst1 - worst2 <= giveUp * giveUp * (count - MAX_OUTLIERS);
    }

    /**
     * RMS distance of {@code q[0..count-1]} from the line through the first and last point, m: never
     * below the total-least-squares line's residual, which minimises it over all lines.
     */
    private static double chordResidual(double[] qx, double[] qy, int count) {
        double ux = qx[count - 1] - qx[0];
        double uy = qy[count - 1] - qy[0];
        double length2 = ux * ux + uy * uy;
        double sum = 0;
        for (int i = 1; i < count - 1; i++) {
            double cross = ux * (qy[i] - qy[0]) - uy * (qx[i] - qx[0]);
            sum += cross * cross;
        }
        return Math.sqrt(sum / (length2 * count));
    }

    private static double squares(double rms, int count) {
        return rms * rms * count;
    }

    /** Distance of a point from the fitter's current circle, m. */
    private double offCircle(double px, double py) {
        double dx = px - fitter.centreX();
        double dy = py - fitter.centreY();
        return Math.abs(Math.sqrt(dx * dx + dy * dy) - fitter.radius());
    }

    /** What lies across a segment's end: nothing that hides, a closer reading, or the field of view's edge. */
    private static final int ACROSS_FREE = 0;
    private static final int ACROSS_CLOSER = 1;
    private static final int ACROSS_EDGE = 2;

    /**
     * What lies across the end {@code end} of a segment (direction -1: before it, +1: after it) within
     * the bridge distance: the edge of the field of view ({@link #ACROSS_EDGE}), a first valid reading
     * that is closer ({@link #ACROSS_CLOSER}), or neither ({@link #ACROSS_FREE}; a missing reading
     * alone hides nothing).
     */
    private int across(ScanWorkspace ws, int end, int direction) {
        int reach = settings.bridgeBeams() + 1;
        for (int k = 1; k <= reach; k++) {
            int i = end + direction * k;
            if (i < 0 || i >= ws.n) {
                return ACROSS_EDGE;
            }
            if (ws.valid[i]) {
                return ws.range[i] < ws.range[end] ? ACROSS_CLOSER : ACROSS_FREE;
            }
        }
        return ACROSS_FREE;
    }

    /** Whether what lies across a segment's end can hide part of the object (a closer reading or the edge). */
    private boolean hiddenAcross(ScanWorkspace ws, int end, int direction) {
        return across(ws, end, direction) != ACROSS_FREE;
    }

    /** Whether nothing but missing readings lies between a segment's end and the edge of the field of view. */
    private boolean reachesEdge(ScanWorkspace ws, int end, int direction) {
        return across(ws, end, direction) == ACROSS_EDGE;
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
