package edu.robotics.bench.devices;

import java.io.IOException;

/**
 * What the benchmark's fake devices share: a {@link DeviceEnd}, the thread that reads what the
 * driver writes and hands it to the device with the time the read returned, and serialised writes
 * (the reading thread answers requests while the benchmark sends data on demand).
 */
abstract class DeviceThread implements AutoCloseable {
    private final DeviceEnd end;
    private final Thread reader;
    private final Object writeLock = new Object();
    private volatile boolean closed;

    DeviceThread(DeviceEnd end, String name) {
        this.end = end;
        this.reader = new Thread(this::serve, name);
        reader.setDaemon(true);
    }

    /** Starts reading; call at the end of the subclass's constructor. */
    final void startReading() {
        reader.start();
    }

    /** Where the driver connects. */
    public final String endpoint() {
        return end.endpoint();
    }

    /** Bytes the driver wrote, read at {@code readNanos}. On the reading thread. */
    abstract void received(byte[] buffer, int length, long readNanos);

    /** No driver is connected (a TCP client went away); on the reading thread. */
    void disconnected() {
    }

    final boolean closed() {
        return closed;
    }

    /** Writes bytes; returns {@code System.nanoTime()} right after the operating system took the last one. */
    final long writeTimed(byte[] data) throws IOException {
        synchronized (writeLock) {
            end.write(data);
            return System.nanoTime();
        }
    }

    /** Writes bytes; a driver that went away (it reconnects) is not an error here. */
    final void write(byte[] data) {
        try {
            writeTimed(data);
        } catch (IOException e) {
            // the driver went away; it reconnects
        }
    }

    /** Writes several byte arrays with no other write between them. */
    final void writeTogether(byte[]... parts) throws IOException {
        synchronized (writeLock) {
            for (byte[] p : parts) {
                end.write(p);
            }
        }
    }

    private void serve() {
        byte[] buf = new byte[1024];
        while (!closed) {
            int n;
            try {
                n = end.read(buf, 50);
            } catch (IOException e) {
                return;
            }
            if (!end.connected()) {
                disconnected();
            }
            if (n > 0) {
                received(buf, n, System.nanoTime());
            }
        }
    }

    /** Stops the device: closes its end and waits for its threads (the reader and {@code others}). */
    final void shutdown(Thread... others) {
        closed = true;
        end.close();
        try {
            reader.join(2000);
            for (Thread t : others) {
                t.join(2000);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
