package edu.robotics.io.driver;

import edu.robotics.framework.testkit.Eventually;
import edu.robotics.io.ByteLink;
import edu.robotics.io.LinkLostException;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * An in-memory {@link ByteLink} for loop tests: the test feeds what the device "sends", the link
 * records every write call, and either side can end it. Reads wait (real time) for bytes, a close, or
 * the timeout; every change is announced to {@link Eventually}.
 */
final class PipeLink implements ByteLink {
    private final String name;
    private final int baud;
    private final ByteArrayOutputStream pending = new ByteArrayOutputStream();
    private final List<byte[]> writes = new ArrayList<>();
    private boolean closed;
    private boolean peerGone;
    private boolean wakeRequested;
    private boolean failWrites;
    private boolean blockWrites;
    private int blockedWrites;

    PipeLink(String name, int baud) {
        this.name = name;
        this.baud = baud;
    }

    /** Bytes from the device. */
    synchronized void send(byte[] bytes) {
        pending.writeBytes(bytes);
        notifyAll();
    }

    /** The device goes away: the next read fails. */
    synchronized void dropPeer() {
        peerGone = true;
        notifyAll();
    }

    synchronized void failWrites() {
        failWrites = true;
    }

    /** Every later write blocks until the link is closed (a wedged adapter). */
    synchronized void blockWrites() {
        blockWrites = true;
    }

    synchronized List<byte[]> writes() {
        return List.copyOf(writes);
    }

    synchronized int blockedWrites() {
        return blockedWrites;
    }

    synchronized boolean isClosed() {
        return closed;
    }

    @Override
    public synchronized int read(byte[] buffer, int offset, int len, Duration timeout) throws IOException {
        long end = System.nanoTime() + timeout.toNanos();
        while (pending.size() == 0 && !closed && !peerGone && !wakeRequested) {
            long left = end - System.nanoTime();
            if (left <= 0) {
                return 0;
            }
            try {
                TimeUnit.NANOSECONDS.timedWait(this, left);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new java.io.InterruptedIOException("interrupted");
            }
        }
        wakeRequested = false;
        if (closed || peerGone) {
            throw new LinkLostException(name + (closed ? " is closed" : ": peer gone"));
        }
        byte[] all = pending.toByteArray();
        int n = Math.min(len, all.length);
        System.arraycopy(all, 0, buffer, offset, n);
        pending.reset();
        pending.write(all, n, all.length - n);
        return n;
    }

    @Override
    public synchronized void wakeReader() {
        wakeRequested = true;
        notifyAll();
    }

    @Override
    public synchronized void write(byte[] data, int offset, int len) throws IOException {
        if (blockWrites && !closed) {
            blockedWrites++;
            Eventually.changed();
        }
        while (blockWrites && !closed) {
            try {
                wait();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IOException("interrupted");
            }
        }
        if (closed || failWrites) {
            throw new LinkLostException(name + ": write failed");
        }
        byte[] b = new byte[len];
        System.arraycopy(data, offset, b, 0, len);
        writes.add(b);
        Eventually.changed();
    }

    @Override
    public boolean hasBaudRate() {
        return baud > 0;
    }

    @Override
    public void setBaudRate(int newBaud) {
        // the tests that need a rate fix it at construction
    }

    @Override
    public int baudRate() {
        return baud;
    }

    @Override
    public synchronized void discardInput() {
        pending.reset();
    }

    @Override
    public String description() {
        return name;
    }

    @Override
    public synchronized void close() {
        closed = true;
        notifyAll();
        Eventually.changed();
    }
}
