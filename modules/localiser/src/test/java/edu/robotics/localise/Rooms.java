package edu.robotics.localise;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import edu.robotics.framework.testkit.world.Worlds;
import java.util.Arrays;
import java.util.Random;

/** The test kit's worlds for the localiser's tests, and scans of them turned into robot-frame points. */
final class Rooms {
    static final Pose2D MOUNT = Worlds.P3AT_LMS200;

    private Rooms() {
    }

    static MovingLaserSimulator course(double sigmaM) {
        return Worlds.course(sigmaM);
    }

    static MovingLaserSimulator corridor(double sigmaM) {
        return Worlds.corridor(sigmaM);
    }

    /** The robot-frame points (m) of a scan taken standing at {@code pose} (world, mm): {xs, ys}. */
    static double[][] points(MovingLaserSimulator laser, Pose2D pose, Random noise) {
        LaserRangeScanData scan = laser.scan(t -> pose, 0, 0, noise);
        double[] xs = new double[scan.count()];
        double[] ys = new double[scan.count()];
        int n = 0;
        for (int i = 0; i < scan.count(); i++) {
            if (!scan.isValid(i)) {
                continue;
            }
            double r = scan.rangeMm(i);
            double[] p = MOUNT.transformPoint(r * Math.cos(scan.angleRad(i)), r * Math.sin(scan.angleRad(i)));
            xs[n] = p[0] / 1000;
            ys[n] = p[1] / 1000;
            n++;
        }
        return new double[][] {Arrays.copyOf(xs, n), Arrays.copyOf(ys, n)};
    }
}
