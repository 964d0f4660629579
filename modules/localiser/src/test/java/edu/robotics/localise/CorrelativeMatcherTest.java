package edu.robotics.localise;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The matcher alone, on a map of one scan, from predictions off by known amounts. */
class CorrelativeMatcherTest {
    private static final double SIGMA = 0.03;

    /** A map of the course from one scan at (3, 3.5) m facing 20 degrees, as the localiser builds it. */
    private static ScanLocaliser mapped(MovingLaserSimulator laser, Pose2D at, Random noise) {
        ScanLocaliser l = new ScanLocaliser(ScanLocaliser.Settings.DEFAULT);
        double[][] p = Rooms.points(laser, at, noise);
        l.update(0, 0, at, p[0], p[1], p[0].length);
        return l;
    }

    @Test
    void convergesToTheTruthFromAnyOffsetInsideItsWindow() throws Exception {
        MovingLaserSimulator laser = Rooms.course(0.005);
        Random noise = new Random(11);
        Pose2D truth = new Pose2D(3000, 3500, Math.toRadians(20));
        ScanLocaliser l = mapped(laser, truth, noise);
        DistanceMap map = mapOf(l);
        double[][] scan = Rooms.points(laser, truth, noise);
        double[] weakPrior = Matrix3.diagonal(1e-4, 1e-4, 1e-4);
        CorrelativeMatcher matcher = new CorrelativeMatcher();
        double worstPosition = 0;
        double worstHeading = 0;
        for (double dx = -0.25; dx <= 0.25; dx += 0.125) {
            for (double dy = -0.25; dy <= 0.25; dy += 0.125) {
                for (double dh = -8; dh <= 8; dh += 4) {
                    double[] prior = {3 + dx, 3.5 + dy, Math.toRadians(20 + dh)};
                    CorrelativeMatcher.Result r = matcher.match(map, scan[0], scan[1], scan[0].length, prior,
                            weakPrior, 0.3, Math.toRadians(10), SIGMA, 0.06);
                    worstPosition = Math.max(worstPosition, Math.hypot(r.x() - 3, r.y() - 3.5));
                    worstHeading = Math.max(worstHeading, Math.abs(r.heading() - Math.toRadians(20)));
                }
            }
        }
        // a 0.25 m, 8 degree error anywhere in the window comes back to within a few millimetres
        assertThat(worstPosition).isLessThan(0.01);
        assertThat(worstHeading).isLessThan(Math.toRadians(0.3));
    }

    @Test
    void aScanMatchedAtItsOwnPoseGivesInformationInEveryDirection() throws Exception {
        MovingLaserSimulator laser = Rooms.course(0.005);
        Random noise = new Random(12);
        Pose2D truth = new Pose2D(3000, 3500, Math.toRadians(20));
        DistanceMap map = mapOf(mapped(laser, truth, noise));
        double[][] scan = Rooms.points(laser, truth, noise);
        CorrelativeMatcher.Result r = new CorrelativeMatcher().match(map, scan[0], scan[1], scan[0].length,
                new double[] {3, 3.5, Math.toRadians(20)}, Matrix3.diagonal(1e-4, 1e-4, 1e-4), 0.1,
                Math.toRadians(3), SIGMA, 0.06);

        double[] weak = Matrix3.weakestPositionInformation(r.dataInformation());
        assertThat(1 / Math.sqrt(weak[0])).as("weakest position sigma, m").isLessThan(0.01);
        assertThat(r.inliers()).isGreaterThan(0.9);
    }

    private static DistanceMap mapOf(ScanLocaliser l) {
        return l.map();
    }
}
