package edu.robotics.bench;

import edu.robotics.DCS;
import edu.robotics.DfltArbiter;
import edu.robotics.DfltExecutor;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.SystemPlan;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.io.BufferedReader;
import java.io.File;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;

/**
 * Framework figures: space post and latest-get throughput (JMH), post-to-listener latency through a
 * module's own thread, passive-sensor period jitter at 100 Hz, and cold start of a fresh JVM to all
 * modules active.
 */
public final class FrameworkFigures implements FigureSource {
    static final Key<Long> PING = Key.of("bench/ping", Long.class);
    private long lastMissedTicks;

    @Override
    public String name() {
        return "framework";
    }

    @Override
    public List<Figure> measure(boolean quick) throws Exception {
        List<Figure> out = new ArrayList<>();
        out.add(new Figure("dcs_post_per_s", JmhRuns.score(JmhRuns.options(DcsBenchmark.class, "post", quick)), "ops/s"));
        out.add(new Figure("dcs_latest_per_s", JmhRuns.score(JmhRuns.options(DcsBenchmark.class, "latest", quick)),
                "ops/s"));
        out.addAll(listenerLatency(quick ? 2_000 : 20_000));
        out.addAll(listenerLatencyUnderLoad(quick ? 1_000 : 10_000));
        out.addAll(platformJitter(quick ? 200 : 3_000));
        out.add(jitter(quick ? 200 : 3_000));
        out.add(new Figure("sensor_missed_periods_at_100hz", lastMissedTicks, "periods"));
        out.add(coldStart(quick ? 1 : 5));
        return out;
    }

    /** A module whose listener (on its own thread) records post-to-delivery latency. */
    public static final class PingListener implements ISensor {
        final long[] latencies;
        int count;
        final CountDownLatch done;

        PingListener(int n) {
            latencies = new long[n];
            done = new CountDownLatch(n);
        }

        @Override
        public void configure(ModuleContext context) {
            context.space().subscribe(PING, p -> {
                long lat = System.nanoTime() - (Long) p.value();
                if (count < latencies.length) {
                    latencies[count++] = lat;
                }
                done.countDown();
            });
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.onRequest();
        }

        @Override
        public void sense() {
            // driven by its listener only
        }
    }

    /** A 100 Hz passive sensor recording when it actually ran. */
    public static final class JitterSensor implements ISensor {
        final long[] times;
        int count;
        final CountDownLatch done;

        JitterSensor(int n) {
            times = new long[n];
            done = new CountDownLatch(n);
        }

        @Override
        public void configure(ModuleContext context) {
            // no parameters
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.atRate(100);
        }

        @Override
        public void sense() {
            if (count < times.length) {
                times[count++] = System.nanoTime();
            }
            done.countDown();
        }
    }

    private static RobotSystem system(IModule... extra) throws Exception {
        List<ModuleSpec> specs = new ArrayList<>();
        List<IModule> all = new ArrayList<>(List.of(new DCS(), new DfltExecutor(), new DfltArbiter()));
        all.addAll(List.of(extra));
        int n = 0;
        for (IModule m : all) {
            String name = m.getClass().getSimpleName() + (n++ < 3 ? "" : "#" + n);
            specs.add(new ModuleSpec(ModuleType.of(m).orElseThrow(), name, m, "bench", Optional.empty()));
        }
        SystemPlan plan = new SystemAssembler().planFor("bench", specs,
                List.of(new edu.robotics.framework.runtime.config.ConfigFile.ParameterLine(1, "status.period_s", "0")));
        return new RobotSystem(plan, new ThreadScheduler());
    }

    private List<Figure> listenerLatency(int n) throws Exception {
        PingListener listener = new PingListener(n);
        RobotSystem sys = system(listener);
        sys.start();
        try {
            // one post every 200 us: latency, not a saturated queue, is what is measured
            for (int i = 0; i < n; i++) {
                sys.space().post("bench", PING, System.nanoTime());
                LockSupport.parkNanos(200_000);
            }
            if (!listener.done.await(30, TimeUnit.SECONDS)) {
                throw new IllegalStateException("listener got only " + listener.count + " of " + n + " posts");
            }
        } finally {
            sys.stop();
        }
        // the first tenth is JIT warm-up
        int skip = n / 10;
        long[] steady = java.util.Arrays.copyOfRange(listener.latencies, skip, n);
        Percentiles p = new Percentiles(steady, steady.length);
        return List.of(new Figure("dcs_post_to_listener_p50_us", p.at(50) / 1000.0, "us"),
                new Figure("dcs_post_to_listener_p99_us", p.at(99) / 1000.0, "us"));
    }

    /** Posters and listeners of the figure under load. */
    static final int LOAD_POSTERS = 4;
    static final int LOAD_LISTENERS = 4;

    /**
     * The same latency with {@value #LOAD_POSTERS} threads posting at once, each a post every 200 us
     * (20,000 posts/s in all), and {@value #LOAD_LISTENERS} listener modules each receiving every post
     * on its own thread (80,000 deliveries/s): p50, p99 and the maximum over all deliveries.
     */
    private List<Figure> listenerLatencyUnderLoad(int postsPerPoster) throws Exception {
        int deliveries = postsPerPoster * LOAD_POSTERS;
        PingListener[] listeners = new PingListener[LOAD_LISTENERS];
        for (int i = 0; i < listeners.length; i++) {
            listeners[i] = new PingListener(deliveries);
        }
        RobotSystem sys = system(listeners);
        sys.start();
        try {
            List<Thread> posters = new ArrayList<>();
            for (int t = 0; t < LOAD_POSTERS; t++) {
                String source = "bench-poster-" + t;
                Thread poster = new Thread(() -> {
                    for (int i = 0; i < postsPerPoster; i++) {
                        sys.space().post(source, PING, System.nanoTime());
                        LockSupport.parkNanos(200_000);
                    }
                }, source);
                posters.add(poster);
                poster.start();
            }
            for (Thread poster : posters) {
                poster.join();
            }
            for (PingListener l : listeners) {
                if (!l.done.await(60, TimeUnit.SECONDS)) {
                    throw new IllegalStateException("a listener got only " + l.count + " of " + deliveries + " posts");
                }
            }
        } finally {
            sys.stop();
        }
        // the first tenth of each listener's deliveries is JIT warm-up
        int skip = deliveries / 10;
        long[] steady = new long[(deliveries - skip) * LOAD_LISTENERS];
        int k = 0;
        for (PingListener l : listeners) {
            System.arraycopy(l.latencies, skip, steady, k, deliveries - skip);
            k += deliveries - skip;
        }
        Percentiles p = new Percentiles(steady, steady.length);
        long max = java.util.Arrays.stream(steady).max().orElse(0);
        return List.of(new Figure("dcs_post_to_listener_loaded_p50_us", p.at(50) / 1000.0, "us"),
                new Figure("dcs_post_to_listener_loaded_p99_us", p.at(99) / 1000.0, "us"),
                new Figure("dcs_post_to_listener_loaded_max_us", max / 1000.0, "us"));
    }

    private Figure jitter(int n) throws Exception {
        JitterSensor sensor = new JitterSensor(n + 50);
        RobotSystem sys = system(sensor);
        sys.start();
        try {
            if (!sensor.done.await(n / 100 + 30, TimeUnit.SECONDS)) {
                throw new IllegalStateException("sensor ran only " + sensor.count + " times");
            }
        } finally {
            sys.stop();
        }
        Deviation d = deviation(sensor.times, 50, n, 10_000_000L);
        lastMissedTicks = d.missed;
        return new Figure("sensor_jitter_p99_ms_at_100hz", d.p99Nanos / 1e6, "ms");
    }

    /** p99 deviation from a fixed-rate schedule, and the periods skipped entirely. */
    private record Deviation(long p99Nanos, long missed) {
    }

    /**
     * Deviation of run times from the ideal fixed-rate schedule anchored at the first steady run
     * ({@code skip} runs of warm-up); a run the scheduler had to skip (a whole period overrun) is
     * counted as missed, not as jitter.
     */
    private static Deviation deviation(long[] times, int skip, int n, long period) {
        long origin = times[skip];
        long[] dev = new long[n];
        long lastSlot = 0;
        long missed = 0;
        for (int i = 0; i < n; i++) {
            long since = times[skip + i] - origin;
            long slot = Math.round((double) since / period);
            if (i > 0 && slot > lastSlot + 1) {
                missed += slot - lastSlot - 1;
            }
            lastSlot = slot;
            dev[i] = Math.abs(since - slot * period);
        }
        return new Deviation(new Percentiles(dev, n).at(99), missed);
    }

    /**
     * The platform's own timer jitter, as a baseline for the sensor figure: a bare thread parking
     * until each 10 ms deadline, no framework at all. On a loaded or virtualised machine this alone
     * can exceed the sensor target; the difference between the two is the framework's share.
     */
    private static List<Figure> platformJitter(int n) throws InterruptedException {
        long period = 10_000_000L;
        long[] times = new long[n + 50];
        Thread t = new Thread(() -> {
            long first = System.nanoTime() + period;
            for (int i = 0; i < times.length; i++) {
                long deadline = first + i * period;
                long wait;
                while ((wait = deadline - System.nanoTime()) > 0) {
                    LockSupport.parkNanos(wait);
                }
                times[i] = System.nanoTime();
            }
        }, "bench platform timer");
        t.start();
        t.join();
        Deviation d = deviation(times, 50, n, period);
        return List.of(new Figure("platform_park_jitter_p99_ms_at_100hz", d.p99Nanos / 1e6, "ms"),
                new Figure("platform_missed_periods_at_100hz", d.missed, "periods"));
    }

    /** Launches a fresh JVM on a representative configuration and times it until all modules are active. */
    private Figure coldStart(int runs) throws Exception {
        Path conf = Files.createTempFile("coldstart", ".conf");
        Files.writeString(conf, String.join("\n", ColdStartConfig.LINES) + "\n");
        String java = ProcessHandle.current().info().command().orElse("java");
        String cp = System.getProperty("java.class.path");
        long best = Long.MAX_VALUE;
        List<Long> all = new ArrayList<>();
        try {
            for (int r = 0; r < runs; r++) {
                long t0 = System.nanoTime();
                Process p = new ProcessBuilder(java, "-cp", cp, "edu.robotics.app.Main", conf.toString(),
                        "--duration", "0").redirectErrorStream(true).start();
                long activeAt = -1;
                try (BufferedReader rd = new BufferedReader(new InputStreamReader(p.getInputStream(),
                        StandardCharsets.UTF_8))) {
                    String line;
                    while ((line = rd.readLine()) != null) {
                        if (activeAt < 0 && line.contains("active:") && line.contains("modules in")) {
                            activeAt = System.nanoTime();
                        }
                    }
                }
                p.waitFor(30, TimeUnit.SECONDS);
                if (activeAt < 0) {
                    throw new IllegalStateException("the system did not report 'active' (exit " + p.exitValue() + ")");
                }
                all.add((activeAt - t0) / 1_000_000);
                best = Math.min(best, activeAt - t0);
            }
        } finally {
            Files.deleteIfExists(conf);
        }
        all.sort(null);
        return new Figure("cold_start_ms", all.get(all.size() / 2), "ms");
    }

    /** The system the cold-start figure launches (no hardware needed). */
    static final class ColdStartConfig {
        static final String[] LINES = {
            "# cold-start benchmark system",
            "ICollaborationSpace=edu.robotics.DCS",
            "ITaskExecutor=edu.robotics.DfltExecutor",
            "IArbiter=edu.robotics.DfltArbiter",
            "IAdviser=edu.robotics.RandomWalkAdviser",
        };

        private ColdStartConfig() {
        }
    }

    static String classPathSeparator() {
        return File.pathSeparator;
    }
}
