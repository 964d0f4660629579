package edu.robotics.detect;

/**
 * Per-beam motion compensation ("de-skewing") of a scan, the detector's step right after the points
 * stage: a laser on a moving robot measures each beam from a slightly different pose (an LMS200's
 * 0.5 degree scan takes two mirror rotations, 13.32 ms apart, and each sweep 6.7 ms), so a scan's points
 * are in as many frames as it has beams. Given, for every beam, the pose of the laser when that beam was
 * measured relative to the laser's pose at one reference time, {@link #apply} moves every point into the
 * laser frame at the reference time; segmentation, fits and the reported centres are then all in that one
 * frame. Ranges and bearings are left as measured (the breakpoint thresholds use them; a beam's range from
 * a laser that moved a millimetre in a few milliseconds is the same range).
 *
 * <p>Preallocated like the workspace: {@link #begin} sizes it, {@link #set} fills one beam; nothing is
 * allocated per scan once it is sized. Not thread-safe.
 */
public final class MotionCompensation {
    private double[] dx = new double[0];
    private double[] dy = new double[0];
    private double[] cos = new double[0];
    private double[] sin = new double[0];
    private int n;

    /** Starts a scan of {@code readings} beams, every beam at the reference pose until {@link #set}. */
    public void begin(int readings) {
        if (readings > dx.length) {
            dx = new double[readings];
            dy = new double[readings];
            cos = new double[readings];
            sin = new double[readings];
        }
        n = readings;
        for (int i = 0; i < readings; i++) {
            dx[i] = 0;
            dy[i] = 0;
            cos[i] = 1;
            sin[i] = 0;
        }
    }

    /**
     * Beam {@code i} was measured from a laser at {@code (xM, yM, headingRad)} in the reference laser frame.
     */
    public void set(int i, double xM, double yM, double headingRad) {
        dx[i] = xM;
        dy[i] = yM;
        cos[i] = Math.cos(headingRad);
        sin[i] = Math.sin(headingRad);
    }

    /** Number of beams set up by {@link #begin}. */
    public int readings() {
        return n;
    }

    /**
     * Moves the points {@code ws.x, ws.y} into the reference laser frame (invalid readings stay NaN).
     *
     * @throws IllegalArgumentException when the scan has another number of readings than {@link #begin} said
     */
    void apply(ScanWorkspace ws) {
        if (ws.n != n) {
            throw new IllegalArgumentException("motion set up for " + n + " readings, scan has " + ws.n);
        }
        double[] x = ws.x;
        double[] y = ws.y;
        for (int i = 0; i < n; i++) {
            double px = x[i];
            double py = y[i];
            x[i] = dx[i] + cos[i] * px - sin[i] * py;
            y[i] = dy[i] + sin[i] * px + cos[i] * py;
        }
    }
}
