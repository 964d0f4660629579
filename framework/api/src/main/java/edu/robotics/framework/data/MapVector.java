package edu.robotics.framework.data;

/**
 * One detected object (the paper's "world vector"): a cylinder's fitted centre and radius, in the
 * frame named by {@code frameId} ({@code "world"} or, with a localiser, {@code "map"} when the robot pose at
 * scan time was known, else
 * the laser frame), plus the same centre in the laser frame for debugging, and how much of it the
 * laser saw. Metres. Immutable.
 *
 * <p>A cylinder partly hidden by a closer object or cut by the edge of the field of view is still
 * reported, with {@code partlyHidden} set and the fraction of its silhouette that was seen: its
 * centre comes from a shorter arc and is less certain, but an adviser can still approach it (and will
 * see it whole from closer). Writers built against the first version of this record use the
 * twelve-argument constructor, which means fully visible.
 *
 * @param frameId          {@code "world"} or the laser frame id
 * @param xM               centre x in {@code frameId}, m
 * @param yM               centre y in {@code frameId}, m
 * @param radiusM          fitted radius, m
 * @param sensorXM         centre x in the laser frame (x forward), m
 * @param sensorYM         centre y in the laser frame (y left), m
 * @param residualM        RMS distance of the fitted points from the circle, m
 * @param points           number of scan points the circle was fitted to
 * @param firstIndex       beam index of the segment's first point
 * @param lastIndex        beam index of the segment's last point
 * @param scanCounter      counter of the scan it came from
 * @param acquisitionNanos acquisition time of that scan
 * @param partlyHidden     whether a closer object or the field-of-view edge hides part of it
 * @param visibleFraction  fraction of its silhouette (the bearings the fitted circle spans) the beams
 *                         covered, 0-1; about 1 when fully visible
 */
public record MapVector(String frameId, double xM, double yM, double radiusM, double sensorXM, double sensorYM,
                        double residualM, int points, int firstIndex, int lastIndex, long scanCounter,
                        long acquisitionNanos, boolean partlyHidden, double visibleFraction) {

    /** A fully visible object (the record's first version). */
    public MapVector(String frameId, double xM, double yM, double radiusM, double sensorXM, double sensorYM,
                     double residualM, int points, int firstIndex, int lastIndex, long scanCounter,
                     long acquisitionNanos) {
        this(frameId, xM, yM, radiusM, sensorXM, sensorYM, residualM, points, firstIndex, lastIndex, scanCounter,
                acquisitionNanos, false, 1.0);
    }

    /**
     * Whether the position is in the robot's fixed frame (pose known at scan time): the odometry's
     * {@code world}, or the localiser's {@code map}.
     */
    public boolean isWorld() {
        return "world".equals(frameId) || LocalisedPose.MAP_FRAME.equals(frameId);
    }
}
