package edu.robotics.bench.devices;

import java.io.IOException;

/**
 * The device's end of a link, as a benchmark's fake device holds it: the driver under test opens
 * {@link #endpoint()} as it would a real device (a TCP address or a serial device path), and the
 * fake reads what the driver wrote and writes what the device would say. One reader thread and any
 * number of writers (writes are serialised by the caller).
 */
public interface DeviceEnd extends AutoCloseable {

    /** What the driver opens: {@code tcp://127.0.0.1:PORT} or {@code /dev/pts/N}. */
    String endpoint();

    /**
     * Reads what the driver wrote, waiting at most {@code timeoutMs} for the first byte.
     *
     * @return bytes read; 0 on timeout or while no driver is connected
     */
    int read(byte[] buffer, int timeoutMs) throws IOException;

    /** Writes bytes to the driver; returns when the operating system has taken the last one. */
    void write(byte[] data) throws IOException;

    /** Whether a driver is connected (always true for a pty: the driver may open it at any time). */
    boolean connected();

    @Override
    void close();
}
