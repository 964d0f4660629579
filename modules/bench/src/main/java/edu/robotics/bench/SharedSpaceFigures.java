package edu.robotics.bench;

import edu.robotics.MqttSpace;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.space.mqtt.EmbeddedBroker;
import edu.robotics.space.mqtt.LocalMosquitto;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;

/**
 * The shared space over MQTT (issue 17): post-to-remote-listener latency, p50 and p99, from one robot's
 * {@code post} of a shared landmark to the listener on the other robot's space that sees it (both
 * spaces in this JVM, so one clock measures both ends; one post in flight at a time, the poster parked
 * until the listener wakes it; QoS 1 through
 * the broker on loopback), and shared posts per second (a burst of landmarks until the other robot
 * has the last). Through a real Mosquitto when it is installed (figures {@code space_mosquitto_*};
 * target p99 &lt;= 5 ms), and through the embedded broker ({@code space_embedded_*}, MQTT 3.1.1).
 */
public final class SharedSpaceFigures implements FigureSource {
    private static final Duration WAIT = Duration.ofSeconds(60);

    @Override
    public String name() {
        return "space";
    }

    @Override
    public List<Figure> measure(boolean quick) throws Exception {
        int pings = quick ? 200 : 5_000;
        int burst = quick ? 500 : 20_000;
        List<Figure> out = new ArrayList<>();
        Path dir = Files.createTempDirectory("bench-space");
        Optional<String> absent = LocalMosquitto.unavailable();
        if (absent.isPresent()) {
            System.err.println("bench space: no Mosquitto figures: " + absent.get());
        } else {
            try (LocalMosquitto broker = LocalMosquitto.start(dir.resolve("mosquitto"))) {
                out.addAll(measureThrough("mosquitto", broker.url(), "5", pings, burst));
            }
        }
        try (EmbeddedBroker broker = EmbeddedBroker.start("127.0.0.1", 0)) {
            out.addAll(measureThrough("embedded", "mqtt://127.0.0.1:" + broker.port(), "3.1.1", pings, burst));
        }
        return out;
    }

    private static TestSystem robot(String name, String url, String protocol, MqttSpace space) throws Exception {
        return TestSystem.builder().module(space).parameter("space.robot", name).parameter("space.broker", url)
                .parameter("space.protocol", protocol).parameter("space.max_shared_keys", "1000000")
                .clock(new ManualClock()).build();
    }

    private static List<Figure> measureThrough(String broker, String url, String protocol, int pings, int burst)
            throws Exception {
        MqttSpace alphaSpace = new MqttSpace();
        MqttSpace bravoSpace = new MqttSpace();
        try (TestSystem alpha = robot("alpha", url, protocol, alphaSpace);
             TestSystem bravo = robot("bravo", url, protocol, bravoSpace)) {
            await(() -> alphaSpace.status().connected() && bravoSpace.status().connected(), "both robots connect");
            // the listener on bravo: the index of the newest landmark of alpha's it has seen
            AtomicLong seen = new AtomicLong(-1);
            Thread poster = Thread.currentThread();
            Subscription sub = bravo.space().subscribe(Fleet.PREFIX + "alpha/" + MapLandmark.PREFIX, p -> {
                if (p.value() instanceof MapLandmark m) {
                    seen.accumulateAndGet(Math.round(m.xM()), Math::max);
                    LockSupport.unpark(poster);
                }
            });
            try {
                int warmup = Math.max(50, pings / 10);
                long[] latencies = new long[pings];
                for (int i = 0; i < warmup + pings; i++) {
                    long index = i;
                    long t0 = System.nanoTime();
                    alpha.post(MapLandmark.key("ping"), new MapLandmark("ping", index, 0, 0.1, "bench", 0));
                    // parked, not spinning: on a small machine a spinning poster takes the core the broker needs
                    while (seen.get() < index) {
                        LockSupport.parkNanos(TimeUnit.MILLISECONDS.toNanos(10));
                        if (System.nanoTime() - t0 > WAIT.toNanos()) {
                            throw new IllegalStateException("bench space: ping " + i + " did not arrive through " + broker);
                        }
                    }
                    if (i >= warmup) {
                        latencies[i - warmup] = System.nanoTime() - t0;
                    }
                }
                Percentiles p = new Percentiles(latencies, pings);
                // the burst: distinct keys (as a mission's landmarks are), all retained
                long base = warmup + pings;
                long t0 = System.nanoTime();
                for (int i = 0; i < burst; i++) {
                    alpha.post(MapLandmark.key("burst-" + i), new MapLandmark("burst-" + i, base + i, 0, 0.1, "bench", 0));
                }
                long last = base + burst - 1;
                await(() -> seen.get() >= last, "bravo gets the whole burst through " + broker);
                double seconds = (System.nanoTime() - t0) / 1e9;
                String prefix = "space_" + broker + "_";
                return List.of(new Figure(prefix + "remote_latency_p50_us", p.at(50) / 1e3, "us"),
                        new Figure(prefix + "remote_latency_p99_us", p.at(99) / 1e3, "us"),
                        new Figure(prefix + "shared_posts_per_s", burst / seconds, "posts/s"));
            } finally {
                sub.close();
            }
        }
    }

    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + WAIT.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new IllegalStateException("bench space: timed out: " + what);
            }
            TimeUnit.MILLISECONDS.sleep(1);
        }
    }
}
