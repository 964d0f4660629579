package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import edu.robotics.framework.runtime.params.DeclarationCollector;
import edu.robotics.framework.runtime.params.ModuleParameters;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The live server's configuration parameters and the live() declaration, checked like any other. */
class LiveSettingsTest {
    private static final String F = "edu.robotics.framework.runtime.fixtures.";

    private static List<String> errors(String text) {
        try {
            new SystemAssembler().assemble(ConfigFile.parse("robot.conf", null, text)).finder().close();
            throw new AssertionError("expected configuration errors");
        } catch (InvalidConfigurationException e) {
            return e.errors().stream().map(ConfigError::toString).toList();
        }
    }

    @Test
    void theLiveSettingsAreReadFromTheFileWithTheirDefaults() throws Exception {
        SystemPlan plan = new SystemAssembler().assemble(ConfigFile.parse("robot.conf", null,
                "ISensor=" + F + "CountingSensor\nlive.port=8765\nlive.max_clients=3\n"));
        LiveSettings s = LiveSettings.from(new ModuleParameters(null, plan.parameters()));
        plan.finder().close();
        assertThat(s.port()).hasValue(8765);
        assertThat(s.portOrigin()).isEqualTo("robot.conf:2");
        assertThat(s.bind()).isEqualTo("127.0.0.1");
        assertThat(s.maxClients()).isEqualTo(3);
        assertThat(s.queuePerTopic()).isEqualTo(8);
    }

    @Test
    void aPortOutOfRangeIsAnErrorAtItsLine() {
        assertThat(errors("ISensor=" + F + "CountingSensor\nlive.port=70000\n")).singleElement().asString()
                .startsWith("robot.conf:2: live.port=70000 is out of range");
    }

    @Test
    void aBindAddressThatIsNoAddressIsAnErrorAtItsLine() {
        assertThat(errors("ISensor=" + F + "CountingSensor\n\nlive.bind=local host\n")).singleElement().asString()
                .isEqualTo("robot.conf:3: live.bind=local host is not an address to bind: expected an IP address"
                        + " (127.0.0.1, 0.0.0.0, ::1) or a host name");
    }

    @Test
    void tooManyClientsIsAnError() {
        assertThat(errors("ISensor=" + F + "CountingSensor\nlive.max_clients=0\n")).singleElement().asString()
                .startsWith("robot.conf:2: live.max_clients=0 is out of range");
    }

    @Test
    void onlyAModulesOwnKeyCanBeLive() {
        DeclarationCollector c = new DeclarationCollector("Wall");
        c.real("gain", 1, 0, 2, "g").live();
        c.string("lms200.port", null, "shared").live();
        assertThat(c.specs().get("Wall.gain").live()).isTrue();
        assertThat(c.specs().get("lms200.port").live()).isFalse();
        assertThat(c.problems()).containsExactly(
                "parameter lms200.port cannot be live: only a module's own keys (without a dot) can");
    }

    @Test
    void liveBeforeAnyDeclarationIsAProblem() {
        DeclarationCollector c = new DeclarationCollector("Wall");
        c.live();
        assertThat(c.problems()).containsExactly("live() must follow the declaration of a parameter");
    }
}
