package edu.robotics.arcos;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The client side of one ARCOS connection, as a sans-IO state machine: it is fed received bytes
 * and clock time, and answers with {@link LinkAction}s (bytes to write, baud changes, disconnect)
 * and {@link Events}. No threads, no sleeps, so scripted fake robots can test it on a manual clock.
 *
 * <p>Handshake as ARIA does it: bare SYNC0, SYNC1, SYNC2, each answered within a second or the
 * handshake restarts at SYNC0; a SIP during the sync means the robot is still open from an earlier
 * client, so it sends CLOSE, ignores input for a moment and starts over. The SYNC2 reply names the
 * robot; its subclass selects the {@link RobotParameters} (an unknown one ends the session with a
 * permanent error). Then OPEN, CONFIG (re-sent until the CONFIGpac arrives, or given up after a
 * second), and SONAR on or off. While open it decodes SIPs, CONFIGpacs, ENCODERpacs and IOpacs,
 * skips and counts unknown packet types, and ends the session when SIPs stop arriving.
 *
 * <p>Motors are not this class's business: the owner sends ENABLE and motion commands through
 * {@link #send}. Not thread-safe: the owner serialises calls.
 */
public final class ArcosSession {
    private static final Logger LOG = LoggerFactory.getLogger(ArcosSession.class);
    private static final byte[] SERIAL_WAKE_UP = "WMS2\r".getBytes(StandardCharsets.US_ASCII);

    /** Where the session is. */
    public enum Phase {
        /** Sending SYNC0/1/2 and waiting for the replies. */
        SYNCING,
        /** Closed a stale session; ignoring input before syncing again. */
        DRAINING,
        /** OPEN sent; waiting for the CONFIGpac (SIPs already flow). */
        CONFIGURING,
        /** Fully open: commands may be sent. */
        OPEN,
        /** Ended; a {@link LinkAction.Disconnect} was issued. */
        CLOSED
    }

    /** What the session reports to its owner. All callbacks run inside {@link #received} or {@link #tick}. */
    public interface Events {
        /** The SYNC2 reply named a known robot; SIPs may follow from now on. */
        default void identified(RobotIdentity identity, RobotParameters parameters, long nowNanos) {
        }

        /** The session is open; {@code config} is null if the robot sent no CONFIGpac in time. */
        default void opened(RobotIdentity identity, RobotParameters parameters, ConfigPac config, long nowNanos) {
        }

        default void sip(Sip sip, long nowNanos) {
        }

        /** A CONFIGpac arrived after the session opened. */
        default void config(ConfigPac config, long nowNanos) {
        }

        default void encoder(EncoderPac packet, long nowNanos) {
        }

        default void io(IoPac packet, long nowNanos) {
        }

        /** The session ended; {@code permanent} marks failures a retry will not fix. */
        default void ended(String reason, boolean permanent, long nowNanos) {
        }
    }

    private final SessionSettings settings;
    private final Events events;
    private final String linkName;
    private final PacketReader reader;
    private final List<LinkAction> actions = new ArrayList<>();

    private Phase phase = Phase.SYNCING;
    private long now;
    private int syncStep;
    private long syncDeadline;
    private int noReplies;
    private int syncAttempts;
    private long drainUntil;
    private RobotIdentity identity;
    private RobotParameters parameters;
    private long configDeadline;
    private long nextConfigSend;
    private long lastSipNanos;
    private long sips;
    private long unknownPackets;
    private long malformedPackets;
    private long staleSessionsClosed;
    private long packetsWhileDraining;
    private String endReason;
    private long lastBadChecksumLog = Long.MIN_VALUE;

    /**
     * @param settings timing and options
     * @param events   receives what happens
     * @param linkName the link, for messages ({@code "tcp://localhost:8101"})
     */
    public ArcosSession(SessionSettings settings, Events events, String linkName) {
        this.settings = settings;
        this.events = events;
        this.linkName = linkName;
        this.reader = new PacketReader(this::dispatch, this::badChecksum, settings.interByteTimeout().toNanos());
    }

    private void badChecksum(int id, int length) {
        // a noisy USB link can corrupt many packets a second: warn at most once a second
        if (lastBadChecksumLog == Long.MIN_VALUE || now - lastBadChecksumLog >= 1_000_000_000L) {
            LOG.warn("{}: bad packet, bad checksum (packet type 0x{}, {} bytes; {} so far); resynchronising",
                    linkName, Integer.toHexString(id), length, reader.badChecksums());
            lastBadChecksumLog = now;
        } else {
            LOG.debug("{}: bad checksum, packet type 0x{}", linkName, Integer.toHexString(id));
        }
    }

    /** Begins the handshake. */
    public void start(long nowNanos) {
        now = nowNanos;
        if (settings.serial()) {
            // ARIA's wake-up for old radio modems; the robot skips bytes until FA FB
            actions.add(new LinkAction.Write(SERIAL_WAKE_UP.clone()));
        }
        sendSync(0);
    }

    /** Feeds bytes received from the robot. */
    public void received(byte[] data, int offset, int length, long nowNanos) {
        now = nowNanos;
        reader.feed(data, offset, length, nowNanos);
    }

    /** Advances timers: sync reply timeouts, CONFIG re-sends, the SIP timeout. Call often (every 10-50 ms). */
    public void tick(long nowNanos) {
        now = nowNanos;
        reader.onTick(nowNanos); // a packet behind a truncated one must not wait for more bytes
        switch (phase) {
            case SYNCING -> {
                if (now - syncDeadline >= 0) {
                    syncTimedOut();
                }
            }
            case DRAINING -> {
                if (now - drainUntil >= 0) {
                    phase = Phase.SYNCING;
                    sendSync(0);
                }
            }
            case CONFIGURING -> {
                if (now - configDeadline >= 0) {
                    LOG.info("{}: no CONFIGpac within {} ms; going on with the robot's defaults", linkName,
                            settings.configWait().toMillis());
                    finishOpening(null);
                } else if (now - nextConfigSend >= 0) {
                    write(Commands.config());
                    nextConfigSend = now + settings.configResend().toNanos();
                }
                checkSipTimeout();
            }
            case OPEN -> checkSipTimeout();
            case CLOSED -> {
            }
        }
    }

    /**
     * Queues a command packet. Only while the session is {@link Phase#OPEN}; returns false (and
     * sends nothing) otherwise.
     */
    public boolean send(byte[] packet) {
        if (phase != Phase.OPEN) {
            return false;
        }
        write(packet);
        return true;
    }

    /**
     * Ends the session from the client side. If OPEN was sent, first STOP, ENABLE 0 and CLOSE go out,
     * in that order (the shutdown sequence); then a disconnect without retry.
     */
    public void close(String reason) {
        if (phase == Phase.CLOSED) {
            return;
        }
        if (phase == Phase.OPEN || phase == Phase.CONFIGURING) {
            writeStopSequence();
        }
        end(reason, false, false);
    }

    /** The actions queued since the last call, oldest first. */
    public List<LinkAction> drainActions() {
        if (actions.isEmpty()) {
            return List.of();
        }
        List<LinkAction> out = List.copyOf(actions);
        actions.clear();
        return out;
    }

    private void dispatch(byte[] buf, int off, int len) {
        int id = ArcosFrame.id(buf, off);
        switch (phase) {
            case SYNCING -> handleSyncReply(id, buf, off, len);
            case DRAINING -> packetsWhileDraining++;
            case CONFIGURING, OPEN -> handleOpenPacket(id, buf, off, len);
            case CLOSED -> {
            }
        }
    }

    private void handleSyncReply(int id, byte[] buf, int off, int len) {
        if (id == syncStep) {
            noReplies = 0;
            if (syncStep < 2) {
                sendSync(syncStep + 1);
                return;
            }
            identity = RobotIdentity.decode(buf, off, len);
            parameters = RobotParameters.forSubclass(identity.subclass()).orElse(null);
            if (parameters == null) {
                end("robot " + identity + " on " + linkName + " reports subclass '" + identity.subclass()
                        + "', which this driver has no parameters for (known: "
                        + String.join(", ", RobotParameters.knownSubclasses())
                        + "); it would convert odometry wrongly, so it does not drive it", true, true);
                return;
            }
            LOG.info("{}: connected to robot {}", linkName, identity);
            events.identified(identity, parameters, now);
            write(Commands.open());
            phase = Phase.CONFIGURING;
            lastSipNanos = now;
            write(Commands.config());
            configDeadline = now + settings.configWait().toNanos();
            nextConfigSend = now + settings.configResend().toNanos();
        } else if (Sip.isSipType(id)) {
            staleSessionsClosed++;
            LOG.warn("{}: the robot is still open from an earlier session (SIP during sync): sending CLOSE and"
                    + " syncing again", linkName);
            write(Commands.close());
            phase = Phase.DRAINING;
            drainUntil = now + settings.staleDrain().toNanos();
        } else {
            LOG.debug("{}: reply 0x{} to SYNC{}; restarting the handshake", linkName, Integer.toHexString(id),
                    syncStep);
            sendSync(0);
        }
    }

    private void handleOpenPacket(int id, byte[] buf, int off, int len) {
        try {
            if (Sip.isSipType(id)) {
                Sip sip = Sip.decode(buf, off, len);
                lastSipNanos = now;
                sips++;
                events.sip(sip, now);
            } else if (id == ConfigPac.PACKET_ID) {
                ConfigPac config = ConfigPac.decode(buf, off, len);
                if (phase == Phase.CONFIGURING) {
                    finishOpening(config);
                } else {
                    events.config(config, now);
                }
            } else if (id == EncoderPac.PACKET_ID) {
                events.encoder(EncoderPac.decode(buf, off, len), now);
            } else if (id == IoPac.PACKET_ID) {
                events.io(IoPac.decode(buf, off, len), now);
            } else if (id == 0xFE || id == 0xFF) {
                end("the robot's microcontroller reset (packet type 0x" + Integer.toHexString(id) + ")", true, false);
            } else if (id > 2) {
                unknownPackets++;
                LOG.debug("{}: skipping packet type 0x{} ({} bytes)", linkName, Integer.toHexString(id), len);
            }
            // IDs 0-2 while open are late echoes of the handshake: harmless, ignored
        } catch (MalformedPacketException e) {
            malformedPackets++;
            LOG.warn("{}: {}", linkName, e.getMessage());
        }
    }

    private void finishOpening(ConfigPac config) {
        phase = Phase.OPEN;
        write(Commands.sonar(settings.sonar()));
        events.opened(identity, parameters, config, now);
    }

    private void syncTimedOut() {
        noReplies++;
        if (noReplies >= settings.maxNoReplies()) {
            end("no reply to SYNC" + syncStep + " on " + linkName + " after " + noReplies
                    + " tries (robot off, wrong port" + (settings.serial() ? " or baud rate" : "") + "?)", true, false);
            return;
        }
        if (settings.serial() && noReplies % 2 == 0) {
            // a robot left at another host baud by an earlier HOSTBAUD: close it at every baud
            for (int b : settings.dislodgeBauds()) {
                actions.add(new LinkAction.ChangeBaud(b));
                write(Commands.close());
            }
            actions.add(new LinkAction.ChangeBaud(settings.baud()));
        }
        sendSync(0);
    }

    private void sendSync(int step) {
        syncAttempts++;
        if (syncAttempts > settings.maxSyncAttempts()) {
            end("no complete handshake on " + linkName + " after " + settings.maxSyncAttempts() + " sync packets",
                    true, false);
            return;
        }
        syncStep = step;
        syncDeadline = now + settings.syncReplyTimeout().toNanos();
        write(Commands.sync(step));
    }

    private void checkSipTimeout() {
        if (now - lastSipNanos > settings.sipTimeout().toNanos()) {
            // the link may still carry bytes to the robot even if nothing comes back: stop it first
            writeStopSequence();
            end("no SIP from the robot on " + linkName + " for " + settings.sipTimeout().toMillis() + " ms", true,
                    false);
        }
    }

    private void writeStopSequence() {
        write(Commands.stop());
        write(Commands.enableMotors(false));
        write(Commands.close());
    }

    private void end(String reason, boolean retry, boolean permanent) {
        if (phase == Phase.CLOSED) {
            return;
        }
        phase = Phase.CLOSED;
        endReason = reason;
        actions.add(new LinkAction.Disconnect(reason, retry, permanent));
        events.ended(reason, permanent, now);
    }

    private void write(byte[] packet) {
        actions.add(new LinkAction.Write(packet));
    }

    public Phase phase() {
        return phase;
    }

    /** Whether OPEN was sent and the session has not ended (SIPs flow). */
    public boolean isOpening() {
        return phase == Phase.CONFIGURING || phase == Phase.OPEN;
    }

    /** The robot that answered SYNC2, or null before. */
    public RobotIdentity identity() {
        return identity;
    }

    /** The parameters chosen by subclass, or null before SYNC2. */
    public RobotParameters parameters() {
        return parameters;
    }

    /** Why the session ended, or null while it runs. */
    public String endReason() {
        return endReason;
    }

    public long sips() {
        return sips;
    }

    /** Intact packets received. */
    public long packets() {
        return reader.packets();
    }

    public long badChecksums() {
        return reader.badChecksums();
    }

    public long junkBytes() {
        return reader.junkBytes();
    }

    /** Packets of types this driver does not handle, skipped. */
    public long unknownPackets() {
        return unknownPackets;
    }

    /** Intact packets whose contents did not fit their type. */
    public long malformedPackets() {
        return malformedPackets;
    }

    /** Times a session left open by an earlier client was closed during the sync. */
    public long staleSessionsClosed() {
        return staleSessionsClosed;
    }

    /** Packets ignored while draining after a stale-session CLOSE. */
    public long packetsWhileDraining() {
        return packetsWhileDraining;
    }
}
