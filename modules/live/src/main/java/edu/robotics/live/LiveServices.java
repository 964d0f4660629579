package edu.robotics.live;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.ParameterType;
import edu.robotics.framework.runtime.LiveControls;
import edu.robotics.framework.runtime.ModuleView;
import edu.robotics.framework.runtime.injection.SharedSecret;
import io.netty.handler.codec.http.websocketx.WebSocketCloseStatus;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.function.IntSupplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The services and parameters of the live server, over the runtime's {@link LiveControls}.
 *
 * <p>Services (JSON requests and responses, JSON Schemas advertised):
 * <ul>
 * <li>{@value #MODULES} (read-only): every module with type, class, state, rate, callbacks, failures,
 * restarts, last error, whether it is enabled and, for an adviser, the tasks it has running;</li>
 * <li>{@value #SET_ADVISER_ENABLED} {@code {"adviser": NAME, "enabled": BOOL, "token": T}}: switches an
 * adviser on or off (off: not asked to advise, its running tasks interrupted);</li>
 * <li>{@value #AUTHENTICATE} {@code {"token": T}}: the connection may make changes from then on (the
 * protocol's {@code setParameters} has no room for a token, so a viewer authenticates once).</li>
 * </ul>
 * A change needs the injection token ({@code injection.token_file}): in the request's {@code token}
 * field or by an earlier {@code authenticate} on the same connection. Tokens are compared by digest in
 * constant time ({@link SharedSecret#matches}); a connection that presents three wrong ones is
 * closed. Without a configured token no change is accepted. Calls run on one thread of their own,
 * never on the network's event loop; at most 64 wait.
 */
final class LiveServices implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger("robot.live");

    static final String MODULES = "modules";
    static final String SET_ADVISER_ENABLED = "set_adviser_enabled";
    static final String AUTHENTICATE = "authenticate";
    static final int MODULES_ID = 1;
    static final int SET_ADVISER_ENABLED_ID = 2;
    static final int AUTHENTICATE_ID = 3;

    private final LiveControls controls;
    private final Optional<SharedSecret> token;
    private final ChannelFeed feed;
    private final IntSupplier clients;
    private final ThreadPoolExecutor executor;

    LiveServices(LiveControls controls, Optional<SharedSecret> token, ChannelFeed feed, IntSupplier clients) {
        this.controls = controls;
        this.token = token;
        this.feed = feed;
        this.clients = clients;
        this.executor = new ThreadPoolExecutor(1, 1, 0, TimeUnit.SECONDS, new ArrayBlockingQueue<>(64), r -> {
            Thread t = new Thread(r, "live-services");
            t.setDaemon(true);
            return t;
        });
    }

    /** Runs a request off the event loop; false when too many wait (the caller reports it). */
    boolean submit(Runnable r) {
        try {
            executor.execute(r);
            return true;
        } catch (RejectedExecutionException e) {
            return false;
        }
    }

    // ---- services --------------------------------------------------------------------------------------

    private static final String MODULES_RESPONSE_SCHEMA = """
            {"title": "robot.ModuleList", "type": "object", "properties": {
              "control_rate_hz": {"type": "number"},
              "viewers": {"type": "integer"},
              "modules": {"type": "array", "items": {"type": "object", "properties": {
                "name": {"type": "string"}, "type": {"type": "string"}, "class": {"type": "string"},
                "state": {"type": "string"}, "enabled": {"type": "boolean"}, "rate_hz": {"type": "number"},
                "callbacks": {"type": "integer"}, "failures": {"type": "integer"}, "restarts": {"type": "integer"},
                "last_error": {"type": "string"}, "origin": {"type": "string"},
                "tasks": {"type": "array", "items": {"type": "object", "properties": {
                  "id": {"type": "integer"}, "name": {"type": "string"}, "priority": {"type": "integer"},
                  "state": {"type": "string"}}}}}}}}}""";
    private static final String EMPTY_SCHEMA = "{\"title\": \"robot.Empty\", \"type\": \"object\"}";
    private static final String SET_ADVISER_REQUEST_SCHEMA = """
            {"title": "robot.SetAdviserEnabledRequest", "type": "object", "required": ["adviser", "enabled"],
             "properties": {"adviser": {"type": "string"}, "enabled": {"type": "boolean"},
               "token": {"type": "string", "description": "the injection token, unless the connection authenticated"}}}""";
    private static final String SET_ADVISER_RESPONSE_SCHEMA = """
            {"title": "robot.SetAdviserEnabledResponse", "type": "object", "properties": {
              "adviser": {"type": "string"}, "enabled": {"type": "boolean"},
              "interrupted_tasks": {"type": "array", "items": {"type": "object"}}}}""";
    private static final String AUTH_REQUEST_SCHEMA = """
            {"title": "robot.AuthenticateRequest", "type": "object", "required": ["token"],
             "properties": {"token": {"type": "string"}}}""";
    private static final String AUTH_RESPONSE_SCHEMA = """
            {"title": "robot.AuthenticateResponse", "type": "object", "properties": {"authenticated": {"type": "boolean"}}}""";

    /** The {@code advertiseServices} message. */
    static String advertisement() {
        ObjectNode o = Wire.op("advertiseServices");
        ArrayNode a = o.putArray("services");
        a.add(service(MODULES_ID, MODULES, "robot/ListModules", EMPTY_SCHEMA, MODULES_RESPONSE_SCHEMA));
        a.add(service(SET_ADVISER_ENABLED_ID, SET_ADVISER_ENABLED, "robot/SetAdviserEnabled",
                SET_ADVISER_REQUEST_SCHEMA, SET_ADVISER_RESPONSE_SCHEMA));
        a.add(service(AUTHENTICATE_ID, AUTHENTICATE, "robot/Authenticate", AUTH_REQUEST_SCHEMA, AUTH_RESPONSE_SCHEMA));
        return Wire.text(o);
    }

    private static ObjectNode service(int id, String name, String type, String request, String response) {
        ObjectNode s = Wire.JSON.createObjectNode();
        s.put("id", id);
        s.put("name", name);
        s.put("type", type);
        s.set("request", part(type + "_Request", request));
        s.set("response", part(type + "_Response", response));
        return s;
    }

    private static ObjectNode part(String schemaName, String schema) {
        ObjectNode p = Wire.JSON.createObjectNode();
        p.put("encoding", "json");
        p.put("schemaName", schemaName);
        p.put("schemaEncoding", "jsonschema");
        p.put("schema", schema);
        return p;
    }

    /** A refusal to report as {@code serviceCallFailure}. */
    static final class ServiceFailure extends Exception {
        ServiceFailure(String message) {
            super(message);
        }
    }

    /**
     * Answers one service call (on the services thread).
     *
     * @return the JSON response
     * @throws ServiceFailure with the message for {@code serviceCallFailure}
     */
    byte[] call(ClientSession session, int serviceId, String encoding, byte[] payload) throws ServiceFailure {
        if (!"json".equals(encoding)) {
            throw new ServiceFailure("encoding '" + encoding + "' is not supported: requests are json");
        }
        JsonNode request;
        try {
            request = payload.length == 0 ? Wire.JSON.createObjectNode() : Wire.JSON.readTree(payload);
        } catch (java.io.IOException e) {
            throw new ServiceFailure("the request is not JSON: " + e.getMessage().split("\n")[0]);
        }
        if (request == null || !request.isObject()) {
            throw new ServiceFailure("the request must be a JSON object");
        }
        switch (serviceId) {
            case MODULES_ID:
                return bytes(modules());
            case SET_ADVISER_ENABLED_ID:
                return bytes(setAdviserEnabled(session, request));
            case AUTHENTICATE_ID:
                requireToken(session, request.path("token"), true);
                session.authenticate();
                ObjectNode ok = Wire.JSON.createObjectNode();
                ok.put("authenticated", true);
                return bytes(ok);
            default:
                throw new ServiceFailure("no service with id " + serviceId + " (services: 1 " + MODULES + ", 2 "
                        + SET_ADVISER_ENABLED + ", 3 " + AUTHENTICATE + ")");
        }
    }

    private static byte[] bytes(JsonNode n) {
        return n.toString().getBytes(StandardCharsets.UTF_8);
    }

    /** The module listing, as the {@value #MODULES} service returns it. */
    ObjectNode modules() {
        ObjectNode o = Wire.JSON.createObjectNode();
        o.put("control_rate_hz", controls.controlRateHz());
        o.put("viewers", clients.getAsInt());
        ArrayNode a = o.putArray("modules");
        for (LiveControls.ModuleStatus s : controls.modules()) {
            ModuleView m = s.module();
            ObjectNode n = a.addObject();
            n.put("name", m.name());
            n.put("type", m.type().configName());
            n.put("class", m.className());
            n.put("state", m.state().name());
            n.put("enabled", s.enabled());
            n.put("rate_hz", Math.round(m.rateHz() * 1000) / 1000.0);
            n.put("callbacks", m.callbacks());
            n.put("failures", m.failures());
            n.put("restarts", m.restarts());
            n.put("last_error", m.lastError());
            n.put("origin", m.origin());
            tasks(n.putArray("tasks"), s.tasks());
        }
        return o;
    }

    private static void tasks(ArrayNode a, List<LiveControls.RunningTask> tasks) {
        for (LiveControls.RunningTask t : tasks) {
            ObjectNode n = a.addObject();
            n.put("id", t.id());
            n.put("name", t.name());
            n.put("priority", t.priority());
            n.put("state", t.state());
        }
    }

    private ObjectNode setAdviserEnabled(ClientSession session, JsonNode request) throws ServiceFailure {
        JsonNode adviser = request.get("adviser");
        JsonNode enabled = request.get("enabled");
        if (adviser == null || !adviser.isTextual() || enabled == null || !enabled.isBoolean()) {
            throw new ServiceFailure("expected {\"adviser\": NAME, \"enabled\": true|false, \"token\": TOKEN}");
        }
        requireToken(session, request.path("token"), false);
        List<LiveControls.RunningTask> interrupted;
        try {
            interrupted = controls.setAdviserEnabled(adviser.asText(), enabled.asBoolean());
        } catch (LiveControls.RefusedException e) {
            throw new ServiceFailure(e.getMessage());
        }
        LOG.info("live: {} {} adviser {}", session.peer(), enabled.asBoolean() ? "enabled" : "disabled",
                adviser.asText());
        ObjectNode o = Wire.JSON.createObjectNode();
        o.put("adviser", adviser.asText());
        o.put("enabled", enabled.asBoolean());
        tasks(o.putArray("interrupted_tasks"), interrupted);
        return o;
    }

    /**
     * Checks that a change may be made: the session authenticated, or {@code presented} is the token.
     *
     * @param mustPresent whether a token must be in the request even if the session authenticated
     */
    private void requireToken(ClientSession session, JsonNode presented, boolean mustPresent) throws ServiceFailure {
        if (token.isEmpty()) {
            throw new ServiceFailure("this robot accepts no changes over the live server: it has no injection token"
                    + " (set injection.token_file in the configuration)");
        }
        if (!mustPresent && session.authenticated() && presented.isMissingNode()) {
            return;
        }
        if (!presented.isTextual()) {
            throw new ServiceFailure("a change needs the injection token: put it in the request's \"token\" field, or"
                    + " call the service '" + AUTHENTICATE + "' with {\"token\": ...} once");
        }
        if (!token.get().matches(presented.asText())) {
            LOG.warn("live: {} presented a wrong token", session.peer());
            if (session.wrongToken()) {
                session.close(WebSocketCloseStatus.POLICY_VIOLATION, "three wrong tokens");
            }
            throw new ServiceFailure("wrong token");
        }
    }

    // ---- parameters ------------------------------------------------------------------------------------

    /** A {@code parameterValues} message for these parameters (with the request's id when it had one). */
    static String parameterValues(List<LiveControls.Parameter> parameters, String id) {
        ObjectNode o = Wire.op("parameterValues");
        ArrayNode a = o.putArray("parameters");
        for (LiveControls.Parameter p : parameters) {
            a.add(parameter(p));
        }
        if (id != null) {
            o.put("id", id);
        }
        return Wire.text(o);
    }

    /**
     * One parameter: integers as JSON integers, reals as numbers with {@code "type": "float64"},
     * booleans as booleans, text and choices as strings; an optional parameter without value has no
     * {@code value}.
     */
    static ObjectNode parameter(LiveControls.Parameter p) {
        ObjectNode n = Wire.JSON.createObjectNode();
        n.put("name", p.key());
        String v = p.value();
        ParameterSpec s = p.spec();
        if (v != null) {
            try {
                switch (s.type()) {
                    case INTEGER -> n.put("value", Long.parseLong(v));
                    case REAL -> {
                        n.put("value", Double.parseDouble(v));
                        n.put("type", "float64");
                    }
                    case BOOLEAN -> n.put("value", Boolean.parseBoolean(v.toLowerCase(java.util.Locale.ROOT)));
                    default -> n.put("value", v);
                }
            } catch (NumberFormatException e) {
                n.put("value", v);
            }
        }
        return n;
    }

    /** The parameters named (all when empty), and the names that are not parameters. */
    List<LiveControls.Parameter> parameters(List<String> names, List<String> unknown) {
        if (names.isEmpty()) {
            return controls.parameters();
        }
        List<LiveControls.Parameter> out = new ArrayList<>();
        for (String n : new LinkedHashSet<>(names)) {
            Optional<LiveControls.Parameter> p = controls.parameter(n);
            if (p.isPresent()) {
                out.add(p.get());
            } else {
                unknown.add(n);
            }
        }
        return out;
    }

    /**
     * Sets parameters for a session (services thread): each is checked (token, live, type, range) on its
     * own; refusals go back as error statuses. Returns the values now in effect of every named
     * parameter, so a viewer's panel shows the old value of a refused one again.
     */
    List<LiveControls.Parameter> setParameters(ClientSession session, JsonNode parameters, List<String> refusals) {
        List<LiveControls.Parameter> after = new ArrayList<>();
        for (JsonNode p : parameters) {
            String name = p.path("name").asText(null);
            if (name == null || !p.path("name").isTextual()) {
                refusals.add("setParameters: every parameter needs a \"name\" string");
                continue;
            }
            Optional<LiveControls.Parameter> current = controls.parameter(name);
            if (current.isEmpty()) {
                refusals.add("setParameters " + name + ": unknown parameter");
                continue;
            }
            try {
                if (token.isEmpty()) {
                    throw new LiveControls.RefusedException("this robot accepts no changes over the live server: it"
                            + " has no injection token (set injection.token_file in the configuration)");
                }
                if (!session.authenticated()) {
                    throw new LiveControls.RefusedException("setting a parameter needs the injection token: call the"
                            + " service '" + AUTHENTICATE + "' with {\"token\": ...} on this connection first");
                }
                String text = text(current.get().spec(), p.get("value"));
                after.add(controls.setParameter(name, text, "live from " + session.peer()));
            } catch (LiveControls.RefusedException e) {
                refusals.add("setParameters " + name + ": " + e.getMessage());
                after.add(controls.parameter(name).orElseThrow());
            }
        }
        return after;
    }

    /** A JSON value as the text the configuration file would hold, checked against the parameter's type. */
    static String text(ParameterSpec spec, JsonNode value) throws LiveControls.RefusedException {
        if (value == null || value.isNull() || value.isMissingNode()) {
            throw new LiveControls.RefusedException("a parameter cannot be unset, only given a new value");
        }
        ParameterType t = spec.type();
        if (value.isTextual()) {
            return value.asText(); // validated like a configuration value
        }
        switch (t) {
            case INTEGER:
                if (value.isIntegralNumber() || value.isNumber() && value.asDouble() == Math.rint(value.asDouble())) {
                    return Long.toString(value.asLong());
                }
                break;
            case REAL:
                if (value.isNumber()) {
                    return value.isIntegralNumber() ? value.asText() : Double.toString(value.asDouble());
                }
                break;
            case BOOLEAN:
                if (value.isBoolean()) {
                    return Boolean.toString(value.asBoolean());
                }
                break;
            default:
                break;
        }
        throw new LiveControls.RefusedException(spec.key() + " is " + describe(t) + ", not " + value.getNodeType()
                .name().toLowerCase(java.util.Locale.ROOT) + " " + value);
    }

    private static String describe(ParameterType t) {
        return switch (t) {
            case INTEGER -> "an integer";
            case REAL -> "a number";
            case BOOLEAN -> "a boolean";
            case CHOICE -> "one of its choices (a string)";
            default -> "a string";
        };
    }

    @Override
    public void close() {
        executor.shutdownNow();
    }
}
