package edu.robotics.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import edu.robotics.framework.runtime.BuiltInModules;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The paper's example configuration runs verbatim, and every file in config/ is valid. */
class ShippedConfigurationsTest {
    /** The example configuration printed in the paper (Gustafson, Chleborad, King 2008). */
    static final String PAPER_EXAMPLE = """
            ICollaborationSpace=edu.robotics.DCS
            ITaskExecutor=edu.robotics.DfltExecutor
            IArbiter=edu.robotics.DfltArbiter
            IAdviser=edu.robotics.RandomWalkAdviser
            ISensor=edu.robotics.P3ATSonar
            ISensor=edu.robotics.P3ATBump
            ISensor=edu.robotics.UKYOLaser
            """;

    @TempDir
    Path dir;

    static Path root() {
        return Path.of(System.getProperty("robot.repo.root", ".."));
    }

    private static int check(Path conf, StringBuilder output) {
        CommandLine cli = Main.commandLine();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        cli.setOut(new PrintWriter(out, true, StandardCharsets.UTF_8));
        cli.setErr(new PrintWriter(out, true, StandardCharsets.UTF_8));
        int code = cli.execute("--check", conf.toString());
        output.append(out.toString(StandardCharsets.UTF_8));
        return code;
    }

    @Test
    void theExampleHereIsThePapersOwn() throws Exception {
        Path paper = root().resolve("../shared/docs/paper.md");
        Assumptions.assumeTrue(Files.isReadable(paper), "the paper (../shared/docs/paper.md) is not here to compare with");
        Matcher m = Pattern.compile("```\\n(ICollaborationSpace=.*?)```", Pattern.DOTALL).matcher(Files.readString(paper));
        assertThat(m.find()).as("the paper's example block").isTrue();
        assertThat(m.group(1)).isEqualTo(PAPER_EXAMPLE);
    }

    @Test
    void thePapersExampleIsValidVerbatim() throws Exception {
        Path conf = dir.resolve("paper.conf");
        Files.writeString(conf, PAPER_EXAMPLE);
        StringBuilder out = new StringBuilder();
        assertThat(check(conf, out)).as(out.toString()).isZero();
        assertThat(out.toString()).contains("ISensor UKYOLaser").contains("IAdviser RandomWalkAdviser");
    }

    @Test
    void robotConfStartsWithThePapersExampleByteForByte() throws Exception {
        String text = Files.readString(root().resolve("config/robot.conf"));
        assertThat(text).startsWith(PAPER_EXAMPLE);
    }

    @Test
    void everyShippedConfigurationIsValid() throws Exception {
        List<Path> confs;
        try (var files = Files.list(root().resolve("config"))) {
            confs = files.filter(f -> f.toString().endsWith(".conf")).sorted().toList();
        }
        assertThat(confs).extracting(f -> f.getFileName().toString()).contains("robot.conf", "sim.conf", "replay.conf", "p3at-lms200.conf");
        for (Path conf : confs) {
            StringBuilder out = new StringBuilder();
            assertThat(check(conf, out)).as(conf + ":\n" + out).isZero();
            assertThat(out.toString()).contains(": OK (");
        }
    }

    @Test
    void everyArtifactsModulesAreKnownToTheLauncher() {
        // each artifact lists its own modules; the launcher's class path (and robot.jar) has them all
        assertThat(BuiltInModules.classNames(Main.class.getClassLoader())).contains("edu.robotics.DCS",
                "edu.robotics.DfltArbiter", "edu.robotics.DfltExecutor", "edu.robotics.SickLMS200",
                "edu.robotics.P3ATSonar", "edu.robotics.P3ATBump", "edu.robotics.UKYOLaser",
                "edu.robotics.ObjectSensor", "edu.robotics.ObjectAdvisor", "edu.robotics.RandomWalkAdviser",
                "edu.robotics.ScanReplay");
    }
}
