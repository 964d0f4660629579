package edu.robotics.app;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.app.injectable.BeaconSensor;
import edu.robotics.framework.IModule;
import edu.robotics.framework.Post;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.ModuleView;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code robot.jar modules | inject | replace | remove} against a real system's injection server on
 * 127.0.0.1: success exits 0, a refusal by the server exits 1 with its message, a wrong command line
 * exits 2.
 */
class InjectionClientCommandsTest {
    private static final String TOKEN = "client-test-token-0123456789";

    @TempDir
    static Path dir;
    private static RobotSystem system;
    private static String to;
    private static Path tokenFile;
    private static Path jar;

    private String stdout;
    private String stderr;

    @BeforeAll
    static void start() throws Exception {
        tokenFile = Files.writeString(dir.resolve("token"), TOKEN + "\n");
        if (java.nio.file.FileSystems.getDefault().supportedFileAttributeViews().contains("posix")) {
            Files.setPosixFilePermissions(tokenFile, java.nio.file.attribute.PosixFilePermissions.fromString("rw-------"));
        }
        jar = dir.resolve("beacon.jar");
        Files.write(jar, jarOf(BeaconSensor.class));
        List<ModuleSpec> specs = new ArrayList<>();
        for (IModule m : List.of(new DCS(), new DfltExecutor(), new DfltArbiter())) {
            specs.add(new ModuleSpec(ModuleType.of(m).orElseThrow(), m.getClass().getSimpleName(), m, "test", Optional.empty()));
        }
        List<ConfigFile.ParameterLine> params = List.of(new ConfigFile.ParameterLine(1, "injection.port", "0"),
                new ConfigFile.ParameterLine(2, "injection.token_file", tokenFile.toString()),
                new ConfigFile.ParameterLine(3, "status.period_s", "0"));
        system = new RobotSystem(new SystemAssembler().planFor("client-test", specs, params), new ThreadScheduler());
        system.start();
        to = "127.0.0.1:" + system.injectionAddress().orElseThrow().getPort();
    }

    @AfterAll
    static void stop() {
        system.stop();
    }

    /** A module jar holding a compiled test class and its nested classes, as a module author would build it. */
    private static byte[] jarOf(Class<?> module) throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (JarOutputStream out = new JarOutputStream(bytes)) {
            for (Class<?> c : module.getNestMembers()) {
                String entry = c.getName().replace('.', '/') + ".class";
                try (InputStream in = module.getClassLoader().getResourceAsStream(entry)) {
                    out.putNextEntry(new JarEntry(entry));
                    out.write(in.readAllBytes());
                    out.closeEntry();
                }
            }
        }
        return bytes.toByteArray();
    }

    private int run(String... args) {
        CommandLine cli = InjectionClientCommands.register(Main.commandLine());
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        int rc = cli.execute(args);
        stdout = out.toString();
        stderr = err.toString();
        return rc;
    }

    private static boolean eventually(java.util.function.BooleanSupplier condition) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (System.nanoTime() < deadline) {
            if (condition.getAsBoolean()) {
                return true;
            }
            TimeUnit.MILLISECONDS.sleep(5);
        }
        return condition.getAsBoolean();
    }

    private static long beacon() {
        return system.space().latest(BeaconSensor.COUNT).map(Post::value).orElse(0L);
    }

    // ---- success -----------------------------------------------------------------------------------------

    @Test
    void modulesPrintsATableOfTheRunningSystem() {
        assertThat(run("modules", "--to", to, "--token-file", tokenFile.toString())).as(stderr).isZero();
        List<String> lines = stdout.lines().toList();
        assertThat(lines.get(0)).startsWith("NAME").contains("TYPE", "STATE", "RATE_HZ", "CPU_%", "FAILURES", "ORIGIN");
        assertThat(lines).anyMatch(l -> l.startsWith("DCS ") && l.contains("ICollaborationSpace") && l.contains("ACTIVE"));
        assertThat(lines).anyMatch(l -> l.startsWith("DfltArbiter ") && l.contains("IArbiter"));
    }

    @Test
    void injectReplaceAndRemoveChangeTheRunningSystem() throws Exception {
        assertThat(run("inject", "--to", to, "--token-file", tokenFile.toString(), "--type", "ISensor",
                "--class", BeaconSensor.class.getName(), "--name", "Beacon", "--param", "rate_hz=50", jar.toString()))
                .as(stderr).isZero();
        assertThat(stdout).contains("injected Beacon (ISensor " + BeaconSensor.class.getName() + "): ACTIVE");
        assertThat(eventually(() -> beacon() >= 3)).as("the injected sensor posts").isTrue();

        assertThat(run("replace", "--to", to, "--token-file", tokenFile.toString(), "--type", "ISensor",
                "--class", BeaconSensor.class.getName(), "Beacon", jar.toString())).as(stderr).isZero();
        assertThat(stdout).contains("replaced Beacon");
        ModuleView replaced = system.module("Beacon").orElseThrow();
        assertThat(replaced.origin()).startsWith("injected from 127.0.0.1:");

        assertThat(run("remove", "--to", to, "--token-file", tokenFile.toString(), "Beacon")).as(stderr).isZero();
        assertThat(stdout).contains("module Beacon removed");
        assertThat(system.module("Beacon")).isEmpty();
    }

    // ---- the server refuses: exit 1 with its message --------------------------------------------------------

    @Test
    void removingAnUnknownModuleExitsOneWithTheServersMessage() {
        assertThat(run("remove", "--to", to, "--token-file", tokenFile.toString(), "Nope")).isEqualTo(1);
        assertThat(stderr).contains("the server refused (refused): no module named Nope");
    }

    @Test
    void aWrongTokenExitsOne() throws Exception {
        Path wrong = Files.writeString(dir.resolve("wrong"), "not-the-token");
        assertThat(run("modules", "--to", to, "--token-file", wrong.toString())).isEqualTo(1);
        assertThat(stderr).contains("(unauthorized): wrong token");
    }

    @Test
    void aJarWithoutTheClassExitsOneWithTheServersMessage() {
        assertThat(run("inject", "--to", to, "--token-file", tokenFile.toString(), "--type", "IAdviser",
                "--class", "x.y.MyAdviser", jar.toString())).isEqualTo(1);
        assertThat(stderr).contains("the jar has no class x.y.MyAdviser");
    }

    @Test
    void thePapersIAdvisorSpellingIsSentAndTakenForIAdviser() {
        // accepted by the command and by the server, which then looks for the class (not in this jar)
        assertThat(run("inject", "--to", to, "--token-file", tokenFile.toString(), "--type", "IAdvisor",
                "--class", "x.y.MyAdviser", jar.toString())).isEqualTo(1);
        assertThat(stderr).contains("the jar has no class x.y.MyAdviser").doesNotContain("unknown module type");
    }

    @Test
    void anUnreachableServerExitsOne() throws Exception {
        int closed;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            closed = s.getLocalPort();
        }
        assertThat(run("modules", "--to", "127.0.0.1:" + closed, "--token-file", tokenFile.toString())).isEqualTo(1);
        assertThat(stderr).contains("no answer from the injection server at 127.0.0.1:" + closed);
    }

    // ---- the command line is wrong: exit 2 ----------------------------------------------------------------

    @Test
    void aMissingRequiredOptionExitsTwo() {
        assertThat(run("inject", "--to", to, "--token-file", tokenFile.toString(), jar.toString())).isEqualTo(2);
        assertThat(stderr).contains("Missing required options").contains("--type").contains("--class");
    }

    @Test
    void anAddressWithoutAPortExitsTwo() {
        assertThat(run("modules", "--to", "robot", "--token-file", tokenFile.toString())).isEqualTo(2);
        assertThat(stderr).contains("--to robot: expected HOST:PORT");
    }

    @Test
    void aParameterWithoutEqualsExitsTwo() {
        assertThat(run("inject", "--to", to, "--token-file", tokenFile.toString(), "--type", "ISensor",
                "--class", BeaconSensor.class.getName(), "--param", "rate_hz", jar.toString())).isEqualTo(2);
        assertThat(stderr).contains("--param");
    }

    @Test
    void aCoreModuleTypeExitsTwo() {
        assertThat(run("inject", "--to", to, "--token-file", tokenFile.toString(), "--type", "IArbiter",
                "--class", "x.Y", jar.toString())).isEqualTo(2);
        assertThat(stderr).contains("--type IArbiter: expected ISensor or IAdviser");
    }

    @Test
    void aMissingTokenFileExitsTwo() {
        Path absent = dir.resolve("absent");
        assertThat(run("modules", "--to", to, "--token-file", absent.toString())).isEqualTo(2);
        assertThat(stderr).contains("--token-file " + absent + ": the file does not exist");
    }

    @Test
    void aMissingJarExitsTwo() {
        Path absent = dir.resolve("absent.jar");
        assertThat(run("inject", "--to", to, "--token-file", tokenFile.toString(), "--type", "ISensor",
                "--class", "x.Y", absent.toString())).isEqualTo(2);
        assertThat(stderr).contains("cannot read the jar " + absent);
    }
}
