package edu.robotics.lms200;

import edu.robotics.io.driver.LinkEffects;
import edu.robotics.io.driver.LinkProtocol;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * The LMS200 host-side protocol state machine, written sans-IO: it is fed received bytes
 * ({@link #onBytes}), link events and the clock time ({@link #onTick}); it acts on the link through
 * {@link LinkEffects} (bytes to write, baud changes, reopening) and reports through its
 * {@link Listener} (decoded scans, state changes, warnings). It never blocks, sleeps or reads a
 * clock itself, so tests drive it on a manual clock with a scripted device, and the shared
 * {@link edu.robotics.io.driver.DriverLoop} runs it on a real {@code ByteLink}.
 *
 * <p>Why one class of this size: the sequence below is one state machine whose steps share the
 * exchange in progress, the probing state, the rates and the recovery timers; the pieces that stand
 * alone are already apart (framing and CRC in {@link Telegram} and {@link TelegramParser}, every
 * request in {@link Lms200Commands}, every reply in {@link Lms200Replies}, the blocks and scan
 * conversion in their own classes). Splitting the steps across classes would spread one sequence
 * over several files that all reach into the same state. There is no I/O plumbing here: the loop
 * around it is the shared {@code DriverLoop}.
 *
 * <p>Sequence (spec §22, §25): open the link; probe with {@code 20 25} (stops a stream left running)
 * at the last known or configured rate, then 9600, 38400, 19200, 500000 Bd, flushing input before
 * each probe; switch to the configured rate with {@code 20 4x} (the reply comes at the old rate),
 * wait 300 ms and verify with 31h; read the type (3Ah) and configuration (74h), and write the
 * configuration (77h, in installation mode) only if the unit is not mm or another measuring mode
 * was asked for; set the variant (3Bh) at every start; start continuous output ({@code 20 24}).
 * On a link without a baud rate (TCP) the probing and switching are skipped: the far side owns the
 * serial rate. Wire time is then estimated at the rate the status block reports for the scanner's
 * serial side, or at the configured rate until one was read (a warning tells when they differ).
 *
 * <p>Each request is one exchange: write, wait for the ACK (06h), then for the reply matched by reply
 * code, never by order, so scans arriving in between are still delivered; 92h fails the exchange;
 * a NAK is answered by sending again after at least 30 ms; a timeout by sending again; after the
 * configured number of tries the step fails. Bytes received before a request was written are
 * never taken as its ACK or reply. While streaming, a request (status poll, stall probe) interrupts
 * the frame being sent; the truncated frame is resynchronised by the parser and the stream goes on.
 *
 * <p>Loss: a link error ({@link #onLinkLost}), a stream that stalls and does not answer a status
 * probe, or an unsolicited power-on message (the device restarted) start detection again; a link
 * that cannot be opened, or a detection round nobody answers (the link then stays open), is retried
 * with a back-off that doubles up to {@link Lms200Settings#reconnectMax()}. A power-on message seen
 * while probing (the scanner finished booting) restarts the probe at once. The driver never gives up by itself; {@link #requestClose}
 * stops the stream, restores 9600 Bd and ends in {@link DriverState#CLOSED}.
 *
 * <p>Not thread-safe: one thread calls every method.
 */
public final class Lms200Driver implements LinkProtocol {

    /** What the driver reports. Calls happen inside the driver's methods, on the thread driving it. */
    public interface Listener {
        /**
         * A complete scan arrived.
         *
         * @param frameEndNanos when its last byte arrived
         * @param frameBytes    size of the frame on the wire
         * @param wireBaud      the rate it travelled at (on TCP: the configured rate)
         */
        void scan(MeasuredValues values, long frameEndNanos, int frameBytes, int wireBaud);

        /** The state or its detail changed. */
        default void stateChanged(DriverState state, String detail) {
        }

        /** Something an operator should know about (refused variant, device status, ...). */
        default void warning(String message) {
        }

        /** Something worth a log line (device type, detected rate). */
        default void info(String message) {
        }

        /**
         * Mean values of a sub-range arrived (BFh: a {@code 3F} reply, or the stream of operating mode
         * {@code 20 28} that another program left the scanner in). The driver itself streams complete
         * scans ({@code 20 24}); these are handed on decoded, for whoever asked for them.
         */
        default void meanValues(MeanSubrangeValues values, long frameEndNanos) {
        }
    }

    /** The request steps of the sequence. */
    private enum Step {
        PROBE, SWITCH_BAUD, VERIFY, READ_TYPE, READ_CONFIG, ENTER_INSTALLATION, WRITE_CONFIG, LEAVE_INSTALLATION,
        SET_VARIANT, START_STREAM, STATUS_POLL, STALL_PROBE, CLOSE_STOP, CLOSE_BAUD
    }

    /** Timed waits outside exchanges. */
    private enum Wait { NONE, REOPEN, SETTLE_AFTER_BAUD, DETECT_AGAIN }

    private enum Phase { WAIT_SEND, AWAIT_ACK, AWAIT_REPLY }

    private enum EventKind { TELEGRAM, SCAN, ACK, NAK }

    private record Event(EventKind kind, long position, Telegram telegram, MeasuredValues values, int frameBytes,
                         String error) {
    }

    /** One request and its reply. */
    private final class Exchange {
        final Step step;
        final byte[] frame;
        final int replyCode;
        final long replyTimeoutNanos;
        int triesLeft;
        int sends;
        Phase phase = Phase.WAIT_SEND;
        long deadline;
        long extensionCap;
        long sentPosition;

        Exchange(Step step, byte[] frame, int replyCode, long replyTimeoutNanos, int tries) {
            this.step = step;
            this.frame = frame;
            this.replyCode = replyCode;
            this.replyTimeoutNanos = replyTimeoutNanos;
            this.triesLeft = tries;
        }
    }

    private static final long MS = 1_000_000L;
    /** The largest frame an LMS sends: LEN 812 plus the 6 framing bytes (and two real-time index bytes). */
    private static final int MAX_FRAME_BYTES = Telegram.MAX_PAYLOAD + Telegram.OVERHEAD + 2;
    private static final int WARN_EVERY_MALFORMED = 100;

    private final Lms200Settings settings;
    private final LinkEffects link;
    private final Listener listener;
    private final Lms200Commands commands;
    private final TelegramParser parser;
    private final ArrayDeque<Event> events = new ArrayDeque<>();

    private DriverState state = DriverState.LINK_DOWN;
    private String detail = "not started";
    private boolean started;
    private boolean closeRequested;

    private boolean linkOpen;
    private boolean linkHasBaud;
    private int linkBaud;

    private List<BaudRate> probeOrder = List.of();
    private int probeIndex;
    private int probeRounds;
    private BaudRate lastKnownBaud;
    private BaudRate deviceBaud;
    private boolean switchTried;
    /** On a link without a rate: the rate the status block reports for the serial side, if read. */
    private BaudRate farSideBaud;

    private MeasuringMode mode = MeasuringMode.MODE_00;
    private ConfigurationBlock configuration;
    private StatusBlock lastStatusBlock;
    private String deviceType = "";
    private int lastStatusByte = -1;

    private Exchange exchange;
    private Wait waiting = Wait.NONE;
    private long wakeAt = Long.MAX_VALUE;
    private long backoffNanos;
    private long stallDeadline = Long.MAX_VALUE;
    private long statusPollAt = Long.MAX_VALUE;
    private long now;

    private boolean everStreamed;
    private boolean lostSinceStreaming;
    private long retries;
    private long scans;
    private long malformed;
    private long linkLosses;
    private long reconnects;
    private long lastFrameNanos = Long.MIN_VALUE;

    /**
     * @param link     where the link effects go (the driver loop, or a simulated line in tests)
     * @param listener where scans, state changes and messages go
     */
    public Lms200Driver(Lms200Settings settings, LinkEffects link, Listener listener) {
        this.settings = settings;
        this.link = link;
        this.listener = listener;
        this.commands = new Lms200Commands(settings.address());
        int expected = settings.address() == 0 ? -1 : 0x80 | settings.address();
        this.parser = new TelegramParser(new ParserEvents(), expected, settings.interByteTimeout().toNanos());
        this.backoffNanos = settings.reconnectMin().toNanos();
    }

    // ---------------------------------------------------------------- inputs

    /** Starts: asks for the link to be opened. */
    @Override
    public void start(long nowNanos) {
        now = nowNanos;
        if (started) {
            throw new IllegalStateException("already started");
        }
        started = true;
        setState(DriverState.LINK_DOWN, "opening the link");
        link.openLink(settings.baud().bitsPerSecond());
    }

    /**
     * The link is open.
     *
     * @param hasBaud whether the link has a serial rate (false for TCP)
     * @param baud    its current rate (ignored without one)
     */
    @Override
    public void onLinkOpened(String description, boolean hasBaud, int baud, long nowNanos) {
        now = nowNanos;
        if (state == DriverState.CLOSED) {
            link.closeLink();
            return;
        }
        linkOpen = true;
        linkHasBaud = hasBaud;
        linkBaud = hasBaud ? baud : 0;
        parser.setInterByteTimeoutNanos((hasBaud ? settings.interByteTimeout() : settings.tcpInterByteTimeout())
                .toNanos());
        if (closeRequested) {
            finishClose("closed before the device was reached");
            return;
        }
        beginDetection();
    }

    /** Opening the link failed; it is tried again after the back-off. */
    @Override
    public void onLinkOpenFailed(String reason, long nowNanos) {
        now = nowNanos;
        if (closeRequested || state == DriverState.CLOSED) {
            finishClose("closed");
            return;
        }
        scheduleReopen("cannot open the link: " + reason);
    }

    /** The link failed (read returned end of stream, socket error, device unplugged). */
    @Override
    public void onLinkLost(String reason, long nowNanos) {
        now = nowNanos;
        if (!linkOpen) {
            return;
        }
        linkOpen = false;
        linkLosses++;
        lostSinceStreaming = everStreamed;
        exchange = null;
        events.clear();
        parser.reset();
        if (deviceBaud != null) {
            lastKnownBaud = deviceBaud;
        }
        link.closeLink();
        if (closeRequested) {
            finishClose("link lost while closing: " + reason);
            return;
        }
        listener.warning("link lost: " + reason);
        scheduleReopen("link lost: " + reason);
    }

    /** Bytes arrived at {@code nowNanos}. */
    @Override
    public void onBytes(byte[] data, int off, int len, long nowNanos) {
        now = nowNanos;
        if (!linkOpen || state == DriverState.CLOSED) {
            return;
        }
        parser.feed(data, off, len, nowNanos);
        drainEvents();
    }

    /** Time passed: runs timers. Call at {@link #nextDeadlineNanos()} at the latest. */
    @Override
    public void onTick(long nowNanos) {
        now = nowNanos;
        if (state == DriverState.CLOSED) {
            return;
        }
        if (linkOpen) {
            parser.onTick(nowNanos);
            drainEvents();
        }
        if (waiting != Wait.NONE && now >= wakeAt) {
            Wait w = waiting;
            waiting = Wait.NONE;
            wakeAt = Long.MAX_VALUE;
            switch (w) {
                case REOPEN -> {
                    setState(DriverState.LINK_DOWN, "opening the link");
                    link.openLink(settings.baud().bitsPerSecond());
                }
                case DETECT_AGAIN -> beginDetection();
                default -> {
                    link.discardInput();
                    parser.reset();
                    startVerify();
                }
            }
        }
        if (exchange != null && now >= exchange.deadline) {
            exchangeTimer();
        }
        if (state == DriverState.STREAMING && exchange == null) {
            if (now >= stallDeadline) {
                listener.warning("no scan for " + stallTimeoutNanos() / MS + " ms: probing with a status request");
                startExchange(Step.STALL_PROBE, commands.requestStatus(), StatusBlock.CODE, replyTimeout());
            } else if (now >= statusPollAt) {
                startExchange(Step.STATUS_POLL, commands.requestStatus(), StatusBlock.CODE, replyTimeout());
            }
        }
    }

    /** Asks for an orderly stop: stop the stream, restore 9600 Bd, close the link. */
    @Override
    public void requestClose(long nowNanos) {
        now = nowNanos;
        if (closeRequested || state == DriverState.CLOSED) {
            return;
        }
        closeRequested = true;
        waiting = Wait.NONE;
        wakeAt = Long.MAX_VALUE;
        if (!linkOpen || state == DriverState.LINK_DOWN || state == DriverState.DETECTING) {
            exchange = null;
            finishClose("closed");
            return;
        }
        exchange = null;
        setState(DriverState.CLOSING, "stopping the stream");
        startExchange(Step.CLOSE_STOP, commands.valuesOnRequest(), Lms200Replies.MODE_SWITCH, 2, modeSwitchTimeout());
    }

    // ---------------------------------------------------------------- outputs

    /** When the driver next needs {@link #onTick}, or {@link Long#MAX_VALUE}. */
    @Override
    public long nextDeadlineNanos() {
        if (state == DriverState.CLOSED) {
            return Long.MAX_VALUE;
        }
        long d = Math.min(wakeAt, linkOpen ? parser.deadlineNanos() : Long.MAX_VALUE);
        if (exchange != null) {
            d = Math.min(d, exchange.deadline);
        } else if (state == DriverState.STREAMING) {
            d = Math.min(d, Math.min(stallDeadline, statusPollAt));
        }
        return d;
    }

    public DriverState state() {
        return state;
    }

    @Override
    public boolean isClosed() {
        return state == DriverState.CLOSED;
    }

    /** The measuring mode B0h values are decoded with (from the device's configuration). */
    public MeasuringMode measuringMode() {
        return mode;
    }

    /** The last status block read, or null. */
    public StatusBlock lastStatusBlock() {
        return lastStatusBlock;
    }

    /** The current statistics. */
    public Lms200Health health() {
        return new Lms200Health(state, detail, linkHasBaud ? linkBaud : 0, deviceType, parser.frames(),
                parser.badChecksums(), parser.junkBytes(), parser.acks(), parser.naks(), parser.timeouts(), retries,
                scans, malformed, linkLosses, reconnects, lastFrameNanos, lastStatusByte);
    }

    // ---------------------------------------------------------------- parser events

    /** Queues what the parser finds; the driver acts on it after the parser returns. */
    private final class ParserEvents implements TelegramParser.Listener {
        @Override
        public void telegram(byte[] frame, int offset, int length, long position) {
            int code = frame[offset + 4] & 0xFF;
            if (code == MeasuredValues.CODE) {
                // decoded straight from the parser's buffer: the hot path copies nothing
                try {
                    MeasuredValues v = MeasuredValues.decodePayload(frame, offset + 4, length - Telegram.OVERHEAD,
                            frame[offset + 1] & 0xFF, mode);
                    events.add(new Event(EventKind.SCAN, position, null, v, length, null));
                } catch (TelegramFormatException e) {
                    events.add(new Event(EventKind.SCAN, position, null, null, length, e.getMessage()));
                }
            } else {
                events.add(new Event(EventKind.TELEGRAM, position, Telegram.ofCheckedFrame(frame, offset, length), null,
                        length, null));
            }
        }

        @Override
        public void ack(long position) {
            events.add(new Event(EventKind.ACK, position, null, null, 0, null));
        }

        @Override
        public void nak(long position) {
            events.add(new Event(EventKind.NAK, position, null, null, 0, null));
        }
    }

    private void drainEvents() {
        Event e;
        while ((e = events.poll()) != null) {
            if (state == DriverState.CLOSED || !linkOpen) {
                events.clear();
                return;
            }
            switch (e.kind) {
                case ACK -> onAck(e.position);
                case NAK -> onNak(e.position);
                case SCAN -> onScanTelegram(e);
                case TELEGRAM -> onTelegram(e.telegram, e.position);
                default -> throw new IllegalStateException(e.kind.toString());
            }
        }
    }

    private void onAck(long position) {
        Exchange x = exchange;
        // An ACK while waiting to resend after a NAK is taken too: when a request interrupts a frame,
        // the cut-off frame's data bytes are rescanned as bytes outside frames, and a 15h among them
        // looks like a NAK; the device's real ACK follows and cancels the resend.
        if (x == null || position < x.sentPosition || x.phase == Phase.AWAIT_REPLY) {
            return;
        }
        x.phase = Phase.AWAIT_REPLY;
        x.deadline = now + x.replyTimeoutNanos + wireNanos(MAX_FRAME_BYTES);
        x.extensionCap = x.deadline + extensionNanos();
    }

    private void onNak(long position) {
        Exchange x = exchange;
        if (x == null || position < x.sentPosition || x.phase != Phase.AWAIT_ACK) {
            return;
        }
        if (x.triesLeft <= 0) {
            failExchange("NAK (the device saw a bad checksum) on every try");
            return;
        }
        x.phase = Phase.WAIT_SEND;
        x.deadline = now + settings.nakPause().toNanos();
    }

    private void onScanTelegram(Event e) {
        lastFrameNanos = parser.lastByteNanos();
        if (e.values == null) {
            malformed++;
            if (malformed % WARN_EVERY_MALFORMED == 1) {
                listener.warning("malformed B0h telegram (" + malformed + " so far): " + e.error);
            }
            return;
        }
        noteStatus(e.values.status());
        if (!ScanConverter.isConvertible(e.values)) {
            malformed++;
            if (malformed % WARN_EVERY_MALFORMED == 1) {
                listener.warning("B0h with " + e.values.count() + " values is no complete scan of a known variant ("
                        + malformed + " so far)");
            }
            return;
        }
        if (state == DriverState.STREAMING) { // else stream data left over from before 20 25 took effect
            scans++;
            stallDeadline = now + stallTimeoutNanos();
            listener.scan(e.values, lastFrameNanos, e.frameBytes, wireBaud());
        }
    }

    private void onTelegram(Telegram t, long position) {
        lastFrameNanos = parser.lastByteNanos();
        // Every telegram is decoded before anything acts on it: a CRC-valid but short or inconsistent
        // reply of any type is a format error, counted and skipped like a malformed B0h, never an
        // exception on the driver's thread.
        Lms200Reply reply;
        try {
            reply = Lms200Replies.decode(t, mode);
        } catch (TelegramFormatException e) {
            malformed++;
            if (malformed % WARN_EVERY_MALFORMED == 1) {
                listener.warning(String.format("malformed %02Xh telegram (%d malformed so far): %s", t.code(),
                        malformed, e.getMessage()));
            }
            return; // when it was the awaited reply, keep waiting: a retry may bring an intact one
        }
        noteStatus(reply.status());
        Exchange x = exchange;
        if (reply instanceof Lms200Replies.PowerOn powerOn) {
            if (x != null && x.step == Step.PROBE) {
                // The scanner just finished booting at the rate being probed (it ignores requests
                // while booting): probe again now, with fresh tries.
                listener.info("power-on message received while probing; probing again");
                startExchange(Step.PROBE, commands.valuesOnRequest(), Lms200Replies.MODE_SWITCH, modeSwitchTimeout());
            } else {
                deviceRestarted(powerOn);
            }
            return;
        }
        if (reply instanceof MeanSubrangeValues means) {
            listener.meanValues(means, lastFrameNanos);
        }
        if (x == null || position < x.sentPosition) {
            return;
        }
        if (reply.code() == Lms200Replies.REJECTED) {
            exchange = null;
            if (x.step == Step.PROBE) {
                // whoever rejects the probe is there, at this rate
                listener.warning("the device rejected the 20 25 probe (92h); taking it as detected");
                deviceDetected(probeOrder.get(probeIndex));
            } else {
                onFailure(x.step, "the device rejected the request (92h)");
            }
            return;
        }
        if (reply.code() != x.replyCode) {
            return;
        }
        exchange = null;
        onReply(x.step, reply);
    }

    private void noteStatus(int status) {
        if (status != lastStatusByte) {
            DeviceStatus s = new DeviceStatus(status);
            if (s.needsAttention()) {
                listener.warning("device status " + s);
            }
            lastStatusByte = status;
        }
    }

    private void deviceRestarted(Lms200Replies.PowerOn powerOn) {
        String type = powerOn.type().trim();
        listener.warning("the device restarted (power-on message \"" + type + "\")");
        if (closeRequested) {
            finishClose("device restarted while closing");
            return;
        }
        deviceLost(BaudRate.B9600, "device restarted");
    }

    // ---------------------------------------------------------------- exchanges

    private void startExchange(Step step, byte[] frame, int replyCode, long replyTimeoutNanos) {
        startExchange(step, frame, replyCode, settings.tries(), replyTimeoutNanos);
    }

    private void startExchange(Step step, byte[] frame, int replyCode, int tries, long replyTimeoutNanos) {
        exchange = new Exchange(step, frame, replyCode, replyTimeoutNanos, tries);
        send(exchange);
    }

    private void send(Exchange x) {
        if (x.sends > 0) {
            retries++;
        }
        x.sends++;
        x.triesLeft--;
        x.sentPosition = parser.bytesFed();
        x.phase = Phase.AWAIT_ACK;
        x.deadline = now + wireNanos(x.frame.length) + settings.ackTimeout().toNanos();
        x.extensionCap = x.deadline + extensionNanos();
        link.write(x.frame);
    }

    private void exchangeTimer() {
        Exchange x = exchange;
        if (x.phase == Phase.WAIT_SEND) {
            send(x);
            return;
        }
        if (parser.hasPendingCandidate() && now < x.extensionCap) {
            // The ACK or reply may be buffered behind a cut-off frame the parser has not given up yet
            // (an interrupted stream); wait for the parser to resolve it before sending again.
            x.deadline = Math.min(x.extensionCap, Math.max(now + MS, parser.deadlineNanos()));
            return;
        }
        if (x.triesLeft > 0) {
            send(x);
            return;
        }
        failExchange(x.phase == Phase.AWAIT_ACK ? "no ACK" : "no reply");
    }

    private void failExchange(String reason) {
        Exchange x = exchange;
        exchange = null;
        onFailure(x.step, reason + " after " + settings.tries() + " tries");
    }

    // ---------------------------------------------------------------- the sequence

    private void beginDetection() {
        switchTried = false;
        farSideBaud = null;
        Set<BaudRate> order = new LinkedHashSet<>();
        if (linkHasBaud) {
            if (lastKnownBaud != null) {
                order.add(lastKnownBaud);
            }
            order.add(settings.baud());
            order.add(BaudRate.B9600);
            order.add(BaudRate.B38400);
            order.add(BaudRate.B19200);
            order.add(BaudRate.B500000);
        } else {
            order.add(settings.baud());
        }
        probeOrder = new ArrayList<>(order);
        probeIndex = 0;
        deviceBaud = null;
        startProbe();
    }

    private void startProbe() {
        BaudRate candidate = probeOrder.get(probeIndex);
        if (linkHasBaud && linkBaud != candidate.bitsPerSecond()) {
            if (!link.setBaudRate(candidate.bitsPerSecond())) {
                listener.warning("the serial adapter refused " + candidate + "; not probing it");
                probeFailed("adapter refused " + candidate);
                return;
            }
            linkBaud = candidate.bitsPerSecond();
        }
        setState(DriverState.DETECTING, linkHasBaud ? "probing at " + candidate : "probing over TCP");
        link.discardInput();
        parser.reset();
        startExchange(Step.PROBE, commands.valuesOnRequest(), Lms200Replies.MODE_SWITCH, modeSwitchTimeout());
    }

    private void probeFailed(String reason) {
        probeIndex++;
        if (probeIndex < probeOrder.size()) {
            startProbe();
            return;
        }
        probeRounds++;
        String tried = linkHasBaud ? "no answer at " + probeOrder : "no answer over the link";
        listener.warning(tried + " (" + reason + "; round " + probeRounds + "): is the scanner powered, the port"
                + " right, the cable a null-modem one and the RS-422 jumper off?");
        // The link stays open: on some robots reopening the port power-cycles the scanner, and a
        // TCP bridge or the emulator may restart its device on every new connection, so reopening
        // could keep a slow-booting unit from ever finishing its boot. A power-on message (90h)
        // during the wait starts detection at once.
        waiting = Wait.DETECT_AGAIN;
        wakeAt = now + backoffNanos;
        setState(DriverState.DETECTING, tried + ", round " + probeRounds + "; probing again in "
                + backoffNanos / MS + " ms");
        backoffNanos = Math.min(settings.reconnectMax().toNanos(), backoffNanos * 2);
    }

    private void deviceDetected(BaudRate at) {
        deviceBaud = at;
        probeRounds = 0;
        if (linkHasBaud) {
            listener.info("LMS answered at " + at);
        }
        if (linkHasBaud && at != settings.baud()) {
            startSwitchBaud();
        } else {
            startVerify();
        }
    }

    private void startSwitchBaud() {
        switchTried = true;
        BaudRate target = settings.baud();
        // Make sure the adapter can follow before telling the device to switch (spec §23.3/§25).
        if (!link.setBaudRate(target.bitsPerSecond())) {
            listener.warning("the serial adapter refused " + target + "; staying at " + deviceBaud);
            link.setBaudRate(deviceBaud.bitsPerSecond());
            startVerify();
            return;
        }
        link.setBaudRate(deviceBaud.bitsPerSecond());
        setState(DriverState.CONFIGURING, "switching to " + target);
        startExchange(Step.SWITCH_BAUD, commands.switchBaud(target), Lms200Replies.MODE_SWITCH, modeSwitchTimeout());
    }

    private void startVerify() {
        setState(DriverState.CONFIGURING, "reading status");
        startExchange(Step.VERIFY, commands.requestStatus(), StatusBlock.CODE, replyTimeout());
    }

    private void startVariant() {
        setState(DriverState.CONFIGURING, "setting variant " + settings.variant());
        startExchange(Step.SET_VARIANT, commands.setVariant(settings.variant()), Lms200Replies.VARIANT,
                replyTimeout());
    }

    private void startStream() {
        setState(DriverState.CONFIGURING, "starting the stream");
        startExchange(Step.START_STREAM, commands.streamAllValues(), Lms200Replies.MODE_SWITCH, modeSwitchTimeout());
    }

    private void onReply(Step step, Lms200Reply reply) {
        switch (step) {
            case PROBE -> {
                if (!((Lms200Replies.ModeSwitch) reply).ok()) {
                    listener.warning("the device answered the probe but refused 20 25 (A0h "
                            + ((Lms200Replies.ModeSwitch) reply).result() + ")");
                }
                deviceDetected(probeOrder.get(probeIndex));
            }
            case SWITCH_BAUD -> {
                if (!((Lms200Replies.ModeSwitch) reply).ok()) {
                    listener.warning("the device refused to switch to " + settings.baud() + "; staying at "
                            + deviceBaud);
                    startVerify();
                    return;
                }
                link.setBaudRate(settings.baud().bitsPerSecond());
                linkBaud = settings.baud().bitsPerSecond();
                deviceBaud = settings.baud();
                setState(DriverState.CONFIGURING, "settling at " + settings.baud());
                waiting = Wait.SETTLE_AFTER_BAUD;
                wakeAt = now + settings.baudSettle().toNanos();
            }
            case VERIFY -> {
                StatusBlock s = (StatusBlock) reply;
                lastStatusBlock = s;
                s.measuringMode().ifPresent(m -> mode = m);
                if (linkHasBaud && s.baudRate().isPresent() && s.baudRate().get() != deviceBaud) {
                    // Possible only where the host rate does not matter (a pty, some bridges): trust
                    // the device and switch it explicitly, once.
                    listener.warning("the status block reports " + s.baudRate().get() + " although the device answers at "
                            + deviceBaud + " (a link that ignores the rate?)");
                    deviceBaud = s.baudRate().get();
                    if (deviceBaud != settings.baud() && !switchTried) {
                        startSwitchBaud();
                        return;
                    }
                }
                if (!linkHasBaud && s.baudRate().isPresent()) {
                    farSideBaud = s.baudRate().get();
                    if (farSideBaud != settings.baud()) {
                        listener.warning("the scanner behind " + "the TCP link runs at " + farSideBaud + ", not the configured "
                                + settings.baud() + "; timestamps use " + farSideBaud);
                    }
                }
                if (s.permanentBaud()) {
                    listener.warning("the device keeps its baud rate over power-on (66h 01h was set; spec §23.2)");
                }
                if (s.defective()) {
                    listener.warning("the device reports itself defective (status block byte C)");
                }
                setState(DriverState.CONFIGURING, "reading the type");
                startExchange(Step.READ_TYPE, commands.requestType(), Lms200Replies.TYPE, replyTimeout());
            }
            case READ_TYPE -> {
                deviceType = ((Lms200Replies.TypeString) reply).type().trim();
                listener.info("device type " + deviceType);
                startReadConfig();
            }
            case READ_CONFIG -> {
                configuration = ((Lms200Replies.Configuration) reply).block();
                MeasuringMode.ofCode(configuration.measuringModeCode()).ifPresent(m -> mode = m);
                ConfigurationBlock wanted = wantedConfiguration(configuration);
                if (wanted.equals(configuration)) {
                    startVariant();
                } else {
                    setState(DriverState.CONFIGURING, "entering installation mode to write the configuration");
                    startExchange(Step.ENTER_INSTALLATION, commands.installationMode(settings.password()),
                            Lms200Replies.MODE_SWITCH, modeSwitchTimeout());
                }
            }
            case ENTER_INSTALLATION -> {
                if (!((Lms200Replies.ModeSwitch) reply).ok()) {
                    listener.warning("installation mode refused (wrong lms200.password?): keeping unit "
                            + configuration.unit().symbol() + " and mode " + mode);
                    startVariant();
                    return;
                }
                ConfigurationBlock wanted = wantedConfiguration(configuration);
                setState(DriverState.CONFIGURING, "writing the configuration");
                startExchange(Step.WRITE_CONFIG, commands.writeConfiguration(wanted),
                        Lms200Replies.CONFIGURATION_WRITTEN, settings.configWriteTimeout().toNanos());
            }
            case WRITE_CONFIG -> {
                Lms200Replies.ConfigurationWritten w = (Lms200Replies.ConfigurationWritten) reply;
                if (!w.accepted()) {
                    listener.warning("the device refused the configuration write; it keeps " + w.block());
                } else {
                    listener.info("configuration written: unit " + w.block().unit().symbol() + ", measuring mode "
                            + Integer.toHexString(w.block().measuringModeCode()) + "h");
                }
                configuration = w.block();
                MeasuringMode.ofCode(configuration.measuringModeCode()).ifPresent(m -> mode = m);
                startLeaveInstallation();
            }
            case LEAVE_INSTALLATION -> startVariant();
            case SET_VARIANT -> {
                Lms200Replies.Variant v = (Lms200Replies.Variant) reply;
                if (!v.accepted() || v.angleDeg() != settings.variant().angleDeg()
                        || v.resolutionCentiDeg() != settings.variant().resolutionCentiDeg()) {
                    listener.warning("the device refused variant " + settings.variant() + " and keeps " + v.angleDeg()
                            + " deg / " + v.resolutionCentiDeg() / 100.0 + " deg; scans are decoded as sent");
                }
                startStream();
            }
            case START_STREAM -> {
                if (!((Lms200Replies.ModeSwitch) reply).ok()) {
                    listener.warning("the device refused to start streaming (A0h " + ((Lms200Replies.ModeSwitch) reply)
                            .result() + ")");
                    deviceLost(deviceBaud, "stream refused");
                    return;
                }
                if (lostSinceStreaming) {
                    reconnects++;
                    lostSinceStreaming = false;
                }
                everStreamed = true;
                backoffNanos = settings.reconnectMin().toNanos();
                stallDeadline = now + stallTimeoutNanos();
                statusPollAt = settings.statusInterval().isZero() ? Long.MAX_VALUE
                        : now + settings.statusInterval().toNanos();
                setState(DriverState.STREAMING, "streaming " + settings.variant() + " at "
                        + (linkHasBaud ? linkBaud + " Bd" : "the far side's rate"));
            }
            case STATUS_POLL, STALL_PROBE -> {
                StatusBlock s = (StatusBlock) reply;
                lastStatusBlock = s;
                if (s.defective()) {
                    listener.warning("the device reports itself defective (status block byte C)");
                }
                statusPollAt = settings.statusInterval().isZero() ? Long.MAX_VALUE
                        : now + settings.statusInterval().toNanos();
                if (step == Step.STALL_PROBE) {
                    // The device answers but sends no scans: start the stream again.
                    startStream();
                } else {
                    stallDeadline = now + stallTimeoutNanos();
                }
            }
            case CLOSE_STOP -> startCloseBaud();
            case CLOSE_BAUD -> {
                if (((Lms200Replies.ModeSwitch) reply).ok()) {
                    link.setBaudRate(BaudRate.B9600.bitsPerSecond());
                    linkBaud = BaudRate.B9600.bitsPerSecond();
                }
                finishClose("closed");
            }
            default -> throw new IllegalStateException(step.toString());
        }
    }

    private void onFailure(Step step, String reason) {
        switch (step) {
            case PROBE -> probeFailed(reason);
            case SWITCH_BAUD -> deviceLost(settings.baud(), "switch to " + settings.baud() + ": " + reason);
            case VERIFY -> deviceLost(deviceBaud, "status request: " + reason);
            case READ_TYPE -> {
                listener.warning("no type string (" + reason + "); continuing");
                startReadConfig();
            }
            case READ_CONFIG -> {
                listener.warning("cannot read the configuration (" + reason + "); decoding with measuring mode " + mode);
                startVariant();
            }
            case ENTER_INSTALLATION, WRITE_CONFIG -> {
                listener.warning("configuration not written (" + reason + ")");
                startLeaveInstallation();
            }
            case LEAVE_INSTALLATION, SET_VARIANT, START_STREAM -> deviceLost(deviceBaud, step + ": " + reason);
            case STATUS_POLL, STALL_PROBE -> deviceLost(deviceBaud, "status probe while streaming: " + reason);
            case CLOSE_STOP -> startCloseBaud();
            case CLOSE_BAUD -> finishClose("closed (the device did not confirm 9600 Bd: " + reason + ")");
            default -> throw new IllegalStateException(step.toString());
        }
    }

    private void startReadConfig() {
        setState(DriverState.CONFIGURING, "reading the configuration");
        startExchange(Step.READ_CONFIG, commands.readConfiguration(), Lms200Replies.CONFIGURATION, replyTimeout());
    }

    private void startLeaveInstallation() {
        setState(DriverState.CONFIGURING, "leaving installation mode");
        startExchange(Step.LEAVE_INSTALLATION, commands.valuesOnRequest(), Lms200Replies.MODE_SWITCH,
                modeSwitchTimeout());
    }

    private void startCloseBaud() {
        if (linkHasBaud && linkBaud != BaudRate.B9600.bitsPerSecond()) {
            setState(DriverState.CLOSING, "restoring 9600 Bd");
            startExchange(Step.CLOSE_BAUD, commands.switchBaud(BaudRate.B9600), Lms200Replies.MODE_SWITCH, 1,
                    modeSwitchTimeout());
        } else {
            finishClose("closed");
        }
    }

    private ConfigurationBlock wantedConfiguration(ConfigurationBlock current) {
        ConfigurationBlock wanted = current.withUnit(DistanceUnit.MILLIMETRE);
        if (settings.measuringMode().isPresent()) {
            wanted = wanted.withMeasuringMode(settings.measuringMode().get());
        }
        return wanted;
    }

    /** The device stopped answering while the link is up: look for it again, first at {@code likelyBaud}. */
    private void deviceLost(BaudRate likelyBaud, String reason) {
        lostSinceStreaming = everStreamed;
        if (state == DriverState.STREAMING) {
            linkLosses++;
        }
        listener.warning("device lost: " + reason);
        lastKnownBaud = likelyBaud;
        exchange = null;
        stallDeadline = Long.MAX_VALUE;
        statusPollAt = Long.MAX_VALUE;
        beginDetection();
    }

    private void scheduleReopen(String why) {
        exchange = null;
        stallDeadline = Long.MAX_VALUE;
        statusPollAt = Long.MAX_VALUE;
        waiting = Wait.REOPEN;
        wakeAt = now + backoffNanos;
        setState(DriverState.LINK_DOWN, why + "; retrying in " + backoffNanos / MS + " ms");
        backoffNanos = Math.min(settings.reconnectMax().toNanos(), backoffNanos * 2);
    }

    private void finishClose(String why) {
        exchange = null;
        waiting = Wait.NONE;
        wakeAt = Long.MAX_VALUE;
        if (linkOpen) {
            linkOpen = false;
            link.closeLink();
        }
        setState(DriverState.CLOSED, why);
    }

    private void setState(DriverState s, String d) {
        if (s != state || !d.equals(detail)) {
            state = s;
            detail = d;
            listener.stateChanged(s, d);
        }
    }

    // ---------------------------------------------------------------- timing

    private int wireBaud() {
        if (linkHasBaud) {
            return linkBaud;
        }
        return farSideBaud != null ? farSideBaud.bitsPerSecond() : settings.baud().bitsPerSecond();
    }

    private long wireNanos(int bytes) {
        return BaudRate.wireNanos(bytes, wireBaud());
    }

    /** How long an ACK or reply may hide behind a cut-off frame: about two frames' wire time. */
    private long extensionNanos() {
        return 2 * wireNanos(MAX_FRAME_BYTES) + 2 * parser.interByteTimeoutNanos();
    }

    private long replyTimeout() {
        return settings.replyTimeout().toNanos();
    }

    private long modeSwitchTimeout() {
        return settings.modeSwitchTimeout().toNanos();
    }

    /**
     * How long the stream may be silent before the device is probed: four scan periods by the spec's
     * model (period = ceil(wire time / scan time) * scan time, §19.4), at least 1.5 s.
     */
    long stallTimeoutNanos() {
        ScanVariant v = settings.variant();
        int frameBytes = 2 * v.valueCount() + 10;
        long scanTime = v.rotationsPerScan() * ScanConverter.ROTATION_NANOS;
        long wire = ScanConverter.transferNanos(frameBytes, wireBaud());
        long period = Math.max(1, (wire + scanTime - 1) / scanTime) * scanTime;
        return Math.max(1_500 * MS, 4 * period);
    }
}
