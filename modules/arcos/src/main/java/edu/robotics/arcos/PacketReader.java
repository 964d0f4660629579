package edu.robotics.arcos;

/**
 * Splits a received byte stream into intact ARCOS packets, resynchronising after corruption: it
 * hunts for {@code FA FB}, rejects impossible COUNT bytes, and on a bad checksum resumes hunting
 * at the byte after the {@code FA} instead of dropping what it has buffered, so the next intact
 * packet is found even if it starts inside the corrupt one. A packet left incomplete for longer
 * than the inter-byte timeout (checked when bytes arrive and on {@link #onTick}, so also when no more
 * come), or at the end of a capture ({@link #finish}), is abandoned the same way: its header byte is
 * junk and the bytes after it are scanned again, so an intact packet behind a truncated header is
 * still delivered. Not thread-safe: one reader thread feeds it.
 *
 * <p>Every byte fed is eventually either part of a delivered packet or counted in
 * {@link #junkBytes()}; {@link #pendingBytes()} holds the undecided rest.
 */
public final class PacketReader {

    /** Receives each intact packet. The array is the reader's buffer: copy what you keep. */
    @FunctionalInterface
    public interface PacketHandler {
        void onPacket(byte[] buffer, int offset, int length);
    }

    /** Told about each rejected packet candidate, for logging (ARIA-style "bad checksum, type 0x32"). */
    @FunctionalInterface
    public interface RejectListener {
        void onBadChecksum(int packetId, int length);
    }

    private final PacketHandler handler;
    private final RejectListener rejects;
    private final long interByteTimeoutNanos;
    private byte[] buf = new byte[4 * ArcosFrame.MAX_PACKET_LENGTH];
    private int start;
    private int end;
    private long lastByteNanos;
    private long packets;
    private long badChecksums;
    private long junkBytes;
    private long timeouts;
    // stream offset of buf[start]: how many bytes were fed before it
    private long startOffset;
    private long packetOffset = -1;

    /** A reader without an inter-byte timeout (for captures, where time means nothing). */
    public PacketReader(PacketHandler handler) {
        this(handler, (id, len) -> { }, 0);
    }

    /**
     * @param handler               receives intact packets
     * @param rejects               told about bad checksums
     * @param interByteTimeoutNanos how long an incomplete packet may wait for its next byte; 0 = forever
     */
    public PacketReader(PacketHandler handler, RejectListener rejects, long interByteTimeoutNanos) {
        this.handler = handler;
        this.rejects = rejects;
        this.interByteTimeoutNanos = interByteTimeoutNanos;
    }

    /** Feeds received bytes; {@code nowNanos} is their arrival time (ignored without a timeout). */
    public void feed(byte[] data, int offset, int length, long nowNanos) {
        if (length <= 0) {
            return;
        }
        onTick(nowNanos); // bytes after a gap cannot complete a packet begun before it
        lastByteNanos = nowNanos;
        int done = 0;
        while (done < length) {
            ensureRoom();
            int n = Math.min(length - done, buf.length - end);
            System.arraycopy(data, offset + done, buf, end, n);
            end += n;
            done += n;
            scan();
        }
    }

    /** Feeds bytes without a time. */
    public void feed(byte[] data, int offset, int length) {
        feed(data, offset, length, lastByteNanos);
    }

    /**
     * Gives up a pending incomplete packet once the line has been silent for longer than the
     * inter-byte timeout (no-op without one), and delivers what its bytes still hold. Call it from the
     * driver's timer: without it an intact packet behind a truncated header would wait for the next byte.
     */
    public void onTick(long nowNanos) {
        if (interByteTimeoutNanos > 0 && end > start && nowNanos - lastByteNanos > interByteTimeoutNanos) {
            timeouts++;
            abandonPending();
        }
    }

    /**
     * End of a capture: the pending bytes are scanned again candidate by candidate, as after a timeout,
     * so intact packets behind a truncated header are delivered; what is left (a truncated last packet)
     * is junk.
     */
    public void finish() {
        abandonPending();
    }

    /** Gives up every pending candidate in turn: its first byte is junk, the rest is scanned again. */
    private void abandonPending() {
        while (end > start) {
            skip(1);
            scan();
        }
    }

    /** Forgets buffered bytes without counting them (a new connection starts). */
    public void reset() {
        startOffset += end - start;
        start = 0;
        end = 0;
    }

    private void ensureRoom() {
        if (end == buf.length) {
            if (start > 0) {
                System.arraycopy(buf, start, buf, 0, end - start);
                end -= start;
                start = 0;
            } else {
                // cannot happen: scan() never leaves more than one packet's worth buffered
                byte[] bigger = new byte[buf.length * 2];
                System.arraycopy(buf, 0, bigger, 0, end);
                buf = bigger;
            }
        }
    }

    private void skip(int n) {
        junkBytes += n;
        start += n;
        startOffset += n;
    }

    private void scan() {
        while (true) {
            int i = start;
            while (i < end && (buf[i] & 0xFF) != ArcosFrame.HEADER_1) {
                i++;
            }
            skip(i - start);
            if (end - start < 2) {
                break;
            }
            if ((buf[start + 1] & 0xFF) != ArcosFrame.HEADER_2) {
                skip(1);
                continue;
            }
            if (end - start < 3) {
                break;
            }
            int count = buf[start + 2] & 0xFF;
            int total = count + 3;
            if (count < ArcosFrame.MIN_COUNT || total > ArcosFrame.MAX_PACKET_LENGTH) {
                skip(1);
                continue;
            }
            if (end - start < total) {
                break;
            }
            int expected = ((buf[start + total - 2] & 0xFF) << 8) | (buf[start + total - 1] & 0xFF);
            if (ArcosFrame.checksum(buf, start + 3, count - 2) == expected) {
                packets++;
                int at = start;
                packetOffset = startOffset;
                start += total;
                startOffset += total;
                handler.onPacket(buf, at, total);
            } else {
                badChecksums++;
                rejects.onBadChecksum(buf[start + 3] & 0xFF, total);
                skip(1);
            }
        }
        if (start == end) {
            start = 0;
            end = 0;
        }
    }

    /**
     * Stream offset of the packet being delivered (bytes fed before its first header byte), valid
     * inside {@link PacketHandler#onPacket}; -1 before the first packet.
     */
    public long packetOffset() {
        return packetOffset;
    }

    /** Intact packets delivered. */
    public long packets() {
        return packets;
    }

    /** Candidates rejected for a bad checksum. */
    public long badChecksums() {
        return badChecksums;
    }

    /** Bytes skipped while hunting for a header (including the header bytes of rejected candidates). */
    public long junkBytes() {
        return junkBytes;
    }

    /** Incomplete packets abandoned after the inter-byte timeout. */
    public long timeouts() {
        return timeouts;
    }

    /** Bytes buffered but not yet decided (the start of an incomplete packet). */
    public int pendingBytes() {
        return end - start;
    }
}
