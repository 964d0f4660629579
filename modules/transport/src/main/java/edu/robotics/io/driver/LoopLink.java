package edu.robotics.io.driver;

import edu.robotics.framework.Clock;
import edu.robotics.io.ByteLink;
import java.io.IOException;
import java.util.concurrent.locks.LockSupport;
import org.slf4j.Logger;

/**
 * The link a {@link DriverLoop} owns, and the protocol's {@link LinkEffects} carried out on it: an
 * open request is kept for the loop to carry out after the protocol method returns, and an I/O
 * failure is kept as the pending loss the loop reports next. Loop thread only, except
 * {@link #current()}, {@link #abort()} and {@link #writingForNanos()}.
 */
final class LoopLink implements LinkEffects {
    private final String device;
    private final Logger log;
    private final DriverLoop.LinkOpener opener;
    private final int pacedFromBaud;
    private final long pausePerByteNanos;

    private volatile ByteLink link;
    /** {@link System#nanoTime()} when the write in progress began, or {@link Long#MIN_VALUE}. */
    private volatile long writingSince = Long.MIN_VALUE;
    private boolean openRequested;
    private int openBaud;
    private IOException pendingLoss;

    LoopLink(String device, Logger log, DriverLoop.LinkOpener opener, int pacedFromBaud, long pausePerByteNanos) {
        this.device = device;
        this.log = log;
        this.opener = opener;
        this.pacedFromBaud = pacedFromBaud;
        this.pausePerByteNanos = pausePerByteNanos;
    }

    /** The open link, or null; any thread. */
    ByteLink current() {
        return link;
    }

    /** How long the loop thread has been inside one write (real time), or 0 when it is not writing; any thread. */
    long writingForNanos() {
        long since = writingSince;
        return since == Long.MIN_VALUE ? 0 : System.nanoTime() - since;
    }

    /** Closes the link from any thread, leaving it to the loop to find out; whether one was open. */
    boolean abort() {
        ByteLink l = link;
        if (l != null) {
            l.close();
            return true;
        }
        return false;
    }

    /** A fresh start for a new run of the loop. */
    void reset() {
        openRequested = false;
        pendingLoss = null;
    }

    /** Whether the protocol asked for the link since the last call. */
    boolean takeOpenRequest() {
        boolean r = openRequested;
        openRequested = false;
        return r;
    }

    /** The failure to report, if any, now taken. */
    IOException takeLoss() {
        IOException e = pendingLoss;
        pendingLoss = null;
        return e;
    }

    /** A read failed: reported next. */
    void lost(IOException e) {
        pendingLoss = e;
    }

    boolean lossPending() {
        return pendingLoss != null;
    }

    /** Opens the link asked for; tells the protocol how that went, at the clock time it is over. */
    void open(LinkProtocol p, Clock clock) {
        ByteLink l;
        try {
            l = opener.open(openBaud);
        } catch (IOException | RuntimeException e) {
            p.onLinkOpenFailed(String.valueOf(e.getMessage()), clock.nanos());
            return;
        }
        link = l;
        log.info("{} link open: {}", device, l.description());
        p.onLinkOpened(l.description(), l.hasBaudRate(), l.baudRate(), clock.nanos());
    }

    @Override
    public void openLink(int baud) {
        closeLink();
        openBaud = baud;
        openRequested = true;
    }

    @Override
    public void closeLink() {
        ByteLink l = link;
        if (l != null) {
            link = null;
            l.close();
        }
    }

    @Override
    public void write(byte[] bytes) {
        ByteLink l = link;
        if (l == null || pendingLoss != null) {
            return;
        }
        writingSince = System.nanoTime();
        try {
            if (pausePerByteNanos > 0 && l.hasBaudRate() && l.baudRate() >= pacedFromBaud) {
                for (int i = 0; i < bytes.length; i++) {
                    l.write(bytes, i, 1);
                    LockSupport.parkNanos(pausePerByteNanos);
                }
            } else {
                l.write(bytes, 0, bytes.length);
            }
        } catch (IOException e) {
            pendingLoss = e;
        } finally {
            writingSince = Long.MIN_VALUE;
        }
    }

    @Override
    public boolean setBaudRate(int baud) {
        ByteLink l = link;
        if (l == null) {
            return false;
        }
        try {
            l.setBaudRate(baud);
            return true;
        } catch (IOException e) {
            log.warn("{}: {}", device, e.getMessage());
            return false;
        }
    }

    @Override
    public void discardInput() {
        ByteLink l = link;
        if (l == null) {
            return;
        }
        try {
            l.discardInput();
        } catch (IOException e) {
            pendingLoss = e;
        }
    }
}
