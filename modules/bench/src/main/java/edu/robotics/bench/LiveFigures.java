package edu.robotics.bench;

import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.testkit.TestSystem;
import edu.robotics.live.LiveServer;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.WebSocket;
import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLongArray;

/**
 * The live server's figures (robot-live), on loopback with viewers on the JDK's WebSocket client:
 * <ul>
 * <li>{@code live_post_to_client_p99_ms}: from {@code space.post} of a 361-reading scan to its message
 * data frame in one viewer's hands (post listener, feed queue, catalogue encoding (protobuf), the
 * viewer's queue, Netty, the socket, the client's decoding), 99th percentile, one scan every 10 ms.
 * Target: at most 5 ms.</li>
 * <li>{@code live_fanout_msgs_per_s}: scan messages delivered per second to 10 viewers together while
 * scans are posted as fast as the poster can; {@code live_fanout_dropped_pct}: the share of them the
 * viewers' bounded queues dropped meanwhile (a viewer slower than the poster loses the oldest).</li>
 * </ul>
 */
public final class LiveFigures implements FigureSource {

    @Override
    public String name() {
        return "live";
    }

    @Override
    public List<Figure> measure(boolean quick) throws Exception {
        List<Figure> out = new ArrayList<>();
        LiveServer.Options options = LiveServer.Options.DEFAULT.withHealthPeriod(Duration.ZERO);
        try (TestSystem sys = TestSystem.builder().parameter("status.period_s", "0").build()) {
            int n = quick ? 300 : 3000;
            // a queue deep enough that a scheduling stall of the machine delays scans rather than dropping them
            try (LiveServer server = LiveServer.start(options.withQueuePerTopic(n), sys.space(), sys.clock(),
                    sys.system().live())) {
                Percentiles latency = latency(sys.space(), server, n);
                out.add(new Figure("live_post_to_client_p50_ms", latency.at(50) / 1e6, "ms"));
                out.add(new Figure("live_post_to_client_p99_ms", latency.at(99) / 1e6, "ms"));
            }
        }
        try (TestSystem sys = TestSystem.builder().parameter("status.period_s", "0").build();
             LiveServer server = LiveServer.start(options, sys.space(), sys.clock(), sys.system().live())) {
            long[] fan = fanout(sys.space(), server, 10, quick ? 2_000 : 20_000);
            double seconds = fan[1] / 1e9;
            out.add(new Figure("live_fanout_msgs_per_s", fan[0] / seconds, "msgs/s"));
            out.add(new Figure("live_fanout_dropped_pct", 100.0 * (fan[2] - fan[0]) / fan[2], "%"));
        }
        return out;
    }

    private static LaserRangeScanData scan(long counter) {
        int[] ranges = new int[361];
        for (int i = 0; i < ranges.length; i++) {
            ranges[i] = 2000 + (int) ((counter * 7 + i * 13) % 500);
        }
        return LaserRangeScanData.builder().frameId("laser").scanCounter(counter).acquisitionNanos(counter)
                .startAngleRad(-Math.PI / 2).angleStepRad(Math.PI / 360).rangesMm(ranges).maxRangeMm(8000).build();
    }

    /** A viewer that subscribes to laser/scan and notes when each message data frame arrives. */
    private static final class Viewer implements WebSocket.Listener {
        final AtomicInteger received = new AtomicInteger();
        final AtomicLongArray arrivals;
        final CompletableFuture<Integer> scanChannel = new CompletableFuture<>();
        private final StringBuilder text = new StringBuilder();
        private boolean binaryStart = true;
        WebSocket socket;

        Viewer(int capacity) {
            arrivals = new AtomicLongArray(capacity);
        }

        @Override
        public CompletionStage<?> onText(WebSocket ws, CharSequence data, boolean last) {
            text.append(data);
            if (last) {
                String t = text.toString();
                text.setLength(0);
                int at = t.indexOf("\"topic\":\"laser/scan\"");
                if (t.contains("\"op\":\"advertise\"") && at >= 0) {
                    int id = t.lastIndexOf("\"id\":", at);
                    scanChannel.complete(Integer.parseInt(t.substring(id + 5, t.indexOf(',', id)).trim()));
                }
            }
            ws.request(1);
            return null;
        }

        @Override
        public CompletionStage<?> onBinary(WebSocket ws, ByteBuffer data, boolean last) {
            if (binaryStart && data.remaining() > 0 && data.get(data.position()) == 1) {
                int k = received.getAndIncrement();
                if (k < arrivals.length()) {
                    arrivals.set(k, System.nanoTime());
                }
            }
            binaryStart = last;
            ws.request(1);
            return null;
        }

        void connect(String url) throws Exception {
            socket = HttpClient.newHttpClient().newWebSocketBuilder().subprotocols("foxglove.websocket.v1")
                    .buildAsync(URI.create(url), this).get(10, TimeUnit.SECONDS);
        }

        void subscribe() throws Exception {
            int id = scanChannel.get(10, TimeUnit.SECONDS);
            socket.sendText("{\"op\":\"subscribe\",\"subscriptions\":[{\"id\":1,\"channelId\":" + id + "}]}", true)
                    .join();
        }
    }

    /** Post-to-arrival times of {@code n} scans posted every 10 ms, ns. */
    private static Percentiles latency(ICollaborationSpace space, LiveServer server, int n) throws Exception {
        Viewer v = new Viewer(n);
        v.connect(server.url());
        space.post("bench", LaserRangeScanData.KEY, scan(0)); // the channel appears with the first scan
        v.subscribe();
        waitFor(() -> v.received.get() >= 1, 10_000); // the latest scan comes on subscribing
        int base = v.received.get();
        long[] posted = new long[n];
        for (int i = 0; i < n; i++) {
            posted[i] = System.nanoTime();
            space.post("bench", LaserRangeScanData.KEY, scan(i + 1));
            long next = posted[i] + 10_000_000L;
            while (System.nanoTime() < next) {
                Thread.sleep(1);
            }
        }
        waitFor(() -> v.received.get() >= base + n, 60_000);
        v.socket.abort();
        long[] latency = new long[n];
        int k = 0;
        for (int i = 0; i < n && base + i < v.arrivals.length() && base + i < v.received.get(); i++) {
            latency[k++] = v.arrivals.get(base + i) - posted[i];
        }
        if (v.received.get() - base != n) {
            throw new IllegalStateException("the viewer received " + (v.received.get() - base) + " of " + n
                    + " scans: dropped at 100 Hz");
        }
        return new Percentiles(latency, k);
    }

    /**
     * Posts {@code scans} as fast as possible with {@code viewers} viewers subscribed.
     *
     * @return messages delivered, ns from the first post to the last arrival, messages that would have been
     *         delivered without drops
     */
    private static long[] fanout(ICollaborationSpace space, LiveServer server, int viewers, int scans) throws Exception {
        space.post("bench", LaserRangeScanData.KEY, scan(0)); // the channel appears with the first scan
        List<Viewer> all = new ArrayList<>();
        for (int i = 0; i < viewers; i++) {
            Viewer v = new Viewer(1);
            v.connect(server.url());
            v.subscribe();
            all.add(v);
        }
        waitFor(() -> all.stream().allMatch(v -> v.received.get() >= 1), 10_000);
        int[] base = all.stream().mapToInt(v -> v.received.get()).toArray();
        long t0 = System.nanoTime();
        for (int i = 0; i < scans; i++) {
            space.post("bench", LaserRangeScanData.KEY, scan(1_000_000 + i));
        }
        // delivered: until no viewer received anything for 300 ms
        long last = System.nanoTime();
        int before = -1;
        while (System.nanoTime() - last < 300_000_000L) {
            int now = all.stream().mapToInt(v -> v.received.get()).sum();
            if (now != before) {
                before = now;
                last = System.nanoTime();
            }
            Thread.sleep(5);
        }
        long delivered = 0;
        for (int i = 0; i < all.size(); i++) {
            delivered += all.get(i).received.get() - base[i];
            all.get(i).socket.abort();
        }
        return new long[] {delivered, last - t0, (long) scans * viewers};
    }

    private static void waitFor(java.util.function.BooleanSupplier c, long ms) throws InterruptedException {
        long deadline = System.nanoTime() + ms * 1_000_000L;
        while (!c.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new IllegalStateException("the live benchmark timed out");
            }
            Thread.sleep(1);
        }
    }
}
