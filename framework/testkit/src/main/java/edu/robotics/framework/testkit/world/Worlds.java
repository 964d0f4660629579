package edu.robotics.framework.testkit.world;

import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.world.MovingLaserSimulator.Cylinder;
import edu.robotics.framework.testkit.world.MovingLaserSimulator.Wall;
import java.util.ArrayList;
import java.util.List;

/** Ready-made worlds for {@link MovingLaserSimulator}, with an LMS200 160 mm ahead of the robot's centre. */
public final class Worlds {
    /** Where the LMS200 sits on a P3AT. */
    public static final Pose2D P3AT_LMS200 = new Pose2D(160, 0, 0);

    /**
     * A tour of the course (m): around the crate, through the doorway, past the cylinders, back to the
     * start. The robot starts at the first point facing the second.
     */
    public static final List<double[]> COURSE_TOUR = List.of(new double[] {1, 1}, new double[] {4, 1.5},
            new double[] {4, 6.5}, new double[] {7, 7}, new double[] {8.5, 4}, new double[] {6, 3.7},
            new double[] {2.5, 3.5});

    private Worlds() {
    }

    /**
     * A 10 x 8 m room like the emulator's IED course: a partition at x = 5 m with a doorway, a crate,
     * two boxes, five cylinders of 20-40 cm.
     */
    public static MovingLaserSimulator course(double sigmaM) {
        List<Wall> w = new ArrayList<>(List.of(new Wall(0, 0, 10, 0), new Wall(10, 0, 10, 8), new Wall(10, 8, 0, 8),
                new Wall(0, 8, 0, 0), new Wall(5, 0, 5, 3.2), new Wall(5, 4.3, 5, 8)));
        box(w, 7.6, 1.4, 0.8, 0.6);
        box(w, 2.0, 6.0, 0.5, 0.5);
        box(w, 8.0, 6.5, 0.6, 0.4);
        List<Cylinder> c = List.of(new Cylinder(3, 2.2, 0.15), new Cylinder(1.5, 4.5, 0.1), new Cylinder(7, 4, 0.2),
                new Cylinder(8.5, 2.8, 0.12), new Cylinder(3.8, 6.8, 0.15));
        return new MovingLaserSimulator(c, w, P3AT_LMS200, sigmaM);
    }

    /** An endless corridor along x, 2 m wide (its walls run 100 m each way). */
    public static MovingLaserSimulator corridor(double sigmaM) {
        return new MovingLaserSimulator(List.of(), List.of(new Wall(-100, -1, 100, -1), new Wall(-100, 1, 100, 1)),
                P3AT_LMS200, sigmaM);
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
}
