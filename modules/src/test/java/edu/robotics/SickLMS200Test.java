package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.lms200.TcpFakeLms200;
import java.time.Duration;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.Test;

class SickLMS200Test {

    private static FakeModuleContext context(SickLMS200 m) {
        FakeModuleContext c = new FakeModuleContext();
        m.declareParameters(c.declarations);
        return c;
    }

    @Test
    void declaresItsParametersWithRangesAndUnits() {
        SickLMS200 m = new SickLMS200();
        FakeModuleContext c = context(m);
        assertThat(c.declarations.kinds).containsKeys("lms200.port", "lms200.baud", "lms200.variant",
                "lms200.address", "lms200.upside_down", "lms200.frame_id", "lms200.measuring_mode",
                "lms200.password", "lms200.status_interval_s", "lms200.health_period_s");
        assertThat(c.declarations.kinds.get("lms200.port")).isEqualTo("required");
        assertThat(c.declarations.choices.get("lms200.baud")).containsExactly("9600", "19200", "38400", "500000");
        assertThat(c.declarations.choices.get("lms200.variant"))
                .containsExactlyInAnyOrder("180/1", "180/0.5", "100/1", "100/0.5", "100/0.25");
        assertThat(c.declarations.defaults).containsEntry("lms200.variant", "180/0.5")
                .containsEntry("lms200.baud", "38400");
        assertThat(c.declarations.kinds.get("lms200.address")).isEqualTo("integer[0,127]");
        assertThat(c.declarations.descriptions.get("lms200.baud")).contains("Bd");
        assertThat(c.declarations.descriptions.get("lms200.status_interval_s")).contains("seconds");
    }

    @Test
    void isAPassiveSensorDrivenByItsSignal() {
        assertThat(new SickLMS200().schedule().kind()).isEqualTo(SensorSchedule.Kind.SIGNAL);
    }

    @Test
    void aMalformedPortStringFailsConfigureNamingTheParameter() {
        SickLMS200 m = new SickLMS200();
        FakeModuleContext c = context(m);
        c.values.put("lms200.port", "tcp://localhost");
        assertThatThrownBy(() -> m.configure(c)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("lms200.port").hasMessageContaining("test.conf:1")
                .hasMessageContaining("tcp://host:port");
    }

    @Test
    void aBadPasswordFailsConfigure() {
        SickLMS200 m = new SickLMS200();
        FakeModuleContext c = context(m);
        c.values.put("lms200.port", "/dev/ttyUSB0");
        c.values.put("lms200.password", "short");
        assertThatThrownBy(() -> m.configure(c)).hasMessageContaining("lms200.password");
    }

    @Test
    void anAbsentDeviceDoesNotFailConfigure() throws Exception {
        SickLMS200 m = new SickLMS200();
        FakeModuleContext c = context(m);
        c.values.put("lms200.port", "/dev/does-not-exist-lms200");
        m.configure(c); // the device is looked for in the background, after activate()
        m.close();
    }

    private static boolean eventually(BooleanSupplier cond) {
        long deadline = System.nanoTime() + Duration.ofSeconds(10).toNanos();
        while (System.nanoTime() < deadline) {
            if (cond.getAsBoolean()) {
                return true;
            }
            LockSupport.parkNanos(5_000_000L);
        }
        return cond.getAsBoolean();
    }

    @Test
    void postsScansAndHealthFromTheDevice() throws Exception {
        try (TcpFakeLms200 device = new TcpFakeLms200()) {
            SickLMS200 m = new SickLMS200();
            FakeModuleContext c = context(m);
            c.values.put("lms200.port", device.endpoint());
            c.values.put("lms200.frame_id", "front_laser");
            c.values.put("lms200.upside_down", "true");
            m.configure(c);
            m.activate();
            try {
                assertThat(eventually(() -> {
                    if (c.signals.get() > 0) {
                        c.signals.set(0);
                        m.sense();
                    }
                    return c.space().latest(LaserRangeScanData.KEY).isPresent()
                            && c.space().latest(DeviceHealth.key("lms200")).map(p -> p.value().connected())
                            .orElse(false);
                })).isTrue();
                LaserRangeScanData s = c.space().latestValue(LaserRangeScanData.KEY).orElseThrow();
                assertThat(s.frameId()).isEqualTo("front_laser");
                assertThat(s.count()).isEqualTo(361);
                assertThat(Math.toDegrees(s.startAngleRad())).isCloseTo(-90, org.assertj.core.api.Assertions.within(1e-9));
                assertThat(s.timeIncrementNanos()).isNegative(); // mirrored: time runs against the index
                DeviceHealth h = c.space().latestValue(DeviceHealth.key("lms200")).orElseThrow();
                assertThat(h.device()).isEqualTo("lms200");
                assertThat(h.state()).startsWith("streaming");
                assertThat(h.frames()).isPositive();
            } finally {
                m.deactivate();
                m.close();
            }
            assertThat(device.received().get(device.received().size() - 1)).isEqualTo("20 25");
        }
    }
}
