package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketException;
import java.net.SocketTimeoutException;
import java.time.Duration;

/**
 * A hand-driven client for the bad-input tests: sends whatever bytes a test wants and reads the
 * server's replies, with deadlines so a test never hangs.
 */
final class RawClient implements AutoCloseable {
    private static final Duration WAIT = Duration.ofSeconds(20);

    final Socket socket;
    private final OutputStream out;
    private final Frames.Reader reader;

    private RawClient(Socket socket) throws IOException {
        this.socket = socket;
        this.out = socket.getOutputStream();
        this.reader = new Frames.Reader(socket, Frames.MAX_REPLY_HEADER_BYTES);
    }

    static RawClient connect(InetSocketAddress address) throws IOException {
        Socket s = new Socket();
        s.connect(address, 5_000);
        return new RawClient(s);
    }

    /** Connects and authenticates with the right token. */
    static RawClient authenticated(InetSocketAddress address) throws Exception {
        RawClient c = connect(address);
        c.send(Header.builder().add("op", "hello").add("protocol", "1").add("token", LiveSystem.TOKEN).build());
        assertThat(c.reply().first("status")).contains("OK");
        return c;
    }

    void send(Header h) throws IOException {
        Frames.write(out, h);
    }

    void send(byte[] bytes) throws IOException {
        out.write(bytes);
        out.flush();
    }

    Header reply() throws Exception {
        Header h = reader.header(System.nanoTime() + WAIT.toNanos());
        if (h == null) {
            fail("the server closed the connection without a reply");
        }
        return h;
    }

    /** Reads a reply and checks it is an ERROR with this code whose message contains {@code fragment}. */
    Header expectError(ErrorCode code, String fragment) throws Exception {
        Header h = reply();
        assertThat(h.first("status")).as("status of %s", h).contains("ERROR");
        assertThat(h.first("code")).as("code of %s", h).contains(code.wire());
        assertThat(h.first("message").orElse("")).contains(fragment);
        return h;
    }

    /** Checks the server has closed the connection (end of stream or reset within the wait). */
    void expectClosed() throws IOException {
        socket.setSoTimeout((int) WAIT.toMillis());
        InputStream in = socket.getInputStream();
        try {
            assertThat(in.read()).as("end of stream").isEqualTo(-1);
        } catch (SocketTimeoutException e) {
            fail("the server kept the connection open");
        } catch (SocketException e) {
            // a reset is a close too
        }
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
