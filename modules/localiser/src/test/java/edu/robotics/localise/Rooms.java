package edu.robotics.localise;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import edu.robotics.framework.testkit.world.MovingLaserSimulator.Cylinder;
import edu.robotics.framework.testkit.world.MovingLaserSimulator.Wall;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/** Synthetic worlds for the localiser's tests, and scans of them turned into robot-frame points. */
final class Rooms {
    static final Pose2D MOUNT = new Pose2D(160, 0, 0);

    private Rooms() {
    }

    /** A 10 x 8 m room like the IED course: a partition with a doorway, a crate, two boxes, five cylinders. */
    static MovingLaserSimulator course(double sigmaM) {
        List<Wall> w = new ArrayList<>(List.of(new Wall(0, 0, 10, 0), new Wall(10, 0, 10, 8), new Wall(10, 8, 0, 8),
                new Wall(0, 8, 0, 0), new Wall(5, 0, 5, 3.2), new Wall(5, 4.3, 5, 8)));
        box(w, 7.6, 1.4, 0.8, 0.6);
        box(w, 2.0, 6.0, 0.5, 0.5);
        box(w, 8.0, 6.5, 0.6, 0.4);
        List<Cylinder> c = List.of(new Cylinder(3, 2.2, 0.15), new Cylinder(1.5, 4.5, 0.1), new Cylinder(7, 4, 0.2),
                new Cylinder(8.5, 2.8, 0.12), new Cylinder(3.8, 6.8, 0.15));
        return new MovingLaserSimulator(c, w, MOUNT, sigmaM);
    }

    /** An endless corridor along x, 2 m wide (its walls run 100 m each way). */
    static MovingLaserSimulator corridor(double sigmaM) {
        return new MovingLaserSimulator(List.of(), List.of(new Wall(-100, -1, 100, -1), new Wall(-100, 1, 100, 1)),
                MOUNT, sigmaM);
    }

    private static void box(List<Wall> w, double cx, double cy, double width, double depth) {
        double x0 = cx - width / 2;
        double x1 = cx + width / 2;
        double y0 = cy - depth / 2;
        double y1 = cy + depth / 2;
        w.add(new Wall(x0, y0, x1, y0));
        w.add(new Wall(x1, y0, x1, y1));
        w.add(new Wall(x1, y1, x0, y1));
        w.add(new Wall(x0, y1, x0, y0));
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
            double r = scan.rangeMm(i) / 1000.0;
            double[] p = MOUNT.transformPoint(r * Math.cos(scan.angleRad(i)) * 1000, r * Math.sin(scan.angleRad(i)) * 1000);
            xs[n] = p[0] / 1000;
            ys[n] = p[1] / 1000;
            n++;
        }
        return new double[][] {java.util.Arrays.copyOf(xs, n), java.util.Arrays.copyOf(ys, n)};
    }
}
