package edu.robotics.lms200;

import edu.robotics.framework.ManualClock;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.io.driver.LinkEffects;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.PriorityQueue;
import java.util.Set;
import java.util.function.BooleanSupplier;

/**
 * A {@link Lms200Driver} wired to a {@link SimulatedLms200} over a simulated serial line, all on a
 * {@link ManualClock}: no threads, no sleeps. Time jumps straight to the next thing that happens (a
 * byte chunk arriving, a device timer, a driver deadline).
 */
final class DriverBench implements LinkEffects, Lms200Driver.Listener {
    private static final long MS = 1_000_000L;

    /** Something scheduled on the simulated time line. */
    private record Scheduled(long time, long seq, Runnable action) {
    }

    final ManualClock clock = new ManualClock();
    final SimulatedLms200 device = new SimulatedLms200(this);
    final Lms200Driver driver;
    final ScanConverter converter = new ScanConverter("laser", false);

    private final PriorityQueue<Scheduled> queue = new PriorityQueue<>((a, b) -> a.time != b.time
            ? Long.compare(a.time, b.time) : Long.compare(a.seq, b.seq));
    private long seq;

    /** Whether the link behaves like a serial port (true) or TCP (false: no baud, bytes pass unchanged). */
    boolean serial = true;
    /** False for a serial-looking link that passes bytes whatever the rates (a pty without baud checks). */
    boolean rateMatters = true;
    int hostBaud = 9600;
    boolean linkOpen;
    boolean pendingOpen;
    int failOpens;
    final Set<Integer> refusedBauds = new HashSet<>();

    final List<String> written = new ArrayList<>();
    final List<Long> writeTimes = new ArrayList<>();
    final List<Long> nakTimes = new ArrayList<>();
    final List<Long> openAttempts = new ArrayList<>();
    final List<Integer> baudChanges = new ArrayList<>();
    final List<LaserRangeScanData> scans = new ArrayList<>();
    final List<MeasuredValues> values = new ArrayList<>();
    final List<MeanSubrangeValues> means = new ArrayList<>();
    final List<String> states = new ArrayList<>();
    final List<String> warnings = new ArrayList<>();
    int linkCloses;

    DriverBench(Lms200Settings settings) {
        driver = new Lms200Driver(settings, this, this);
    }

    /** A bench whose driver streams over a TCP-like link (no baud) from a scanner at 38400 Bd: its first scan came. */
    static DriverBench streamingOverTcp() {
        DriverBench b = new DriverBench(Lms200Settings.defaults());
        b.serial = false;
        b.device.baud = 38400;
        b.start();
        if (!b.runUntil(() -> b.scans.size() >= 1, Duration.ofSeconds(10))) {
            throw new AssertionError("the driver did not stream within 10 s of simulated time: " + b.states);
        }
        return b;
    }

    long now() {
        return clock.nanos();
    }

    void at(long time, Runnable action) {
        queue.add(new Scheduled(Math.max(time, now()), seq++, action));
    }

    void start() {
        driver.start(now());
    }

    /** Advances simulated time by {@code d}, running everything due. */
    void run(Duration d) {
        runUntil(() -> false, d);
    }

    /** Runs until {@code condition} holds or {@code limit} of simulated time passes; returns whether it held. */
    boolean runUntil(BooleanSupplier condition, Duration limit) {
        long end = now() + limit.toNanos();
        int spins = 0;
        while (!condition.getAsBoolean()) {
            if (pendingOpen) {
                pendingOpen = false;
                openAttempts.add(now());
                if (failOpens > 0) {
                    failOpens--;
                    driver.onLinkOpenFailed("no such device (simulated)", now());
                } else {
                    linkOpen = true;
                    driver.onLinkOpened("simulated line", serial, serial ? hostBaud : 0, now());
                }
                continue;
            }
            long next = Math.min(driver.nextDeadlineNanos(), queue.isEmpty() ? Long.MAX_VALUE : queue.peek().time);
            if (next > end) {
                clock.setNanos(end);
                return condition.getAsBoolean();
            }
            if (next > now()) {
                clock.setNanos(next);
                spins = 0;
            } else if (++spins > 100_000) {
                throw new AssertionError("simulation makes no progress at " + now() + " ns");
            }
            while (!queue.isEmpty() && queue.peek().time <= now()) {
                queue.poll().action.run();
            }
            if (driver.nextDeadlineNanos() <= now()) {
                driver.onTick(now());
            }
        }
        return true;
    }

    /** The device's bytes reach the host; garbled when the rates differ. */
    void deliverToHost(byte[] chunk, int sentAtBaud) {
        if (!linkOpen) {
            return;
        }
        byte[] bytes = chunk;
        if (serial && rateMatters && sentAtBaud != hostBaud) {
            bytes = garble(chunk, sentAtBaud);
        }
        for (byte b : bytes) {
            if (b == 0x15 && bytes == chunk && chunk.length == 1) {
                nakTimes.add(now());
            }
        }
        driver.onBytes(bytes, 0, bytes.length, now());
    }

    /**
     * What a UART at the wrong rate makes of a chunk: different bytes, none of them STX, ACK or NAK,
     * so a test at the wrong rate is not decided by a lucky byte. (Real garbage can hold them; the
     * driver copes, see the parser properties, but scripted timings would become unpredictable.)
     */
    private static byte[] garble(byte[] chunk, int seed) {
        byte[] out = new byte[Math.max(1, chunk.length / 2)];
        int x = seed ^ chunk.length;
        for (int i = 0; i < out.length; i++) {
            x = x * 1103515245 + 12345 + (chunk[i % chunk.length] & 0xFF);
            int b = (x >>> 16) & 0xFF;
            if (b == 0x02 || b == 0x06 || b == 0x15) {
                b = 0x55;
            }
            out[i] = (byte) b;
        }
        return out;
    }

    /** The link fails (socket closed, adapter unplugged). */
    void dropLink() {
        linkOpen = false;
        driver.onLinkLost("peer closed (simulated)", now());
    }

    // ----------------------------------------------------------------- link effects and listener

    @Override
    public void openLink(int baud) {
        pendingOpen = true;
    }

    @Override
    public void closeLink() {
        linkOpen = false;
        linkCloses++;
    }

    @Override
    public void write(byte[] frame) {
        if (!linkOpen) {
            return;
        }
        byte[] payload = SpecFrames.payloadOf(frame);
        if (payload == null) {
            throw new AssertionError("the driver wrote a malformed frame: " + SpecFrames.hex(frame));
        }
        written.add(SpecFrames.hex(payload));
        writeTimes.add(now());
        int baud = serial ? hostBaud : device.baud;
        long arrival = now() + BaudRate.wireNanos(frame.length, serial ? hostBaud : 38400);
        byte[] copy = frame.clone();
        at(arrival, () -> {
            if (linkOpen) {
                device.receive(copy, baud);
            }
        });
    }

    @Override
    public boolean setBaudRate(int baud) {
        if (!serial) {
            throw new AssertionError("the driver changed the baud rate of a TCP link");
        }
        if (refusedBauds.contains(baud)) {
            return false;
        }
        hostBaud = baud;
        baudChanges.add(baud);
        return true;
    }

    @Override
    public void discardInput() {
        // bytes are handed to the driver the moment they arrive: nothing is ever buffered here
    }

    @Override
    public void scan(MeasuredValues v, long frameEndNanos, int frameBytes, int wireBaud) {
        values.add(v);
        scans.add(converter.convert(v, frameEndNanos, frameBytes, wireBaud, scans.size()));
    }

    @Override
    public void meanValues(MeanSubrangeValues v, long frameEndNanos) {
        means.add(v);
    }

    @Override
    public void stateChanged(DriverState state, String detail) {
        states.add(state + ": " + detail);
    }

    @Override
    public void warning(String message) {
        warnings.add(message);
    }

    /** Commands the device understood, without the repeated probes. */
    List<String> deviceCommands() {
        return device.received;
    }

    boolean streaming() {
        return driver.state() == DriverState.STREAMING;
    }

    static Duration ms(long n) {
        return Duration.ofMillis(n);
    }

    static long ms() {
        return MS;
    }
}
