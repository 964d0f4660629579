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
