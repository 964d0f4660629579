package edu.robotics.bench;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.options.Options;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;

/**
 * The ARCOS figures: {@code arcos_sip_parse_per_s} (SIP framing + decoding) and
 * {@code arcos_sip_driver_per_s} (the driver's whole per-SIP path), from {@link ArcosSipBenchmark}.
 */
public final class ArcosFigures implements FigureSource {

    @Override
    public String name() {
        return "arcos";
    }

    @Override
    public List<Figure> measure(boolean quick) throws Exception {
        Options options = new OptionsBuilder()
                .include(ArcosSipBenchmark.class.getName() + "\\.")
                .forks(quick ? 0 : 1)
                .warmupIterations(quick ? 1 : 3)
                .warmupTime(TimeValue.milliseconds(quick ? 100 : 1000))
                .measurementIterations(quick ? 1 : 5)
                .measurementTime(TimeValue.milliseconds(quick ? 200 : 1000))
                .shouldFailOnError(true)
                .build();
        Collection<RunResult> results = new Runner(options).run();
        List<Figure> figures = new ArrayList<>();
        for (RunResult r : results) {
            String label = r.getParams().getBenchmark();
            double score = r.getPrimaryResult().getScore();
            if (label.endsWith(".parse")) {
                figures.add(new Figure("arcos_sip_parse_per_s", score, "SIP/s"));
            } else if (label.endsWith(".driver")) {
                figures.add(new Figure("arcos_sip_driver_per_s", score, "SIP/s"));
            }
        }
        figures.sort(java.util.Comparator.comparing(Figure::name).reversed());
        return figures;
    }
}
