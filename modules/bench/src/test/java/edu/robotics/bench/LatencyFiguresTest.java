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
            plausible(f);
        });
    }

    /**
     * Every path through the driver and the framework takes time. The bare link's baseline is stamped
     * when the fake's write() returns, and the reader thread (on the other core) may have its bytes a
     * few microseconds before that: its median can come out at or just below zero, never by much.
     */
    private static void plausible(Figure f) {
        if (f.name().startsWith("latency_link_only_p50")) {
            assertThat(f.value()).as(f.name()).isGreaterThan(-0.1);
        } else {
            assertThat(f.value()).as(f.name()).isPositive();
        }
    }

    @Test
    void everyFigureIsMeasuredOverAPseudoTerminal() throws Exception {
        String why = PtyDeviceEnd.unavailableReason();
        assumeTrue(why == null, () -> "no pseudo-terminal: " + why);
        List<Figure> figures = new LatencyFigures().measureOn("pty", PtyDeviceEnd::new, 60, 2, 1);
        assertThat(figures).extracting(Figure::name).containsExactlyElementsOf(
                NAMES.stream().map(n -> n + "_on_pty").toList());
        assertThat(figures).allSatisfy(LatencyFiguresTest::plausible);
    }
}
