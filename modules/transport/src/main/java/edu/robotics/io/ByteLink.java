package edu.robotics.io;

import java.io.IOException;
import java.time.Duration;

/**
 * A bidirectional byte stream to a device: a serial port or a TCP connection (serial-to-TCP
 * bridges, the emulator, MobileSim). Reads time out instead of blocking forever; a vanished peer is
 * reported as {@link LinkLostException}. One reader thread and one writer thread may use a link at
 * the same time; {@link #close()} may be called from any thread and unblocks both, and
 * {@link #wakeReader()} may be called from any thread to end a read early.
 */
public interface ByteLink extends AutoCloseable {

    /**
     * Reads up to {@code len} bytes, waiting at most {@code timeout} for the first one.
     *
     * @return the number of bytes read, 0 when the timeout elapsed with nothing received
     * @throws LinkLostException when the peer disconnected or the device vanished
     */
    int read(byte[] buffer, int offset, int len, Duration timeout) throws IOException;

    /**
     * Makes the read in progress return 0 at once, or, when none is in progress, the next one: so a
     * thread that reads and also has other work (a driver loop with a new command to write) is not
     * held up by a read that waits for the device. Any thread; cheap; a wake-up nobody waits for is
     * kept until the next read. The default does nothing: such a link's reads end at their timeout.
     */
    default void wakeReader() {
    }

    /** Writes all bytes (blocking until the OS accepted them). */
    void write(byte[] data, int offset, int len) throws IOException;

    default void write(byte[] data) throws IOException {
        write(data, 0, data.length);
    }

    /** Whether {@link #setBaudRate} means anything (true for serial ports, false for TCP). */
    boolean hasBaudRate();

    /** Changes the serial baud rate (8N1 kept); a no-op on links without a baud rate. */
    void setBaudRate(int baud) throws IOException;

    /** The current baud rate, or 0 on links without one. */
    int baudRate();

    /** Discards bytes received but not read yet. */
    void discardInput() throws IOException;

    /** What this link is connected to, for logs: {@code "/dev/ttyUSB0 @38400"}, {@code "tcp://localhost:8101"}. */
    String description();

    /** Closes the link; idempotent. */
    @Override
    void close();
}
