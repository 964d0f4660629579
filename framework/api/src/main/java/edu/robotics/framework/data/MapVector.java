package edu.robotics.framework.data;

/**
 * One detected object (the paper's "world vector"): a cylinder's fitted centre and radius, in the
 * frame named by {@code frameId} ({@code "world"} when the robot pose at scan time was known, else
 * the laser frame), plus the same centre in the laser frame for debugging. Metres. Immutable.
 *
 * @param frameId         {@code "world"} or the laser frame id
 * @param xM              centre x in {@code frameId}, m
 * @param yM              centre y in {@code frameId}, m
 * @param radiusM         fitted radius, m
 * @param sensorXM        centre x in the laser frame (x forward), m
 * @param sensorYM        centre y in the laser frame (y left), m
 * @param residualM       RMS distance of the segment's points from the fitted circle, m
 * @param points          number of scan points in the fitted segment
 * @param firstIndex      beam index of the segment's first point
 * @param lastIndex       beam index of the segment's last point
 * @param scanCounter     counter of the scan it came from
 * @param acquisitionNanos acquisition time of that scan
 */
public record MapVector(String frameId, double xM, double yM, double radiusM, double sensorXM, double sensorYM,
                        double residualM, int points, int firstIndex, int lastIndex, long scanCounter,
                        long acquisitionNanos) {

    /** Whether the position is in world coordinates (pose known at scan time). */
    public boolean isWorld() {
        return "world".equals(frameId);
    }
}
