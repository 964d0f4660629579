package edu.robotics.bench;

import java.util.Collection;
import java.util.List;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.Options;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;

/**
 * Figures of the MCAP library, measured by {@link McapBenchmarks} with JMH:
 * <ul>
 *   <li>{@code mcap_read_MBps}: streamed read of a zstd recording of {@value McapBenchmarks#SCANS}
 *       {@code foxglove.LaserScan} JSON scans (361 readings), in MB (10^6 bytes) of file per second,
 *       with decompression and every CRC check;</li>
 *   <li>{@code mcap_write_msgs_per_s}: messages per second written by {@code McapWriter} with default
 *       options (zstd, 1 MiB chunks, message indexes, summary) to a discarding stream.</li>
 * </ul>
 */
public final class McapFigures implements FigureSource {

    @Override
    public String name() {
        return "mcap";
    }

    @Override
    public List<Figure> measure(boolean quick) throws RunnerException {
        Options options = new OptionsBuilder()
                .include(McapBenchmarks.class.getName().replace(".", "\\.") + "\\.")
                .forks(quick ? 0 : 1)
                .warmupIterations(quick ? 1 : 3)
                .warmupTime(TimeValue.milliseconds(quick ? 200 : 1000))
                .measurementIterations(quick ? 1 : 5)
                .measurementTime(TimeValue.milliseconds(quick ? 300 : 1000))
                .shouldFailOnError(true)
                .build();
        Collection<RunResult> results = new Runner(options).run();
        double fileMb = McapBenchmarks.recording(McapBenchmarks.scanMessages(McapBenchmarks.SCANS)).length / 1e6;
        double readOps = score(results, "streamedRead");
        double writeOps = score(results, "write");
        return List.of(
                new Figure("mcap_read_MBps", readOps * fileMb, "MB/s"),
                new Figure("mcap_write_msgs_per_s", writeOps * McapBenchmarks.SCANS, "msgs/s"));
    }

    private static double score(Collection<RunResult> results, String method) {
        for (RunResult r : results) {
            if (r.getParams().getBenchmark().endsWith("." + method)) {
                return r.getPrimaryResult().getScore(); // ops/s
            }
        }
        throw new IllegalStateException("JMH produced no result for " + method);
    }
}
