package edu.robotics.localise;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.testkit.world.DrivenRun;
import edu.robotics.framework.testkit.world.MovingLaserSimulator;
import edu.robotics.framework.testkit.world.Worlds;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class ScanLocaliserTest {
    private static final long SCAN_NANOS = 213_120_000L;
    private static final List<double[]> TOUR = Worlds.COURSE_TOUR;

    /** The localiser over a driven run; returns {localised error m, odometry error m} at the end, world frame. */
    private static double[] drive(DrivenRun run, MovingLaserSimulator laser, ScanLocaliser localiser, long seed) {
        Random noise = new Random(seed);
        Pose2D start = run.start();
        LocalisedPose last = null;
        long counter = 0;
        for (long t = 0; t <= run.durationNanos(); t += SCAN_NANOS) {
            double[][] p = Rooms.points(laser, run.truth(t), noise);
            last = localiser.update(t, counter++, run.odometry(t), p[0], p[1], p[0].length);
        }
        Pose2D truth = run.truth(last.timeNanos());
        Pose2D localised = start.compose(last.mapPose());
        Pose2D odometry = start.compose(last.odomPose());
        return new double[] {Math.hypot(localised.xMm() - truth.xMm(), localised.yMm() - truth.yMm()) / 1000,
                Math.hypot(odometry.xMm() - truth.xMm(), odometry.yMm() - truth.yMm()) / 1000,
                Math.abs(Pose2D.normalizeAngle(localised.headingRad() - truth.headingRad()))};
    }

    @Test
    void correctsAnOdometryThatErsLikeABadlyCalibratedSkidSteer() {
        DrivenRun run = new DrivenRun(TOUR, 0.3, 0.5, 90_000_000_000L,
                new DrivenRun.OdometryErrors(0.03, 0.10, Math.toRadians(2), 0.01), 1);
        double[] e = drive(run, Rooms.course(0.005), new ScanLocaliser(ScanLocaliser.Settings.DEFAULT), 2);

        assertThat(e[1]).as("the odometry alone").isGreaterThan(0.3);
        assertThat(e[0]).as("the localised pose").isLessThan(0.05);
        assertThat(e[2]).isLessThan(Math.toRadians(1));
    }

    @Test
    void standingStillItDoesNotDrift() {
        MovingLaserSimulator laser = Rooms.course(0.005);
        ScanLocaliser localiser = new ScanLocaliser(ScanLocaliser.Settings.DEFAULT);
        Pose2D at = new Pose2D(2500, 3000, 0.4);
        Random noise = new Random(3);
        LocalisedPose last = null;
        for (int i = 0; i < 600; i++) {
            double[][] p = Rooms.points(laser, at, noise);
            last = localiser.update(i * SCAN_NANOS, i, Pose2D.ORIGIN, p[0], p[1], p[0].length);
        }
        // the map frame starts at the odometry's origin: standing still, the pose stays there
        assertThat(Math.hypot(last.mapPose().xMm(), last.mapPose().yMm())).isLessThan(3);
        assertThat(Math.abs(last.mapPose().headingRad())).isLessThan(Math.toRadians(0.1));
        assertThat(last.quality()).isEqualTo(LocalisedPose.Quality.MATCHED);
        assertThat(localiser.keyframes()).isEqualTo(1);
    }

    @Test
    void inAFeaturelessCorridorTheLengthIsLeftToTheOdometryAndSaidSo() {
        MovingLaserSimulator laser = Rooms.corridor(0.005);
        ScanLocaliser localiser = new ScanLocaliser(ScanLocaliser.Settings.DEFAULT);
        Random noise = new Random(4);
        LocalisedPose last = null;
        // the robot drives 3 m along the corridor; its odometry reads 5 % long and 2 cm to the side
        for (int i = 0; i <= 30; i++) {
            Pose2D truth = new Pose2D(i * 100, 0, 0);
            Pose2D odometry = new Pose2D(i * 105, i * 0.7, 0);
            double[][] p = Rooms.points(laser, truth, noise);
            last = localiser.update(i * SCAN_NANOS, i, odometry, p[0], p[1], p[0].length);
        }
        assertThat(last.quality()).isEqualTo(LocalisedPose.Quality.DEGENERATE);
        // along the corridor: the odometry's 3.15 m (nothing better to go by), not some other place
        assertThat(last.mapPose().xMm()).isBetween(3100.0, 3200.0);
        // across it: corrected to the middle
        assertThat(Math.abs(last.mapPose().yMm())).isLessThan(10);
        // and the covariance says which way it is unsure
        assertThat(last.covariance().xx()).isGreaterThan(50 * last.covariance().yy());
    }

    @Test
    void aScanThatFitsNothingIsLostAndTheOdometryCarriesOn() {
        MovingLaserSimulator laser = Rooms.course(0.005);
        ScanLocaliser localiser = new ScanLocaliser(ScanLocaliser.Settings.DEFAULT);
        Random noise = new Random(5);
        double[][] first = Rooms.points(laser, new Pose2D(2500, 3000, 0), noise);
        localiser.update(0, 0, Pose2D.ORIGIN, first[0], first[1], first[0].length);
        // a scan of another place altogether (the corridor) while the odometry says 5 cm forward
        double[][] elsewhere = Rooms.points(Rooms.corridor(0.005), Pose2D.ORIGIN, noise);
        LocalisedPose r = localiser.update(SCAN_NANOS, 1, new Pose2D(50, 0, 0), elsewhere[0], elsewhere[1],
                elsewhere[0].length);

        assertThat(r.quality()).isEqualTo(LocalisedPose.Quality.LOST);
        assertThat(r.mapPose().xMm()).isCloseTo(50, within(1e-6));
    }
}
