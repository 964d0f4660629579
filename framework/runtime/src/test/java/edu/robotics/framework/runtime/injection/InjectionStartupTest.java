package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.read.ListAppender;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.StartupException;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.SystemPlan;
import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import edu.robotics.framework.runtime.fixtures.CountingSensor;
import edu.robotics.framework.runtime.schedule.ManualScheduler;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.slf4j.LoggerFactory;

/**
 * The server is off unless configured, and a system configured for it refuses to start, before
 * any module is configured, when the server could not be secure or could not listen.
 */
class InjectionStartupTest {
    @TempDir
    Path dir;

    private final List<String> lifecycle = new ArrayList<>();

    private RobotSystem system(String... params) throws Exception {
        return new RobotSystem(LiveSystem.plan(List.of(params), new CountingSensor(lifecycle)), new ThreadScheduler());
    }

    private Path token(String text) throws Exception {
        Path f = Files.writeString(dir.resolve("token"), text);
        if (FileSystems.getDefault().supportedFileAttributeViews().contains("posix")) {
            Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("rw-------"));
        }
        return f;
    }

    private void assertRefusedBeforeAnyModuleConfigured(RobotSystem sys, String... fragments) throws Exception {
        assertThatThrownBy(sys::start).isInstanceOf(StartupException.class).satisfies(e -> {
            for (String f : fragments) {
                assertThat(e.getMessage()).contains(f);
            }
        });
        assertThat(lifecycle).as("no module was configured").isEmpty();
        assertThat(sys.awaitStop(Duration.ZERO)).isTrue();
    }

    @Test
    void withoutAPortThereIsNoServer() throws Exception {
        RobotSystem sys = system("injection.token_file=" + token("secret-secret-secret"));
        sys.start();
        try {
            assertThat(sys.injectionAddress()).isEmpty();
            assertThat(Thread.getAllStackTraces().keySet()).noneMatch(t -> t.getName().startsWith("worker injection/"));
        } finally {
            sys.stop();
        }
    }

    @Test
    void aPortWithoutATokenFileRefusesStartUpNamingTheParameter() throws Exception {
        assertRefusedBeforeAnyModuleConfigured(system("injection.port=0"), "injection.port=0",
                "needs injection.token_file=", "refuses to run without a shared secret");
    }

    @Test
    void anEmptyTokenFileRefusesStartUp() throws Exception {
        assertRefusedBeforeAnyModuleConfigured(system("injection.port=0", "injection.token_file=" + token("\n  \n")),
                "injection.token_file=", "is empty");
    }

    @Test
    void aMissingTokenFileRefusesStartUp() throws Exception {
        Path absent = dir.resolve("absent");
        assertRefusedBeforeAnyModuleConfigured(system("injection.port=0", "injection.token_file=" + absent),
                "injection.token_file=" + absent, "does not exist");
    }

    @Test
    void aPortInUseRefusesStartUp() throws Exception {
        try (ServerSocket taken = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            int port = taken.getLocalPort();
            assertRefusedBeforeAnyModuleConfigured(system("injection.port=" + port, "injection.token_file="
                    + token("secret-secret-secret")), "injection.port=" + port, "cannot listen on 127.0.0.1:" + port);
        }
    }

    @Test
    void aManualSchedulerRefusesTheServer() throws Exception {
        SystemPlan plan = LiveSystem.plan(List.of("injection.port=0", "injection.token_file=" + token("secret-secret-1234")),
                new CountingSensor(lifecycle));
        RobotSystem sys = new RobotSystem(plan, new ManualScheduler());
        assertRefusedBeforeAnyModuleConfigured(sys, "needs real threads");
    }

    @Test
    void aTokenFileReadableByOthersDrawsAWarning() throws Exception {
        assumeTrue(FileSystems.getDefault().supportedFileAttributeViews().contains("posix"),
                "file permissions are POSIX-only; this file system has none");
        Path f = token("secret-secret-secret");
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("rw-r--r--"));
        Logger log = (Logger) LoggerFactory.getLogger("robot.injection");
        ListAppender<ILoggingEvent> captured = new ListAppender<>();
        captured.start();
        log.addAppender(captured);
        RobotSystem sys = system("injection.port=0", "injection.token_file=" + f);
        try {
            sys.start();
            assertThat(captured.list).anyMatch(e -> e.getFormattedMessage().contains("is readable by group or others"
                    + " (rw-r--r--)") && e.getFormattedMessage().contains("chmod 600"));
        } finally {
            sys.stop();
            log.detachAppender(captured);
        }
    }

    // ---- configuration files (--check catches these too) -----------------------------------------------

    /** A module line: a configuration names at least one module. */
    private static final String CORE = "ICollaborationSpace=edu.robotics.DCS\n";

    private SystemPlan assemble(String text) throws InvalidConfigurationException {
        return new SystemAssembler().assemble(ConfigFile.parse("robot.conf", dir, text));
    }

    @Test
    void aConfigurationWithAPortButNoTokenFileFailsNamingFileAndLine() {
        assertThatThrownBy(() -> assemble("# robot\ninjection.port=7010\n" + CORE))
                .isInstanceOf(InvalidConfigurationException.class)
                .satisfies(e -> assertThat(((InvalidConfigurationException) e).errors()).extracting(ConfigError::toString)
                        .anyMatch(s -> s.startsWith("robot.conf:2: injection.port=7010 needs injection.token_file=")));
    }

    @Test
    void aConfigurationWithAnEmptyTokenFileFailsNamingTheLine() throws Exception {
        Files.writeString(dir.resolve("empty.token"), "");
        assertThatThrownBy(() -> assemble("injection.port=7010\ninjection.token_file=empty.token\n" + CORE))
                .isInstanceOf(InvalidConfigurationException.class)
                .satisfies(e -> assertThat(((InvalidConfigurationException) e).errors()).extracting(ConfigError::toString)
                        .anyMatch(s -> s.startsWith("robot.conf:2: injection.token_file=empty.token ("
                                + dir.resolve("empty.token").toAbsolutePath() + "): ") && s.contains("is empty")));
    }

    @Test
    void aRelativeTokenFileIsResolvedAgainstTheConfigurationDirectory() throws Exception {
        token("secret-secret-secret");
        SystemPlan plan = assemble("injection.port=0\ninjection.token_file=token\n" + CORE);
        try {
            assertThat(plan.parameters().values().get("injection.token_file").text())
                    .isEqualTo(dir.resolve("token").toString());
        } finally {
            plan.finder().close();
        }
    }

    @Test
    void aBindAddressThatIsNoHostIsAConfigurationErrorOnItsLine() {
        assertThatThrownBy(() -> assemble(CORE + "injection.bind=[[[\n"))
                .isInstanceOf(InvalidConfigurationException.class)
                .satisfies(e -> assertThat(((InvalidConfigurationException) e).errors()).extracting(ConfigError::toString)
                        .containsExactly("robot.conf:2: injection.bind=[[[: '[[[' is not an IPv6 address (e.g. ::1 or"
                                + " [fe80::1%eth0])"));
        assertThatThrownBy(() -> assemble(CORE + "injection.bind=robot_1.local\n"))
                .hasMessageContaining("robot.conf:2: injection.bind=robot_1.local: 'robot_1.local' is not a host name");
    }

    @Test
    void aBindNameThatDoesNotResolveIsAWarningOfTheCheckAndAStartUpErrorNamingItsLine() throws Exception {
        token("secret-secret-secret");
        Logger log = (Logger) LoggerFactory.getLogger("robot.config");
        ListAppender<ILoggingEvent> captured = new ListAppender<>();
        captured.start();
        log.addAppender(captured);
        SystemPlan plan;
        try {
            // .invalid never resolves (RFC 2606)
            plan = assemble(CORE + "injection.port=0\ninjection.token_file=token\ninjection.bind=not.a.real.host.invalid\n");
        } finally {
            log.detachAppender(captured);
        }
        assertThat(captured.list).anyMatch(e -> e.getFormattedMessage().startsWith("robot.conf:4: warning:"
                + " injection.bind=not.a.real.host.invalid: the name does not resolve"));
        RobotSystem sys = new RobotSystem(plan, new ThreadScheduler());
        assertThatThrownBy(sys::start).isInstanceOf(StartupException.class)
                .hasMessageContaining("robot.conf:4: injection.bind=not.a.real.host.invalid: no such address");
        assertThat(sys.awaitStop(Duration.ZERO)).isTrue();
    }
}
