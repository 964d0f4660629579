package edu.robotics.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketException;
import java.net.SocketTimeoutException;
import java.time.Duration;

/**
 * A {@link ByteLink} over a TCP connection (serial-to-TCP bridge, emulator, MobileSim). An open link
 * holds JVM shutdown off (bounded) until its owner closed it (see {@code OpenLinks}).
 *
 * <p>The socket is read by the link's own reader thread ({@link InputPump}), so {@link #read} waits
 * on what it hands over and {@link #wakeReader()} ends that wait at once. (A non-blocking NIO channel
 * with a selector would wake too, but an NIO channel is closed by an interrupt of the thread using
 * it, and the driver loop's thread is interrupted when it is told to stop, just before it writes the
 * robot's STOP: a plain socket's streams are not.)
 */
public final class TcpLink implements ByteLink {
    /** The reader thread's socket timeout: a read this long with nothing looks again (close ends it anyway). */
    private static final int READER_TIMEOUT_MS = 1000;
    private static final Duration READER_EXIT_LIMIT = Duration.ofMillis(200);

    private final Socket socket;
    private final InputStream in;
    private final OutputStream out;
    private final String description;
    private final InputPump input;
    private volatile boolean closed;

    private TcpLink(Socket socket, String description) throws IOException {
        this.socket = socket;
        this.in = socket.getInputStream();
        this.out = socket.getOutputStream();
        this.description = description;
        socket.setSoTimeout(READER_TIMEOUT_MS);
        this.input = new InputPump(description, this::readSocket);
    }

    /** Connects, waiting at most {@code connectTimeout}. */
    public static TcpLink connect(String host, int port, Duration connectTimeout) throws IOException {
        Socket s = new Socket();
        try {
            s.setTcpNoDelay(true);
            s.connect(new InetSocketAddress(host, port), (int) Math.max(1, connectTimeout.toMillis()));
            TcpLink link = new TcpLink(s, "tcp://" + host + ":" + port);
            OpenLinks.opened(link, false);
            link.input.start();
            return link;
        } catch (IOException e) {
            s.close();
            throw e;
        }
    }

    /** The reader thread's read. */
    private int readSocket(byte[] buffer) throws IOException {
        try {
            int n = in.read(buffer, 0, buffer.length);
            if (n < 0) {
                throw new LinkLostException(description + ": peer closed the connection");
            }
            return n;
        } catch (SocketTimeoutException e) {
            return 0;
        } catch (SocketException e) {
            throw closed ? new LinkLostException(description + " is closed")
                    : new LinkLostException(description + ": " + e.getMessage(), e);
        }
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
            throw new LinkLostException(description + " is closed");
        }
        try {
            out.write(data, offset, len);
            out.flush();
        } catch (SocketException e) {
            throw new LinkLostException(description + ": " + e.getMessage(), e);
        }
    }

    @Override
    public boolean hasBaudRate() {
        return false;
    }

    @Override
    public void setBaudRate(int baud) {
        // A TCP stream has no baud rate; the bridge or emulator on the other side owns it.
    }

    @Override
    public int baudRate() {
        return 0;
    }

    /**
     * Drops what the reader thread has read and not handed over. The socket itself holds nothing
     * more: the reader thread takes bytes as they arrive.
     */
    @Override
    public void discardInput() {
        input.discard();
    }

    @Override
    public String description() {
        return description;
    }

    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        input.close();
        try {
            socket.close(); // ends the reader thread's read
        } catch (IOException ignored) {
            // closing a socket that is already broken: nothing left to release
        }
        input.awaitExit(READER_EXIT_LIMIT);
        OpenLinks.closed(this);
    }
}
