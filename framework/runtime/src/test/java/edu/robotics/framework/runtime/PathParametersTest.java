package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.ParameterType;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.fixtures.ReadsFileSensor;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import edu.robotics.framework.runtime.params.ModuleParameters;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Path parameters: a relative value in a configuration file is taken from the file's directory (as
 * {@code modules.dir} is), so the file runs the same from any working directory.
 */
class PathParametersTest {
    private static final String SENSOR = "ISensor=edu.robotics.framework.runtime.fixtures.ReadsFileSensor\n";

    @TempDir
    Path dir;

    private SystemPlan assembleFile(String text) throws Exception {
        Path conf = Files.createDirectories(dir.resolve("config")).resolve("robot.conf");
        Files.writeString(conf, text);
        return new SystemAssembler().assemble(ConfigFile.read(conf));
    }

    private static ModuleSpec core(ModuleType type, edu.robotics.framework.IModule module) {
        return new ModuleSpec(type, module.getClass().getSimpleName(), module, "test", Optional.empty());
    }

    private static ModuleParameters parametersOf(SystemPlan plan) {
        return new ModuleParameters("ReadsFileSensor", plan.parameters());
    }

    @Test
    void aRelativePathIsResolvedAgainstTheConfigurationFilesDirectory() throws Exception {
        SystemPlan plan = assembleFile(SENSOR + "ReadsFileSensor.input=recordings/run.mcap\n");
        assertThat(parametersOf(plan).path("input")).isEqualTo(dir.resolve("config/recordings/run.mcap").toAbsolutePath());
        assertThat(plan.parameters().values().get("ReadsFileSensor.input").origin()).endsWith("robot.conf:2");
        plan.finder().close();
    }

    @Test
    void aPathGoingUpIsResolvedFromTheFilesDirectoryToo() throws Exception {
        SystemPlan plan = assembleFile(SENSOR + "ReadsFileSensor.input=../data/run.mcap\n");
        assertThat(parametersOf(plan).path("input").normalize()).isEqualTo(dir.resolve("data/run.mcap").toAbsolutePath());
        plan.finder().close();
    }

    @Test
    void anAbsolutePathIsKeptAsItIs() throws Exception {
        Path elsewhere = dir.resolve("elsewhere/run.mcap").toAbsolutePath();
        SystemPlan plan = assembleFile(SENSOR + "ReadsFileSensor.input=" + elsewhere + "\n");
        assertThat(parametersOf(plan).path("input")).isEqualTo(elsewhere);
        plan.finder().close();
    }

    @Test
    void aDefaultIsNotResolved() throws Exception {
        SystemPlan plan = assembleFile(SENSOR + "ReadsFileSensor.input=a\n");
        assertThat(parametersOf(plan).path("cache")).isEqualTo(Path.of("cache.bin"));
        plan.finder().close();
    }

    @Test
    void withoutAFileARelativePathStaysAsWritten() throws Exception {
        List<ModuleSpec> modules = List.of(core(ModuleType.SPACE, new edu.robotics.DCS()),
                core(ModuleType.EXECUTOR, new edu.robotics.DfltExecutor()),
                core(ModuleType.ARBITER, new edu.robotics.DfltArbiter()),
                core(ModuleType.SENSOR, new ReadsFileSensor()));
        SystemPlan plan = new SystemAssembler().planFor("test", modules,
                List.of(new ConfigFile.ParameterLine(2, "ReadsFileSensor.input", "recordings/run.mcap")));
        assertThat(parametersOf(plan).path("input")).isEqualTo(Path.of("recordings/run.mcap"));
    }

    @Test
    void aPathIsReadableAsTextToo() throws Exception {
        SystemPlan plan = assembleFile(SENSOR + "ReadsFileSensor.input=x.bin\n");
        assertThat(parametersOf(plan).string("input")).isEqualTo(dir.resolve("config/x.bin").toAbsolutePath().toString());
        assertThat(plan.parameters().specs().get("ReadsFileSensor.input").type()).isEqualTo(ParameterType.PATH);
        plan.finder().close();
    }

    @Test
    void anEmptyPathIsAnErrorAtItsLine() {
        assertThatThrownBy(() -> assembleFile(SENSOR + "\nReadsFileSensor.input=\n"))
                .isInstanceOf(InvalidConfigurationException.class)
                .hasMessageContaining("robot.conf:3: ReadsFileSensor.input is empty: expected a path");
    }

    @Test
    void theInjectionTokenFileIsAPathToo() throws Exception {
        Files.createDirectories(dir.resolve("config"));
        Files.writeString(dir.resolve("config/token"), "0123456789abcdef0123456789abcdef\n");
        SystemPlan plan = assembleFile("ICollaborationSpace=edu.robotics.DCS\ninjection.port=0\ninjection.token_file=token\n");
        assertThat(plan.parameters().values().get("injection.token_file").text())
                .isEqualTo(dir.resolve("config/token").toAbsolutePath().toString());
        plan.finder().close();
    }
}
