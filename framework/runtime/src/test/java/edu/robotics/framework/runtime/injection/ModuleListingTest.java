package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.ModuleState;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.ModuleView;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Module snapshots written into a reply header and read back by the client. */
class ModuleListingTest {

    private static List<ModuleView> roundTrip(List<ModuleView> views) throws Exception {
        Header h = ModuleListing.write(Header.builder().add("status", "OK"), views).build();
        return ModuleListing.read(Header.decode(h.encode()));
    }

    @Test
    void everyFieldSurvivesTheTrip() throws Exception {
        List<ModuleView> views = List.of(
                new ModuleView("DCS", ModuleType.SPACE, "edu.robotics.DCS", ModuleState.ACTIVE, 0, 0, 0, 0, "", "default"),
                new ModuleView("Tick#2", ModuleType.SENSOR, "x.Tick", ModuleState.RESTARTING, 9.5, 120, 3, 1,
                        "sense threw java.io.IOException: port\nclosed", "injected from 127.0.0.1:4000"));
        assertThat(roundTrip(views)).isEqualTo(views);
    }

    @Test
    void aMeasuredCpuShareSurvivesTheTrip() throws Exception {
        ModuleView v = new ModuleView("ObjectSensor", ModuleType.SENSOR, "edu.robotics.ObjectSensor", ModuleState.ACTIVE,
                37.5, 900, 0, 0, "", "robot.conf:9", 12.25);
        assertThat(roundTrip(List.of(v)).get(0).cpuPercent()).isEqualTo(12.25);
    }

    @Test
    void aModuleWithoutACpuShareIsReadAsUnknown() throws Exception {
        Header h = Header.decode(String.join("\n", "status=OK", "modules=1", "module.1.name=S", "module.1.type=ISensor",
                "module.1.class=x.S", "module.1.state=ACTIVE", "module.1.rate_hz=1.0", "module.1.callbacks=1",
                "module.1.failures=0", "module.1.restarts=0", "module.1.last_error=", "module.1.origin=test", "")
                .getBytes(java.nio.charset.StandardCharsets.UTF_8));
        assertThat(ModuleListing.read(h).get(0).cpuPercent()).isNaN();
    }

    @Test
    void aVeryLongLastErrorIsCut() throws Exception {
        String error = "x".repeat(5000);
        ModuleView v = new ModuleView("S", ModuleType.SENSOR, "x.S", ModuleState.FAILED, 0, 1, 1, 0, error, "test");
        String read = roundTrip(List.of(v)).get(0).lastError();
        assertThat(read).hasSize(ModuleListing.MAX_ERROR_CHARS + 3).endsWith("...");
    }

    @Test
    void aReplyWithoutAFieldOfAModuleIsRefused() throws Exception {
        Header h = Header.decode("status=OK\nmodules=1\nmodule.1.name=S\n".getBytes(java.nio.charset.StandardCharsets.UTF_8));
        assertThatThrownBy(() -> ModuleListing.read(h)).isInstanceOf(ProtocolException.class)
                .hasMessageContaining("the reply lacks module.1.type");
    }
}
