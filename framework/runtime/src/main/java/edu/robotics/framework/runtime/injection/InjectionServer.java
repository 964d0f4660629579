package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.Workers;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.loading.ApiOnlyClassLoader;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.net.Inet6Address;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.UnknownHostException;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Set;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.Semaphore;
import java.util.stream.Stream;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The transport of run-time module injection (off unless {@code injection.port} is set): the
 * listening socket, at most {@link #MAX_CONNECTIONS} connections served at once on framework-owned
 * worker threads (one more is told {@code busy}), and for each connection the framing of
 * docs/injection.md with its deadlines: every request must arrive within the read timeout, an
 * upload within the read timeout plus one second per 64 KiB. What is said over a connection —
 * authentication with the shared secret, the operations, refusals — is the {@link InjectionProtocol}'s.
 */
public final class InjectionServer {
    /** Connections served at once; one more is told {@code busy} and closed. */
    public static final int MAX_CONNECTIONS = 4;
    /** Uploads get, beyond the read timeout, one second per this many bytes. */
    public static final int MIN_UPLOAD_BYTES_PER_SECOND = 64 * 1024;

    private static final Logger LOG = LoggerFactory.getLogger("robot.injection");

    private final InjectionConfig config;
    private final InjectionProtocol protocol;
    private final Workers workers;
    private final ServerSocket listener;
    private final Path uploads;
    private final Semaphore slots = new Semaphore(MAX_CONNECTIONS);
    private final BlockingQueue<Socket> pending = new LinkedBlockingQueue<>();
    private final Set<Socket> open = ConcurrentHashMap.newKeySet();
    private final List<Workers.WorkerHandle> threads = new ArrayList<>();
    private volatile boolean stopping;

    private InjectionServer(InjectionConfig config, InjectionProtocol protocol, Workers workers, ServerSocket listener,
                            Path uploads) {
        this.config = config;
        this.protocol = protocol;
        this.workers = workers;
        this.listener = listener;
        this.uploads = uploads;
    }

    /**
     * Checks the settings, reads the token and binds the port, without accepting yet, so a
     * misconfiguration stops the system before any module is configured.
     *
     * @param api     the parent class loader of injected jars (the framework API only)
     * @param workers framework-owned threads for the server (stopped by {@link #stop})
     */
    public static InjectionServer open(InjectionConfig config, RobotSystem system, ApiOnlyClassLoader api,
                                       Workers workers) throws InjectionSetupException {
        if (!config.enabled()) {
            throw new IllegalArgumentException("injection.port is not set: there is no server to open");
        }
        int port = config.port().getAsInt();
        if (config.tokenFile().isEmpty()) {
            throw new InjectionSetupException("injection.port=" + port + " (" + config.portOrigin() + ") needs"
                    + " injection.token_file=...: the injection server refuses to run without a shared secret"
                    + " (a file holding a long random token, readable only by the robot's user)");
        }
        Path tokenFile = config.tokenFile().get();
        SharedSecret secret;
        try {
            secret = SharedSecret.of(SharedSecret.readToken(tokenFile));
        } catch (IOException e) {
            throw new InjectionSetupException("injection.token_file=" + tokenFile + ": " + e.getMessage(), e);
        }
        SharedSecret.tooOpen(tokenFile).ifPresent(perms -> LOG.warn("injection.token_file {} is readable by group or"
                + " others ({}): whoever can read it can load code into this robot; chmod 600 {}", tokenFile, perms,
                tokenFile));
        if (secret.length() < SharedSecret.RECOMMENDED_MIN_CHARS) {
            LOG.warn("the injection token in {} is only {} characters: use at least {} random ones", tokenFile,
                    secret.length(), SharedSecret.RECOMMENDED_MIN_CHARS);
        }
        InetAddress address;
        try {
            address = InetAddress.getByName(config.bind());
        } catch (UnknownHostException e) {
            throw new InjectionSetupException(config.bindOrigin() + ": injection.bind=" + config.bind() + ": no such"
                    + " address: the name does not resolve (" + e.getMessage() + ")", e);
        }
        ServerSocket listener;
        try {
            listener = new ServerSocket();
            listener.setReuseAddress(true);
            listener.bind(new InetSocketAddress(address, port), 16);
        } catch (IOException e) {
            throw new InjectionSetupException("injection.port=" + port + ": cannot listen on " + config.bind() + ":"
                    + port + ": " + e.getMessage(), e);
        }
        Path uploads;
        try {
            uploads = FileSystems.getDefault().supportedFileAttributeViews().contains("posix")
                    ? Files.createTempDirectory("robot-injection-",
                            PosixFilePermissions.asFileAttribute(PosixFilePermissions.fromString("rwx------")))
                    : Files.createTempDirectory("robot-injection-");
        } catch (IOException e) {
            closeQuietly(listener);
            throw new InjectionSetupException("cannot create a private directory for uploaded jars: " + e.getMessage(), e);
        }
        if (!address.isLoopbackAddress()) {
            LOG.warn("the injection server listens on {} beyond this machine: the protocol is not encrypted, so the"
                    + " token and the modules cross the network in clear; prefer injection.bind=127.0.0.1 and an SSH"
                    + " tunnel (docs/injection.md)", config.bind());
        }
        InjectionProtocol protocol = new InjectionProtocol(system, secret, config.maxUploadBytes(), api, uploads);
        return new InjectionServer(config, protocol, workers, listener, uploads);
    }

    /** Starts accepting connections. */
    public void start() {
        threads.add(workers.start("accept", this::acceptLoop));
        for (int i = 1; i <= MAX_CONNECTIONS; i++) {
            threads.add(workers.start("connection " + i, this::serveLoop));
        }
        LOG.info("injection server listening on {} (at most {} connections, uploads up to {} bytes, read timeout {} ms)",
                describe(address()), MAX_CONNECTIONS, config.maxUploadBytes(), config.readTimeout().toMillis());
    }

    /** The address the server listens on (with the actual port when {@code injection.port=0}). */
    public InetSocketAddress address() {
        return (InetSocketAddress) listener.getLocalSocketAddress();
    }

    /**
     * Stops accepting, drops every connection and stops the server's threads, within {@code bound}.
     * A change in progress finishes first (the system refuses new ones once it is stopping).
     */
    public void stop(Duration bound) {
        stopping = true;
        long deadline = System.nanoTime() + bound.toNanos();
        closeQuietly(listener);
        for (Socket s : open) {
            closeQuietly(s);
        }
        for (Workers.WorkerHandle h : threads) {
            long left = Math.max(1_000_000, deadline - System.nanoTime());
            if (!h.stop(Duration.ofNanos(left))) {
                LOG.warn("an injection server thread did not stop within {} ms", bound.toMillis());
            }
        }
        threads.clear();
        for (Socket s; (s = pending.poll()) != null; ) {
            closeQuietly(s);
        }
        for (Socket s : open) {
            closeQuietly(s);
        }
        LOG.info("injection server stopped");
    }

    /** Deletes what is left of the upload directory; call after the injected modules are closed. */
    public void close() {
        try (Stream<Path> files = Files.walk(uploads)) {
            for (Path p : (Iterable<Path>) files.sorted(Comparator.reverseOrder())::iterator) {
                Files.deleteIfExists(p);
            }
        } catch (IOException e) {
            LOG.warn("could not delete the upload directory {}: {}", uploads, e.toString());
        }
    }

    // ---- threads ------------------------------------------------------------------------------------

    private void acceptLoop(Workers.WorkerControl control) throws IOException {
        while (!control.stopRequested() && !stopping) {
            Socket s;
            try {
                s = listener.accept();
            } catch (IOException e) {
                if (stopping || control.stopRequested()) {
                    return;
                }
                throw e;
            }
            if (stopping) {
                closeQuietly(s);
                return;
            }
            if (!slots.tryAcquire()) {
                refuseBusy(s);
                continue;
            }
            open.add(s);
            pending.add(s);
        }
    }

    private void refuseBusy(Socket s) {
        String peer = peerOf(s);
        LOG.warn("{}: refused: all {} connection slots are in use", peer, MAX_CONNECTIONS);
        // a fresh socket's send buffer takes this small reply without blocking the accept thread
        try {
            Frames.write(s.getOutputStream(), InjectionProtocol.error(ErrorCode.BUSY, "the injection server is serving "
                    + MAX_CONNECTIONS + " connections already; try again shortly"));
        } catch (IOException ignored) {
            // the peer is gone already
        } finally {
            closeQuietly(s);
        }
    }

    private void serveLoop(Workers.WorkerControl control) throws InterruptedException {
        while (!control.stopRequested() && !stopping) {
            Socket s = pending.take();
            try {
                protocol.converse(new Connection(s));
            } catch (IOException e) {
                if (!stopping) {
                    LOG.info("{}: connection lost before hello: {}", peerOf(s), e.toString());
                }
            } finally {
                open.remove(s);
                closeQuietly(s);
                slots.release();
            }
        }
    }

    // ---- one connection -------------------------------------------------------------------------------

    /** One client connection: framing over the socket, with the request and upload deadlines. */
    private final class Connection implements InjectionProtocol.Exchange {
        private final String peer;
        private final Frames.Reader reader;
        private final OutputStream out;

        Connection(Socket socket) throws IOException {
            this.peer = peerOf(socket);
            socket.setTcpNoDelay(true);
            this.reader = new Frames.Reader(socket, Frames.MAX_REQUEST_HEADER_BYTES);
            this.out = new BufferedOutputStream(socket.getOutputStream());
        }

        @Override
        public String peer() {
            return peer;
        }

        @Override
        public Header request() throws ProtocolException, IOException {
            // the deadline covers the whole request, whatever the pace of its bytes
            return reader.header(System.nanoTime() + config.readTimeout().toNanos());
        }

        @Override
        public void reply(Header reply) throws IOException {
            Frames.write(out, reply);
        }

        @Override
        public byte[] upload(int size) throws ProtocolException, IOException {
            long allowance = config.readTimeout().toNanos() + size * 1_000_000_000L / MIN_UPLOAD_BYTES_PER_SECOND;
            return reader.upload(size, System.nanoTime() + allowance);
        }

        @Override
        public boolean closing() {
            return stopping;
        }
    }

    private static String peerOf(Socket s) {
        return describe(new InetSocketAddress(s.getInetAddress(), s.getPort()));
    }

    private static String describe(InetSocketAddress a) {
        String host = a.getAddress() == null ? a.getHostString() : a.getAddress().getHostAddress();
        return (a.getAddress() instanceof Inet6Address ? "[" + host + "]" : host) + ":" + a.getPort();
    }

    private static void closeQuietly(AutoCloseable c) {
        try {
            c.close();
        } catch (Exception ignored) {
            // closing to release; nothing to do about a failure
        }
    }
}
