package edu.robotics.space.mqtt;

import edu.robotics.framework.data.Pose2D;
import java.util.Locale;

/**
 * The place of this robot's own frame (its odometry: (0, 0, 0) where the base started) in the frame
 * the robots share ({@code space.origin=X_M,Y_M,HEADING_DEG}, the robot's start pose on the course).
 * Positions leave the robot through {@link #toShared} and arrive through {@link #toLocal}, so every
 * value in a robot's space is in that robot's own frame and modules need not know about frames.
 * Immutable.
 *
 * @param xM         origin x in the shared frame, m
 * @param yM         origin y in the shared frame, m
 * @param headingRad heading of the local x axis in the shared frame, rad
 */
public record SharedFrame(double xM, double yM, double headingRad) {

    /** The local frame is the shared frame (one robot, or robots that share a localiser's map). */
    public static final SharedFrame IDENTITY = new SharedFrame(0, 0, 0);

    /** Parses {@code X_M,Y_M,HEADING_DEG}; {@link IllegalArgumentException} says what is expected. */
    public static SharedFrame parse(String text) {
        String[] parts = text.split(",", -1);
        if (parts.length != 3) {
            throw new IllegalArgumentException("'" + text + "' is not X_M,Y_M,HEADING_DEG (three numbers, e.g. 1.0,1.0,35)");
        }
        double[] v = new double[3];
        for (int i = 0; i < 3; i++) {
            try {
                v[i] = Double.parseDouble(parts[i].strip());
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("'" + parts[i].strip() + "' in '" + text + "' is not a number"
                        + " (expected X_M,Y_M,HEADING_DEG)");
            }
            if (!Double.isFinite(v[i])) {
                throw new IllegalArgumentException("'" + text + "': every value must be finite");
            }
        }
        return new SharedFrame(v[0], v[1], Math.toRadians(v[2]));
    }

    public boolean isIdentity() {
        return xM == 0 && yM == 0 && headingRad == 0;
    }

    /** A point of the local frame in the shared frame, metres. */
    public double[] toShared(double x, double y) {
        double c = Math.cos(headingRad);
        double s = Math.sin(headingRad);
        return new double[] {xM + c * x - s * y, yM + s * x + c * y};
    }

    /** A point of the shared frame in the local frame, metres. */
    public double[] toLocal(double x, double y) {
        double c = Math.cos(headingRad);
        double s = Math.sin(headingRad);
        double dx = x - xM;
        double dy = y - yM;
        return new double[] {c * dx + s * dy, -s * dx + c * dy};
    }

    /** A local pose (mm, rad) in the shared frame. */
    public Pose2D toShared(Pose2D p) {
        double[] xy = toShared(p.xMm() / 1000, p.yMm() / 1000);
        return new Pose2D(xy[0] * 1000, xy[1] * 1000, p.headingRad() + headingRad);
    }

    /** A shared pose (mm, rad) in the local frame. */
    public Pose2D toLocal(Pose2D p) {
        double[] xy = toLocal(p.xMm() / 1000, p.yMm() / 1000);
        return new Pose2D(xy[0] * 1000, xy[1] * 1000, p.headingRad() - headingRad);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%.3f,%.3f,%.2f", xM, yM, Math.toDegrees(headingRad));
    }
}
