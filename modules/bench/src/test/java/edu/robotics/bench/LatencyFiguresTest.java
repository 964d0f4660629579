package edu.robotics.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import edu.robotics.bench.devices.PtyDeviceEnd;
import edu.robotics.bench.devices.TcpDeviceEnd;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The latency benchmark's path works end to end through the real drivers against its device fakes:
 * the LMS200 driver streams from the fake scanner, ObjectSensor posts for each telegram, the wanderer
 * reacts to an obstacle and to a bumper on the fake base's wire. Few samples; no timing is asserted.
 */
class LatencyFiguresTest {
    private static final List<String> NAMES = List.of("latency_link_only_p50_ms", "latency_link_only_p99_ms",
            "latency_telegram_to_mapvector_p50_ms",
            "latency_telegram_to_mapvector_p99_ms", "latency_scan_to_command_p50_ms", "latency_scan_to_command_p99_ms",
            "latency_bumper_to_stop_p50_ms", "latency_bumper_to_stop_p99_ms");

    @Test
    void everyFigureIsMeasuredOverTcp() throws Exception {
        List<Figure> figures = new LatencyFigures().measureOn("tcp", TcpDeviceEnd::new, 60, 2, 1);
        assertThat(figures).extracting(Figure::name).containsExactlyElementsOf(
                NAMES.stream().map(n -> n + "_on_tcp").toList());
        assertThat(figures).allSatisfy(f -> {
            assertThat(f.unit()).isEqualTo("ms");
            assertThat(f.value()).isPositive();
        });
    }

    @Test
    void everyFigureIsMeasuredOverAPseudoTerminal() throws Exception {
        String why = PtyDeviceEnd.unavailableReason();
        assumeTrue(why == null, () -> "no pseudo-terminal: " + why);
        List<Figure> figures = new LatencyFigures().measureOn("pty", PtyDeviceEnd::new, 60, 2, 1);
        assertThat(figures).extracting(Figure::name).containsExactlyElementsOf(
                NAMES.stream().map(n -> n + "_on_pty").toList());
        assertThat(figures).allSatisfy(f -> assertThat(f.value()).isPositive());
    }
}
