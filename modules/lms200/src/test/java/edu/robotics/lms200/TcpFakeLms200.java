package edu.robotics.lms200;

import edu.robotics.framework.testkit.Eventually;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * A minimal LMS200 behind a TCP port, in real time, for tests of the I/O loop and the module over a
 * real socket: it answers the start-up sequence and streams a 361-value scan every 30 ms while
 * streaming. The protocol corner cases are covered by {@link SimulatedLms200} on a manual clock. Its
 * replies are built by {@link SpecFrames} from the spec alone: it needs no vector file.
 */
public final class TcpFakeLms200 implements AutoCloseable {
    private static final int ACK = 0x06;
    private static final int NAK = 0x15;
    private final ServerSocket server;
    private final Thread acceptor;
    private final List<String> received = new CopyOnWriteArrayList<>();
    private final List<Socket> clients = new CopyOnWriteArrayList<>();
    private volatile boolean closed;
    private volatile int connections;

    public TcpFakeLms200() throws IOException {
        server = new ServerSocket(0, 4, InetAddress.getLoopbackAddress());
        acceptor = new Thread(this::acceptLoop, "fake-lms200-accept");
        acceptor.setDaemon(true);
        acceptor.start();
    }

    /** The port string for the driver. */
    public String endpoint() {
        return "tcp://127.0.0.1:" + server.getLocalPort();
    }

    /** Host commands received so far, as hex payloads ("20 25", "31", ...). */
    public List<String> received() {
        return List.copyOf(received);
    }

    /** How many connections were accepted. */
    public int connections() {
        return connections;
    }

    /** Closes the current client connections (the emulator restarting); new ones are accepted. */
    public void dropClients() throws IOException {
        for (Socket s : clients) {
            s.close();
        }
        clients.clear();
    }

    @Override
    public void close() throws IOException {
        closed = true;
        server.close();
        dropClients();
    }

    private void acceptLoop() {
        while (!closed) {
            try {
                Socket s = server.accept();
                s.setTcpNoDelay(true);
                clients.add(s);
                connections++;
                Eventually.changed();
                Thread t = new Thread(() -> serve(s), "fake-lms200-client");
                t.setDaemon(true);
                t.start();
            } catch (IOException e) {
                return;
            }
        }
    }

    private void serve(Socket s) {
        boolean streaming = false;
        long nextScan = 0;
        ByteArrayOutputStream pending = new ByteArrayOutputStream();
        byte[] buf = new byte[1024];
        try (s; InputStream in = s.getInputStream(); OutputStream out = s.getOutputStream()) {
            s.setSoTimeout(5);
            while (!closed) {
                int n;
                try {
                    n = in.read(buf);
                } catch (SocketTimeoutException e) {
                    n = 0;
                }
                if (n < 0) {
                    return;
                }
                pending.write(buf, 0, n);
                byte[] p = pending.toByteArray();
                int used = 0;
                while (p.length - used >= 4 && p[used] == 0x02) {
                    int len = (p[used + 2] & 0xFF) | (p[used + 3] & 0xFF) << 8;
                    if (p.length - used < len + 6) {
                        break;
                    }
                    byte[] frame = Arrays.copyOfRange(p, used, used + len + 6);
                    used += len + 6;
                    byte[] payload = SpecFrames.payloadOf(frame);
                    if (payload == null) {
                        out.write(NAK);
                        out.flush();
                        continue;
                    }
                    streaming = handle(payload, out, streaming);
                    nextScan = System.nanoTime() + 30_000_000L;
                }
                pending.reset();
                pending.write(p, used, p.length - used);
                if (streaming && System.nanoTime() >= nextScan) {
                    out.write(scan());
                    out.flush();
                    nextScan = System.nanoTime() + 30_000_000L;
                }
            }
        } catch (IOException e) {
            // client gone or test over
        }
    }

    private boolean handle(byte[] p, OutputStream out, boolean streaming) throws IOException {
        received.add(SpecFrames.hex(p));
        Eventually.changed();
        out.write(ACK);
        int cmd = p[0] & 0xFF;
        byte[] reply;
        boolean nowStreaming = streaming;
        if (cmd == 0x20) {
            reply = SpecFrames.reply(0xA0, new byte[] {0});
            nowStreaming = (p[1] & 0xFF) == 0x24;
        } else if (cmd == 0x31) {
            reply = SpecFrames.status(new SpecFrames.Status(streaming ? 0x24 : 0x25, 0x00, 180, 50,
                    SpecFrames.baudCode(38400), 1));
        } else if (cmd == 0x3A) {
            reply = SpecFrames.textReply(0xBA, SpecFrames.TYPE);
        } else if (cmd == 0x74) {
            reply = SpecFrames.reply(0xF4, SpecFrames.hex(SpecFrames.DEFAULT_CONFIGURATION));
        } else if (cmd == 0x3B) {
            reply = SpecFrames.reply(0xBB, Arrays.copyOfRange(new byte[] {1, p[1], p[2], p[3], p[4]}, 0, 5));
        } else {
            reply = SpecFrames.reply(0x92, new byte[0]);
        }
        out.write(reply);
        out.flush();
        return nowStreaming;
    }

    private static byte[] scan() {
        return SpecFrames.scan361At1000Mm();
    }
}
