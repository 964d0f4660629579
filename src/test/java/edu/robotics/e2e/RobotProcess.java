package edu.robotics.e2e;

import static java.nio.charset.StandardCharsets.UTF_8;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.OffsetDateTime;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * {@code robot.jar}'s main ({@code edu.robotics.app.Main}) in a child JVM, on this test's class path,
 * as a user runs it: its log (INFO, each line stamped with the wall-clock time it was made) is
 * collected line by line, and tests wait for a line to appear, send it signals and wait for its exit.
 * SIGINT reaches it even when this JVM was started with SIGINT ignored (a background job): the child
 * is started through {@code env --default-signal=INT}. SIGINT is sent by a shell started beside the
 * child beforehand and waiting for a line ({@code kill} is its builtin), so the time a signal takes
 * is not that of starting a process. The child is killed when the test is done.
 */
final class RobotProcess implements AutoCloseable {
    private static final Pattern STAMP = Pattern.compile("^(\\S+) ");

    private final Process process;
    private final List<String> lines = new ArrayList<>();
    private final Thread reader;
    private final java.util.concurrent.CountDownLatch exited = new java.util.concurrent.CountDownLatch(1);
    private volatile long exitNanos;
    private final Process interrupter;

    private RobotProcess(Process process) throws IOException {
        this.process = process;
        this.interrupter = new ProcessBuilder("sh", "-c", "read go && kill -INT " + process.pid())
                .redirectErrorStream(true).start();
        process.onExit().thenRun(() -> {
            exitNanos = System.nanoTime();
            exited.countDown();
        });
        this.reader = new Thread(this::read, "robot-process-log");
        reader.setDaemon(true);
        reader.start();
    }

    /** Starts {@code Main} with these arguments; {@code dir} receives the child's log configuration. */
    static RobotProcess start(Path dir, String... args) throws IOException {
        Path logConfig = dir.resolve("child-logback.xml");
        Files.writeString(logConfig, """
                <configuration>
                  <appender name="OUT" class="ch.qos.logback.core.ConsoleAppender">
                    <target>System.err</target>
                    <encoder><pattern>%d{yyyy-MM-dd'T'HH:mm:ss.SSSXXX} %-5level %logger - %msg%n</pattern></encoder>
                  </appender>
                  <root level="INFO"><appender-ref ref="OUT"/></root>
                </configuration>
                """);
        String java = ProcessHandle.current().info().command().orElse("java");
        List<String> cmd = new ArrayList<>(List.of("env", "--default-signal=INT", java, "-cp",
                System.getProperty("java.class.path"), "-Dlogback.configurationFile=" + logConfig,
                "edu.robotics.app.Main"));
        cmd.addAll(List.of(args));
        return new RobotProcess(new ProcessBuilder(cmd).redirectErrorStream(true).start());
    }

    private void read() {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(), UTF_8))) {
            String line;
            while ((line = r.readLine()) != null) {
                synchronized (lines) {
                    lines.add(line);
                    lines.notifyAll();
                }
            }
        } catch (IOException ignored) {
            // the child is gone
        } finally {
            synchronized (lines) {
                lines.add(null);
                lines.notifyAll();
            }
        }
    }

    /** Waits for the first log line matching {@code what}; fails after {@code timeout} with the log so far. */
    String awaitLine(Predicate<String> what, Duration timeout, String description) throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        int seen = 0;
        synchronized (lines) {
            while (true) {
                for (; seen < lines.size(); seen++) {
                    String l = lines.get(seen);
                    if (l == null) {
                        throw new AssertionError("the robot exited before " + description + "\n" + log());
                    }
                    if (what.test(l)) {
                        return l;
                    }
                }
                long left = deadline - System.nanoTime();
                if (left <= 0) {
                    throw new AssertionError("timed out after " + timeout.toSeconds() + " s waiting for " + description
                            + "\n" + log());
                }
                TimeUnit.NANOSECONDS.timedWait(lines, left);
            }
        }
    }

    /** The group of {@code pattern} in the first line that matches it. */
    String awaitGroup(Pattern pattern, Duration timeout, String description) throws InterruptedException {
        Matcher m = pattern.matcher(awaitLine(l -> pattern.matcher(l).find(), timeout, description));
        if (!m.find()) {
            throw new IllegalStateException("unreachable");
        }
        return m.group(1);
    }

    /** The wall-clock time (epoch ms) a log line was made, from its stamp. */
    static long stampMillis(String line) {
        Matcher m = STAMP.matcher(line);
        if (!m.find()) {
            throw new IllegalArgumentException("no time stamp: " + line);
        }
        return OffsetDateTime.parse(m.group(1)).toInstant().toEpochMilli();
    }

    /** Sends a signal ({@code "TERM"}, {@code "INT"}) to the JVM (the child of {@code env}, which it execs). */
    void signal(String name) throws IOException, InterruptedException {
        switch (name) {
            case "TERM" -> process.toHandle().destroy();
            case "INT" -> {
                interrupter.getOutputStream().write('\n');
                interrupter.getOutputStream().flush();
                if (!interrupter.waitFor(60, TimeUnit.SECONDS) || interrupter.exitValue() != 0) {
                    throw new IOException("kill -INT " + process.pid() + " failed: "
                            + new String(interrupter.getInputStream().readAllBytes(), UTF_8));
                }
            }
            default -> throw new IllegalArgumentException("signal " + name);
        }
    }

    /** Waits for the exit; returns the exit code. */
    int awaitExit(Duration timeout) throws InterruptedException {
        if (!process.waitFor(timeout.toMillis(), TimeUnit.MILLISECONDS)) {
            throw new AssertionError("the robot did not exit within " + timeout.toSeconds() + " s\n" + log());
        }
        reader.join(TimeUnit.SECONDS.toMillis(10));
        return process.exitValue();
    }

    /** {@link System#nanoTime()} at which the process was seen to exit (valid after {@link #awaitExit}). */
    long exitNanos() throws InterruptedException {
        if (!exited.await(10, TimeUnit.SECONDS)) {
            throw new AssertionError("the exit of the robot was not reported");
        }
        return exitNanos;
    }

    /** The log so far. */
    String log() {
        synchronized (lines) {
            StringBuilder sb = new StringBuilder();
            for (String l : lines) {
                if (l != null) {
                    sb.append(l).append('\n');
                }
            }
            return sb.toString();
        }
    }

    @Override
    public void close() {
        process.destroyForcibly();
        interrupter.destroyForcibly();
    }
}
