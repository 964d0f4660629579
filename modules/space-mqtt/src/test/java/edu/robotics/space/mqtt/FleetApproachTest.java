package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.ObjectAdvisor;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Post;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;
import edu.robotics.framework.testkit.SimulatedDrive;
import edu.robotics.framework.testkit.TestSystem;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Two robots search one course for the same four objects, each with ObjectAdvisor on its own shared
 * space, through a real Mosquitto that is killed (SIGKILL) and restarted empty in the middle of the
 * mission. Each robot runs on its own manual clock; the objects are detected perfectly within 6 m.
 * Every object must be visited exactly once in total, and each robot must end with every landmark.
 */
class FleetApproachTest {
    /**
     * The objects on the course (shared frame, metres): the first is as far from both robots' starts,
     * so both set off for it at once, and without claims both would visit it.
     */
    private static final double[][] OBJECTS = {{3.5, 0}, {1.5, 2.5}, {5.5, 2.5}, {3.5, 3.5}};
    private static final Duration STEP = Duration.ofMillis(100);

    @TempDir
    Path dir;
    private LocalMosquitto broker;
    private final List<Robot> robots = new ArrayList<>();

    /** A robot: its system, its drive, and where its frame starts on the course. */
    private static final class Robot {
        final SpaceRobot r;
        final SharedFrame origin;
        final SimulatedDrive drive = new SimulatedDrive(new DriveLimits(500, 1.5));
        long scan;

        Robot(String name, String broker, String origin) throws Exception {
            this.origin = SharedFrame.parse(origin);
            this.r = SpaceRobot.startWith(name, broker, new ManualClock(), new String[] {"space.origin", origin,
                    "ObjectAdvisor.check_corridor", "false", "ObjectAdvisor.retry_delay_s", "1"},
                    b -> b.actuator(Resource.DRIVE, DriveActuator.class, drive), new ObjectAdvisor());
        }

        TestSystem sys() {
            return r.sys;
        }

        /** One step: time moves, the base moves, pose and the objects within 6 m are posted. */
        void step() {
            r.sys.advance(STEP);
            Pose2D pose = drive.move(STEP.toNanos() / 1e9);
            r.post(Pose2D.ROBOT_POSE, pose);
            List<MapVector> seen = new ArrayList<>();
            for (double[] o : OBJECTS) {
                double[] local = origin.toLocal(o[0], o[1]);
                if (pose.distanceToMm(local[0] * 1000, local[1] * 1000) < 6000) {
                    seen.add(new MapVector("world", local[0], local[1], 0.15, 0, 0, 0.003, 12, 1, 12, scan, 0));
                }
            }
            r.post(MapVectors.KEY, new MapVectors(seen, scan++, r.sys.clock().nanos(), pose));
        }

        /** This robot's own landmarks, on the course. */
        List<double[]> ownLandmarks() {
            List<double[]> out = new ArrayList<>();
            for (Post<?> p : r.sys.space().latestWithPrefix(MapLandmark.PREFIX)) {
                MapLandmark m = (MapLandmark) p.value();
                out.add(origin.toShared(m.xM(), m.yM()));
            }
            return out;
        }

        long allLandmarks() {
            return edu.robotics.framework.fleet.Fleet.latestFromAnyRobot(new SpaceOnCollaborationSpace(r.sys.space()),
                    MapLandmark.PREFIX).size();
        }
    }

    @AfterEach
    void stop() {
        for (Robot r : robots) {
            r.r.close();
        }
        if (broker != null) {
            broker.close();
        }
    }

    private void barrier() throws InterruptedException {
        Robot a = robots.get(0);
        Robot b = robots.get(1);
        a.r.awaitCaughtUpWith(b.r);
        b.r.awaitCaughtUpWith(a.r);
    }

    @Test
    void twoRobotsVisitEveryObjectOnceInTotalThroughABrokerKilledAndRestarted() throws Exception {
        Assumptions.assumeTrue(LocalMosquitto.unavailable().isEmpty(), () -> "skipped: " + LocalMosquitto.unavailable().get());
        broker = LocalMosquitto.start(dir.resolve("broker"));
        robots.add(new Robot("alpha", broker.url(), "0,0,0"));
        robots.add(new Robot("bravo", broker.url(), "7,0,180"));
        for (Robot r : robots) {
            r.r.awaitConnected();
        }
        for (int step = 0; step < 900; step++) {
            if (step == 120) {
                broker.kill();
                for (Robot r : robots) {
                    r.r.awaitUntil(() -> !r.r.space.status().connected(), r.r.name + " noticed the broker is gone");
                }
            }
            if (step == 140) {
                broker.restart();
                for (Robot r : robots) {
                    r.r.awaitConnected();
                }
            }
            for (Robot r : robots) {
                r.step();
            }
            if (step < 120 || step >= 140) {
                barrier();
            }
        }
        int[] visits = new int[OBJECTS.length];
        int[] byRobot = new int[robots.size()];
        for (int i = 0; i < robots.size(); i++) {
            for (double[] l : robots.get(i).ownLandmarks()) {
                for (int k = 0; k < OBJECTS.length; k++) {
                    if (Math.hypot(l[0] - OBJECTS[k][0], l[1] - OBJECTS[k][1]) < 0.05) {
                        visits[k]++;
                        byRobot[i]++;
                    }
                }
            }
        }
        assertThat(visits).as("visits per object").containsOnly(1);
        assertThat(byRobot).as("objects visited by each robot").doesNotContain(0);
        for (Robot r : robots) {
            assertThat(r.allLandmarks()).as("%s holds every landmark", r.r.name).isEqualTo(OBJECTS.length);
        }
    }
}
