package edu.robotics.io.driver;

import edu.robotics.framework.testkit.Eventually;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * A protocol for loop tests, sans-IO like the real ones: it asks for the link at start, again right
 * after a loss, and 10 ms (on the clock) after a failed open; it answers each received chunk "PING"
 * with "PONG", throws on "CRASH", writes "BYE" on a close request and ends when "OK" comes back (or at
 * once without a link), and on a wake-up writes what the test left in {@link #toSend} (the way a driver
 * writes a command another thread gave it). Everything the loop tells it is recorded as text and announced to
 * {@link Eventually}.
 */
final class ScriptedProtocol implements LinkProtocol {
    final List<String> events = new CopyOnWriteArrayList<>();
    private final LinkEffects link;
    private final int baud;
    volatile long deadline = Long.MAX_VALUE;
    volatile boolean endWithoutWaitingForOk;
    /** Written at the next wake-up, then cleared; set by the test's thread. */
    volatile String toSend;
    private long retryAt = Long.MAX_VALUE;
    private boolean linkUp;
    private boolean closing;
    private boolean closed;

    ScriptedProtocol(LinkEffects link, int baud) {
        this.link = link;
        this.baud = baud;
    }

    private void record(String event) {
        events.add(event);
        Eventually.changed();
    }

    boolean saw(String event) {
        return events.contains(event);
    }

    long count(String prefix) {
        return events.stream().filter(e -> e.startsWith(prefix)).count();
    }

    @Override
    public void start(long nowNanos) {
        record("start");
        link.openLink(baud);
    }

    @Override
    public void onLinkOpened(String description, boolean hasBaudRate, int baudRate, long nowNanos) {
        linkUp = true;
        record("opened " + description);
        if (closing) {
            closed = true;
        }
    }

    @Override
    public void onLinkOpenFailed(String reason, long nowNanos) {
        record("open failed: " + reason);
        if (closing) {
            closed = true;
        } else {
            retryAt = nowNanos + 10_000_000L;
        }
    }

    @Override
    public void onLinkLost(String reason, long nowNanos) {
        linkUp = false;
        record("lost: " + reason);
        if (closing) {
            closed = true;
        } else {
            link.openLink(baud);
        }
    }

    @Override
    public void onBytes(byte[] data, int offset, int length, long nowNanos) {
        String text = new String(data, offset, length, StandardCharsets.US_ASCII);
        record("bytes " + text);
        if (text.equals("CRASH")) {
            throw new IllegalStateException("scripted crash");
        }
        if (text.equals("PING")) {
            link.write("PONG".getBytes(StandardCharsets.US_ASCII));
        } else if (closing && text.equals("OK")) {
            closed = true;
        }
    }

    @Override
    public void onTick(long nowNanos) {
        if (nowNanos >= retryAt) {
            retryAt = Long.MAX_VALUE;
            link.openLink(baud);
        }
        if (nowNanos >= deadline) {
            deadline = Long.MAX_VALUE;
            record("tick");
        }
    }

    @Override
    public void onWake(long nowNanos) {
        record("wake");
        String s = toSend;
        if (s != null && linkUp) {
            toSend = null;
            link.write(s.getBytes(StandardCharsets.US_ASCII));
        }
    }

    @Override
    public long nextDeadlineNanos() {
        return Math.min(deadline, retryAt);
    }

    @Override
    public void requestClose(long nowNanos) {
        record("close requested");
        closing = true;
        if (!linkUp) {
            closed = true;
            return;
        }
        link.write("BYE".getBytes(StandardCharsets.US_ASCII));
        if (endWithoutWaitingForOk) {
            closed = true;
        }
    }

    @Override
    public boolean isClosed() {
        return closed;
    }
}
