package edu.robotics.io;

import com.fazecast.jSerialComm.SerialPort;
import com.fazecast.jSerialComm.SerialPortInvalidPortException;
import java.io.IOException;
import java.time.Duration;
import java.util.concurrent.locks.LockSupport;
import org.slf4j.LoggerFactory;

/**
 * A {@link ByteLink} over a serial port through jSerialComm, 8N1, no flow control. Works with USB
 * adapters, on-board UARTs, Linux pseudo-terminals and symlinks to them. jSerialComm reports a
 * vanished device as a read of -1 while {@code isOpen()} stays true; that becomes
 * {@link LinkLostException}. At JVM shutdown jSerialComm would close every port at once; open links
 * hold that off (bounded) until their owners have closed them, so drivers can send their last
 * commands (see {@code OpenLinks}).
 *
 * <p>Reads are not jSerialComm's: on Linux it waits in tenths of a second (VTIME), so a 1 ms or
 * 20 ms read timeout returns after 100 ms, and nothing can end a read early. Instead a reader
 * thread of the link's own ({@link InputPump}) blocks in jSerialComm's read, which returns as soon
 * as bytes arrive, and hands them over; {@link #read} waits for them with its exact timeout and
 * returns at once on {@link #wakeReader()}. The reader thread touches only the port's read side;
 * the caller's thread does everything else (writes, baud changes, discards).
 */
public final class SerialLink implements ByteLink {
    private static final long DRAIN_LIMIT_NANOS = 250_000_000L;
    /** A write that makes no progress for this long fails. */
    private static final long WRITE_STALL_NANOS = 1_000_000_000L;
    /** jSerialComm's read timeout on the reader thread: how soon it sees a close (VTIME counts tenths). */
    private static final int READER_TIMEOUT_MS = 100;
    /** How long {@link #close()} waits for the reader thread to leave the port before closing it. */
    private static final Duration READER_EXIT_LIMIT = Duration.ofMillis(200);

    private final SerialPort port;
    private final String path;
    private volatile int baud;
    private volatile boolean closed;

    private final InputPump input;

    private SerialLink(SerialPort port, String path, int baud) {
        this.port = port;
        this.path = path;
        this.baud = baud;
        this.input = new InputPump(path, this::readPort);
    }

    /** Opens a serial device at a baud rate. */
    public static SerialLink open(String path, int baud) throws IOException {
        SerialPort p;
        try {
            p = SerialPort.getCommPort(path);
        } catch (SerialPortInvalidPortException e) {
            throw new IOException("no serial device " + path + ": " + e.getMessage(), e);
        }
        p.setComPortParameters(baud, 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        p.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        p.setComPortTimeouts(SerialPort.TIMEOUT_READ_SEMI_BLOCKING | SerialPort.TIMEOUT_WRITE_BLOCKING,
                READER_TIMEOUT_MS, 0);
        // openPort(0): no safety sleep; we pace ourselves and the device handshake follows anyway
        if (!p.openPort(0)) {
            throw new IOException("cannot open serial device " + path + " (error " + p.getLastErrorCode()
                    + "; missing, busy or no permission: add yourself to the 'dialout' group)");
        }
        SerialLink link = new SerialLink(p, path, baud);
        OpenLinks.opened(link, true);
        link.input.start();
        return link;
    }

    /** The reader thread's read: jSerialComm's, semi-blocking (returns once bytes are there, or at its timeout). */
    private int readPort(byte[] buffer) throws IOException {
        int n = port.readBytes(buffer, buffer.length);
        if (n < 0) {
            throw new LinkLostException(closed ? description() + " is closed"
                    : description() + ": device gone (read returned " + n + ")");
        }
        return n;
    }

    @Override
    public int read(byte[] buffer, int offset, int len, Duration timeout) throws IOException {
        return input.take(buffer, offset, len, timeout);
    }

    @Override
    public void wakeReader() {
        input.wake();
    }

    @Override
    public void write(byte[] data, int offset, int len) throws IOException {
        if (closed) {
            throw new LinkLostException(description() + " is closed");
        }
        int done = 0;
        long lastProgress = System.nanoTime();
        while (done < len) {
            int n = port.writeBytes(data, len - done, offset + done);
            if (n < 0) {
                throw new LinkLostException(description() + ": write failed, device gone");
            }
            if (n == 0) {
                // jSerialComm returns 0 rather than blocking when the device takes nothing (a pty
                // nobody reads, a wedged adapter): wait a little, and give up instead of spinning forever
                if (closed) {
                    throw new LinkLostException(description() + " is closed");
                }
                if (System.nanoTime() - lastProgress > WRITE_STALL_NANOS) {
                    throw new LinkLostException(description() + ": write stalled: the device took no byte for "
                            + WRITE_STALL_NANOS / 1_000_000 + " ms");
                }
                LockSupport.parkNanos(1_000_000L);
                continue;
            }
            done += n;
            lastProgress = System.nanoTime();
        }
    }

    @Override
    public boolean hasBaudRate() {
        return true;
    }

    @Override
    public void setBaudRate(int newBaud) throws IOException {
        if (!port.setBaudRate(newBaud)) {
            throw new IOException(path + ": the serial adapter refused " + newBaud + " Bd");
        }
        baud = newBaud;
    }

    @Override
    public int baudRate() {
        return baud;
    }

    /**
     * Drops what the reader thread read and the caller did not take, and what the OS holds. A read of
     * the reader thread that returns after this call keeps its bytes (they may be the reply to what
     * the caller writes next); one that returned before is dropped.
     */
    @Override
    public void discardInput() {
        input.discard();
        port.flushIOBuffers();
    }

    @Override
    public String description() {
        return path + " @" + baud;
    }

    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        input.close();
        drainOutput();
        // the reader leaves jSerialComm's read within its timeout; closing the port under it could
        // let it read from a descriptor the OS has already given to another file
        input.awaitExit(READER_EXIT_LIMIT);
        port.closePort();
        OpenLinks.closed(this);
    }

    /**
     * Waits, briefly, until the bytes written last have left the output queue: closing the port
     * discards what is still queued, and the last bytes are the ones that matter most (a robot's
     * STOP and CLOSE, a laser's stop-streaming request). Bounded, because a device that reads
     * nothing must not hold a shutdown up.
     */
    private void drainOutput() {
        long deadline = System.nanoTime() + DRAIN_LIMIT_NANOS;
        int queued;
        while ((queued = port.bytesAwaitingWrite()) > 0 && System.nanoTime() < deadline) {
            LockSupport.parkNanos(1_000_000L);
        }
        if (queued > 0) {
            LoggerFactory.getLogger(SerialLink.class).warn("{}: closing with {} bytes not yet sent (the device read"
                    + " nothing for {} ms)", description(), queued, DRAIN_LIMIT_NANOS / 1_000_000);
        }
    }
}
