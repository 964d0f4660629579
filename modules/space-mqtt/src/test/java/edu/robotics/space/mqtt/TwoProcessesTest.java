package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.fleet.RobotPresence;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Two robots in two JVMs on one Mosquitto: they share landmarks, the broker is killed (SIGKILL) and
 * restarted empty while both keep posting, and nothing is lost; then the second robot is killed
 * and the first learns it is offline from the broker (its will).
 */
class TwoProcessesTest {
    @TempDir
    Path dir;
    private LocalMosquitto broker;
    private SpaceRobot alpha;
    private Process bravo;

    @AfterEach
    void stop() {
        if (bravo != null) {
            bravo.destroyForcibly();
        }
        if (alpha != null) {
            alpha.close();
        }
        if (broker != null) {
            broker.close();
        }
    }

    private static final class Peer {
        final PrintWriter in;
        final BufferedReader out;

        Peer(Process p) {
            in = new PrintWriter(p.getOutputStream(), true, StandardCharsets.UTF_8);
            out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8));
        }

        /** Sends a command and returns the first answer line with this prefix. */
        String ask(String command, String answerPrefix) throws Exception {
            if (command != null) {
                in.println(command);
            }
            for (String line = out.readLine(); line != null; line = out.readLine()) {
                if (line.startsWith(answerPrefix)) {
                    return line;
                }
            }
            throw new AssertionError("the peer ended before answering " + command);
        }

        long count() throws Exception {
            return Long.parseLong(ask("count", "COUNT ").substring(6));
        }

        void awaitCount(long n) throws Exception {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
            while (count() < n) {
                assertThat(System.nanoTime()).as("bravo holds %d of alpha's landmarks", n).isLessThan(deadline);
                Thread.sleep(50);
            }
        }
    }

    private long bravosLandmarksOnAlpha() {
        return alpha.sys.space().latestWithPrefix(Fleet.PREFIX + "bravo/" + MapLandmark.PREFIX).size();
    }

    @Test
    void twoProcessesShareLandmarksThroughABrokerKilledAndRestartedAndAKilledRobotGoesOffline() throws Exception {
        Assumptions.assumeTrue(LocalMosquitto.unavailable().isEmpty(), () -> "skipped: " + LocalMosquitto.unavailable().get());
        broker = LocalMosquitto.start(dir.resolve("broker"));
        alpha = SpaceRobot.start("alpha", broker.url());
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        bravo = new ProcessBuilder(java.toString(), "-cp", System.getProperty("java.class.path"),
                SpacePeerMain.class.getName(), broker.url(), "bravo", "alpha")
                .redirectError(dir.resolve("bravo.log").toFile()).start();
        Peer peer = new Peer(bravo);
        peer.ask(null, "READY");
        alpha.awaitConnected();

        for (int i = 1; i <= 3; i++) {
            alpha.post(MapLandmark.key("a" + i), new MapLandmark("a" + i, i, 0, 0.15, "cylinder", 0));
            peer.ask("post b" + i + " " + i + " 5", "POSTED");
        }
        alpha.awaitUntil(() -> bravosLandmarksOnAlpha() == 3, "alpha holds bravo's three landmarks");
        peer.awaitCount(3);

        broker.kill();
        alpha.awaitUntil(() -> !alpha.space.status().connected(), "alpha noticed the broker is gone");
        for (int i = 4; i <= 5; i++) {
            alpha.post(MapLandmark.key("a" + i), new MapLandmark("a" + i, i, 0, 0.15, "cylinder", 0));
            peer.ask("post b" + i + " " + i + " 5", "POSTED");
        }
        broker.restart();
        alpha.awaitUntil(() -> bravosLandmarksOnAlpha() == 5, "alpha holds all five of bravo's landmarks");
        peer.awaitCount(5);
        assertThat(alpha.space.status().badTotal()).isZero();

        bravo.destroyForcibly(); // SIGKILL: no goodbye; the broker publishes bravo's will
        alpha.awaitUntil(() -> alpha.sys.latest(RobotPresence.key("bravo"))
                .map(p -> p.state() == RobotPresence.State.OFFLINE).orElse(false), "bravo is offline");
        // what bravo shared stays: it is still knowledge
        assertThat(bravosLandmarksOnAlpha()).isEqualTo(5);
    }
}
