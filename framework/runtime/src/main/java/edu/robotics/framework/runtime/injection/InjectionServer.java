package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.Workers;
import edu.robotics.framework.runtime.ModuleChangeException;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.ModuleView;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.loading.ApiOnlyClassLoader;
import edu.robotics.framework.runtime.loading.InjectedJar;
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
import java.util.concurrent.locks.ReentrantLock;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The network interface for run-time module injection (off unless {@code injection.port} is set):
 * lists the modules of the running system and injects, removes and replaces sensors and advisers
 * sent as jar bytes, over the protocol of docs/injection.md. Every connection must first present
 * the shared secret; requests must arrive within a deadline; uploads are bounded and the bound is
 * checked before a byte of the upload is read; at most {@link #MAX_CONNECTIONS} connections are
 * served at once, on framework-owned worker threads; changes to the system are serialised. Every
 * operation is logged with the peer's address.
 */
public final class InjectionServer {
    /** Connections served at once; one more is told {@code busy} and closed. */
    public static final int MAX_CONNECTIONS = 4;
    /** The protocol version this server speaks. */
    public static final String PROTOCOL = "1";
    /** Uploads get, beyond the read timeout, one second per this many bytes. */
    public static final int MIN_UPLOAD_BYTES_PER_SECOND = 64 * 1024;

    private static final Logger LOG = LoggerFactory.getLogger("robot.injection");
    private static final Pattern CLASS_NAME = Pattern.compile("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*");
    /** What an op may look like before it is echoed in a log line or a reply. */
    private static final Pattern OP = Pattern.compile("[a-z_]{1,32}");
    private static final Pattern MODULE_NAME = Pattern.compile("[A-Za-z0-9_$.#-]{1,100}");
    private static final Set<String> HELLO_FIELDS = Set.of("op", "protocol", "token");
    private static final Set<String> LIST_FIELDS = Set.of("op");
    private static final Set<String> INJECT_FIELDS = Set.of("op", "type", "class", "name", "param", "jar_bytes");
    private static final Set<String> REMOVE_FIELDS = Set.of("op", "name");
    private static final Set<String> REPLACE_FIELDS = Set.of("op", "type", "class", "name", "param", "jar_bytes");
    private static final Set<String> REPEATABLE = Set.of("param");

    private final InjectionConfig config;
    private final SharedSecret secret;
    private final RobotSystem system;
    private final ApiOnlyClassLoader api;
    private final Workers workers;
    private final ServerSocket listener;
    private final Path uploads;
    private final Semaphore slots = new Semaphore(MAX_CONNECTIONS);
    private final BlockingQueue<Socket> pending = new LinkedBlockingQueue<>();
    private final Set<Socket> open = ConcurrentHashMap.newKeySet();
    /** Held while a jar is loaded and applied: module changes happen one at a time. */
    private final ReentrantLock changes = new ReentrantLock();
    private final List<Workers.WorkerHandle> threads = new ArrayList<>();
    private volatile boolean stopping;

    private InjectionServer(InjectionConfig config, SharedSecret secret, RobotSystem system, ApiOnlyClassLoader api,
                            Workers workers, ServerSocket listener, Path uploads) {
        this.config = config;
        this.secret = secret;
        this.system = system;
        this.api = api;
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
            throw new InjectionSetupException("injection.bind=" + config.bind() + ": unknown address", e);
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
        return new InjectionServer(config, secret, system, api, workers, listener, uploads);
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
        String peer = peer(s);
        LOG.warn("{}: refused: all {} connection slots are in use", peer, MAX_CONNECTIONS);
        // a fresh socket's send buffer takes this small reply without blocking the accept thread
        try {
            Frames.write(s.getOutputStream(), error(ErrorCode.BUSY, "the injection server is serving "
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
                new Session(s).run();
            } finally {
                open.remove(s);
                closeQuietly(s);
                slots.release();
            }
        }
    }

    // ---- one connection -------------------------------------------------------------------------------

    /** One client connection: authentication, then requests until the client closes or a fatal error. */
    private final class Session {
        private final Socket socket;
        private final String peer;
        private Frames.Reader reader;
        private OutputStream out;

        Session(Socket socket) {
            this.socket = socket;
            this.peer = peer(socket);
        }

        void run() {
            String op = "hello";
            try {
                socket.setTcpNoDelay(true);
                reader = new Frames.Reader(socket, Frames.MAX_REQUEST_HEADER_BYTES);
                out = new BufferedOutputStream(socket.getOutputStream());
                if (!authenticate()) {
                    return;
                }
                while (!stopping) {
                    op = "request";
                    Header request = reader.header(requestDeadline());
                    if (request == null) {
                        LOG.debug("{}: closed the connection", peer);
                        return;
                    }
                    op = request.first("op").map(o -> OP.matcher(o).matches() ? o : "(malformed op)").orElse("(no op)");
                    try {
                        Frames.write(out, dispatch(op, request));
                    } catch (ProtocolException e) {
                        refuse(op, e, e.code().fatal());
                        if (e.code().fatal()) {
                            return;
                        }
                    }
                }
            } catch (ProtocolException e) {
                refuse(op, e, true);
            } catch (IOException e) {
                if (!stopping) {
                    LOG.info("{}: connection lost during {}: {}", peer, op, e.toString());
                }
            } catch (RuntimeException e) {
                LOG.error("{}: internal error during {}: {}", peer, op, e.toString(), e);
                replyQuietly(error(ErrorCode.INTERNAL, "internal error: " + e));
            }
        }

        private boolean authenticate() throws IOException {
            Header hello;
            try {
                hello = reader.header(requestDeadline());
                if (hello == null) {
                    LOG.info("{}: closed the connection before authenticating", peer);
                    return false;
                }
                if (!hello.first("op").orElse("").equals("hello")) {
                    throw new ProtocolException(ErrorCode.UNAUTHORIZED, "authenticate first: the first request must be"
                            + " op=hello with protocol=" + PROTOCOL + " and token=<the token>");
                }
                expect("hello", hello, HELLO_FIELDS);
                String protocol = hello.first("protocol").orElseThrow(() -> new ProtocolException(
                        ErrorCode.BAD_REQUEST, "op=hello needs protocol=" + PROTOCOL));
                if (!protocol.equals(PROTOCOL)) {
                    throw new ProtocolException(ErrorCode.UNSUPPORTED_PROTOCOL, "this server speaks protocol "
                            + PROTOCOL + ", not " + protocol);
                }
                String token = hello.first("token").orElseThrow(() -> new ProtocolException(ErrorCode.UNAUTHORIZED,
                        "no token: op=hello needs token=<the contents of the token file>"));
                if (!secret.matches(token)) {
                    throw new ProtocolException(ErrorCode.UNAUTHORIZED, "wrong token");
                }
            } catch (ProtocolException e) {
                // before authentication nothing more is read from this peer, whatever the error
                refuse("hello", e, true);
                return false;
            }
            Frames.write(out, ok().add("server", "robot-injection").add("protocol", PROTOCOL)
                    .add("max_upload_bytes", config.maxUploadBytes()).build());
            LOG.info("{}: authenticated", peer);
            return true;
        }

        private Header dispatch(String op, Header request) throws ProtocolException, IOException {
            return switch (op) {
                case "list" -> list(request);
                case "inject" -> inject(request);
                case "remove" -> remove(request);
                case "replace" -> replace(request);
                case "hello" -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "already authenticated");
                case "(no op)" -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "the request has no op=...");
                case "(malformed op)" -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "op= must be a lower-case"
                        + " word: list, inject, remove or replace");
                default -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "unknown operation op=" + op
                        + ": expected list, inject, remove or replace");
            };
        }

        private Header list(Header request) throws ProtocolException {
            expect("list", request, LIST_FIELDS);
            List<ModuleView> modules = system.modules();
            LOG.info("{}: list: {} modules", peer, modules.size());
            return ModuleListing.write(ok(), modules).build();
        }

        private Header inject(Header request) throws ProtocolException, IOException {
            expect("inject", request, INJECT_FIELDS);
            ModuleType type = injectableType(request);
            String className = className(request);
            String name = request.first("name").isPresent() ? moduleName(request) : simpleName(className);
            List<String[]> params = params(request);
            int size = uploadSize(request);
            requireRunning();
            if (system.module(name).isPresent()) {
                throw new ProtocolException(ErrorCode.REFUSED, "a module named " + name + " is already running;"
                        + " use replace, or give the new one another name");
            }
            byte[] jar = receive(size);
            changes.lock();
            try {
                ModuleSpec spec = load(jar, className, type, name);
                ModuleView view;
                try {
                    view = system.inject(spec, lines(spec, params));
                } catch (ModuleChangeException | RuntimeException | LinkageError e) {
                    closePlugin(spec);
                    throw refused(e);
                }
                LOG.info("{}: inject {} ({} {}, {} bytes): OK, {}", peer, name, type.configName(), className, size,
                        view.state());
                return ModuleListing.write(ok().add("message", "module " + name + " injected"), List.of(view)).build();
            } finally {
                changes.unlock();
            }
        }

        private Header remove(Header request) throws ProtocolException {
            expect("remove", request, REMOVE_FIELDS);
            String name = moduleName(request);
            requireRunning();
            changes.lock();
            try {
                system.remove(name);
            } catch (ModuleChangeException | RuntimeException | LinkageError e) {
                throw refused(e);
            } finally {
                changes.unlock();
            }
            LOG.info("{}: remove {}: OK", peer, name);
            return ok().add("message", "module " + name + " removed").build();
        }

        private Header replace(Header request) throws ProtocolException, IOException {
            expect("replace", request, REPLACE_FIELDS);
            String name = moduleName(request);
            ModuleType type = injectableType(request);
            String className = className(request);
            List<String[]> params = params(request);
            int size = uploadSize(request);
            requireRunning();
            ModuleView old = system.module(name).orElseThrow(() -> new ProtocolException(ErrorCode.REFUSED,
                    "no module named " + name + " (running: " + names() + ")"));
            if (old.type() != type) {
                throw new ProtocolException(ErrorCode.REFUSED, name + " is an " + old.type().configName()
                        + "; its replacement must be one too, not an " + type.configName());
            }
            byte[] jar = receive(size);
            changes.lock();
            try {
                ModuleSpec spec = load(jar, className, type, name);
                ModuleView view;
                try {
                    view = system.replace(name, spec, lines(spec, params));
                } catch (ModuleChangeException | RuntimeException | LinkageError e) {
                    closePlugin(spec);
                    throw refused(e);
                }
                LOG.info("{}: replace {} by {} ({} bytes): OK, {}", peer, name, className, size, view.state());
                return ModuleListing.write(ok().add("message", "module " + name + " replaced"), List.of(view)).build();
            } finally {
                changes.unlock();
            }
        }

        /** Tells the client to send the upload, then reads it. */
        private byte[] receive(int size) throws ProtocolException, IOException {
            Frames.write(out, Header.builder().add("status", "CONTINUE").add("jar_bytes", size).build());
            long allowance = config.readTimeout().toNanos() + size * 1_000_000_000L / MIN_UPLOAD_BYTES_PER_SECOND;
            return reader.upload(size, System.nanoTime() + allowance);
        }

        private ModuleSpec load(byte[] jar, String className, ModuleType type, String name) throws ProtocolException {
            try {
                return InjectedJar.load(jar, className, type, name, "injected from " + peer, api, uploads);
            } catch (ModuleChangeException | RuntimeException | LinkageError e) {
                throw refused(e);
            }
        }

        private void requireRunning() throws ProtocolException {
            if (stopping || !system.isRunning()) {
                throw new ProtocolException(ErrorCode.NOT_RUNNING, "the system is not running: it takes no changes");
            }
        }

        private void refuse(String op, ProtocolException e, boolean closing) {
            LOG.warn("{}: {} refused ({}): {}{}", peer, op, e.code().wire(), e.getMessage(),
                    closing ? "; closing the connection" : "");
            replyQuietly(error(e.code(), e.getMessage()));
        }

        private void replyQuietly(Header reply) {
            if (out == null) {
                return;
            }
            try {
                Frames.write(out, reply);
            } catch (IOException ignored) {
                // the peer is gone; the log has the reason
            }
        }
    }

    // ---- request fields -------------------------------------------------------------------------------

    private static void expect(String op, Header request, Set<String> allowed) throws ProtocolException {
        for (String key : request.keys()) {
            if (!allowed.contains(key)) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, "op=" + op + " takes no field '" + key
                        + "' (it takes " + String.join(", ", new java.util.TreeSet<>(allowed)) + ")");
            }
            if (!REPEATABLE.contains(key) && request.all(key).size() > 1) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, key + " is given more than once");
            }
        }
    }

    private static String required(Header request, String key, String what) throws ProtocolException {
        String v = request.first(key).orElseThrow(() -> new ProtocolException(ErrorCode.BAD_REQUEST,
                "op=" + request.first("op").orElse("?") + " needs " + key + "=" + what));
        if (v.isBlank()) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, key + " is empty: expected " + what);
        }
        return v;
    }

    private static ModuleType injectableType(Header request) throws ProtocolException {
        String t = required(request, "type", "ISensor or IAdviser");
        ModuleType type = ModuleType.byConfigName(t).orElseThrow(() -> new ProtocolException(ErrorCode.BAD_REQUEST,
                "unknown module type '" + t + "': expected ISensor or IAdviser"));
        if (type.single()) {
            throw new ProtocolException(ErrorCode.REFUSED, "a system has exactly one " + type.configName()
                    + ": it cannot be injected, removed or replaced at run time (only ISensor and IAdviser modules can)");
        }
        return type;
    }

    private static String className(Header request) throws ProtocolException {
        String c = required(request, "class", "the module's fully qualified class name");
        if (!CLASS_NAME.matcher(c).matches()) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "'" + c + "' is not a Java class name");
        }
        return c;
    }

    private static String moduleName(Header request) throws ProtocolException {
        String n = required(request, "name", "the module's instance name");
        if (!MODULE_NAME.matcher(n).matches()) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "'" + n + "' is not a module name (letters, digits"
                    + " and _ $ . # -, at most 100)");
        }
        return n;
    }

    private static String simpleName(String className) {
        return className.substring(className.lastIndexOf('.') + 1);
    }

    private static List<String[]> params(Header request) throws ProtocolException {
        List<String[]> out = new ArrayList<>();
        for (String p : request.all("param")) {
            int eq = p.indexOf('=');
            if (eq <= 0) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, "param=" + p + " is not key=value");
            }
            String key = p.substring(0, eq).strip();
            if (key.isEmpty() || key.chars().anyMatch(Character::isWhitespace) || key.startsWith(".") || key.endsWith(".")) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, "param=" + p + ": '" + key + "' is not a parameter key");
            }
            out.add(new String[] {key, p.substring(eq + 1).strip()});
        }
        return out;
    }

    /** Parameter lines for a loaded module: a key without a dot is the module's own, as in declareParameters. */
    private static List<ConfigFile.ParameterLine> lines(ModuleSpec spec, List<String[]> params) {
        List<ConfigFile.ParameterLine> out = new ArrayList<>();
        for (String[] p : params) {
            String key = p[0].indexOf('.') < 0 ? spec.namespace() + "." + p[0] : p[0];
            out.add(new ConfigFile.ParameterLine(out.size() + 1, key, p[1]));
        }
        return out;
    }

    private int uploadSize(Header request) throws ProtocolException {
        String t = required(request, "jar_bytes", "the size of the jar in bytes");
        long size;
        try {
            size = Long.parseLong(t);
        } catch (NumberFormatException e) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "jar_bytes=" + t + " is not a number of bytes");
        }
        if (size <= 0) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "jar_bytes=" + t + ": an upload has at least one byte");
        }
        if (size > config.maxUploadBytes()) {
            throw new ProtocolException(ErrorCode.TOO_LARGE, "the jar is " + size + " bytes; this server accepts at most "
                    + config.maxUploadBytes() + " (injection.max_upload_bytes); nothing was read");
        }
        return (int) size;
    }

    private String names() {
        List<String> n = new ArrayList<>();
        for (ModuleView m : system.modules()) {
            n.add(m.name());
        }
        return String.join(", ", n);
    }

    // ---- replies --------------------------------------------------------------------------------------

    private static Header.Builder ok() {
        return Header.builder().add("status", "OK");
    }

    private static Header error(ErrorCode code, String message) {
        return Header.builder().add("status", "ERROR").add("code", code.wire()).add("message", message).build();
    }

    private static ProtocolException refused(Throwable e) {
        String m = e.getMessage();
        return new ProtocolException(ErrorCode.REFUSED, m == null || m.isBlank() ? e.toString() : m, e);
    }

    private static void closePlugin(ModuleSpec spec) {
        spec.plugin().ifPresent(p -> {
            try {
                p.close();
            } catch (IOException e) {
                LOG.warn("could not close the class loader of the refused module {}: {}", spec.name(), e.toString());
            }
        });
    }

    private static String peer(Socket s) {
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

    private long requestDeadline() {
        return System.nanoTime() + config.readTimeout().toNanos();
    }
}
