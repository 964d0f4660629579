package edu.robotics.bench.devices;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.SocketTimeoutException;

/**
 * A device behind a loopback TCP port (as a serial-to-TCP bridge or the emulator offers one): one
 * driver connection at a time; a new connection replaces the old one. Nagle is off on both ends'
 * behalf (the fake sets TCP_NODELAY), so a write leaves at once.
 */
public final class TcpDeviceEnd implements DeviceEnd {
    private final ServerSocket server;
    private volatile Socket client;
    private volatile InputStream in;
    private volatile OutputStream out;

    public TcpDeviceEnd() throws IOException {
        server = new ServerSocket(0, 4, InetAddress.getLoopbackAddress());
    }

    @Override
    public String endpoint() {
        return "tcp://127.0.0.1:" + server.getLocalPort();
    }

    @Override
    public int read(byte[] buffer, int timeoutMs) throws IOException {
        if (client == null && !accept(timeoutMs)) {
            return 0;
        }
        Socket s = client;
        try {
            s.setSoTimeout(Math.max(1, timeoutMs));
            int n = in.read(buffer);
            if (n < 0) {
                drop();
                return 0;
            }
            return n;
        } catch (SocketTimeoutException e) {
            return 0;
        } catch (IOException e) {
            if (server.isClosed()) {
                throw e;
            }
            drop();
            return 0;
        }
    }

    private boolean accept(int timeoutMs) throws IOException {
        server.setSoTimeout(Math.max(1, timeoutMs));
        try {
            Socket s = server.accept();
            s.setTcpNoDelay(true);
            in = s.getInputStream();
            out = s.getOutputStream();
            client = s;
            return true;
        } catch (SocketTimeoutException e) {
            return false;
        }
    }

    private void drop() {
        Socket s = client;
        client = null;
        if (s != null) {
            try {
                s.close();
            } catch (IOException e) {
                // already gone
            }
        }
    }

    @Override
    public void write(byte[] data) throws IOException {
        OutputStream o = out;
        if (client == null || o == null) {
            throw new IOException("no driver connected to " + endpoint());
        }
        o.write(data);
        o.flush();
    }

    @Override
    public boolean connected() {
        return client != null;
    }

    @Override
    public void close() {
        drop();
        try {
            server.close();
        } catch (IOException e) {
            // closing anyway
        }
    }
}
