package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.app.injectable.HangsInConfigure;
import edu.robotics.app.injectable.HangsInSense;
import edu.robotics.arcos.FakeRobotServers;
import edu.robotics.framework.runtime.injection.InjectionClient;
import edu.robotics.framework.testkit.Eventually;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * The stop path of a real robot process ({@code robot.jar}'s main in a child JVM) driving a fake P3AT
 * on a loopback port, while a hostile module hangs: injected and stuck in configure(), stuck in
 * sense() while it is being removed, or stuck in configure() during start-up. Whether the stop comes
 * from SIGTERM, SIGINT or {@code --duration}, STOP, ENABLE 0 and CLOSE must reach the robot within
 * 200 ms of it (the fake robot stamps every command with the time it read it), and the process must
 * exit within {@code runtime.shutdown_bound_ms} plus a fixed margin, with the documented exit code.
 * Everything else is waited for on events (log lines, commands arriving) with generous deadlines.
 */
class StopWithHungModulesTest {
    private static final String TOKEN = "stop-test-token-0123456789abcdef";
    private static final long STOP_WITHIN_MS = 200;
    private static final long SHUTDOWN_BOUND_MS = 1000;
    /** Beyond the shutdown bound: the JVM's own exit (hooks, exit actions, teardown). */
    private static final long EXIT_MARGIN_MS = 1500;
    private static final Duration WAIT = Duration.ofSeconds(60);
    /** Long enough for start-up, the injection and the hang to happen first, even on a loaded machine. */
    private static final int DURATION_S = 15;

    /** How the robot is told to stop, and the exit code that follows. */
    enum Stop {
        SIGTERM(143), SIGINT(130), DURATION(0);

        final int exitCode;

        Stop(int exitCode) {
            this.exitCode = exitCode;
        }
    }

    @TempDir
    Path dir;

    private Path config(FakeRobotServers.Handle robot, String... extra) throws Exception {
        Path token = Files.writeString(dir.resolve("token"), TOKEN + "\n");
        Files.setPosixFilePermissions(token, java.nio.file.attribute.PosixFilePermissions.fromString("rw-------"));
        List<String> lines = new ArrayList<>(List.of(
                "ISensor=edu.robotics.P3ATSonar",
                "IAdviser=edu.robotics.RandomWalkAdviser",
                "p3at.port=" + robot.deviceContext().parameters().string("p3at.port"),
                "injection.port=0",
                "injection.token_file=" + token,
                "status.period_s=0",
                "runtime.shutdown_bound_ms=" + SHUTDOWN_BOUND_MS));
        lines.addAll(List.of(extra));
        return Files.write(dir.resolve("robot.conf"), lines);
    }

    private static String[] args(Path conf, Stop how) {
        return how == Stop.DURATION ? new String[] {conf.toString(), "--duration", Integer.toString(DURATION_S)}
                : new String[] {conf.toString()};
    }

    /** A module jar holding a compiled test class, as a module author would build it. */
    private static byte[] jarOf(Class<?> module) throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (JarOutputStream out = new JarOutputStream(bytes)) {
            String entry = module.getName().replace('.', '/') + ".class";
            try (InputStream in = module.getClassLoader().getResourceAsStream(entry)) {
                out.putNextEntry(new JarEntry(entry));
                out.write(in.readAllBytes());
                out.closeEntry();
            }
        }
        return bytes.toByteArray();
    }

    private static InjectionClient client(RobotProcess robot) throws Exception {
        int port = Integer.parseInt(robot.awaitGroup(Pattern.compile("injection server listening on 127\\.0\\.0\\.1:(\\d+)"),
                WAIT, "the injection server"));
        return InjectionClient.connect(new InetSocketAddress("127.0.0.1", port), TOKEN, Duration.ofSeconds(10), WAIT);
    }

    /** Runs a change that will hang on its own thread; its reply (an error once the robot stops) is not awaited. */
    private static void inBackground(String name, ThrowingRunnable change) {
        Thread t = new Thread(() -> {
            try {
                change.run();
            } catch (Exception expected) {
                // the robot stops while the change hangs
            }
        }, name);
        t.setDaemon(true);
        t.start();
    }

    @FunctionalInterface
    private interface ThrowingRunnable {
        void run() throws Exception;
    }

    private static void awaitDriving(FakeRobotServers.Handle robot, RobotProcess process) throws InterruptedException {
        process.awaitLine(l -> l.contains("active:"), WAIT, "the system to be active");
        Eventually.await(robot::moving, WAIT, "the robot drives (RandomWalkAdviser)");
    }

    /**
     * Stops the robot as {@code how} says, then checks the stop sequence reached the robot within
     * 200 ms of the stop and the process exited within the bound, with the expected code.
     */
    private static void stopAndCheck(FakeRobotServers.Handle robot, RobotProcess process, Stop how) throws Exception {
        int before = robot.receivedWithTimes().size();
        long stopNanos;
        if (how == Stop.DURATION) {
            // the child's own stamp of the moment its stop began, on the wall clock both processes share
            String line = process.awaitLine(l -> l.contains("shutting down"), Duration.ofSeconds(DURATION_S).plus(WAIT),
                    "the duration to end");
            long offset = System.currentTimeMillis() * 1_000_000L - System.nanoTime();
            stopNanos = RobotProcess.stampMillis(line) * 1_000_000L - offset;
        } else {
            stopNanos = System.nanoTime();
            process.signal(how == Stop.SIGTERM ? "TERM" : "INT");
        }
        Eventually.await(() -> robot.receivedWithTimes().stream().skip(before).anyMatch(c -> c.command().equals("CLOSE 1")),
                WAIT, "the robot receives CLOSE");
        int code = process.awaitExit(WAIT);
        long exitMs = (process.exitNanos() - stopNanos) / 1_000_000;
        List<FakeRobotServers.Handle.TimedCommand> after = robot.receivedWithTimes().subList(before,
                robot.receivedWithTimes().size());
        assertThat(after).extracting(FakeRobotServers.Handle.TimedCommand::command)
                .containsSubsequence("STOP", "ENABLE 0", "CLOSE 1");
        StringBuilder figures = new StringBuilder(how + ":");
        for (String command : List.of("STOP", "ENABLE 0", "CLOSE 1")) {
            long at = after.stream().filter(c -> c.command().equals(command)).findFirst().orElseThrow().nanos();
            figures.append(' ').append(command).append(" +").append((at - stopNanos) / 1_000_000).append(" ms,");
            assertThat((at - stopNanos) / 1_000_000).as("%s reached the robot, ms after the stop (%s)\n%s", command, how,
                    process.log()).isLessThanOrEqualTo(STOP_WITHIN_MS);
        }
        // the figures, for the record of loaded runs (surefire keeps a test's output)
        System.out.println(figures.append(" exit +").append(exitMs).append(" ms, code ").append(code));
        assertThat(robot.moving()).isFalse();
        assertThat(exitMs).as("the process exited, ms after the stop (%s)\n%s", how, process.log())
                .isLessThanOrEqualTo(SHUTDOWN_BOUND_MS + EXIT_MARGIN_MS);
        assertThat(code).as("exit code (%s)\n%s", how, process.log()).isEqualTo(how.exitCode);
    }

    @ParameterizedTest
    @EnumSource(Stop.class)
    void motorsStopAtOnceWhileAnInjectedModuleHangsInConfigure(Stop how) throws Exception {
        try (FakeRobotServers.Handle robot = FakeRobotServers.start();
             RobotProcess process = RobotProcess.start(dir, args(config(robot), how))) {
            awaitDriving(robot, process);
            InjectionClient client = client(process);
            byte[] jar = jarOf(HangsInConfigure.class);
            inBackground("inject", () -> client.inject("ISensor", HangsInConfigure.class.getName(), null, Map.of(), jar));
            process.awaitLine(l -> l.contains("configure entered"), WAIT, "the injected module to hang in configure()");
            stopAndCheck(robot, process, how);
        }
    }

    @ParameterizedTest
    @EnumSource(Stop.class)
    void motorsStopAtOnceWhileAModuleStuckInSenseIsBeingRemoved(Stop how) throws Exception {
        try (FakeRobotServers.Handle robot = FakeRobotServers.start();
             RobotProcess process = RobotProcess.start(dir, args(config(robot), how))) {
            awaitDriving(robot, process);
            InjectionClient client = client(process);
            client.inject("ISensor", HangsInSense.class.getName(), null, Map.of(), jarOf(HangsInSense.class));
            process.awaitLine(l -> l.contains("sense entered"), WAIT, "the injected module to hang in sense()");
            inBackground("remove", () -> client.remove("HangsInSense"));
            process.awaitLine(l -> l.contains("removing module HangsInSense"), WAIT, "the removal to begin");
            stopAndCheck(robot, process, how);
        }
    }

    @Test
    void motorsStopAtOnceWhenSigtermArrivesWhileAModuleHangsInConfigureDuringStartUp() throws Exception {
        try (FakeRobotServers.Handle robot = FakeRobotServers.start();
             RobotProcess process = RobotProcess.start(dir, config(robot, "ISensor=" + HangsInConfigure.class.getName())
                     .toString())) {
            process.awaitLine(l -> l.contains("configure entered"), WAIT, "the module to hang in configure() at start-up");
            Eventually.await(() -> robot.connections() == 1, WAIT, "the base is connected");
            stopAndCheck(robot, process, Stop.SIGTERM);
        }
    }
}
