package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.MqttSpace;
import edu.robotics.framework.testkit.TestSystem;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The space.* parameters: every mistake stops start-up with the line that made it. */
class SpaceSettingsTest {
    @TempDir
    Path dir;

    private static TestSystem.Builder space(String... keyValues) {
        TestSystem.Builder b = TestSystem.builder().module(new MqttSpace());
        for (int i = 0; i < keyValues.length; i += 2) {
            b.parameter(keyValues[i], keyValues[i + 1]);
        }
        return b;
    }

    @Test
    void aBrokerAddressWithAnUnknownSchemeNamesItsLine() {
        assertThatThrownBy(() -> space("space.robot", "r1", "space.broker", "http://localhost:1883").build())
                .hasMessageContaining("space.broker (test:3)").hasMessageContaining("unknown scheme 'http'")
                .hasMessageContaining("mqtt://HOST[:PORT]");
    }

    @Test
    void credentialsInTheUrlAreRefused() {
        assertThatThrownBy(() -> space("space.robot", "r1", "space.broker", "mqtt://me:secret@localhost").build())
                .hasMessageContaining("space.credentials_file");
    }

    @Test
    void aRobotNameThatIsNotOneTopicLevelIsRefused() {
        assertThatThrownBy(() -> space("space.robot", "robot/1").build())
                .hasMessageContaining("space.robot (test:2)").hasMessageContaining("'/'");
        assertThatThrownBy(() -> space("space.robot", "r+").build()).hasMessageContaining("'+'");
    }

    @Test
    void aMissingRobotNameIsAConfigurationError() {
        assertThatThrownBy(() -> space().build()).hasMessageContaining("space.robot");
    }

    @Test
    void shareEntriesWithWildcardsOrOtherRobotsKeysAreRefused() {
        assertThatThrownBy(() -> space("space.robot", "r1", "space.share", "landmarks/#").build())
                .hasMessageContaining("space.share (test:3)").hasMessageContaining("'#'");
        assertThatThrownBy(() -> space("space.robot", "r1", "space.share", "landmarks/,fleet/").build())
                .hasMessageContaining("only this robot's own keys");
        assertThatThrownBy(() -> space("space.robot", "r1", "space.share", "landmarks/,,robot/pose").build())
                .hasMessageContaining("empty entry");
    }

    @Test
    void anOriginThatIsNotThreeNumbersIsRefused() {
        assertThatThrownBy(() -> space("space.robot", "r1", "space.origin", "1.0,north,35").build())
                .hasMessageContaining("space.origin (test:3)").hasMessageContaining("'north'");
    }

    @Test
    void aCaFileNeedsATlsBroker() {
        assertThatThrownBy(() -> space("space.robot", "r1", "space.broker", "mqtt://127.0.0.1:1",
                "space.ca_file", "ca.pem").build()).hasMessageContaining("space.ca_file (test:4)")
                .hasMessageContaining("not mqtts://");
    }

    @Test
    void aCaFileThatIsNotPemIsRefused() throws Exception {
        Path ca = Files.writeString(dir.resolve("ca.pem"), "not a certificate");
        assertThatThrownBy(() -> space("space.robot", "r1", "space.broker", "mqtts://127.0.0.1:1",
                "space.ca_file", ca.toString()).build()).hasMessageContaining("space.ca_file (test:4)");
    }

    @Test
    void aCredentialsFileWithoutAUserNameIsRefused() throws Exception {
        Path cred = Files.writeString(dir.resolve("cred"), "password=x\n");
        assertThatThrownBy(() -> space("space.robot", "r1", "space.broker", "mqtt://127.0.0.1:1",
                "space.credentials_file", cred.toString()).build()).hasMessageContaining("space.credentials_file (test:4)")
                .hasMessageContaining("username=");
        Path missing = dir.resolve("nope");
        assertThatThrownBy(() -> space("space.robot", "r1", "space.broker", "mqtt://127.0.0.1:1",
                "space.credentials_file", missing.toString()).build()).hasMessageContaining("cannot read");
    }

    @Test
    void theEmbeddedBrokerCannotBeAskedForMqtt5() {
        assertThatThrownBy(() -> space("space.robot", "r1", "space.protocol", "5").build())
                .hasMessageContaining("space.protocol (test:3)").hasMessageContaining("3.1.1");
    }

    @Test
    void aStaleTimeoutShorterThanTwoHeartbeatsIsRefused() {
        assertThatThrownBy(() -> space("space.robot", "r1", "space.heartbeat_s", "2", "space.stale_after_s", "3").build())
                .hasMessageContaining("space.stale_after_s (test:4)").hasMessageContaining("space.heartbeat_s (test:3");
    }

    @Test
    void sharedKeysMatchSubtreesAndWholeKeys() {
        SharedKeys k = SharedKeys.parse("landmarks/, robot/pose");
        assertThat(k.shares("landmarks/object-1")).isTrue();
        assertThat(k.shares("robot/pose")).isTrue();
        assertThat(k.shares("robot/pose/covariance")).isTrue();
        assertThat(k.shares("robot/pose_estimate")).isFalse();
        assertThat(k.shares("laser/scan")).isFalse();
        assertThat(k.shares("landmarks")).isFalse();
    }

    @Test
    void brokerAddressesHaveDefaultPorts() {
        assertThat(BrokerAddress.parse("mqtt://broker.lab")).isEqualTo(new BrokerAddress(false, false, "broker.lab", 1883));
        assertThat(BrokerAddress.parse("mqtts://broker.lab")).isEqualTo(new BrokerAddress(false, true, "broker.lab", 8883));
        assertThat(BrokerAddress.parse("mqtt://[::1]:1884").host()).isEqualTo("::1");
        assertThat(BrokerAddress.parse(" embedded ").embedded()).isTrue();
    }
}
