package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.runtime.fixtures.ZipBombs;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Zip bombs over the injection port: a jar whose class entry unpacks to 1 GiB used to kill one
 * server thread per attempt (four and the server never answered again). Each is now refused while it
 * is inflated and counted, and the server keeps serving.
 */
class InjectionZipBombTest {
    @TempDir
    Path dir;

    @Test
    void fiveZipBombsInARowAreRefusedAndTheServerStillAnswers() throws Exception {
        byte[] bomb = Files.readAllBytes(ZipBombs.gigabyteClass());
        try (LiveSystem live = LiveSystem.start(dir, "injection.max_upload_bytes=" + (16 << 20))) {
            for (int attempt = 1; attempt <= 5; attempt++) {
                try (RawClient c = RawClient.authenticated(live.address())) {
                    c.send(Header.builder().add("op", "inject").add("type", "ISensor").add("class", "injected.Big")
                            .add("jar_bytes", bomb.length).build());
                    assertThat(c.reply().first("status")).contains("CONTINUE");
                    c.send(bomb);
                    Header refused = c.expectError(ErrorCode.REFUSED, "entry injected/Big.class unpacks to more than"
                            + " 64 MiB");
                    assertThat(refused.first("message").orElseThrow()).as("attempt %d", attempt)
                            .doesNotContain(System.getProperty("java.io.tmpdir")).doesNotContain("robot-injection-");
                }
            }
            try (InjectionClient c = live.client()) {
                c.inject("ISensor", "injected.TickSensor", null, Map.of(), ModuleJars.tickSensor("v1"));
                assertThat(live.moduleNames()).contains("TickSensor");
            }
            live.awaitCounterAdvances(10);
            live.assertCounterGaplessAndNeverRestarted();
        }
    }
}
