package edu.robotics.framework.data;

import edu.robotics.framework.Key;
import java.util.Arrays;

/**
 * The newest range of each sonar disc, with the disc geometry, robot frame (x forward, y left),
 * millimetres and radians. A disc that has not reported yet has range {@code -1}. Immutable.
 */
public final class SonarReadings {

    /** Key under which the base posts sonar. */
    public static final Key<SonarReadings> KEY = Key.of("robot/sonar", SonarReadings.class);

    private final int[] rangesMm;
    private final double[] discXMm;
    private final double[] discYMm;
    private final double[] discHeadingRad;
    private final long timeNanos;

    public SonarReadings(int[] rangesMm, double[] discXMm, double[] discYMm, double[] discHeadingRad, long timeNanos) {
        int n = rangesMm.length;
        if (discXMm.length != n || discYMm.length != n || discHeadingRad.length != n) {
            throw new IllegalArgumentException("sonar arrays differ in length");
        }
        this.rangesMm = rangesMm.clone();
        this.discXMm = discXMm.clone();
        this.discYMm = discYMm.clone();
        this.discHeadingRad = discHeadingRad.clone();
        this.timeNanos = timeNanos;
    }

    public int count() {
        return rangesMm.length;
    }

    public int rangeMm(int disc) {
        return rangesMm[disc];
    }

    public double discXMm(int disc) {
        return discXMm[disc];
    }

    public double discYMm(int disc) {
        return discYMm[disc];
    }

    public double discHeadingRad(int disc) {
        return discHeadingRad[disc];
    }

    /** Clock time of the status packet these came with. */
    public long timeNanos() {
        return timeNanos;
    }

    public int[] rangesMm() {
        return rangesMm.clone();
    }

    @Override
    public String toString() {
        return "SonarReadings" + Arrays.toString(rangesMm);
    }
}
