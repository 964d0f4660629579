package edu.robotics.detect;

import edu.robotics.framework.data.LaserRangeScanData;
import java.util.Objects;

/**
 * The paper's laser object detector, as a pure algorithm over a {@link ScanWorkspace}. One scan goes
 * through these stages, in this order (each is one method below, or a class of its own):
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
 *   <li>classification per segment ({@link SegmentClassifier}): point count and chord gates; a
 *       centred-and-scaled algebraic circle fit refined by Gauss-Newton (or a fixed-radius fit), the
 *       radius bounded by the silhouette too; interior outliers left out; mixed pixels at the segment's
 *       ends (readings between a foreground and a background surface) trimmed and the circle fitted
 *       again; radius, residual, convex towards the sensor, clearly better than a line, not a corner of
 *       two straight pieces; and visibility: a cylinder partly hidden by a closer object or the
 *       field-of-view edge is reported flagged, with the fraction of its silhouette seen;</li>
 *   <li>{@link #dropDuplicates duplicates}: of two overlapping circles (one cylinder in two pieces)
 *       only the one fitted to more readings is kept.</li>
 * </ol>
 * The reported position is the fitted centre, never the point centroid (which lies about 0.8 R in
 * front of the axis). {@link #detect} allocates nothing once the workspace is sized.
 *
 * <p>Not thread-safe (it keeps fit scratch state): one detector per thread, like the workspace.
 */
public final class CylinderDetector {
    private final DetectorSettings settings;
    private final AdaptiveBreakpointCriterion criterion = new AdaptiveBreakpointCriterion();
    private final SegmentClassifier classifier;

    /** Per scan: the accuracy model and the adaptive factors for gaps of 1..bridge+1 steps (NaN: lambda too small). */
    private RangeAccuracy accuracy;
    private final double[] gapFactor = new double[DetectorSettings.MAX_BRIDGE_BEAMS + 2];
    private double nearNoise;
    private double farNoise;
    private double noiseBreak;
    private double proportionalNoise;

    public CylinderDetector(DetectorSettings settings) {
        this.settings = Objects.requireNonNull(settings, "settings");
        this.classifier = new SegmentClassifier(settings);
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
            ws.verdict[s] = classifier.classify(ws, s);
        }
        dropDuplicates(ws);
        return ws.objectCount;
    }

    /** Sets up the breakpoint constants for this scan's step and the range accuracy for its device. */
    private void configure(ScanWorkspace ws) {
        RangeAccuracy a = settings.accuracyFor(ws.maxRangeM);
        criterion.configure(ws.angleStepRad, settings.lambdaRad(), a.sigmaM(1.0));
        if (a != accuracy) {
            accuracy = a;
            classifier.configure(a);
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
     * Two solid cylinders cannot overlap: of two accepted circles that do (centres closer than the sum
     * of their radii), both are pieces of one cylinder split by a stray reading or a closer object, and
     * the one fitted to fewer readings is dropped ({@link SegmentVerdict#DUPLICATE}).
     */
    static void dropDuplicates(ScanWorkspace ws) {
        int kept = 0;
        for (int k = 0; k < ws.objectCount; k++) {
            int twin = -1;
            for (int j = 0; j < ws.objectCount; j++) {
                if (j != k && overlap(ws, j, k)
                        && (ws.objectPoints[j] > ws.objectPoints[k] || ws.objectPoints[j] == ws.objectPoints[k] && j < k)) {
                    twin = j;
                    break;
                }
            }
            if (twin >= 0) {
                ws.verdict[ws.objectSegment[k]] = SegmentVerdict.DUPLICATE;
            }
        }
        for (int k = 0; k < ws.objectCount; k++) {
            if (ws.verdict[ws.objectSegment[k]] == SegmentVerdict.DUPLICATE) {
                continue;
            }
            if (kept != k) {
                ws.moveObject(k, kept);
            }
            kept++;
        }
        ws.objectCount = kept;
    }

    private static boolean overlap(ScanWorkspace ws, int a, int b) {
        double d = Math.hypot(ws.objectX[a] - ws.objectX[b], ws.objectY[a] - ws.objectY[b]);
        return d < ws.objectRadius[a] + ws.objectRadius[b];
    }
}
