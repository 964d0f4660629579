package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.runtime.ModuleChangeException;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.ModuleView;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.loading.ApiOnlyClassLoader;
import edu.robotics.framework.runtime.loading.InjectedJar;
import edu.robotics.framework.runtime.schedule.DisposableCall;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.locks.ReentrantLock;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The injection protocol (docs/injection.md) over one connection: authentication first, then
 * requests answered one at a time — list, inject, replace, remove — with a refusal for anything
 * wrong, fatal or not as its {@link ErrorCode} says. Uploaded jars go through jar validation
 * ({@link InjectedJar}); changes go to the {@link RobotSystem}, one jar loaded and applied at a
 * time whatever the number of connections. Sockets, limits and deadlines are the transport's
 * ({@link InjectionServer}); this class sees a connection as an {@link Exchange}.
 */
final class InjectionProtocol {
    /** The protocol version this server speaks. */
    static final String VERSION = "1";

    private static final Logger LOG = LoggerFactory.getLogger("robot.injection");

    /** One connection as the protocol sees it: framed requests and replies, with the transport's deadlines. */
    interface Exchange {
        /** The peer's address, for logs ({@code 10.0.0.5:40012}). */
        String peer();

        /** The next request, read within the request deadline; null when the client closed the connection. */
        Header request() throws ProtocolException, IOException;

        void reply(Header reply) throws IOException;

        /** The jar the client sends after {@code CONTINUE}: exactly {@code size} bytes within the upload deadline. */
        byte[] upload(int size) throws ProtocolException, IOException;

        /** Whether the server is stopping: no more requests are served. */
        boolean closing();
    }

    private final RobotSystem system;
    private final SharedSecret secret;
    private final int maxUploadBytes;
    private final ApiOnlyClassLoader api;
    private final Path uploads;
    /** Held while a jar is loaded and applied: module changes happen one at a time. */
    private final ReentrantLock changes = new ReentrantLock();

    /**
     * @param api     the parent class loader of uploaded jars (the framework API only)
     * @param uploads the server's private directory for uploaded jars
     */
    InjectionProtocol(RobotSystem system, SharedSecret secret, int maxUploadBytes, ApiOnlyClassLoader api,
                      Path uploads) {
        this.system = system;
        this.secret = secret;
        this.maxUploadBytes = maxUploadBytes;
        this.api = api;
        this.uploads = uploads;
    }

    /** Serves one connection until the client closes it, a fatal error, or the server stops. */
    void converse(Exchange x) {
        String op = "hello";
        try {
            if (!authenticate(x)) {
                return;
            }
            while (!x.closing()) {
                op = "request";
                Header request = x.request();
                if (request == null) {
                    LOG.debug("{}: closed the connection", x.peer());
                    return;
                }
                op = RequestFields.op(request);
                try {
                    x.reply(dispatch(x, op, request));
                } catch (ProtocolException e) {
                    refuse(x, op, e, e.code().fatal());
                    if (e.code().fatal()) {
                        return;
                    }
                }
            }
        } catch (ProtocolException e) {
            refuse(x, op, e, true);
        } catch (IOException e) {
            if (!x.closing()) {
                LOG.info("{}: connection lost during {}: {}", x.peer(), op, ClientText.message(e.toString()));
            }
        } catch (RuntimeException e) {
            LOG.error("{}: internal error during {}: {}", x.peer(), op, ClientText.message(e.toString()), e);
            replyQuietly(x, error(ErrorCode.INTERNAL, "internal error: " + ClientText.message(e.toString())));
        }
    }

    private boolean authenticate(Exchange x) throws IOException {
        try {
            Header hello = x.request();
            if (hello == null) {
                LOG.info("{}: closed the connection before authenticating", x.peer());
                return false;
            }
            if (!hello.first("op").orElse("").equals("hello")) {
                throw new ProtocolException(ErrorCode.UNAUTHORIZED, "authenticate first: the first request must be"
                        + " op=hello with protocol=" + VERSION + " and token=<the token>");
            }
            RequestFields.expect("hello", hello, RequestFields.HELLO);
            String protocol = hello.first("protocol").orElseThrow(() -> new ProtocolException(
                    ErrorCode.BAD_REQUEST, "op=hello needs protocol=" + VERSION));
            if (!protocol.equals(VERSION)) {
                throw new ProtocolException(ErrorCode.UNSUPPORTED_PROTOCOL, "this server speaks protocol "
                        + VERSION + ", not " + ClientText.value(protocol));
            }
            String token = hello.first("token").orElseThrow(() -> new ProtocolException(ErrorCode.UNAUTHORIZED,
                    "no token: op=hello needs token=<the contents of the token file>"));
            if (!secret.matches(token)) {
                throw new ProtocolException(ErrorCode.UNAUTHORIZED, "wrong token");
            }
        } catch (ProtocolException e) {
            // before authentication nothing more is read from this peer, whatever the error
            refuse(x, "hello", e, true);
            return false;
        }
        x.reply(ok().add("server", "robot-injection").add("protocol", VERSION)
                .add("max_upload_bytes", maxUploadBytes).build());
        LOG.info("{}: authenticated", x.peer());
        return true;
    }

    private Header dispatch(Exchange x, String op, Header request) throws ProtocolException, IOException {
        return switch (op) {
            case "list" -> list(x, request);
            case "inject" -> inject(x, request);
            case "remove" -> remove(x, request);
            case "replace" -> replace(x, request);
            case "hello" -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "already authenticated");
            case "(no op)" -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "the request has no op=...");
            case "(malformed op)" -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "op= must be a lower-case"
                    + " word: list, inject, remove or replace");
            default -> throw new ProtocolException(ErrorCode.BAD_REQUEST, "unknown operation op=" + op
                    + ": expected list, inject, remove or replace");
        };
    }

    private Header list(Exchange x, Header request) throws ProtocolException {
        RequestFields.expect("list", request, RequestFields.LIST);
        List<ModuleView> modules = system.modules();
        LOG.info("{}: list: {} modules", x.peer(), modules.size());
        return ModuleListing.writeAbandoned(ModuleListing.write(ok(), modules), system.abandonedModules()).build();
    }

    private Header inject(Exchange x, Header request) throws ProtocolException, IOException {
        RequestFields.expect("inject", request, RequestFields.INJECT);
        ModuleType type = RequestFields.injectableType(request);
        String className = RequestFields.className(request);
        String name = request.first("name").isPresent() ? RequestFields.moduleName(request)
                : RequestFields.simpleName(className);
        List<String[]> params = RequestFields.params(request);
        int size = RequestFields.uploadSize(request, maxUploadBytes);
        requireRunning(x);
        if (system.module(name).isPresent()) {
            throw new ProtocolException(ErrorCode.REFUSED, "a module named " + name + " is already running;"
                    + " use replace, or give the new one another name");
        }
        byte[] jar = receive(x, size);
        ModuleView view = apply(x, jar, className, type, name,
                spec -> system.inject(spec, RequestFields.lines(spec, params)));
        LOG.info("{}: inject {} ({} {}, {} bytes): OK, {}", x.peer(), name, type.configName(), className, size,
                view.state());
        return ModuleListing.write(ok().add("message", "module " + name + " injected"), List.of(view)).build();
    }

    private Header remove(Exchange x, Header request) throws ProtocolException {
        RequestFields.expect("remove", request, RequestFields.REMOVE);
        String name = RequestFields.moduleName(request);
        requireRunning(x);
        changes.lock();
        try {
            system.remove(name);
        } catch (ModuleChangeException | RuntimeException | LinkageError e) {
            throw refused(e);
        } finally {
            changes.unlock();
        }
        LOG.info("{}: remove {}: OK", x.peer(), name);
        return ok().add("message", "module " + name + " removed").build();
    }

    private Header replace(Exchange x, Header request) throws ProtocolException, IOException {
        RequestFields.expect("replace", request, RequestFields.REPLACE);
        String name = RequestFields.moduleName(request);
        ModuleType type = RequestFields.injectableType(request);
        String className = RequestFields.className(request);
        List<String[]> params = RequestFields.params(request);
        int size = RequestFields.uploadSize(request, maxUploadBytes);
        requireRunning(x);
        ModuleView old = system.module(name).orElseThrow(() -> new ProtocolException(ErrorCode.REFUSED,
                "no module named " + name + " (running: " + names() + ")"));
        if (old.type() != type) {
            throw new ProtocolException(ErrorCode.REFUSED, name + " is an " + old.type().configName()
                    + "; its replacement must be one too, not an " + type.configName());
        }
        byte[] jar = receive(x, size);
        ModuleView view = apply(x, jar, className, type, name,
                spec -> system.replace(name, spec, RequestFields.lines(spec, params)));
        LOG.info("{}: replace {} by {} ({} bytes): OK, {}", x.peer(), name, className, size, view.state());
        return ModuleListing.write(ok().add("message", "module " + name + " replaced"), List.of(view)).build();
    }

    /** A change of the running system made with a module from an uploaded jar. */
    @FunctionalInterface
    private interface UploadedChange {
        ModuleView apply(ModuleSpec spec) throws ModuleChangeException;
    }

    /**
     * Loads the uploaded jar and applies the change with its module, one jar at a time; if the system
     * refuses the change, the jar's class loader is closed again.
     */
    private ModuleView apply(Exchange x, byte[] jar, String className, ModuleType type, String name,
                             UploadedChange change) throws ProtocolException {
        changes.lock();
        try {
            ModuleSpec spec = load(x, jar, className, type, name);
            try {
                return change.apply(spec);
            } catch (ModuleChangeException | RuntimeException | LinkageError e) {
                closePlugin(spec);
                throw refused(e);
            }
        } finally {
            changes.unlock();
        }
    }

    /** Tells the client to send the upload, then reads it. */
    private static byte[] receive(Exchange x, int size) throws ProtocolException, IOException {
        x.reply(Header.builder().add("status", "CONTINUE").add("jar_bytes", size).build());
        return x.upload(size);
    }

    private ModuleSpec load(Exchange x, byte[] jar, String className, ModuleType type, String name)
            throws ProtocolException {
        String origin = "injected from " + x.peer();
        try {
            return InjectedJar.load(jar, className, type, name, origin, api, uploads, system.configureBound());
        } catch (ModuleChangeException e) {
            if (e.getCause() instanceof DisposableCall.CallAbandonedException stuck) {
                system.recordAbandoned(name, className, origin, "constructor", stuck.thread());
            }
            throw refused(e);
        } catch (RuntimeException | LinkageError e) {
            throw refused(e);
        }
    }

    private void requireRunning(Exchange x) throws ProtocolException {
        if (x.closing() || !system.isRunning()) {
            throw new ProtocolException(ErrorCode.NOT_RUNNING, "the system is not running: it takes no changes");
        }
    }

    private String names() {
        List<String> n = new ArrayList<>();
        for (ModuleView m : system.modules()) {
            n.add(m.name());
        }
        return String.join(", ", n);
    }

    /**
     * Logs and answers a refusal. Its message may hold what the client sent (values, parameter texts,
     * entry names of its jar), so it is escaped and cut before it reaches the log or the reply.
     */
    private static void refuse(Exchange x, String op, ProtocolException e, boolean closing) {
        String message = ClientText.message(e.getMessage());
        LOG.warn("{}: {} refused ({}): {}{}", x.peer(), op, e.code().wire(), message,
                closing ? "; closing the connection" : "");
        replyQuietly(x, error(e.code(), message));
    }

    private static void replyQuietly(Exchange x, Header reply) {
        try {
            x.reply(reply);
        } catch (IOException ignored) {
            // the peer is gone; the log has the reason
        }
    }

    // ---- replies --------------------------------------------------------------------------------------

    static Header.Builder ok() {
        return Header.builder().add("status", "OK");
    }

    static Header error(ErrorCode code, String message) {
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
}
