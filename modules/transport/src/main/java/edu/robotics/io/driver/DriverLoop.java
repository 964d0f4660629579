package edu.robotics.io.driver;

import edu.robotics.framework.Clock;
import edu.robotics.framework.Space;
import edu.robotics.framework.Workers;
import edu.robotics.framework.data.DeviceBytes;
import edu.robotics.io.ByteLink;
import edu.robotics.io.ByteLinks;
import java.io.IOException;
import java.time.Duration;
import java.util.Arrays;
import java.util.Objects;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import org.slf4j.Logger;

/**
 * The one blocking I/O loop every driver runs its sans-IO {@link LinkProtocol} in: it opens the
 * {@link ByteLink} when the protocol asks, reads with a timeout bounded by the protocol's next
 * deadline, feeds bytes and clock time in, carries out the protocol's {@link LinkEffects} (writes,
 * baud changes, discards, reopening), reports link failures back to it, and on a close request lets
 * the protocol run its close sequence, within a hard limit, before it closes the link. It runs as a
 * framework worker ({@link #start}); the protocol's results leave it through the protocol's own
 * listener, on this thread, and must be handed over without blocking (see {@link SensorHandover}).
 *
 * <p>Without a link the loop waits in real-time slices of at most the read slice, so a close request
 * is seen at once and a manual clock (in tests) is looked at again soon. The protocol is made afresh
 * by the factory each time the worker (re)starts.
 *
 * <p>Thread-safety: {@link #requestClose}, {@link #awaitFinished}, {@link #abortLink},
 * {@link #wake}, {@link #linkOpen}, {@link #writingForNanos} and {@link #stop} may be called from any thread;
 * {@link #healthChanged} only from the loop thread (inside the protocol's callbacks).
 */
public final class DriverLoop implements Workers.Worker {

    /** Opens the device's link at a bit rate (ignored by links without one). */
    @FunctionalInterface
    public interface LinkOpener {
        ByteLink open(int baud) throws IOException;
    }

    /** Reports the driver's health, on the loop thread: after {@link #healthChanged} and once per period. */
    @FunctionalInterface
    public interface HealthReport {
        void report(long nowNanos);
    }

    private static final long MIN_READ_WAIT_NANOS = 1_000_000L;
    private static final int BUFFER_BYTES = 4096;

    private final String device;
    private final Clock clock;
    private final Logger log;
    private final Function<LinkEffects, ? extends LinkProtocol> protocolFactory;
    private final long readSliceNanos;
    private final long closeLimitNanos;
    private final long healthPeriodNanos;
    private final HealthReport health;
    private final Space rawBytes;
    private final long lingerNanos;
    private final LoopLink link;
    private final CountDownLatch closed = new CountDownLatch(1);
    private final CountDownLatch finished = new CountDownLatch(1);
    private final Object idle = new Object();

    private volatile boolean closeRequested;
    private volatile Workers.WorkerHandle worker;
    private boolean wakeRequested; // guarded by idle

    // confined to the loop thread
    private boolean healthDirty;
    private long lastHealthNanos;

    private DriverLoop(Builder b, Function<LinkEffects, ? extends LinkProtocol> protocolFactory) {
        this.device = b.device;
        this.clock = b.clock;
        this.log = b.log;
        this.protocolFactory = protocolFactory;
        this.readSliceNanos = b.readSlice.toNanos();
        this.closeLimitNanos = b.closeLimit.toNanos();
        this.healthPeriodNanos = b.healthPeriod.toNanos();
        this.health = b.health;
        this.link = new LoopLink(device, log, Objects.requireNonNull(b.opener, "no link: call link(...)"),
                b.pacedFromBaud, b.pausePerByte.toNanos());
        this.rawBytes = b.rawBytes;
        this.lingerNanos = b.linger.toNanos();
    }

    /**
     * A loop for a device.
     *
     * @param device the device name, for logs and for the raw-bytes key ({@code "lms200"})
     */
    public static Builder builder(String device, Clock clock, Logger log) {
        return new Builder(device, clock, log);
    }

    /** Starts the loop on a framework worker named {@code name}. */
    public void start(Workers workers, String name) {
        worker = workers.start(name, this);
    }

    /**
     * Asks the protocol to run its close sequence and end; returns at once.
     *
     * @return true when no link is open, so there is nothing to say to the device
     */
    public boolean requestClose() {
        closeRequested = true;
        wake();
        return !linkOpen();
    }

    /** Waits until the loop has ended and closed its link; true if it did within {@code timeout}. */
    public boolean awaitFinished(Duration timeout) throws InterruptedException {
        return finished.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    /**
     * Waits until the protocol has finished its close sequence (its last bytes are written), which
     * comes before the end of the loop when it lingers; true if it did within {@code timeout}.
     */
    public boolean awaitClosed(Duration timeout) throws InterruptedException {
        return closed.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    /**
     * Asks for the close sequence and, while a link is open, waits up to {@code closeWait} for it;
     * then stops the worker, waiting up to {@code stopWait}. Returns false when a link was open and
     * the close sequence did not end within {@code closeWait}.
     */
    public boolean stop(Duration closeWait, Duration stopWait) throws InterruptedException {
        boolean ended = requestClose() || awaitFinished(closeWait);
        Workers.WorkerHandle w = worker;
        if (w != null) {
            w.stop(stopWait);
            worker = null;
        }
        return ended;
    }

    /**
     * Closes the link now, from any thread, without the close sequence: for a link that takes no
     * bytes (a wedged adapter), so a loop thread blocked in a write gets free. The protocol hears of
     * it as a lost link. Returns whether a link was open.
     */
    public boolean abortLink() {
        return link.abort();
    }

    /**
     * How long the loop thread has been stuck in one write, real time (0 when it is not writing): a
     * link that takes no bytes (a wedged adapter, a full socket) shows here, while a loop thread that
     * is merely slow to be scheduled on a busy machine does not.
     */
    public long writingForNanos() {
        return link.writingForNanos();
    }

    /** Makes a loop waiting without a link look at the clock and its protocol again at once. */
    public void wake() {
        synchronized (idle) {
            wakeRequested = true;
            idle.notifyAll();
        }
    }

    /** Whether a link is open now. */
    public boolean linkOpen() {
        return link.current() != null;
    }

    /** The driver's health changed: report it at the end of this step. Loop thread only. */
    public void healthChanged() {
        healthDirty = true;
    }

    @Override
    public void run(Workers.WorkerControl control) throws Exception {
        boolean ended = false;
        try {
            runLoop(control);
            ended = true;
        } finally {
            link.closeLink();
            if (ended || closeRequested || control.stopRequested()) {
                closed.countDown();
                finished.countDown();
            }
        }
    }

    private void runLoop(Workers.WorkerControl control) throws InterruptedException {
        link.reset();
        LinkProtocol p = protocolFactory.apply(link);
        healthDirty = true;
        lastHealthNanos = Long.MIN_VALUE;
        p.start(clock.nanos());
        byte[] buf = new byte[BUFFER_BYTES];
        long closeDeadline = Long.MAX_VALUE;
        while (!p.isClosed()) {
            long now = clock.nanos();
            if ((closeRequested || control.stopRequested()) && closeDeadline == Long.MAX_VALUE) {
                closeDeadline = now + closeLimitNanos;
                p.requestClose(now);
                continue;
            }
            if (now >= closeDeadline) {
                log.warn("{} did not finish its close sequence within {} ms; closing the link anyway", device,
                        closeLimitNanos / 1_000_000);
                break;
            }
            IOException loss = link.takeLoss();
            if (loss != null) {
                link.closeLink();
                p.onLinkLost(String.valueOf(loss.getMessage()), now);
                continue;
            }
            if (link.takeOpenRequest()) {
                link.open(p, clock);
                continue;
            }
            long wait = Math.max(MIN_READ_WAIT_NANOS, Math.min(readSliceNanos, p.nextDeadlineNanos() - now));
            ByteLink l = link.current();
            if (l == null) {
                waitWithoutLink(wait);
            } else {
                try {
                    int n = l.read(buf, 0, buf.length, Duration.ofNanos(wait));
                    if (n > 0) {
                        long at = clock.nanos();
                        postRaw(buf, n, at);
                        p.onBytes(buf, 0, n, at);
                    }
                } catch (IOException e) {
                    link.lost(e);
                    continue;
                }
            }
            now = clock.nanos();
            if (p.nextDeadlineNanos() <= now) {
                p.onTick(now);
            }
            reportHealth(now, false);
        }
        reportHealth(clock.nanos(), true);
        if (closeRequested || control.stopRequested()) {
            closed.countDown();
            linger(buf, control);
        }
        IOException loss = link.takeLoss();
        if (loss != null) {
            log.warn("{}: the link failed at the end: {}", device, loss.getMessage());
        }
    }

    /**
     * After the close sequence, keeps a serial link the protocol left open for up to the linger time
     * (real time), reading and dropping what arrives, so the far end takes the last bytes before the
     * link goes: closing a pseudo-terminal discards what its reader has not read yet, and a device
     * whose last command gets no reply cannot say when it has. Ends early when the far end closes. A
     * TCP link is closed at once: closing a socket still delivers what was written.
     */
    private void linger(byte[] buf, Workers.WorkerControl control) {
        ByteLink l = link.current();
        if (l == null || !l.hasBaudRate()) {
            return;
        }
        long end = System.nanoTime() + lingerNanos;
        long left;
        while (l != null && !link.lossPending() && !control.stopRequested() && (left = end - System.nanoTime()) > 0) {
            try {
                long wait = Math.max(MIN_READ_WAIT_NANOS, Math.min(left, readSliceNanos));
                l.read(buf, 0, buf.length, Duration.ofNanos(wait));
            } catch (IOException e) {
                return; // the far end closed: nothing more to wait for
            }
            l = link.current();
        }
    }

    /** Waits at most {@code nanos}, and never more than the read slice of real time; woken by {@link #wake}. */
    private void waitWithoutLink(long nanos) throws InterruptedException {
        synchronized (idle) {
            if (!wakeRequested) {
                idle.wait(Math.max(1, Math.min(nanos, readSliceNanos) / 1_000_000));
            }
            wakeRequested = false;
        }
    }

    private void postRaw(byte[] buf, int n, long at) {
        if (rawBytes != null) {
            // straight from the loop thread: Space.post is thread-safe and this keeps the bytes in read order
            rawBytes.post(DeviceBytes.key(device), new DeviceBytes(device, Arrays.copyOf(buf, n), at));
        }
    }

    private void reportHealth(long now, boolean force) {
        if (health != null && (force || healthDirty || lastHealthNanos == Long.MIN_VALUE
                || now - lastHealthNanos >= healthPeriodNanos)) {
            healthDirty = false;
            lastHealthNanos = now;
            health.report(now);
        }
    }

    /** The loop's link, timing and reporting. */
    public static final class Builder {
        private final String device;
        private final Clock clock;
        private final Logger log;
        private LinkOpener opener;
        private Duration readSlice = Duration.ofMillis(50);
        private Duration closeLimit = Duration.ofSeconds(3);
        private Duration healthPeriod = Duration.ofSeconds(1);
        private HealthReport health;
        private int pacedFromBaud = Integer.MAX_VALUE;
        private Duration pausePerByte = Duration.ZERO;
        private Space rawBytes;
        private Duration linger = Duration.ZERO;

        private Builder(String device, Clock clock, Logger log) {
            this.device = Objects.requireNonNull(device, "device");
            this.clock = Objects.requireNonNull(clock, "clock");
            this.log = Objects.requireNonNull(log, "log");
        }

        /** The link is {@code port} ({@link edu.robotics.io.PortSpec}), opened with {@code opener}. */
        public Builder link(String port, ByteLinks.Opener opener) {
            Objects.requireNonNull(port, "port");
            Objects.requireNonNull(opener, "opener");
            this.opener = baud -> opener.open(port, baud);
            return this;
        }

        /** The link is whatever {@code opener} opens (several ports in turn, say). */
        public Builder link(LinkOpener opener) {
            this.opener = Objects.requireNonNull(opener, "opener");
            return this;
        }

        /** The longest a read waits (default 50 ms): also how often the protocol is ticked at the least. */
        public Builder readSlice(Duration d) {
            this.readSlice = positive(d, "readSlice");
            return this;
        }

        /** How long the close sequence may take before the link is closed regardless (default 3 s). */
        public Builder closeLimit(Duration d) {
            this.closeLimit = positive(d, "closeLimit");
            return this;
        }

        /** Reports health after each change and every {@code period} while nothing changes. */
        public Builder health(Duration period, HealthReport report) {
            this.healthPeriod = positive(period, "health period");
            this.health = Objects.requireNonNull(report, "report");
            return this;
        }

        /**
         * Writes byte by byte with a pause at {@code fromBaud} and above, for devices that need gaps
         * between host bytes (the LMS200 at 500 kBd, where a UART sends back to back).
         */
        public Builder pacedWrites(int fromBaud, Duration pausePerByte) {
            this.pacedFromBaud = fromBaud;
            this.pausePerByte = Objects.requireNonNull(pausePerByte, "pausePerByte");
            return this;
        }

        /**
         * Posts the bytes of every read as {@link DeviceBytes} under {@code <device>/raw} (for the
         * flight recorder and raw replay); null posts nothing.
         */
        public Builder postRawBytes(Space space) {
            this.rawBytes = space;
            return this;
        }

        /**
         * After a close sequence that leaves a serial link (one with a baud rate: a port, a
         * pseudo-terminal) open, keeps it open this long (real time, or until the far end closes) so
         * the last bytes reach a device that does not answer them (default: none).
         */
        public Builder lingerAfterClose(Duration d) {
            this.linger = Objects.requireNonNull(d, "linger");
            return this;
        }

        /** The loop; {@code protocol} makes the protocol, with the loop's link effects, at every (re)start. */
        public DriverLoop build(Function<LinkEffects, ? extends LinkProtocol> protocol) {
            return new DriverLoop(this, Objects.requireNonNull(protocol, "protocol"));
        }

        private static Duration positive(Duration d, String what) {
            if (d.isNegative() || d.isZero()) {
                throw new IllegalArgumentException(what + " must be positive: " + d);
            }
            return d;
        }
    }
}
