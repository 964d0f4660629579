package edu.robotics.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code java -jar robot.jar bench}: runs every benchmark and prints one line per figure,
 * {@code name<TAB>value<TAB>unit}, on stdout (progress goes to stderr).
 */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Measures the performance figures (JMH and direct measurements) and prints"
                + " name<TAB>value<TAB>unit lines. Takes a few minutes; --quick gives rough figures fast.")
public final class BenchCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--quick", description = "short runs: rough figures, for checking that the benchmarks work")
    boolean quick;

    @Option(names = "--only", paramLabel = "NAME", split = ",",
            description = "run only these groups (see --list)")
    List<String> only;

    @Option(names = "--list", description = "list the benchmark groups and exit")
    boolean list;

    /** Every figure source, in the order they run. */
    public static List<FigureSource> sources() {
        List<FigureSource> all = new ArrayList<>();
        all.add(new FrameworkFigures());
        all.add(new McapFigures());
        all.add(new DetectorFigures());
        all.add(new ArcosFigures());
        all.add(new Lms200Figures());
        all.add(new HokuyoFigures());
        all.add(new ReplayFigures());
        all.add(new SharedSpaceFigures());
        all.add(new LatencyFigures());
        all.add(new LiveFigures());
        return all;
    }

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (list) {
            for (FigureSource s : sources()) {
                out.println(s.name());
            }
            out.flush();
            return 0;
        }
        int failures = 0;
        for (FigureSource s : sources()) {
            if (only != null && !only.contains(s.name())) {
                continue;
            }
            err.println("bench: " + s.name() + (quick ? " (quick)" : "") + " ...");
            err.flush();
            try {
                for (Figure f : s.measure(quick)) {
                    out.println(f.line());
                    out.flush();
                }
            } catch (Exception e) {
                failures++;
                err.println("bench: " + s.name() + " failed: " + e);
                e.printStackTrace(err);
                err.flush();
            }
        }
        return failures == 0 ? 0 : 1;
    }
}
