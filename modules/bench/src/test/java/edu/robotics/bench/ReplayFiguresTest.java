package edu.robotics.bench;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.recording.ChannelCatalogue;
import java.nio.file.Path;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** The benchmark's path is the one it claims to measure (no timing is asserted here). */
class ReplayFiguresTest {

    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(value = ChannelCatalogue.Encoding.class, names = {"PROTOBUF", "JSON"})
    void everyRecordedScanGoesThroughObjectSensor(ChannelCatalogue.Encoding encoding) throws Exception {
        Path file = dir.resolve("bench.mcap");
        ReplayFigures.writeRecording(file, 120, encoding);
        assertThat(ReplayFigures.replay(file)).isEqualTo(120);
    }
}
