package edu.robotics;

import edu.robotics.framework.testkit.Eventually;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.arcos.FakeRobotServers;
import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.data.BumperState;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.SonarReadings;
import edu.robotics.framework.motion.DriveForTask;
import edu.robotics.framework.task.Plan;
import edu.robotics.arcos.P3atBase;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.runtime.ModuleChangeException;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.testkit.TestSystem;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * The P3AT modules in the real runtime (TestSystem, manual clock) against a fake robot on a
 * loopback port: both sensors share one connection, a drive task reaches the robot, and stopping
 * the system puts the stop sequence on the wire. The link is real I/O on its own thread, so the
 * test advances the manual clock one control period per status packet received.
 */
class P3atSystemTest {
    private final FakeRobotServers.Handle robot = FakeRobotServers.start();

    @AfterEach
    void tearDown() throws Exception {
        robot.close();
    }

    /** Proposes one drive task on its first cycle. */
    public static final class DriveOnce implements IAdviser {
        private boolean done;

        @Override
        public void configure(ModuleContext context) {
        }

        @Override
        public Plan advise(AdviserContext context) {
            if (done) {
                return Plan.none();
            }
            done = true;
            return Plan.of(5, new DriveForTask(200, 0, Duration.ofSeconds(30)));
        }
    }

    /** Advances one control period each time a new pose arrives, until the condition holds. */
    private static void runUntil(TestSystem sys, BooleanSupplier condition, String what) throws Exception {
        long deadline = System.nanoTime() + Duration.ofSeconds(10).toNanos();
        while (!condition.getAsBoolean()) {
            long last = lastPoseSequence(sys);
            Duration left = Duration.ofNanos(Math.max(1, deadline - System.nanoTime()));
            // the robot's next status packet, then one control period of the manual clock
            sys.awaitUntil(() -> lastPoseSequence(sys) > last, left, "the next status packet, waiting until " + what);
            sys.advance(Duration.ofMillis(100));
        }
    }

    private static long lastPoseSequence(TestSystem sys) {
        return sys.space().latest(Pose2D.ROBOT_POSE).map(p -> p.sequence()).orElse(-1L);
    }

    @Test
    void bothSensorsShareTheBaseAndADriveTaskMovesTheRobotUntilShutdownStopsIt() throws Exception {
        List<String> sent;
        try (TestSystem sys = TestSystem.builder().sensor(new P3ATSonar()).sensor(new P3ATBump())
                .adviser(new DriveOnce()).parameter("p3at.port", robot.deviceContext().parameters()
                        .string("p3at.port")).build()) {
            assertThat(robot.connections()).isEqualTo(1);
            runUntil(sys, () -> robot.velocityMmS() == 200, "the robot drives at 200 mm/s");
            runUntil(sys, () -> sys.latest(SonarReadings.KEY).isPresent() && sys.latest(BumperState.KEY).isPresent(),
                    "sonar and bumpers are posted");
            assertThat(robot.received()).contains("ENABLE 1", "VEL 200");
            sent = robot.received();
        }
        // the bytes are on the socket: the fake robot's thread announces each command it reads
        Eventually.await(() -> robot.received().subList(sent.size(), robot.received().size()).contains("CLOSE 1"),
                Duration.ofSeconds(10), "the robot receives CLOSE");
        List<String> after = robot.received().subList(sent.size(), robot.received().size());
        assertThat(after).containsSubsequence("STOP", "ENABLE 0", "CLOSE 1");
        assertThat(robot.velocityMmS()).isZero();
    }

    /** A new version of the sonar module with a bug: it acquires the shared base, then fails to configure. */
    public static final class SonarThatFailsToConfigure implements ISensor {
        private final boolean acquireFirst;

        SonarThatFailsToConfigure(boolean acquireFirst) {
            this.acquireFirst = acquireFirst;
        }

        @Override
        public void configure(ModuleContext context) throws Exception {
            if (acquireFirst) {
                context.devices().acquire(P3atBase.DEVICE_NAME, P3atBase.class, P3atBase::open);
            }
            throw new IllegalStateException("bug in the new sonar module");
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.onSignal();
        }

        @Override
        public void sense() {
            // never configured
        }
    }

    @Test
    void aRefusedReplacementLeavesTheOldSonarAndTheSharedBaseUntouched() throws Exception {
        for (boolean acquireFirst : new boolean[] {false, true}) {
            try (FakeRobotServers.Handle fresh = FakeRobotServers.start();
                 TestSystem sys = TestSystem.builder().sensor(new P3ATSonar()).adviser(new DriveOnce())
                         .parameter("p3at.port", fresh.deviceContext().parameters().string("p3at.port")).build()) {
                runUntil(sys, () -> fresh.velocityMmS() == 200, "the robot drives at 200 mm/s");
                int commandsBefore = fresh.received().size();
                ModuleSpec replacement = new ModuleSpec(ModuleType.SENSOR, "P3ATSonar",
                        new SonarThatFailsToConfigure(acquireFirst), "injected from test", Optional.empty());
                assertThatThrownBy(() -> sys.system().replace("P3ATSonar", replacement, List.of()))
                        .isInstanceOf(ModuleChangeException.class).hasMessageContaining("bug in the new sonar module");
                // the old module, the device and its session are as they were: sonar keeps coming, the drive goes on
                assertThat(sys.system().deviceNames()).as("acquire first: %s", acquireFirst)
                        .containsExactly(P3atBase.DEVICE_NAME);
                long sonarBefore = sys.space().latest(SonarReadings.KEY).map(p -> p.keyIndex()).orElse(-1L);
                runUntil(sys, () -> sys.space().latest(SonarReadings.KEY).map(p -> p.keyIndex()).orElse(-1L)
                        > sonarBefore + 3, "the old sonar module posts again");
                assertThat(sys.module("P3ATSonar").state()).isEqualTo(ModuleState.ACTIVE);
                assertThat(sys.module("P3ATSonar").className()).isEqualTo(P3ATSonar.class.getName());
                assertThat(fresh.received().subList(commandsBefore, fresh.received().size()))
                        .doesNotContain("CLOSE 1", "ENABLE 0", "STOP");
                assertThat(fresh.connections()).isEqualTo(1);
                assertThat(fresh.velocityMmS()).isEqualTo(200);
            }
        }
    }
}
