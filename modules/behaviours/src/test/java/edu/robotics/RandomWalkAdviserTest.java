package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.Key;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.BumperState;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.SonarReadings;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;
import edu.robotics.framework.testkit.TestSystem;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class RandomWalkAdviserTest {

    /** Records the commanded velocities. */
    static final class RecordingDrive implements DriveActuator {
        final List<double[]> commands = new ArrayList<>();

        @Override
        public void setVelocity(double v, double w) {
            commands.add(new double[] {v, w});
        }

        @Override
        public void stop() {
            commands.add(new double[] {0, 0});
        }

        @Override
        public DriveLimits limits() {
            return new DriveLimits(700, 2);
        }

        double[] last() {
            return commands.get(commands.size() - 1);
        }
    }

    private static TestSystem system(RecordingDrive drive, long seed) throws Exception {
        return TestSystem.builder().adviser(new RandomWalkAdviser())
                .parameter("RandomWalkAdviser.seed", Long.toString(seed))
                .actuator(Resource.DRIVE, DriveActuator.class, drive).build();
    }

    @Test
    void keepsTheRobotWanderingWithLegsAndTurns() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        try (TestSystem sys = system(drive, 42)) {
            sys.advance(Duration.ofSeconds(60));
            long forward = drive.commands.stream().filter(c -> c[0] > 0 && c[1] == 0).count();
            long turning = drive.commands.stream().filter(c -> c[0] == 0 && c[1] != 0).count();
            assertThat(forward).as("forward commands").isGreaterThan(50);
            assertThat(turning).as("turn commands").isGreaterThan(50);
            // a new leg follows each one: the drive is commanded in nearly every control cycle
            assertThat(drive.commands.size()).isGreaterThan(550);
        }
    }

    @Test
    void withWaitForItStandsStillUntilTheKeyIsPostedThenWanders() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        try (TestSystem sys = TestSystem.builder().adviser(new RandomWalkAdviser())
                .parameter("RandomWalkAdviser.seed", "5").parameter("RandomWalkAdviser.wait_for", "localiser/pose")
                .actuator(Resource.DRIVE, DriveActuator.class, drive).build()) {
            sys.advance(Duration.ofSeconds(5));
            assertThat(drive.commands).allSatisfy(c -> assertThat(c).containsExactly(0, 0));

            sys.post(Key.of("localiser/pose", String.class), "placed");
            sys.advance(Duration.ofSeconds(5));
            assertThat(drive.commands).anySatisfy(c -> assertThat(c[0] != 0 || c[1] != 0).isTrue());
        }
    }

    @Test
    void theSameSeedGivesTheSameWalk() throws Exception {
        RecordingDrive a = new RecordingDrive();
        RecordingDrive b = new RecordingDrive();
        try (TestSystem s1 = system(a, 7); TestSystem s2 = system(b, 7)) {
            s1.advance(Duration.ofSeconds(20));
            s2.advance(Duration.ofSeconds(20));
        }
        assertThat(a.commands).hasSameSizeAs(b.commands);
        for (int i = 0; i < a.commands.size(); i++) {
            assertThat(a.commands.get(i)).containsExactly(b.commands.get(i));
        }
    }

    @Test
    void aPressedFrontBumperBacksTheRobotUpAtOnce() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        try (TestSystem sys = system(drive, 3)) {
            sys.advance(Duration.ofMillis(1000));
            sys.post(BumperState.KEY, new BumperState(0b00100, 0, 5, 5, sys.clock().nanos()));
            // the bumper post triggers a control cycle immediately: the escape starts now
            assertThat(drive.last()[0]).isEqualTo(-150.0);
            sys.advance(Duration.ofMillis(500));
            assertThat(drive.last()[0]).isEqualTo(-150.0);
        }
    }

    @Test
    void wheelsStalledForASecondWithNoBumperPressedBackTheRobotUp() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        try (TestSystem sys = system(drive, 3)) {
            sys.advance(Duration.ofMillis(1000));
            // pushing forward against a chair leg at the side: the wheels slip, the base sets its stall bits
            for (int i = 0; i < 8; i++) {
                sys.post(BaseState.KEY, new BaseState(Pose2D.ORIGIN, 140, 0, 13, true, true, true, sys.clock().nanos()));
                sys.advance(Duration.ofMillis(100));
                assertThat(drive.last()[0]).as("not before a second of stall").isNotEqualTo(-150.0);
            }
            for (int i = 0; i < 4; i++) {
                sys.post(BaseState.KEY, new BaseState(Pose2D.ORIGIN, 140, 0, 13, true, true, true, sys.clock().nanos()));
                sys.advance(Duration.ofMillis(100));
            }
            assertThat(drive.commands).anySatisfy(c -> assertThat(c).containsExactly(-150, 0));
        }
    }

    /** A purposeful adviser that drives forward at priority 20 and never gives up. */
    public static final class Persistent implements edu.robotics.framework.IAdviser {
        final edu.robotics.framework.task.Task push = new edu.robotics.framework.motion.DriveForTask(300, 0,
                Duration.ofHours(1));
        edu.robotics.framework.AdviserContext last;

        @Override
        public void configure(edu.robotics.framework.ModuleContext context) {
        }

        @Override
        public edu.robotics.framework.task.Plan advise(edu.robotics.framework.AdviserContext ctx) {
            last = ctx;
            return ctx.activeTasks().isEmpty() && ctx.stateOf(push) == edu.robotics.framework.task.TaskState.UNKNOWN
                    ? edu.robotics.framework.task.Plan.of(20, push) : edu.robotics.framework.task.Plan.none();
        }
    }

    @Test
    void aBumpFreesTheRobotFromAnotherAdvisersTaskOnceAPress() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        Persistent persistent = new Persistent();
        try (TestSystem sys = TestSystem.builder().adviser(persistent).adviser(new RandomWalkAdviser())
                .parameter("RandomWalkAdviser.seed", "5")
                .actuator(Resource.DRIVE, DriveActuator.class, drive).build()) {
            sys.advance(Duration.ofMillis(500));
            assertThat(drive.last()[0]).isEqualTo(300.0);
            // the bumper stays pressed for several status packets: one escape, not one per packet
            for (int i = 0; i < 5; i++) {
                sys.post(BumperState.KEY, new BumperState(0b01000, 0, 5, 5, sys.clock().nanos()));
                sys.advance(Duration.ofMillis(100));
            }
            assertThat(persistent.last.stateOf(persistent.push))
                    .isEqualTo(edu.robotics.framework.task.TaskState.INTERRUPTED);
            assertThat(drive.last()[0]).isEqualTo(-150.0);
            long escapes = sys.space().history(edu.robotics.framework.data.TaskEvent.KEY).stream()
                    .filter(p -> p.value().adviser().equals("RandomWalkAdviser") && p.value().state().equals("COMMITTED"))
                    .count();
            assertThat(escapes).isEqualTo(1);
        }
    }

    @Test
    void anObstacleAheadOnSonarTurnsInsteadOfDrivingOn() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        double[] x = new double[16];
        double[] y = new double[16];
        double[] th = new double[16];
        int[] ranges = new int[16];
        for (int i = 0; i < 16; i++) {
            th[i] = Math.toRadians(i < 8 ? 90 - i * 25 : 180);
            ranges[i] = 4000;
        }
        ranges[3] = 300;
        ranges[4] = 300;
        th[3] = Math.toRadians(10);
        th[4] = Math.toRadians(-10);
        try (TestSystem sys = system(drive, 11)) {
            for (int t = 0; t < 100; t++) {
                sys.post(SonarReadings.KEY, new SonarReadings(ranges, x, y, th, sys.clock().nanos()));
                sys.advance(Duration.ofMillis(100));
            }
            assertThat(drive.commands).allMatch(c -> c[0] <= 0, "never drives forward into the obstacle");
        }
    }

    /** A 181-beam scan over 180 degrees with everything at 4 m but the front 20 degrees at {@code frontMm}. */
    private static LaserRangeScanData scan(int frontMm, long nanos) {
        int[] mm = new int[181];
        for (int i = 0; i < mm.length; i++) {
            mm[i] = Math.abs(i - 90) <= 10 ? frontMm : 4000;
        }
        return LaserRangeScanData.builder().rangesMm(mm).startAngleRad(-Math.PI / 2).angleStepRad(Math.toRadians(1))
                .maxRangeMm(8183).acquisitionNanos(nanos).build();
    }

    /** Advances the control loop until the adviser has the robot on a forward leg. */
    private static void untilDrivingForward(TestSystem sys, RecordingDrive drive) {
        for (int i = 0; i < 600 && (drive.commands.isEmpty() || drive.last()[0] <= 0); i++) {
            sys.post(LaserRangeScanData.KEY, scan(4000, sys.clock().nanos()));
            sys.advance(Duration.ofMillis(100));
        }
        assertThat(drive.last()[0]).as("a forward leg").isPositive();
    }

    @Test
    void anObstacleInANewScanEndsAForwardLegInTheCycleThatScanTriggers() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        try (TestSystem sys = system(drive, 5)) {
            untilDrivingForward(sys, drive);
            sys.post(LaserRangeScanData.KEY, scan(300, sys.clock().nanos()));
            // no time has passed: no periodic cycle ran, the scan's own cycle turned the robot
            assertThat(drive.last()[0]).isZero();
            assertThat(drive.last()[1]).isNotZero();
        }
    }

    @Test
    void withoutReactOnScansTheObstacleWaitsForThePeriodicCycle() throws Exception {
        RecordingDrive drive = new RecordingDrive();
        try (TestSystem sys = TestSystem.builder().adviser(new RandomWalkAdviser())
                .parameter("RandomWalkAdviser.seed", "5").parameter("RandomWalkAdviser.react_on_scans", "false")
                .actuator(Resource.DRIVE, DriveActuator.class, drive).build()) {
            untilDrivingForward(sys, drive);
            int before = drive.commands.size();
            sys.post(LaserRangeScanData.KEY, scan(300, sys.clock().nanos()));
            assertThat(drive.commands).hasSize(before);
            sys.advance(Duration.ofMillis(100));
            assertThat(drive.last()[0]).isZero();
            assertThat(drive.last()[1]).isNotZero();
        }
    }
}
