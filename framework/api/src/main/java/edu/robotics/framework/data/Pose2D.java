package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * A planar pose: position in millimetres and heading in radians (counter-clockwise from the world x
 * axis, normalised to (-pi, pi]). Immutable.
 *
 * @param xMm        x, mm
 * @param yMm        y, mm
 * @param headingRad heading, rad
 */
public record Pose2D(double xMm, double yMm, double headingRad) {

    /** The robot's odometric pose, posted by the base driver on every status packet. */
    public static final Key<Pose2D> ROBOT_POSE = Key.of("robot/pose", Pose2D.class);

    public static final Pose2D ORIGIN = new Pose2D(0, 0, 0);

    public Pose2D {
        if (!Double.isFinite(xMm) || !Double.isFinite(yMm) || !Double.isFinite(headingRad)) {
            throw new IllegalArgumentException("pose must be finite: " + xMm + ", " + yMm + ", " + headingRad);
        }
        headingRad = normalizeAngle(headingRad);
    }

    /** Wraps an angle into (-pi, pi]. */
    public static double normalizeAngle(double a) {
        double r = Math.IEEEremainder(a, 2 * Math.PI);
        return r <= -Math.PI ? r + 2 * Math.PI : r;
    }

    /** Transforms a point given in this pose's frame (mm) into the parent frame (mm). */
    public double[] transformPoint(double localXMm, double localYMm) {
        double c = Math.cos(headingRad);
        double s = Math.sin(headingRad);
        return new double[] {xMm + c * localXMm - s * localYMm, yMm + s * localXMm + c * localYMm};
    }

    /** Euclidean distance to a point, mm. */
    public double distanceToMm(double xMm2, double yMm2) {
        return Math.hypot(xMm2 - xMm, yMm2 - yMm);
    }

    /** Linear interpolation between two poses (heading along the shorter arc); {@code t} in [0, 1]. */
    public Pose2D interpolate(Pose2D other, double t) {
        double dh = normalizeAngle(other.headingRad - headingRad);
        return new Pose2D(xMm + (other.xMm - xMm) * t, yMm + (other.yMm - yMm) * t, headingRad + dh * t);
    }
}
