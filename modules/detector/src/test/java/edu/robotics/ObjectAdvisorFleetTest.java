package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.Key;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.TargetClaim;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.fleet.RobotPresence;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;
import edu.robotics.framework.testkit.SimulatedDrive;
import edu.robotics.framework.testkit.TestSystem;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * ObjectAdvisor beside another robot: what the other robot shared is posted here as a shared space
 * would post it ({@code fleet/robot2/...}, {@code presence/robot2}), on a manual clock.
 */
class ObjectAdvisorFleetTest {
    private static final Key<TargetClaim> THEIR_CLAIM = Fleet.remoteKey("robot2", TargetClaim.KEY);
    private static final Duration STEP = Duration.ofMillis(100);

    private final SimulatedDrive drive = new SimulatedDrive(new DriveLimits(600, 1.5));
    private TestSystem sys;
    private long scan;

    @AfterEach
    void stop() {
        if (sys != null) {
            sys.close();
        }
    }

    private void start() throws Exception {
        sys = TestSystem.builder().adviser(new ObjectAdvisor()).parameter("ObjectAdvisor.check_corridor", "false")
                .actuator(Resource.DRIVE, DriveActuator.class, drive).build();
        sys.post(Pose2D.ROBOT_POSE, drive.pose());
    }

    /** One step in which the robot sees objects at these world positions (m). */
    private void see(double... xy) {
        List<MapVector> v = new ArrayList<>();
        for (int i = 0; i < xy.length; i += 2) {
            v.add(new MapVector("world", xy[i], xy[i + 1], 0.15, 0, 0, 0.003, 12, 100, 111, scan, 0));
        }
        sys.post(MapVectors.KEY, new MapVectors(v, scan++, sys.clock().nanos(), drive.pose()));
        step();
    }

    private void step() {
        sys.advance(STEP);
        drive.move(STEP.toNanos() / 1e9);
        sys.post(Pose2D.ROBOT_POSE, drive.pose());
    }

    private void robot2(RobotPresence.State state) {
        sys.space().post("robot2", RobotPresence.key("robot2"), new RobotPresence("robot2", state, sys.clock().nanos(), ""));
    }

    private List<TargetClaim> ourActiveClaims() {
        return sys.space().history(TargetClaim.KEY).stream().map(p -> p.value()).filter(TargetClaim::active).toList();
    }

    @Test
    void anObjectANearerLiveRobotClaimedIsLeftToItAndTheOtherOneIsApproached() throws Exception {
        start();
        robot2(RobotPresence.State.LIVE);
        sys.space().post("robot2", THEIR_CLAIM, new TargetClaim(2, 0, 0.15, 0.8, true, 0));
        for (int i = 0; i < 3; i++) {
            see(2, 0, 0, 3);
        }
        assertThat(ourActiveClaims()).singleElement().satisfies(c -> {
            assertThat(c.xM()).isEqualTo(0);
            assertThat(c.yM()).isEqualTo(3);
            assertThat(c.distanceM()).isEqualTo(3);
        });
    }

    @Test
    void aStaleRobotsClaimDoesNotHoldTheObject() throws Exception {
        start();
        robot2(RobotPresence.State.STALE);
        sys.space().post("robot2", THEIR_CLAIM, new TargetClaim(2, 0, 0.15, 0.8, true, 0));
        for (int i = 0; i < 3; i++) {
            see(2, 0, 0, 3);
        }
        assertThat(ourActiveClaims()).singleElement().satisfies(c -> assertThat(c.xM()).isEqualTo(2));
    }

    @Test
    void anApproachGivesWayWhenANearerRobotClaimsTheObjectAndIsNotCountedAsAVisit() throws Exception {
        start();
        robot2(RobotPresence.State.LIVE);
        for (int i = 0; i < 3; i++) {
            see(3, 0);
        }
        assertThat(ourActiveClaims()).hasSize(1);
        for (int i = 0; i < 5; i++) {
            step();
        }
        assertThat(drive.velocity()).isPositive();
        sys.space().post("robot2", THEIR_CLAIM, new TargetClaim(3, 0, 0.15, 1.0, true, 0));
        for (int i = 0; i < 5; i++) {
            step();
        }
        assertThat(drive.velocity()).isZero();
        assertThat(sys.latest(TargetClaim.KEY)).hasValueSatisfying(c -> assertThat(c.active()).isFalse());
        // robot2 visits it: it stays visited for this robot too, and nothing is posted as ours
        sys.space().post("robot2", Fleet.remoteKey("robot2", MapLandmark.key("object-7")),
                new MapLandmark("object-7", 3.02, 0, 0.15, "cylinder", 0));
        sys.space().post("robot2", THEIR_CLAIM, new TargetClaim(3, 0, 0.15, 1.0, false, 0));
        for (int i = 0; i < 100; i++) {
            step();
        }
        assertThat(sys.space().latestWithPrefix(MapLandmark.PREFIX)).isEmpty();
        assertThat(ourActiveClaims()).hasSize(1);
    }

    @Test
    void anObjectAnotherRobotVisitedIsNotApproached() throws Exception {
        start();
        sys.space().post("robot2", Fleet.remoteKey("robot2", MapLandmark.key("object-1")),
                new MapLandmark("object-1", 2.1, 0.1, 0.15, "cylinder", 0));
        for (int i = 0; i < 3; i++) {
            see(2, 0);
        }
        for (int i = 0; i < 20; i++) {
            step();
        }
        assertThat(ourActiveClaims()).isEmpty();
        assertThat(drive.velocity()).isZero();
    }

    @Test
    void aFartherRobotsClaimGivesWayToThisOne() throws Exception {
        start();
        robot2(RobotPresence.State.LIVE);
        sys.space().post("robot2", THEIR_CLAIM, new TargetClaim(2, 0, 0.15, 5.0, true, 0));
        for (int i = 0; i < 3; i++) {
            see(2, 0);
        }
        assertThat(ourActiveClaims()).singleElement().satisfies(c -> assertThat(c.distanceM()).isEqualTo(2));
    }

    @Test
    void anObjectWhereAnotherRobotStandsIsThatRobotAndNotApproached() throws Exception {
        start();
        robot2(RobotPresence.State.LIVE);
        // robot2 stands at (2.3, 0.2): the corner of its body is seen as an object at (2, 0); one at (0, 3) is free
        sys.space().post("robot2", Fleet.remoteKey("robot2", Pose2D.ROBOT_POSE), new Pose2D(2300, 200, Math.PI));
        for (int i = 0; i < 3; i++) {
            see(2, 0, 0, 3);
        }
        assertThat(ourActiveClaims()).singleElement().satisfies(c -> assertThat(c.yM()).isEqualTo(3));
    }
}
