package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.runtime.params.DeclarationCollector;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.lms200.TcpFakeLms200;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class SickLMS200Test {

    private static Map<String, ParameterSpec> declared() {
        DeclarationCollector c = new DeclarationCollector("SickLMS200");
        new SickLMS200().declareParameters(c);
        assertThat(c.problems()).isEmpty();
        return c.specs();
    }

    @Test
    void declaresItsParametersWithRangesAndUnits() {
        Map<String, ParameterSpec> p = declared();
        assertThat(p).containsKeys("lms200.port", "lms200.baud", "lms200.variant", "lms200.address",
                "lms200.upside_down", "lms200.frame_id", "lms200.measuring_mode", "lms200.password",
                "lms200.status_interval_s", "lms200.health_period_s");
        assertThat(p.get("lms200.port").required()).isTrue();
        assertThat(p.get("lms200.baud").choices()).containsExactly("9600", "19200", "38400", "500000");
        assertThat(p.get("lms200.baud").defaultValue()).isEqualTo("38400");
        assertThat(p.get("lms200.baud").description()).contains("Bd");
        assertThat(p.get("lms200.variant").choices())
                .containsExactlyInAnyOrder("180/1", "180/0.5", "100/1", "100/0.5", "100/0.25");
        assertThat(p.get("lms200.variant").defaultValue()).isEqualTo("180/0.5");
        assertThat(p.get("lms200.address").max()).isEqualTo(127);
        assertThat(p.get("lms200.status_interval_s").description()).contains("seconds");
    }

    @Test
    void isAPassiveSensorDrivenByItsSignal() {
        assertThat(new SickLMS200().schedule().kind()).isEqualTo(SensorSchedule.Kind.SIGNAL);
    }

    @Test
    void aMalformedPortStringIsAConfigurationErrorNamingTheParameter() {
        // found by the parameter's syntax check, as --check finds it, before anything is configured
        assertThatThrownBy(() -> TestSystem.builder().sensor(new SickLMS200())
                .parameter("lms200.port", "tcp://localhost").build())
                .hasMessageContaining("lms200.port=tcp://localhost").hasMessageContaining("tcp://host:port");
    }

    @Test
    void anUnknownBaudRateIsRefusedWithTheChoices() {
        assertThatThrownBy(() -> TestSystem.builder().sensor(new SickLMS200())
                .parameter("lms200.port", "/dev/ttyUSB0").parameter("lms200.baud", "57600").build())
                .hasMessageContaining("lms200.baud").hasMessageContaining("38400");
    }

    @Test
    void aBadPasswordFailsStartUp() {
        assertThatThrownBy(() -> TestSystem.builder().sensor(new SickLMS200())
                .parameter("lms200.port", "/dev/ttyUSB0").parameter("lms200.password", "short").build())
                .hasMessageContaining("lms200.password");
    }

    @Test
    void anAbsentDeviceDoesNotStopTheSystem() throws Exception {
        try (TestSystem sys = TestSystem.builder().sensor(new SickLMS200())
                .parameter("lms200.port", "/dev/does-not-exist-lms200").build()) {
            sys.awaitUntil(() -> sys.latest(DeviceHealth.key("lms200"))
                    .map(h -> h.state().contains("cannot open")).orElse(false), Duration.ofSeconds(10),
                    "the health says the port cannot be opened");
            DeviceHealth h = sys.latest(DeviceHealth.key("lms200")).orElseThrow();
            assertThat(h.connected()).isFalse();
            assertThat(h.state()).startsWith("link down");
        }
    }

    @Test
    void postsScansAndHealthFromTheDevice() throws Exception {
        try (TcpFakeLms200 device = new TcpFakeLms200()) {
            try (TestSystem sys = TestSystem.builder().sensor(new SickLMS200())
                    .parameter("lms200.port", device.endpoint())
                    .parameter("lms200.frame_id", "front_laser")
                    .parameter("lms200.upside_down", "true").build()) {
                sys.awaitUntil(() -> sys.latest(LaserRangeScanData.KEY).isPresent()
                        && sys.latest(DeviceHealth.key("lms200")).map(DeviceHealth::connected).orElse(false),
                        Duration.ofSeconds(10), "a scan is posted and the device is connected");
                LaserRangeScanData s = sys.latest(LaserRangeScanData.KEY).orElseThrow();
                assertThat(s.frameId()).isEqualTo("front_laser");
                assertThat(s.count()).isEqualTo(361);
                assertThat(s.rangeMm(0)).isEqualTo(1000);
                assertThat(Math.toDegrees(s.startAngleRad())).isCloseTo(-90, within(1e-9));
                assertThat(s.timeIncrementNanos()).isNegative(); // mirrored: time runs against the index
                DeviceHealth h = sys.latest(DeviceHealth.key("lms200")).orElseThrow();
                assertThat(h.device()).isEqualTo("lms200");
                assertThat(h.state()).startsWith("streaming");
                assertThat(h.frames()).isPositive();
                assertThat(sys.space().latest(LaserRangeScanData.KEY).orElseThrow().source()).isEqualTo("SickLMS200");
                // the bytes as read are posted too (flight recordings replay them through the parser)
                java.io.ByteArrayOutputStream raw = new java.io.ByteArrayOutputStream();
                for (var post : sys.space().history(SickLMS200.RAW)) {
                    raw.writeBytes(post.value().data());
                    assertThat(post.source()).isEqualTo("SickLMS200");
                }
                assertThat(containsScanFrameHeader(raw.toByteArray())).as("a B0 telegram among the raw bytes").isTrue();
            }
            List<String> r = device.received();
            assertThat(r.get(r.size() - 1)).isEqualTo("20 25"); // the stream was stopped at shutdown
        }
    }

    /** Whether the bytes contain the start of a B0 telegram: STX, host address 80h, two length bytes, B0h. */
    private static boolean containsScanFrameHeader(byte[] b) {
        for (int i = 0; i + 4 < b.length; i++) {
            if (b[i] == 0x02 && (b[i + 1] & 0xFF) == 0x80 && (b[i + 4] & 0xFF) == 0xB0) {
                return true;
            }
        }
        return false;
    }
}
