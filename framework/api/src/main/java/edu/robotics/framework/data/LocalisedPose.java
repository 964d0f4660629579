package edu.robotics.framework.data;

import edu.robotics.framework.Key;
import java.util.Objects;

/**
 * What a localiser (a scan matcher) made of one laser scan: the robot's pose in the {@code map} frame,
 * the odometry it corrected, and the {@code map -> odom} transform between the two, with the
 * uncertainty of the result and how good the match was. Posted under {@link #KEY} once per scan; the
 * newest one's {@link #mapToOdom()} places any odometric pose in the map
 * ({@code mapToOdom.compose(odometry)}), which is how {@code edu.robotics.framework.pose.PoseHistory}
 * gives every module the corrected pose. Millimetres and radians, like {@link Pose2D}. Immutable.
 *
 * <p>The map frame starts where the odometry frame started (the first correction is the identity), so
 * a map-frame position is comparable with an odometry-frame one from the same run.
 *
 * @param timeNanos   the clock time the pose is for: the scan's reference time (its middle beam)
 * @param scanCounter the counter of the scan it came from
 * @param mapPose     {@code map -> base_link} at {@code timeNanos}
 * @param odomPose    {@code odom -> base_link} at {@code timeNanos}, the odometry that was corrected
 * @param mapToOdom   {@code map -> odom}: {@code mapPose = mapToOdom.compose(odomPose)}
 * @param covariance  uncertainty of {@code mapPose}: x, y in mm, heading in rad
 * @param quality     what the match achieved
 * @param matchScore  mean likelihood of the scan's points on the map at the result, 0-1
 * @param points      scan points the match used
 */
public record LocalisedPose(long timeNanos, long scanCounter, Pose2D mapPose, Pose2D odomPose, Pose2D mapToOdom,
                            Covariance covariance, Quality quality, double matchScore, int points) {

    /** Where localisers post. */
    public static final Key<LocalisedPose> KEY = Key.of("localiser/pose", LocalisedPose.class);
    /** The localiser's fixed frame. */
    public static final String MAP_FRAME = "map";
    /** The odometry's frame when a localiser runs (without one the odometry frame is called {@code world}). */
    public static final String ODOM_FRAME = "odom";

    public LocalisedPose {
        Objects.requireNonNull(mapPose, "mapPose");
        Objects.requireNonNull(odomPose, "odomPose");
        Objects.requireNonNull(mapToOdom, "mapToOdom");
        Objects.requireNonNull(covariance, "covariance");
        Objects.requireNonNull(quality, "quality");
    }

    /** How far the scan match could be trusted. */
    public enum Quality {
        /** The first scan: it started the map, the pose is the odometry's. */
        INITIALISING,
        /** The scan matched the map in every direction: position and heading are corrected. */
        MATCHED,
        /**
         * The scan matched in some directions only (a corridor, one wall): the match corrected what it
         * could see and the odometry carries the rest; the covariance says which way is uncertain.
         */
        DEGENERATE,
        /** The scan did not match (too few points on the map, or no clear optimum): odometry only. */
        LOST
    }

    /**
     * A symmetric 3x3 covariance of (x, y, heading).
     *
     * @param xx mm^2
     * @param xy mm^2
     * @param yy mm^2
     * @param xh mm rad
     * @param yh mm rad
     * @param hh rad^2
     */
    public record Covariance(double xx, double xy, double yy, double xh, double yh, double hh) {
        /** No uncertainty. */
        public static final Covariance ZERO = new Covariance(0, 0, 0, 0, 0, 0);

        public Covariance {
            if (!(xx >= 0) || !(yy >= 0) || !(hh >= 0) || !Double.isFinite(xy) || !Double.isFinite(xh)
                    || !Double.isFinite(yh) || !Double.isFinite(xx) || !Double.isFinite(yy) || !Double.isFinite(hh)) {
                throw new IllegalArgumentException("a covariance needs finite values and non-negative variances");
            }
        }

        /** The standard deviation along the least certain direction of the position, mm. */
        public double largestPositionSigmaMm() {
            double mean = (xx + yy) / 2;
            double d = Math.sqrt((xx - yy) * (xx - yy) / 4 + xy * xy);
            return Math.sqrt(Math.max(0, mean + d));
        }

        /** The heading's standard deviation, rad. */
        public double headingSigmaRad() {
            return Math.sqrt(hh);
        }
    }
}
