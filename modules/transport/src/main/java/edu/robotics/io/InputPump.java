package edu.robotics.io;

import java.io.IOException;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

/**
 * A link's reader thread and the bytes it hands over: the thread blocks in the link's own read
 * (which returns as soon as bytes arrive) and puts what it gets in a ring; {@link #take} waits on the
 * ring with an exact timeout and returns at once when {@link #wake()} is called. This is what lets
 * a driver loop that waits for its device be told it has a command to write, on any link: neither a
 * socket's nor jSerialComm's read can be ended early, and jSerialComm's read timeout counts tenths
 * of a second on Linux. Written here because no library offers an interruptible read on a serial
 * port; the cost is one thread per open link and a hand-over per read.
 *
 * <p>The reader thread only reads the link and fills the ring; everything else (writes, baud
 * changes, the protocol) stays on the caller's thread. Thread-safety: {@link #take} from one thread,
 * {@link #wake} and {@link #discard} from any; {@link #close} once.
 */
final class InputPump {
    /** The link's own read. */
    @FunctionalInterface
    interface Source {
        /**
         * Reads what has arrived, waiting a while (a fixed timeout) for the first byte.
         *
         * @return bytes read, 0 when nothing came
         * @throws IOException when the link is gone; the pump ends and {@link #take} reports it
         */
        int read(byte[] buffer) throws IOException;
    }

    /**
     * The reader threads' own group, under the JVM's top group: a link opened from a module's worker
     * is not a thread the module started (the framework lists and interrupts those), it is the link's.
     */
    private static final ThreadGroup READERS = new ThreadGroup(topGroup(), "link readers");

    /** Bytes held that the caller has not taken; then the reader stops reading (the OS buffers). */
    private static final int RING_BYTES = 64 * 1024;

    private final String name;
    private final Source source;
    private final Thread thread;
    private final byte[] ring = new byte[RING_BYTES];
    /** Orders the reader's reads against discards: a read that returned before a discard is dropped. */
    private final AtomicLong tickets = new AtomicLong();
    // guarded by ring
    private int start;
    private int count;
    private boolean wakeRequested;
    private boolean closed;
    private IOException failure;
    private long discardTicket;

    /** A pump for the link called {@code name} (for the thread's name and messages); not started. */
    InputPump(String name, Source source) {
        this.name = name;
        this.source = source;
        this.thread = new Thread(READERS, this::pump, "link-reader " + name);
        thread.setDaemon(true);
    }

    private static ThreadGroup topGroup() {
        ThreadGroup g = Thread.currentThread().getThreadGroup();
        while (g.getParent() != null) {
            g = g.getParent();
        }
        return g;
    }

    void start() {
        thread.start();
    }

    private void pump() {
        byte[] buf = new byte[4096];
        while (true) {
            int n;
            IOException lost = null;
            try {
                n = source.read(buf);
            } catch (IOException | RuntimeException e) {
                n = -1;
                lost = e instanceof IOException io ? io : new LinkLostException(name + ": " + e, e);
            }
            long ticket = tickets.incrementAndGet();
            synchronized (ring) {
                if (closed) {
                    ring.notifyAll();
                    return;
                }
                if (n < 0) {
                    failure = lost;
                    ring.notifyAll();
                    return;
                }
                if (ticket < discardTicket) {
                    continue; // this read returned before a discard: its bytes go with the rest
                }
                int done = 0;
                while (done < n && !closed) {
                    int room = Math.min(n - done, ring.length - count);
                    if (room == 0) {
                        waitQuietly(100_000_000L);
                        continue;
                    }
                    int at = (start + count) % ring.length;
                    int first = Math.min(room, ring.length - at);
                    System.arraycopy(buf, done, ring, at, first);
                    System.arraycopy(buf, done + first, ring, 0, room - first);
                    count += room;
                    done += room;
                    ring.notifyAll();
                }
            }
        }
    }

    /**
     * Waits on the ring (its lock held). An interrupt ends a caller's wait and stays set; the reader
     * thread ignores interrupts (only {@link #close} ends it, so the link is read until it closes).
     */
    private boolean waitQuietly(long nanos) {
        try {
            TimeUnit.NANOSECONDS.timedWait(ring, nanos);
            return true;
        } catch (InterruptedException e) {
            if (Thread.currentThread() != thread) {
                Thread.currentThread().interrupt();
            }
            return false;
        }
    }

    /**
     * Takes up to {@code len} bytes, waiting at most {@code timeout} for the first; returns 0 at the
     * timeout, after a {@link #wake()}, or when the calling thread is interrupted (its interrupt
     * status stays set). Bytes read before the link failed are taken before the failure is thrown.
     *
     * @throws LinkLostException once the link is closed or the reader found it gone
     */
    int take(byte[] buffer, int offset, int len, Duration timeout) throws IOException {
        long end = System.nanoTime() + timeout.toNanos();
        synchronized (ring) {
            while (count == 0 && failure == null && !wakeRequested && !closed) {
                long left = end - System.nanoTime();
                if (left <= 0 || !waitQuietly(left)) {
                    return 0;
                }
            }
            wakeRequested = false;
            if (count > 0) {
                int n = Math.min(len, count);
                int first = Math.min(n, ring.length - start);
                System.arraycopy(ring, start, buffer, offset, first);
                System.arraycopy(ring, 0, buffer, offset + first, n - first);
                start = (start + n) % ring.length;
                count -= n;
                ring.notifyAll();
                return n;
            }
            if (closed) {
                throw new LinkLostException(name + " is closed");
            }
            if (failure != null) {
                throw failure;
            }
            return 0;
        }
    }

    /** Makes the {@link #take} in progress, or the next one, return at once. */
    void wake() {
        synchronized (ring) {
            wakeRequested = true;
            ring.notifyAll();
        }
    }

    /**
     * Drops every byte read so far and not taken, including a read that returned before this call
     * but was not handed over yet. A read that returns after this call keeps its bytes: they may be
     * the reply to what the caller writes next.
     */
    void discard() {
        synchronized (ring) {
            discardTicket = tickets.incrementAndGet();
            start = 0;
            count = 0;
            ring.notifyAll();
        }
    }

    /** Marks the pump closed: {@link #take} fails from now on and the reader thread ends after its read. */
    void close() {
        synchronized (ring) {
            closed = true;
            ring.notifyAll();
        }
    }

    /** Waits (at most {@code limit}) for the reader thread to have left the link's read; false if it has not. */
    boolean awaitExit(Duration limit) {
        if (Thread.currentThread() == thread) {
            return true;
        }
        try {
            thread.join(Math.max(1, limit.toMillis()));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return !thread.isAlive();
    }
}
