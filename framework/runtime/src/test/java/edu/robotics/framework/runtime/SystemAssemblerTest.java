package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Every class of configuration error is reported as FILE:LINE with what would be valid. */
class SystemAssemblerTest {
    private static final String F = "edu.robotics.framework.runtime.fixtures.";
    /** A module line: a configuration names at least one module. */
    private static final String CORE = "ICollaborationSpace=edu.robotics.DCS\n";

    @TempDir
    Path dir;

    private static SystemPlan assemble(String text) throws InvalidConfigurationException {
        return new SystemAssembler().assemble(ConfigFile.parse("robot.conf", null, text));
    }

    private static List<String> errors(String text) {
        try {
            SystemPlan p = assemble(text);
            p.finder().close();
            throw new AssertionError("expected configuration errors");
        } catch (InvalidConfigurationException e) {
            return e.errors().stream().map(ConfigError::toString).toList();
        }
    }

    @Test
    void aValidFileKeepsRepeatedSensorLinesInOrderAndAddsMissingCoreModules() throws Exception {
        SystemPlan plan = assemble("""
                # comment
                ISensor=%1$sCountingSensor

                ISensor=%1$sEchoSensor
                IAdviser=%1$sScriptedAdviser
                CountingSensor.rate_hz = 5
                """.formatted(F));
        assertThat(plan.modules()).extracting(ModuleSpec::name).containsExactly("DCS", "DfltExecutor", "DfltArbiter",
                "CountingSensor", "EchoSensor", "ScriptedAdviser");
        assertThat(plan.modules().get(0).origin()).isEqualTo("default");
        assertThat(plan.modules().get(3).origin()).isEqualTo("robot.conf:2");
        assertThat(plan.parameters().values().get("CountingSensor.rate_hz").origin()).isEqualTo("robot.conf:6");
        plan.finder().close();
    }

    @Test
    void theSameClassTwiceGetsNumberedInstanceNames() throws Exception {
        SystemPlan plan = assemble("ISensor=%1$sCountingSensor\nISensor=%1$sCountingSensor\n".formatted(F));
        assertThat(plan.modules()).extracting(ModuleSpec::name).contains("CountingSensor", "CountingSensor#2");
        plan.finder().close();
    }

    @Test
    void aLineWithoutEqualsIsMalformed() {
        assertThat(errors("ISensor " + F + "CountingSensor\n")).singleElement().asString()
                .startsWith("robot.conf:1: ").contains("expected Type=fully.qualified.ClassName");
    }

    @Test
    void anUnknownModuleTypeListsTheValidOnesAndSuggests() {
        assertThat(errors("\nISenser=" + F + "CountingSensor\n")).singleElement().asString()
                .startsWith("robot.conf:2: unknown module type 'ISenser'")
                .contains("ICollaborationSpace, ITaskExecutor, IArbiter, ISensor, IAdviser")
                .contains("did you mean ISensor?");
    }

    @Test
    void aMissingClassIsReportedWithTheBuiltInOfTheSameSimpleName() {
        assertThat(errors("ICollaborationSpace=edu.robotic.DCS\n")).singleElement().asString()
                .startsWith("robot.conf:1: class edu.robotic.DCS not found")
                .contains("did you mean edu.robotics.DCS?");
    }

    @Test
    void aClassOfTheWrongTypeSaysWhatItIs() {
        assertThat(errors("ISensor=edu.robotics.DCS\n")).singleElement().asString()
                .isEqualTo("robot.conf:1: edu.robotics.DCS is an ICollaborationSpace, not an ISensor"
                        + " (write ICollaborationSpace=edu.robotics.DCS)");
    }

    @Test
    void aClassThatIsNoModuleAtAllIsRefused() {
        assertThat(errors("IAdviser=" + F + "NotAModule\n")).singleElement().asString()
                .contains("is not a framework module");
    }

    @Test
    void aSecondCollaborationSpaceIsRefused() {
        assertThat(errors("ICollaborationSpace=edu.robotics.DCS\n# two\nICollaborationSpace=edu.robotics.DCS\n"))
                .singleElement().asString()
                .isEqualTo("robot.conf:3: second ICollaborationSpace (the first is at line 1): a system has exactly one");
    }

    @Test
    void aMissingRequiredParameterNamesTheModuleLine() {
        assertThat(errors("\n\nISensor=" + F + "NeedsPortSensor\n")).singleElement().asString()
                .startsWith("robot.conf:3: NeedsPortSensor needs gizmo.port=...")
                .contains("serial device of the gizmo");
    }

    @Test
    void anOutOfRangeParameterSaysTheRange() {
        assertThat(errors("ISensor=" + F + "NeedsPortSensor\ngizmo.port=/dev/x\ngizmo.baud=300\n"))
                .singleElement().asString()
                .isEqualTo("robot.conf:3: gizmo.baud=300 is out of range: expected an integer in [1200, 500000]"
                        + " (gizmo baud rate)");
    }

    @Test
    void anUnknownParameterListsWhatItsModuleAccepts() {
        assertThat(errors("ISensor=" + F + "CountingSensor\nCountingSensor.rate=5\n")).singleElement().asString()
                .startsWith("robot.conf:2: unknown parameter CountingSensor.rate (did you mean CountingSensor.rate_hz?)")
                .contains("CountingSensor accepts CountingSensor.label, CountingSensor.rate_hz");
    }

    @Test
    void aParameterOfAModuleThatIsNotInTheSystemIsUnknown() {
        assertThat(errors("ObjectSensor.lambda_deg=10\n" + CORE)).singleElement().asString()
                .contains("no module of this system declares parameters under 'ObjectSensor'");
    }

    @Test
    void aParameterSetTwiceIsAnError() {
        assertThat(errors("control.rate_hz=10\ncontrol.rate_hz=20\n" + CORE)).singleElement().asString()
                .isEqualTo("robot.conf:2: control.rate_hz is set twice (first at line 1): remove one");
    }

    @Test
    void aPluginDirectoryThatDoesNotExistIsAnError() {
        assertThatThrownBy(() -> new SystemAssembler().assemble(
                ConfigFile.parse("robot.conf", dir, "modules.dir=nowhere\n" + CORE)))
                .isInstanceOf(InvalidConfigurationException.class)
                .hasMessageContaining("robot.conf:1: modules.dir=nowhere:")
                .hasMessageContaining("is not a directory");
    }

    @Test
    void everyErrorIsReportedNotJustTheFirst() {
        List<String> all = errors("""
                ISensor=%1$sCountingSensor
                oops
                ISensor=no.such.Sensor
                CountingSensor.rate_hz=-1
                """.formatted(F));
        assertThat(all).hasSize(3);
        assertThat(all).anyMatch(e -> e.startsWith("robot.conf:2:"))
                .anyMatch(e -> e.startsWith("robot.conf:3:"))
                .anyMatch(e -> e.startsWith("robot.conf:4:"));
    }

    @Test
    void errorsComeInLineOrderWhicheverCheckFoundThem() {
        // found by the parameter check, the module check and the parser, in that order
        List<String> all = errors("""
                CountingSensor.rate_hz=-1
                ISensor=no.such.Sensor
                oops
                ISensor=%1$sCountingSensor
                """.formatted(F));
        assertThat(all).extracting(e -> e.substring(0, e.indexOf(':', "robot.conf:".length())))
                .containsExactly("robot.conf:1", "robot.conf:2", "robot.conf:3");
    }

    @Test
    void anEmptyConfigurationIsRefusedInsteadOfRunningTheCoreModulesAlone() {
        assertThat(errors("")).singleElement().asString().startsWith("robot.conf: names no module:")
                .contains("ICollaborationSpace=edu.robotics.DCS");
        assertThat(errors("# nothing yet\n\nstatus.period_s=5\n")).singleElement().asString()
                .startsWith("robot.conf: names no module:");
    }

    @Test
    void theCoreModulesAloneRunWhenOneIsNamed() throws Exception {
        SystemPlan p = assemble("ICollaborationSpace=edu.robotics.DCS\n");
        p.finder().close();
        assertThat(p.modules()).extracting(ModuleSpec::name).containsExactly("DCS", "DfltExecutor", "DfltArbiter");
    }

    @Test
    void thePapersSpellingIAdvisorNamesAnAdviser() throws Exception {
        SystemPlan p = assemble("IAdvisor=%sOtherAdviser\n".formatted(F));
        p.finder().close();
        assertThat(p.modules()).filteredOn(m -> m.type() == ModuleType.ADVISER).extracting(ModuleSpec::name)
                .containsExactly("OtherAdviser");
    }

    @Test
    void aModulesValueCheckIsRunOnTheConfiguredValueWithFileAndLine() {
        assertThat(errors("""
                ISensor=%1$sCheckedAddressSensor
                gizmo.host=gizmo-1.lab
                CheckedAddressSensor.label=long
                """.formatted(F))).containsExactly("robot.conf:3: CheckedAddressSensor.label=long: at most 3 characters");
        assertThat(errors("""
                ISensor=%1$sCheckedAddressSensor
                gizmo.host=-gizmo
                """.formatted(F))).singleElement().asString().startsWith("robot.conf:2: gizmo.host=-gizmo: '-gizmo' is"
                + " not a host name");
    }

    @Test
    void aFileThatDoesNotExistIsOneClearError() {
        ConfigFile f = ConfigFile.read(dir.resolve("missing.conf"));
        assertThat(f.errors()).singleElement().asString().endsWith("missing.conf: no such file");
    }

    @Test
    void aDirectoryIsSaidToBeOne() throws Exception {
        Path d = Files.createDirectories(dir.resolve("config"));
        assertThat(ConfigFile.read(d).errors()).singleElement().asString()
                .startsWith(d + ": is a directory, not a configuration file");
    }

    @Test
    void binaryGarbageIsNotTakenForAConfigurationAndTheFirstBadByteIsNamed() throws Exception {
        Path bin = dir.resolve("robot.jar");
        Files.write(bin, new byte[] {(byte) 0xC3, 0x28, (byte) 0xFF, 0x00});
        assertThat(ConfigFile.read(bin).errors()).singleElement().asString()
                .startsWith(bin + ":1: column 1: byte C3h is not UTF-8");
    }

    @Test
    void aLatin1FileNamesTheLineAndColumnOfItsFirstNonUtf8Byte() throws Exception {
        Path f = dir.resolve("robot.conf");
        Files.write(f, "# Roboter\r\nISensor=edu.robotics.SickLMS200\r\n# Gr\u00fc\u00dfe, caf\u00e9\n"
                .getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        assertThat(ConfigFile.read(f).errors()).singleElement().asString()
                .startsWith(f + ":3: column 5: byte FCh is not UTF-8").contains("Latin-1");
    }

    @Test
    void aValidUtf8FileWithNulBytesNamesTheLineOfTheFirst() throws Exception {
        Path f = dir.resolve("robot.conf");
        Files.write(f, "ICollaborationSpace=edu.robotics.DCS\nISensor=x\u0000y\n".getBytes(
                java.nio.charset.StandardCharsets.UTF_8));
        assertThat(ConfigFile.read(f).errors()).singleElement().asString()
                .startsWith(f + ":2: column 10: byte 00h is a control character");
    }

    @Test
    void utf8TextWithTabsAndAByteOrderMarkIsRead() throws Exception {
        Path f = dir.resolve("robot.conf");
        Files.write(f, "\uFEFFICollaborationSpace=edu.robotics.DCS\t# Gr\u00fc\u00dfe\n".getBytes(
                java.nio.charset.StandardCharsets.UTF_8));
        assertThat(ConfigFile.read(f).errors()).isEmpty();
        assertThat(ConfigFile.read(f).modules()).hasSize(1);
    }
}
