package edu.robotics.approach;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.RangeState;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

class ApproachCorridorTest {
    private final ApproachCorridor corridor = new ApproachCorridor(300);
    private static final Pose2D MOUNT = new Pose2D(160, 0, 0);

    /** A 361-beam scan with no return except one point at (x, y) in the laser frame, mm. */
    private static LaserRangeScanData onePoint(double x, double y) {
        int[] r = new int[361];
        RangeState[] s = new RangeState[361];
        Arrays.fill(s, RangeState.NO_ECHO);
        int i = (int) Math.round((Math.toDegrees(Math.atan2(y, x)) + 90) / 0.5);
        r[i] = (int) Math.round(Math.hypot(x, y));
        s[i] = RangeState.VALID;
        return LaserRangeScanData.builder().rangesMm(r).states(s).build();
    }

    @Test
    void aReturnOnTheWayBlocksItAtItsDistanceFromTheStart() {
        double d = corridor.firstObstacleMm(onePoint(1000, 0), MOUNT, 0, 0, 3000, 0);
        assertThat(d).isCloseTo(1160, within(1.0));
    }

    @Test
    void aReturnBesideTheRobotsWidthOrBeyondTheGoalLeavesTheWayClear() {
        assertThat(corridor.firstObstacleMm(onePoint(1000, 400), MOUNT, 0, 0, 3000, 0)).isNaN();
        assertThat(corridor.firstObstacleMm(onePoint(3500, 0), MOUNT, 0, 0, 3000, 0)).isNaN();
    }

    @Test
    void theCheckFollowsTheRobotPose() {
        // robot at (5 m, 5 m) facing +y: the laser looks along +y, the goal lies ahead at (5 m, 8 m)
        Pose2D laser = new Pose2D(5000, 5000, Math.PI / 2).compose(MOUNT);
        assertThat(corridor.firstObstacleMm(onePoint(1000, 0), laser, 5000, 5000, 5000, 8000))
                .isCloseTo(1160, within(1.0));
        // a goal to the robot's right, away from the return straight ahead, is clear
        assertThat(corridor.firstObstacleMm(onePoint(1000, 0), laser, 5000, 5000, 8000, 5000)).isNaN();
    }

    @Test
    void aLaserMountedSidewaysAndTurnedSeesTheReturnWhereItIs() {
        // laser 200 mm left of the centre, looking left (+90 deg); robot at the origin facing +x.
        // A return 1 m ahead of that laser lies at (0, 1.2 m): on the way to a goal at (0, 3 m), not to (3 m, 0).
        Pose2D laser = Pose2D.ORIGIN.compose(new Pose2D(0, 200, Math.PI / 2));
        assertThat(corridor.firstObstacleMm(onePoint(1000, 0), laser, 0, 0, 0, 3000)).isCloseTo(1200, within(1.0));
        assertThat(corridor.firstObstacleMm(onePoint(1000, 0), laser, 0, 0, 3000, 0)).isNaN();
    }

    @Test
    void aReturnBesideTheLaserIsBesideTheRobotNotOnTheWay() {
        // a wall 0.2 m to the laser's left, seen by its leftmost beam: beside the robot's body
        assertThat(corridor.firstObstacleMm(onePoint(0, 200), MOUNT, 0, 0, 3000, 0)).isNaN();
    }

    @Test
    void aScanTakenBeforeTheRobotMovedOnIsPlacedWhereItWasTaken() {
        // the scan was taken at x = 0; the robot has since driven to x = 500: the return 1 m ahead of the
        // laser then (x = 1.16 m) is 0.66 m ahead now
        Pose2D laserThen = Pose2D.ORIGIN.compose(MOUNT);
        assertThat(corridor.firstObstacleMm(onePoint(1000, 0), laserThen, 500, 0, 3000, 0))
                .isCloseTo(660, within(1.0));
    }
}
