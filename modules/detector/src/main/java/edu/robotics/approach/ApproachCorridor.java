package edu.robotics.approach;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;

/**
 * Whether the straight drive from the robot to an approach point is free, judged from the latest
 * laser scan: no valid return may lie in the corridor as wide as the robot (plus a margin) between
 * where the drive starts (level with the laser) and the goal. The drive tasks go straight, so an object seen behind a wall,
 * or past the end of a bench, must not be approached from where the robot stands; it stays a candidate
 * and is approached once the robot has moved to where the way is clear.
 *
 * <p>Every return is placed in the fixed frame with the laser's full pose when the scan was taken (the
 * robot's pose composed with the laser's mount, heading included), so a laser mounted off-centre or
 * turned, and a scan taken a moment before the robot moved on, are judged where they really are. Only
 * what the scan covers is checked: a goal behind the laser is judged clear (the drive turns towards it
 * first, and the next check sees the way).
 */
public final class ApproachCorridor {
    private final double halfWidthMm;

    /** @param halfWidthMm half the corridor width: half the robot's width plus a margin, mm */
    public ApproachCorridor(double halfWidthMm) {
        this.halfWidthMm = halfWidthMm;
    }

    /**
     * The distance along the corridor from the start to the first return inside it, mm, or
     * {@link Double#NaN} when the way is clear.
     *
     * @param scan    the latest scan (laser frame, x forward)
     * @param laser   the laser's pose when the scan was taken, in the fixed frame (mm, rad)
     * @param fromXMm where the drive starts (the robot's centre now), fixed frame, mm
     * @param fromYMm where the drive starts, y
     * @param goalXMm goal x, fixed frame, mm
     * @param goalYMm goal y, fixed frame, mm
     */
    public double firstObstacleMm(LaserRangeScanData scan, Pose2D laser, double fromXMm, double fromYMm,
                                  double goalXMm, double goalYMm) {
        double gx = goalXMm - fromXMm;
        double gy = goalYMm - fromYMm;
        double length = Math.hypot(gx, gy);
        if (length < 1) {
            return Double.NaN;
        }
        double ux = gx / length;
        double uy = gy / length;
        double c = Math.cos(laser.headingRad());
        double s = Math.sin(laser.headingRad());
        // the corridor starts level with the laser, as a scan sees it: returns beside or behind the laser
        // are beside the robot's own body, which a turn towards the goal sweeps past, not the way ahead
        double start = Math.max(0, (laser.xMm() - fromXMm) * ux + (laser.yMm() - fromYMm) * uy);
        double nearest = Double.NaN;
        for (int i = 0; i < scan.count(); i++) {
            if (!scan.isValid(i)) {
                continue;
            }
            double r = scan.rangeMm(i);
            double a = scan.angleRad(i);
            double lx = r * Math.cos(a);
            double ly = r * Math.sin(a);
            // the return in the fixed frame, relative to the start
            double px = laser.xMm() + c * lx - s * ly - fromXMm;
            double py = laser.yMm() + s * lx + c * ly - fromYMm;
            double along = px * ux + py * uy;
            if (along <= start || along > length) {
                continue;
            }
            double across = Math.abs(px * uy - py * ux);
            if (across < halfWidthMm && (Double.isNaN(nearest) || along < nearest)) {
                nearest = along;
            }
        }
        return nearest;
    }
}
