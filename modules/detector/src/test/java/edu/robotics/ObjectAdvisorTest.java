package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.TaskEvent;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import edu.robotics.framework.testkit.TestSystem;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** ObjectAdvisor in a whole system on a manual clock, with a simulated differential-drive base. */
class ObjectAdvisorTest {
    private static final Duration STEP = Duration.ofMillis(100);

    /** A drive that integrates the commanded velocities into the pose each step; can be made to fail. */
    private static final class SimulatedBase implements DriveActuator {
        double x;
        double y;
        double heading;
        double v;
        double w;
        boolean broken;
        int commands;

        @Override
        public void setVelocity(double velocityMmS, double turnRateRadS) {
            if (broken) {
                throw new IllegalStateException("motor controller offline");
            }
            commands++;
            v = limits().clampVelocity(velocityMmS);
            w = limits().clampTurnRate(turnRateRadS);
        }

        @Override
        public void stop() {
            v = 0;
            w = 0;
        }

        @Override
        public DriveLimits limits() {
            return new DriveLimits(700, 2.0);
        }

        Pose2D pose() {
            return new Pose2D(x, y, heading);
        }

        void integrate(double dt) {
            heading += w * dt;
            x += v * Math.cos(heading) * dt;
            y += v * Math.sin(heading) * dt;
        }
    }

    /** Holds the drive at a high priority while {@code busy}; the competitor of the tests. */
    public static final class DriveHog implements IAdviser {
        volatile boolean busy;
        private final Task hold = new Task() {
            @Override
            public Set<Resource> requirements() {
                return Set.of(Resource.DRIVE);
            }

            @Override
            public void step(TaskContext context) {
                context.actuator(Resource.DRIVE, DriveActuator.class).stop();
            }

            @Override
            public boolean finished(TaskContext context) {
                return !busy;
            }
        };

        @Override
        public void configure(ModuleContext context) {
        }

        @Override
        public Plan advise(AdviserContext context) {
            return busy ? Plan.of(1000, hold) : Plan.none();
        }
    }

    private final SimulatedBase base = new SimulatedBase();
    private final DriveHog hog = new DriveHog();
    private final List<TaskEvent> taskEvents = new CopyOnWriteArrayList<>();
    private TestSystem sys;
    private long scanCounter;

    private void start(String... parameters) throws Exception {
        TestSystem.Builder b = TestSystem.builder().adviser(new ObjectAdvisor()).adviser(hog)
                .actuator(Resource.DRIVE, DriveActuator.class, base);
        for (int i = 0; i < parameters.length; i += 2) {
            b.parameter(parameters[i], parameters[i + 1]);
        }
        sys = b.build();
        sys.space().subscribe(TaskEvent.KEY.name(), post -> taskEvents.add((TaskEvent) post.value()));
        sys.post(Pose2D.ROBOT_POSE, base.pose());
    }

    @AfterEach
    void stop() {
        if (sys != null) {
            sys.close();
        }
    }

    /** One control step: time moves, the base moves, the new pose is posted. */
    private void step() {
        sys.advance(STEP);
        base.integrate(STEP.toNanos() / 1e9);
        sys.post(Pose2D.ROBOT_POSE, base.pose());
    }

    private void steps(int n) {
        for (int i = 0; i < n; i++) {
            step();
        }
    }

    /** ObjectSensor's output for one scan with objects at these world positions (m), radius 0.15 m. */
    private void scan(double... xy) {
        MapVector[] v = new MapVector[xy.length / 2];
        for (int i = 0; i < v.length; i++) {
            v[i] = new MapVector("world", xy[2 * i], xy[2 * i + 1], 0.15, 0, 0, 0.003, 12, 100, 111, scanCounter, 0);
        }
        sys.post(MapVectors.KEY, new MapVectors(List.of(v), scanCounter++, sys.clock().nanos(), base.pose()));
        step();
    }

    private Optional<MapLandmark> landmark(String id) {
        return sys.latest(MapLandmark.key(id));
    }

    private long events(String state) {
        return taskEvents.stream().filter(e -> e.adviser().equals("ObjectAdvisor") && e.state().equals(state)).count();
    }

    /** A laser scan (laser 160 mm ahead of the base) seeing a wall across the way at {@code wallXMm} (laser frame). */
    private void wallScan(double wallXMm) {
        int n = 361;
        int[] r = new int[n];
        for (int i = 0; i < n; i++) {
            double a = Math.toRadians(-90 + 0.5 * i);
            double c = Math.cos(a);
            r[i] = c > 0.05 ? (int) Math.min(8000, wallXMm / c) : 8000;
        }
        sys.post(edu.robotics.framework.data.LaserRangeScanData.KEY, edu.robotics.framework.data.LaserRangeScanData
                .builder().rangesMm(r).scanCounter(scanCounter).acquisitionNanos(sys.clock().nanos()).build());
    }

    @Test
    void aConfirmedObjectBehindAWallIsNotApproachedUntilTheWayIsClear() throws Exception {
        start();
        for (int i = 0; i < 3; i++) {
            wallScan(1000);
            scan(3, 0);
        }
        for (int i = 0; i < 20; i++) {
            wallScan(1000);
            step();
        }
        assertThat(events("COMMITTED")).isZero();
        assertThat(base.commands).isZero();
        // the wall is gone (a door opened, or the robot moved): the approach starts
        sys.post(edu.robotics.framework.data.LaserRangeScanData.KEY, edu.robotics.framework.data.LaserRangeScanData
                .builder().rangesMm(new int[361]).states(allNoEcho()).acquisitionNanos(sys.clock().nanos()).build());
        steps(2);
        assertThat(events("COMMITTED")).isEqualTo(1);
    }

    private static edu.robotics.framework.data.RangeState[] allNoEcho() {
        edu.robotics.framework.data.RangeState[] s = new edu.robotics.framework.data.RangeState[361];
        java.util.Arrays.fill(s, edu.robotics.framework.data.RangeState.NO_ECHO);
        return s;
    }

    @Test
    void objectSeenOnceIsNotChased() throws Exception {
        start();
        scan(3, 0);
        for (int i = 0; i < 10; i++) {
            scan();
        }

        assertThat(base.commands).isZero();
        assertThat(events("COMMITTED")).isZero();
    }

    @Test
    void confirmedObjectIsApproachedAndMarkedVisited() throws Exception {
        start();
        for (int i = 0; i < 3; i++) {
            scan(3, 0);
        }
        steps(200);

        assertThat(landmark("object-1")).hasValueSatisfying(m -> {
            assertThat(m.xM()).isCloseTo(3, within(1e-9));
            assertThat(m.radiusM()).isCloseTo(0.15, within(1e-9));
            assertThat(m.label()).isEqualTo("cylinder");
        });
        // stopped about the standoff (0.6 m) before the surface, on the line from the start
        // (the drive task stops within its 100 mm arrival tolerance)
        assertThat(base.x).isBetween(2250.0 - 110, 2250.0 + 10);
        assertThat(base.y).isCloseTo(0, within(50.0));
        assertThat(base.v).isZero();
    }

    @Test
    void withACloseLookTheObjectIsMarkedOnlyWhenDetectedAgainFromTheApproachPoint() throws Exception {
        start("ObjectAdvisor.close_look_s", "1.5");
        for (int i = 0; i < 3; i++) {
            scan(3, 0);
        }
        // drive until it has arrived (stopped at the approach point)
        for (int i = 0; i < 300 && !(base.x > 2000 && base.v == 0 && base.w == 0); i++) {
            step();
        }
        step();
        // arrived, but nothing seen since: looking still... then a detection from up close
        assertThat(landmark("object-1")).isEmpty();
        scan(3.01, 0);
        steps(3);

        assertThat(landmark("object-1")).hasValueSatisfying(m -> assertThat(m.xM()).isCloseTo(3, within(1e-9)));
    }

    @Test
    void withACloseLookAnObjectNotDetectedFromTheApproachPointIsGivenUpUnmarked() throws Exception {
        start("ObjectAdvisor.close_look_s", "1");
        for (int i = 0; i < 3; i++) {
            scan(3, 0);
        }
        steps(300);

        assertThat(landmark("object-1")).isEmpty();
        // given up: not approached again, though it is still confirmed
        long committed = events("COMMITTED");
        for (int i = 0; i < 3; i++) {
            scan(3, 0);
        }
        steps(100);
        assertThat(events("COMMITTED")).isEqualTo(committed);
    }

    @Test
    void approachIsProposedOnceWhileItRuns() throws Exception {
        start();
        for (int i = 0; i < 3; i++) {
            scan(3, 0);
        }
        for (int i = 0; i < 20; i++) {
            scan(3, 0);
        }

        assertThat(events("COMMITTED")).isEqualTo(1);
        assertThat(events("REJECTED")).isZero();
    }

    @Test
    void visitedObjectIsNotApproachedAgain() throws Exception {
        start();
        sys.post(MapLandmark.key("earlier"), new MapLandmark("earlier", 3.2, 0.1, 0.15, "cylinder", 0));
        for (int i = 0; i < 5; i++) {
            scan(3, 0);
        }
        steps(20);

        assertThat(events("COMMITTED")).isZero();
        assertThat(base.commands).isZero();
    }

    @Test
    void nearestUnvisitedObjectIsApproachedFirstThenTheNext() throws Exception {
        start();
        for (int i = 0; i < 3; i++) {
            scan(4, 2, 2, 0);
        }
        steps(400);

        assertThat(landmark("object-2")).hasValueSatisfying(m -> assertThat(m.xM()).isCloseTo(2, within(1e-9)));
        assertThat(landmark("object-1")).hasValueSatisfying(m -> assertThat(m.xM()).isCloseTo(4, within(1e-9)));
        assertThat(sys.space().history(MapLandmark.key("object-2")).get(0).timeNanos())
                .isLessThan(sys.space().history(MapLandmark.key("object-1")).get(0).timeNanos());
    }

    @Test
    void failedApproachIsRetriedAfterTheDelayAndThenGivenUp() throws Exception {
        start("ObjectAdvisor.max_attempts", "3", "ObjectAdvisor.retry_delay_s", "2");
        base.broken = true;
        for (int i = 0; i < 3; i++) {
            scan(3, 0);
        }
        steps(5);
        assertThat(events("FAILED")).isEqualTo(1);
        steps(10);
        assertThat(events("FAILED")).as("no retry before the delay").isEqualTo(1);
        steps(100);

        assertThat(events("FAILED")).isEqualTo(3);
        assertThat(events("COMMITTED")).isEqualTo(3);
        assertThat(landmark("object-1")).isEmpty();
    }

    @Test
    void interruptedApproachIsRetried() throws Exception {
        start("ObjectAdvisor.retry_delay_s", "1");
        for (int i = 0; i < 3; i++) {
            scan(4, 0);
        }
        steps(3);
        hog.busy = true;
        steps(3);
        assertThat(events("INTERRUPTED")).isEqualTo(1);
        hog.busy = false;
        steps(300);

        assertThat(events("COMMITTED")).isEqualTo(2);
        assertThat(landmark("object-1")).isPresent();
    }

    @Test
    void rejectedProposalIsOfferedAgainWithoutCountingAsAnAttempt() throws Exception {
        start("ObjectAdvisor.max_attempts", "1");
        hog.busy = true;
        steps(2);
        for (int i = 0; i < 3; i++) {
            scan(3, 0);
        }
        steps(10);
        assertThat(events("REJECTED")).isGreaterThanOrEqualTo(5);
        assertThat(events("COMMITTED")).isZero();
        hog.busy = false;
        steps(200);

        assertThat(events("COMMITTED")).isEqualTo(1);
        assertThat(landmark("object-1")).isPresent();
    }

    @Test
    void laserFrameVectorsAreIgnored() throws Exception {
        start();
        for (int i = 0; i < 5; i++) {
            MapVector v = new MapVector("laser", 3, 0, 0.15, 3, 0, 0.003, 12, 100, 111, i, 0);
            sys.post(MapVectors.KEY, new MapVectors(List.of(v), i, sys.clock().nanos(), null));
            step();
        }
        steps(10);

        assertThat(events("COMMITTED")).isZero();
    }

    @Test
    void objectWithinTheStandoffIsMarkedWithoutDriving() throws Exception {
        start();
        for (int i = 0; i < 3; i++) {
            scan(0.5, 0);
        }
        steps(3);

        assertThat(landmark("object-1")).isPresent();
        assertThat(base.commands).isZero();
    }
}
