package edu.robotics.framework.testkit.world;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.RangeState;
import java.util.List;
import java.util.Random;
import java.util.function.LongFunction;

/**
 * A SICK LMS200 at 180 deg / 0.5 deg on a robot that moves while it scans, with the real device's
 * timing: the even readings are measured in one mirror rotation, the odd ones in the next (13.32 ms
 * later), and within a rotation each half degree takes 13.32 ms / 720; every beam is cast from the
 * laser's pose at its own measuring time. The scan is stamped as the LMS200 driver stamps it
 * (acquisition = reading 0's time, the per-reading increment, the interlace offset) and carries the
 * mount, so a consumer that knows the robot's trajectory can place each beam exactly, and one that
 * does not sees the smear a real scan taken while turning has.
 *
 * <p>The world: circles (cylinders) and walls in world coordinates, metres. Gaussian range noise,
 * whole millimetres, no return beyond 8.183 m. Written for the turning-error benchmark and tests; its
 * ray casting is independent of the emulator's. Immutable apart from the noise source it is given.
 */
public final class MovingLaserSimulator {
    /** One mirror rotation of the LMS200 (75 Hz). */
    public static final long ROTATION_NANOS = 13_320_000L;
    /** Per half degree within a rotation. */
    public static final long INCREMENT_NANOS = Math.round(ROTATION_NANOS / 720.0);
    private static final int READINGS = 361;
    private static final double START = -Math.PI / 2;
    private static final double STEP = Math.toRadians(0.5);
    private static final int MAX_RANGE_MM = 8183;

    /** A cylinder in the world, m. */
    public record Cylinder(double x, double y, double radius) {
    }

    /** A wall from (x1, y1) to (x2, y2) in the world, m. */
    public record Wall(double x1, double y1, double x2, double y2) {
    }

    private final List<Cylinder> cylinders;
    private final List<Wall> walls;
    private final Pose2D mount;
    private final double sigmaM;

    /**
     * @param mount  where the laser sits on the robot (mm, rad)
     * @param sigmaM range noise, 1 sigma, m
     */
    public MovingLaserSimulator(List<Cylinder> cylinders, List<Wall> walls, Pose2D mount, double sigmaM) {
        this.cylinders = List.copyOf(cylinders);
        this.walls = List.copyOf(walls);
        this.mount = mount;
        this.sigmaM = sigmaM;
    }

    public List<Cylinder> cylinders() {
        return cylinders;
    }

    /** Measuring time of reading {@code i} of a scan whose reading 0 is measured at {@code acquisition}. */
    public static long readingTime(long acquisition, int i) {
        return acquisition + i * INCREMENT_NANOS + ((i & 1) == 1 ? ROTATION_NANOS : 0);
    }

    /**
     * One scan.
     *
     * @param trajectory  the robot's true pose (world, mm and rad) at a clock time
     * @param acquisition clock time reading 0 is measured at
     * @param counter     scan counter to stamp
     * @param noise       range noise source
     */
    public LaserRangeScanData scan(LongFunction<Pose2D> trajectory, long acquisition, long counter, Random noise) {
        int[] mm = new int[READINGS];
        RangeState[] states = new RangeState[READINGS];
        for (int i = 0; i < READINGS; i++) {
            Pose2D laser = trajectory.apply(readingTime(acquisition, i)).compose(mount);
            double a = laser.headingRad() + START + i * STEP;
            double t = cast(laser.xMm() / 1000, laser.yMm() / 1000, Math.cos(a), Math.sin(a));
            long value = Double.isFinite(t) ? Math.round((t + sigmaM * noise.nextGaussian()) * 1000) : Long.MAX_VALUE;
            if (value >= MAX_RANGE_MM || value <= 0) {
                mm[i] = MAX_RANGE_MM;
                states[i] = RangeState.NO_ECHO;
            } else {
                mm[i] = (int) value;
                states[i] = RangeState.VALID;
            }
        }
        return LaserRangeScanData.builder().rangesMm(mm).states(states).startAngleRad(START).angleStepRad(STEP)
                .maxRangeMm(MAX_RANGE_MM).scanCounter(counter).acquisitionNanos(acquisition)
                .timeIncrementNanos(INCREMENT_NANOS).interlaceOffsetNanos(ROTATION_NANOS).mount(mount).build();
    }

    /** Distance along the ray from (ox, oy) in direction (dx, dy) to the first surface, or infinity. */
    double cast(double ox, double oy, double dx, double dy) {
        double best = Double.POSITIVE_INFINITY;
        for (Cylinder c : cylinders) {
            double cx = c.x() - ox;
            double cy = c.y() - oy;
            double b = dx * cx + dy * cy;
            double disc = b * b - (cx * cx + cy * cy - c.radius() * c.radius());
            if (disc >= 0) {
                double near = b - Math.sqrt(disc);
                if (near > 0 && near < best) {
                    best = near;
                }
            }
        }
        for (Wall w : walls) {
            double ex = w.x2() - w.x1();
            double ey = w.y2() - w.y1();
            double den = dx * ey - dy * ex;
            if (Math.abs(den) < 1e-12) {
                continue;
            }
            double qx = w.x1() - ox;
            double qy = w.y1() - oy;
            double t = (qx * ey - qy * ex) / den;
            double u = (qx * dy - qy * dx) / den;
            if (t > 0 && u >= 0 && u <= 1 && t < best) {
                best = t;
            }
        }
        return best;
    }
}
