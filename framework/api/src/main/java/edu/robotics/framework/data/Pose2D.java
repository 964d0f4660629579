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

    /**
     * This pose followed by {@code child}: the pose of a frame given in this pose's frame, in the parent
     * frame ({@code map->odom} composed with {@code odom->base_link} is {@code map->base_link}).
     */
    public Pose2D compose(Pose2D child) {
        double c = Math.cos(headingRad);
        double s = Math.sin(headingRad);
        return new Pose2D(xMm + c * child.xMm - s * child.yMm, yMm + s * child.xMm + c * child.yMm,
                headingRad + child.headingRad);
    }

    /** The inverse transform: {@code p.compose(p.inverse())} is the origin. */
    public Pose2D inverse() {
        double c = Math.cos(headingRad);
        double s = Math.sin(headingRad);
        return new Pose2D(-c * xMm - s * yMm, s * xMm - c * yMm, -headingRad);
    }

    /**
     * Parses a mounting or offset written {@code X_MM,Y_MM,HEADING_DEG} ({@code 160,0,0}: 160 mm ahead,
     * facing forward), blanks around the numbers allowed.
     *
     * @throws IllegalArgumentException saying what was expected, for anything else
     */
    public static Pose2D parse(String text) {
        String[] parts = text.split(",", -1);
        if (parts.length != 3) {
            throw new IllegalArgumentException("expected X_MM,Y_MM,HEADING_DEG (e.g. 160,0,0), got '" + text + "'");
        }
        double[] v = new double[3];
        for (int i = 0; i < 3; i++) {
            try {
                v[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                v[i] = Double.NaN;
            }
            if (!Double.isFinite(v[i])) {
                throw new IllegalArgumentException("expected three finite numbers X_MM,Y_MM,HEADING_DEG (e.g."
                        + " 160,0,0), got '" + text + "'");
            }
        }
        return new Pose2D(v[0], v[1], Math.toRadians(v[2]));
    }

    /** Linear interpolation between two poses (heading along the shorter arc); {@code t} in [0, 1]. */
    public Pose2D interpolate(Pose2D other, double t) {
        double dh = normalizeAngle(other.headingRad - headingRad);
        return new Pose2D(xMm + (other.xMm - xMm) * t, yMm + (other.yMm - yMm) * t, headingRad + dh * t);
    }
}
