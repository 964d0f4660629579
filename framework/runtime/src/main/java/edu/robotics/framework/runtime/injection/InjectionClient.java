package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.runtime.AbandonedModule;
import edu.robotics.framework.runtime.ModuleView;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.time.Duration;
import java.util.List;
import java.util.Map;

/**
 * A client of the injection server (used by {@code robot.jar inject|modules|remove|replace} and by
 * tests): connects, authenticates with the token, then runs any number of operations on the same
 * connection. A refusal by the server is a {@link ProtocolException} carrying the server's code and
 * message; a lost connection is an {@link IOException}.
 */
public final class InjectionClient implements AutoCloseable {
    private final Socket socket;
    private final Frames.Reader reader;
    private final OutputStream out;
    private final Duration replyTimeout;
    private int maxUploadBytes;

    private InjectionClient(Socket socket, Duration replyTimeout) throws IOException {
        this.socket = socket;
        this.reader = new Frames.Reader(socket, Frames.MAX_REPLY_HEADER_BYTES);
        this.out = new BufferedOutputStream(socket.getOutputStream(), 64 * 1024);
        this.replyTimeout = replyTimeout;
    }

    /**
     * Connects and authenticates.
     *
     * @param replyTimeout how long to wait for each reply (an injection waits for the module's
     *                     configure and activate, so allow for them)
     */
    public static InjectionClient connect(InetSocketAddress server, String token, Duration connectTimeout,
                                          Duration replyTimeout) throws IOException, ProtocolException {
        Socket s = new Socket();
        try {
            s.connect(server, (int) Math.min(Integer.MAX_VALUE, connectTimeout.toMillis()));
            s.setTcpNoDelay(true);
            InjectionClient c = new InjectionClient(s, replyTimeout);
            Header reply = c.exchange(Header.builder().add("op", "hello").add("protocol", InjectionProtocol.VERSION)
                    .add("token", token).build());
            c.maxUploadBytes = (int) Math.min(Integer.MAX_VALUE, parseCount(reply, "max_upload_bytes"));
            return c;
        } catch (IOException | ProtocolException | RuntimeException e) {
            s.close();
            throw e;
        }
    }

    /** The modules of the running system, in start order. */
    public List<ModuleView> list() throws IOException, ProtocolException {
        return ModuleListing.read(exchange(Header.builder().add("op", "list").build()));
    }

    /** The modules the system gave up on and that are still stuck in a call (see {@link AbandonedModule}). */
    public List<AbandonedModule> abandoned() throws IOException, ProtocolException {
        return ModuleListing.readAbandoned(exchange(Header.builder().add("op", "list").build()));
    }

    /**
     * Injects a module from jar bytes.
     *
     * @param type       {@code ISensor} or {@code IAdviser}
     * @param name       instance name, or null for the class's simple name
     * @param parameters key to value; a key without a dot is the module's own
     * @return the new module
     */
    public ModuleView inject(String type, String className, String name, Map<String, String> parameters, byte[] jar)
            throws IOException, ProtocolException {
        Header.Builder b = Header.builder().add("op", "inject").add("type", type).add("class", className);
        if (name != null) {
            b.add("name", name);
        }
        return upload(b, parameters, jar);
    }

    /** Replaces the module {@code name} by a new implementation from jar bytes (hot swap). */
    public ModuleView replace(String name, String type, String className, Map<String, String> parameters, byte[] jar)
            throws IOException, ProtocolException {
        return upload(Header.builder().add("op", "replace").add("name", name).add("type", type).add("class", className),
                parameters, jar);
    }

    /** Removes the module {@code name}; returns the server's message. */
    public String remove(String name) throws IOException, ProtocolException {
        return exchange(Header.builder().add("op", "remove").add("name", name).build()).first("message").orElse("removed");
    }

    private ModuleView upload(Header.Builder b, Map<String, String> parameters, byte[] jar)
            throws IOException, ProtocolException {
        if (jar.length > maxUploadBytes) {
            throw new ProtocolException(ErrorCode.TOO_LARGE, "the jar is " + jar.length + " bytes; the server accepts at"
                    + " most " + maxUploadBytes + " (injection.max_upload_bytes)");
        }
        for (Map.Entry<String, String> p : parameters.entrySet()) {
            b.add("param", p.getKey() + "=" + p.getValue());
        }
        Header proceed = exchange(b.add("jar_bytes", jar.length).build());
        if (!"CONTINUE".equals(proceed.first("status").orElse(""))) {
            throw new ProtocolException(ErrorCode.BAD_HEADER, "the server did not ask for the upload: " + proceed);
        }
        out.write(jar);
        out.flush();
        List<ModuleView> v = ModuleListing.read(reply());
        if (v.size() != 1) {
            throw new ProtocolException(ErrorCode.BAD_HEADER, "the reply describes " + v.size() + " modules, not one");
        }
        return v.get(0);
    }

    private Header exchange(Header request) throws IOException, ProtocolException {
        Frames.write(out, request);
        return reply();
    }

    /** Reads a reply: OK or CONTINUE is returned, ERROR is thrown with the server's code and message. */
    private Header reply() throws IOException, ProtocolException {
        Header h = reader.header(System.nanoTime() + replyTimeout.toNanos());
        if (h == null) {
            throw new IOException("the server closed the connection without a reply");
        }
        String status = h.first("status").orElse("");
        switch (status) {
            case "OK", "CONTINUE" -> {
                return h;
            }
            case "ERROR" -> {
                String code = h.first("code").orElse("");
                String message = h.first("message").orElse("(no message)");
                throw new ProtocolException(ErrorCode.byWire(code).orElse(ErrorCode.INTERNAL),
                        ErrorCode.byWire(code).isPresent() ? message : code + ": " + message);
            }
            default -> throw new ProtocolException(ErrorCode.BAD_HEADER, "reply without a status: " + h);
        }
    }

    private static long parseCount(Header h, String key) throws ProtocolException {
        String t = h.first(key).orElseThrow(() -> new ProtocolException(ErrorCode.BAD_HEADER, "the reply lacks " + key));
        try {
            return Long.parseLong(t);
        } catch (NumberFormatException e) {
            throw new ProtocolException(ErrorCode.BAD_HEADER, key + "=" + t + " is not a number");
        }
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
