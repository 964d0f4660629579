package edu.robotics.app;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.runtime.fixtures.ZipBombs;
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

    /** Writes {@code text} to {@code name} in the test directory and runs {@code --check} on it. */
    private Result check(String name, String text) throws java.io.IOException {
        Path conf = Files.writeString(dir.resolve(name), text);
        return run("--check", conf.toString());
    }

    /** robot.jar's main in a JVM of its own (with {@code jvmOption}, if not null), output and errors merged. */
    private static Process launch(String jvmOption, String... args) throws java.io.IOException {
        List<String> command = new ArrayList<>(List.of(ProcessHandle.current().info().command().orElse("java")));
        if (jvmOption != null) {
            command.add(jvmOption);
        }
        command.addAll(List.of("-cp", System.getProperty("java.class.path"), "edu.robotics.app.Main"));
        command.addAll(List.of(args));
        return new ProcessBuilder(command).redirectErrorStream(true).start();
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
    void checkRefusesMalformedDeviceLinksAndAddressesOnTheirLines() throws Exception {
        Path conf = dir.resolve("links.conf");
        Result r = check("links.conf", String.join("\n",
                "ISensor=edu.robotics.P3ATSonar",
                "p3at.port=tcp://[[[:x",
                "ISensor=edu.robotics.SickLMS200",
                "lms200.port=tcp://lidar.lab:99999",
                "ISensor=edu.robotics.UKYOLaser",
                "hokuyo.port=tcp://::1:10940",
                "injection.bind=not a host",
                ""));
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains(conf + ":2: p3at.port=tcp://[[[:x: 'tcp://[[[:x' has a bad host: '[[[' is not an"
                + " IPv6 address")
                .contains(conf + ":4: lms200.port=tcp://lidar.lab:99999: 'tcp://lidar.lab:99999' has port 99999")
                .contains(conf + ":6: hokuyo.port=tcp://::1:10940: 'tcp://::1:10940': write an IPv6 address in brackets")
                .contains(conf + ":7: injection.bind=not a host: 'not a host' is not a host name")
                .contains("4 errors");
        java.util.regex.Pattern lineNo = java.util.regex.Pattern.compile("^" + java.util.regex.Pattern.quote(
                conf.toString()) + ":(\\d+): ");
        List<Integer> lines = r.err().lines().map(lineNo::matcher).filter(java.util.regex.Matcher::find)
                .map(m -> Integer.parseInt(m.group(1))).toList();
        assertThat(lines).as("in line order").containsExactly(2, 4, 6, 7);
    }

    @Test
    void checkAcceptsThePapersIAdvisorSpellingAndPrintsIntegerRangesAsIntegers() throws Exception {
        Result accepted = check("paper.conf", "IAdvisor=edu.robotics.RandomWalkAdviser\n");
        assertThat(accepted.code()).isZero();
        assertThat(accepted.out()).contains("IAdviser RandomWalkAdviser");
        Result refused = check("seed.conf", "IAdvisor=edu.robotics.RandomWalkAdviser\nRandomWalkAdviser.seed=lucky\n");
        assertThat(refused.code()).isEqualTo(2);
        assertThat(refused.err()).contains(dir.resolve("seed.conf") + ":2: RandomWalkAdviser.seed=lucky is not an integer: expected an"
                + " integer (random seed").doesNotContain("E18");
    }

    @Test
    void checkRefusesAnEmptyConfiguration() throws Exception {
        Result r = check("empty.conf", "# to do\n");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains(dir.resolve("empty.conf") + ": names no module");
    }

    @Test
    void checkRefusesAZipBombPluginInASmallHeapWithoutRunningOutOfMemory() throws Exception {
        Path plugins = Files.createDirectories(dir.resolve("plugins"));
        Files.copy(ZipBombs.gigabyteClass(), plugins.resolve("bomb.jar"));
        Path conf = dir.resolve("bomb.conf");
        Files.writeString(conf, "modules.dir=plugins\nISensor=injected.Big\n");
        // 48 MiB of heap: reading the 1 GiB class entry whole would throw OutOfMemoryError at once
        Process p = launch("-Xmx48m", "--check", conf.toString());
        CompletableFuture.delayedExecutor(60, TimeUnit.SECONDS).execute(p::destroyForcibly);
        String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(10, TimeUnit.SECONDS)).isTrue();
        assertThat(output).doesNotContain("OutOfMemoryError")
                .contains(conf + ":1: plugin jar unusable: " + plugins.resolve("bomb.jar") + ": entry injected/Big.class"
                        + " unpacks to more than 64 MiB");
        assertThat(p.exitValue()).as(output).isEqualTo(2);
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
        // --log-level INFO: the test class path carries logback-test.xml (WARN), and this test reads the INFO lines
        Process p = launch(null, conf.toString(), "--log-level", "INFO");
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
