package edu.robotics.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.ByteArrayOutputStream;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The launcher as users run it: --check exit codes and messages, and shutdown on SIGTERM. */
class LauncherTest {

    @TempDir
    Path dir;

    private record Result(int code, String out, String err) {
    }

    private static Result run(String... args) {
        CommandLine cli = Main.commandLine();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        cli.setOut(new PrintWriter(out, true, StandardCharsets.UTF_8));
        cli.setErr(new PrintWriter(err, true, StandardCharsets.UTF_8));
        int code = cli.execute(args);
        return new Result(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void checkAcceptsAValidFileWithExitZero() throws Exception {
        Path conf = dir.resolve("ok.conf");
        Files.writeString(conf, "ICollaborationSpace=edu.robotics.DCS\nIAdviser=edu.robotics.RandomWalkAdviser\n");
        Result r = run("--check", conf.toString());
        assertThat(r.code()).isZero();
        assertThat(r.out()).contains("OK (4 modules").contains("IAdviser RandomWalkAdviser");
    }

    @Test
    void checkPrintsEveryErrorAsFileLineAndExitsTwo() throws Exception {
        Path conf = dir.resolve("bad.conf");
        Files.writeString(conf, "ISensor=edu.robotics.Nope\n\nRandomWalkAdviser.speed_mm_s=fast\n");
        Result r = run("--check", conf.toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains(conf + ":1: class edu.robotics.Nope not found")
                .contains(conf + ":3: unknown parameter RandomWalkAdviser.speed_mm_s")
                .contains("2 errors; nothing was started");
    }

    @Test
    void checkValidatesTheFormOfALaserMount() throws Exception {
        Path conf = dir.resolve("mount.conf");
        Files.writeString(conf, "ICollaborationSpace=edu.robotics.DCS\nISensor=edu.robotics.SickLMS200\n"
                + "lms200.port=/dev/ttyUSB0\nlms200.mount=160;0;0\n");
        Result r = run("--check", conf.toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains(conf + ":4:").contains("lms200.mount").contains("X_MM,Y_MM,HEADING_DEG");
    }

    @Test
    void runningAnInvalidFileStartsNothingAndExitsTwo() throws Exception {
        Path conf = dir.resolve("bad.conf");
        Files.writeString(conf, "ISensor edu.robotics.DCS\n");
        Result r = run(conf.toString(), "--duration", "10");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains(":1: ").contains("nothing was started");
    }

    @Test
    void aMissingConfigurationIsACommandLineError() {
        Result r = run();
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("name a configuration file");
        assertThat(run("--no-such-option").code()).isEqualTo(2);
    }

    @Test
    void versionAndHelpWork() {
        assertThat(run("--version").out()).startsWith("robot ");
        assertThat(run("--help").out()).contains("--check").contains("bench");
    }

    @Test
    void sigtermStopsARunningSystemWithinTheShutdownBound() throws Exception {
        Path conf = dir.resolve("run.conf");
        Files.writeString(conf, "IAdviser=edu.robotics.RandomWalkAdviser\nstatus.period_s=0\n");
        String java = ProcessHandle.current().info().command().orElse("java");
        // --log-level INFO: the test class path carries logback-test.xml (WARN), and this test reads the INFO lines
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), "edu.robotics.app.Main",
                conf.toString(), "--log-level", "INFO").redirectErrorStream(true).start();
        // never hang the suite: a child that does not get to the expected lines is killed, closing the pipe
        CompletableFuture.delayedExecutor(60, TimeUnit.SECONDS).execute(p::destroyForcibly);
        List<String> lines = new ArrayList<>();
        try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            String line;
            while ((line = r.readLine()) != null) {
                lines.add(line);
                if (line.contains("active:")) {
                    p.toHandle().destroy(); // SIGTERM; Process.destroy() would also close our end of the pipe
                }
            }
        }
        assertThat(p.waitFor(10, TimeUnit.SECONDS)).isTrue();
        String stopped = lines.stream().filter(l -> l.contains("stopped in")).findFirst().orElse("");
        assertThat(stopped).as(String.join("\n", lines)).isNotEmpty();
        int ms = Integer.parseInt(stopped.replaceAll(".*stopped in (\\d+) ms.*", "$1"));
        assertThat(ms).isLessThanOrEqualTo(1000);
        assertThat(lines).anyMatch(l -> l.contains("shutting down"));
    }
}
