package edu.robotics.detect;

import edu.robotics.framework.data.LaserRangeScanData;
import java.util.Arrays;

/**
 * The preallocated per-scan state of the detector: the loaded scan (ranges in metres, validity;
 * Cartesian points only for the segments that get fitted), the second-derivative image, the
 * breakpoints, the segments with their verdicts, and the detected cylinders. {@link CylinderDetector#detect} overwrites it for every scan; arrays
 * grow only when a scan has more readings than any before, so steady state allocates nothing.
 *
 * <p>Not thread-safe: one workspace per thread. Readers copy what they keep ({@link ScanFeatures}).
 * Coordinates are in the laser frame: x forward, y left, angles counter-clockwise.
 */
public final class ScanWorkspace {
    int n;
    long scanCounter;
    long acquisitionNanos;
    double startAngleRad;
    double angleStepRad;

    double[] range = new double[0];
    boolean[] valid = new boolean[0];
    double[] x = new double[0];
    double[] y = new double[0];
    double[] secondDerivative = new double[0];
    /** The scan's maximum range, m (chooses the range accuracy model when it is not configured). */
    double maxRangeM = Double.POSITIVE_INFINITY;

    /** Valid and not repaired away: the readings segments and fits are made of. */
    boolean[] usable = new boolean[0];
    /** {@code jump[i]}: the breakpoint test separates readings i-1 and i (true where either is invalid). */
    boolean[] jump = new boolean[0];
    /** Single-beam outliers the repair step took out (beam indices, ascending). */
    int[] repaired = new int[0];
    int repairedCount;

    /** Compact copy of the points of the segment being fitted: usable readings only. */
    double[] fitX = new double[0];
    double[] fitY = new double[0];
    double[] fitRange = new double[0];
    int[] fitBeam = new int[0];
    /** Scratch points for a refit without one reading. */
    double[] scratchX = new double[0];
    double[] scratchY = new double[0];

    private int[] mmBuffer = new int[0];
    double[] cos = new double[0];
    double[] sin = new double[0];
    private int tableCount = -1;
    private double tableStart = Double.NaN;
    private double tableStep = Double.NaN;

    int[] breakpoints = new int[0];
    int breakpointCount;

    int[] segmentStart = new int[0];
    int[] segmentEnd = new int[0];
    SegmentVerdict[] verdict = new SegmentVerdict[0];
    int segmentCount;

    double[] objectX = new double[0];
    double[] objectY = new double[0];
    double[] objectRadius = new double[0];
    double[] objectResidual = new double[0];
    int[] objectSegment = new int[0];
    int[] objectPoints = new int[0];
    int[] objectFirstBeam = new int[0];
    int[] objectLastBeam = new int[0];
    boolean[] objectPartial = new boolean[0];
    double[] objectVisibleFraction = new double[0];
    int objectCount;

    /** An empty workspace; the first scans size it. */
    public ScanWorkspace() {
    }

    /** A workspace already sized for scans of up to {@code readings} readings. */
    public ScanWorkspace(int readings) {
        ensureCapacity(readings);
    }

    /**
     * Loads a framework scan: ranges converted from mm to m; a reading is valid when its state is
     * VALID and its range is positive and below the device's maximum range (the LMS200 codes
     * start at the maximum).
     */
    public void load(LaserRangeScanData scan) {
        int count = scan.count();
        ensureCapacity(count);
        begin(count, scan.startAngleRad(), scan.angleStepRad(), scan.scanCounter(), scan.acquisitionNanos());
        int max = scan.maxRangeMm() > 0 ? scan.maxRangeMm() : Integer.MAX_VALUE;
        maxRangeM = scan.maxRangeMm() > 0 ? scan.maxRangeMm() * 0.001 : Double.POSITIVE_INFINITY;
        int[] mm = mmBuffer;
        double[] r = range;
        boolean[] ok = valid;
        scan.copyRangesMm(mm);
        // three simple loops rather than one: the JIT vectorises each of them (measured 2x faster)
        for (int i = 0; i < count; i++) {
            int v = mm[i];
            ok[i] = v > 0 & v < max;
        }
        for (int i = 0; i < count; i++) {
            ok[i] &= scan.isValid(i);
        }
        for (int i = 0; i < count; i++) {
            r[i] = ok[i] ? mm[i] * 0.001 : Double.NaN;
        }
    }

    /**
     * Loads ranges in metres. A reading is valid when {@code validMask} (may be {@code null}: all)
     * says so and its range is finite, positive and below {@code maxRangeM}.
     */
    public void load(double[] rangesM, boolean[] validMask, int count, double startAngleRad, double angleStepRad,
                     double maxRangeM) {
        if (count > rangesM.length || (validMask != null && count > validMask.length)) {
            throw new IllegalArgumentException("count " + count + " exceeds the arrays");
        }
        ensureCapacity(count);
        begin(count, startAngleRad, angleStepRad, 0, 0);
        this.maxRangeM = maxRangeM;
        for (int i = 0; i < count; i++) {
            double v = rangesM[i];
            boolean good = (validMask == null || validMask[i]) && v > 0 && v < maxRangeM;
            valid[i] = good;
            range[i] = good ? v : Double.NaN;
        }
    }

    /** Sets the scan counter and acquisition time reported with the results (for {@code load(double[]...)}). */
    public void stamp(long counter, long acquisitionTimeNanos) {
        this.scanCounter = counter;
        this.acquisitionNanos = acquisitionTimeNanos;
    }

    /** Starts a new scan: geometry, stamps, cleared results, and the angle tables when the geometry changed. */
    private void begin(int count, double start, double step, long counter, long acquisition) {
        if (!(step > 0) || !Double.isFinite(start)) {
            throw new IllegalArgumentException("angle step must be positive and start finite");
        }
        n = count;
        startAngleRad = start;
        angleStepRad = step;
        scanCounter = counter;
        acquisitionNanos = acquisition;
        if (count != tableCount || start != tableStart || step != tableStep) {
            for (int i = 0; i < count; i++) {
                double a = start + i * step;
                cos[i] = Math.cos(a);
                sin[i] = Math.sin(a);
            }
            tableCount = count;
            tableStart = start;
            tableStep = step;
        }
        breakpointCount = 0;
        segmentCount = 0;
        objectCount = 0;
        repairedCount = 0;
    }

    private void ensureCapacity(int readings) {
        if (readings <= range.length) {
            return;
        }
        range = new double[readings];
        valid = new boolean[readings];
        x = new double[readings];
        y = new double[readings];
        secondDerivative = new double[readings];
        mmBuffer = new int[readings];
        cos = new double[readings];
        sin = new double[readings];
        tableCount = -1;
        breakpoints = new int[readings];
        // at most one segment per reading
        segmentStart = new int[readings];
        segmentEnd = new int[readings];
        verdict = new SegmentVerdict[readings];
        objectX = new double[readings];
        objectY = new double[readings];
        objectRadius = new double[readings];
        objectResidual = new double[readings];
        objectSegment = new int[readings];
        objectPoints = new int[readings];
        objectFirstBeam = new int[readings];
        objectLastBeam = new int[readings];
        objectPartial = new boolean[readings];
        objectVisibleFraction = new double[readings];
        usable = new boolean[readings];
        jump = new boolean[readings];
        repaired = new int[readings];
        fitX = new double[readings];
        fitY = new double[readings];
        fitRange = new double[readings];
        fitBeam = new int[readings];
        scratchX = new double[readings];
        scratchY = new double[readings];
    }

    /** Moves detected cylinder {@code from} to slot {@code to} (for dropping objects in place). */
    void moveObject(int from, int to) {
        objectX[to] = objectX[from];
        objectY[to] = objectY[from];
        objectRadius[to] = objectRadius[from];
        objectResidual[to] = objectResidual[from];
        objectSegment[to] = objectSegment[from];
        objectPoints[to] = objectPoints[from];
        objectFirstBeam[to] = objectFirstBeam[from];
        objectLastBeam[to] = objectLastBeam[from];
        objectPartial[to] = objectPartial[from];
        objectVisibleFraction[to] = objectVisibleFraction[from];
    }

    /** Number of readings of the loaded scan. */
    public int readingCount() {
        return n;
    }

    public long scanCounter() {
        return scanCounter;
    }

    public long acquisitionNanos() {
        return acquisitionNanos;
    }

    public double startAngleRad() {
        return startAngleRad;
    }

    public double angleStepRad() {
        return angleStepRad;
    }

    /** Angle of reading {@code i}, rad. */
    public double angleRad(int i) {
        return startAngleRad + i * angleStepRad;
    }

    /** Whether reading {@code i} is valid (measured, positive, below the maximum range). */
    public boolean isValid(int i) {
        return valid[i];
    }

    /** Range of reading {@code i}, m, or NaN when invalid. */
    public double rangeM(int i) {
        return range[i];
    }

    /** Point of reading {@code i} in the laser frame, x, m (0 when invalid). */
    public double pointXM(int i) {
        return valid[i] ? range[i] * cos[i] : 0;
    }

    /** Point of reading {@code i} in the laser frame, y, m (0 when invalid). */
    public double pointYM(int i) {
        return valid[i] ? range[i] * sin[i] : 0;
    }

    /** The scan's maximum range, m (infinite when the scan does not say). */
    public double maxRangeM() {
        return maxRangeM;
    }

    /**
     * Whether reading {@code i} went into segments: valid and not taken out as a single-beam outlier
     * by the repair step.
     */
    public boolean isUsable(int i) {
        return usable[i];
    }

    /** Number of readings the repair step took out as single-beam outliers. */
    public int repairedCount() {
        return repairedCount;
    }

    /** Reading taken out as a single-beam outlier, {@code k}-th in ascending order. */
    public int repaired(int k) {
        return repaired[k];
    }

    /** The repaired readings as a new array. */
    public int[] repairedCopy() {
        return Arrays.copyOf(repaired, repairedCount);
    }

    /**
     * The second derivative {@code r[i+1] + r[i-1] - 2 r[i]} (paper eq. 4) at reading {@code i}, m;
     * NaN where any of the three readings is invalid, and at both ends of the scan.
     */
    public double secondDerivativeM(int i) {
        return secondDerivative[i];
    }

    /** Number of breakpoints. */
    public int breakpointCount() {
        return breakpointCount;
    }

    /**
     * Breakpoint {@code k} (ascending beam indices): a valid reading next to a discontinuity, i.e.
     * both readings of a pair the adaptive test separates (paper: both i-1 and i are added), and a
     * valid reading next to an invalid one. The two ends of the scan are not breakpoints.
     */
    public int breakpoint(int k) {
        return breakpoints[k];
    }

    /** Number of segments (maximal runs of valid readings without a breakpoint between them). */
    public int segmentCount() {
        return segmentCount;
    }

    /** Number of segments with at least {@code minPoints} readings. */
    public int segmentCount(int minPoints) {
        int c = 0;
        for (int s = 0; s < segmentCount; s++) {
            if (segmentEnd[s] - segmentStart[s] + 1 >= minPoints) {
                c++;
            }
        }
        return c;
    }

    /** First beam index of segment {@code s}, inclusive. */
    public int segmentStart(int s) {
        return segmentStart[s];
    }

    /** Last beam index of segment {@code s}, inclusive. */
    public int segmentEnd(int s) {
        return segmentEnd[s];
    }

    /** Number of readings of segment {@code s}, from its first to its last (bridged ones included). */
    public int segmentPoints(int s) {
        return segmentEnd[s] - segmentStart[s] + 1;
    }

    /** Number of usable readings of segment {@code s} (bridged missing and repaired readings left out). */
    public int segmentUsablePoints(int s) {
        int c = 0;
        for (int i = segmentStart[s]; i <= segmentEnd[s]; i++) {
            if (usable[i]) {
                c++;
            }
        }
        return c;
    }

    /** What the detector concluded about segment {@code s}. */
    public SegmentVerdict segmentVerdict(int s) {
        return verdict[s];
    }

    /** Number of detected cylinders. */
    public int objectCount() {
        return objectCount;
    }

    /** Fitted centre of cylinder {@code k}, laser frame, x, m. */
    public double objectXM(int k) {
        return objectX[k];
    }

    /** Fitted centre of cylinder {@code k}, laser frame, y, m. */
    public double objectYM(int k) {
        return objectY[k];
    }

    /** Fitted (or fixed) radius of cylinder {@code k}, m. */
    public double objectRadiusM(int k) {
        return objectRadius[k];
    }

    /** RMS distance of cylinder {@code k}'s points from its circle, m. */
    public double objectResidualM(int k) {
        return objectResidual[k];
    }

    /** The segment cylinder {@code k} was fitted to. */
    public int objectSegment(int k) {
        return objectSegment[k];
    }

    /** First beam index of cylinder {@code k}'s segment. */
    public int objectFirstIndex(int k) {
        return segmentStart[objectSegment[k]];
    }

    /** Last beam index of cylinder {@code k}'s segment. */
    public int objectLastIndex(int k) {
        return segmentEnd[objectSegment[k]];
    }

    /** Number of readings cylinder {@code k} was fitted to (its segment's usable readings, less trimmed mixed pixels). */
    public int objectPoints(int k) {
        return objectPoints[k];
    }

    /** First beam of cylinder {@code k}'s fit (after mixed-pixel trimming). */
    public int objectFirstFittedBeam(int k) {
        return objectFirstBeam[k];
    }

    /** Last beam of cylinder {@code k}'s fit (after mixed-pixel trimming). */
    public int objectLastFittedBeam(int k) {
        return objectLastBeam[k];
    }

    /** Whether a closer object or the field-of-view edge hides part of cylinder {@code k}. */
    public boolean objectPartlyHidden(int k) {
        return objectPartial[k];
    }

    /**
     * Fraction of cylinder {@code k}'s silhouette (the bearings its fitted circle spans, seen from the
     * laser) covered by the beams of its fit, 0-1; about 1 for a fully visible cylinder.
     */
    public double objectVisibleFraction(int k) {
        return objectVisibleFraction[k];
    }

    /** The breakpoints as a new array (for tests and immutable snapshots). */
    public int[] breakpointsCopy() {
        return Arrays.copyOf(breakpoints, breakpointCount);
    }
}
