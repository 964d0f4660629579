package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.config.ConfigFile;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Pattern;

/**
 * Validation of the fields of an injection request (docs/injection.md, "Operations"): which fields an
 * operation takes, and what a type, class name, instance name, parameter and upload size may look
 * like. Every refusal says what was wrong and what would be right; nothing here touches the system.
 */
final class RequestFields {
    static final Set<String> HELLO = Set.of("op", "protocol", "token");
    static final Set<String> LIST = Set.of("op");
    static final Set<String> INJECT = Set.of("op", "type", "class", "name", "param", "jar_bytes");
    static final Set<String> REMOVE = Set.of("op", "name");
    static final Set<String> REPLACE = Set.of("op", "type", "class", "name", "param", "jar_bytes");

    private static final Set<String> REPEATABLE = Set.of("param");
    private static final Pattern CLASS_NAME = Pattern.compile("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*");
    /** What an op may look like before it is echoed in a log line or a reply. */
    private static final Pattern OP = Pattern.compile("[a-z_]{1,32}");
    private static final Pattern MODULE_NAME = Pattern.compile("[A-Za-z0-9_$.#-]{1,100}");

    private RequestFields() {
    }

    /** The request's op, or {@code (no op)} / {@code (malformed op)}: safe to log and to echo. */
    static String op(Header request) {
        return request.first("op").map(o -> OP.matcher(o).matches() ? o : "(malformed op)").orElse("(no op)");
    }

    /** Refuses fields the operation does not take, and repeats of fields that do not repeat. */
    static void expect(String op, Header request, Set<String> allowed) throws ProtocolException {
        for (String key : request.keys()) {
            if (!allowed.contains(key)) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, "op=" + op + " takes no field '" + key
                        + "' (it takes " + String.join(", ", new TreeSet<>(allowed)) + ")");
            }
            if (!REPEATABLE.contains(key) && request.all(key).size() > 1) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, key + " is given more than once");
            }
        }
    }

    static String required(Header request, String key, String what) throws ProtocolException {
        String v = request.first(key).orElseThrow(() -> new ProtocolException(ErrorCode.BAD_REQUEST,
                "op=" + ClientText.value(request.first("op").orElse("?")) + " needs " + key + "=" + what));
        if (v.isBlank()) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, key + " is empty: expected " + what);
        }
        return v;
    }

    /** {@code type=}: ISensor or IAdviser (the single types cannot change at run time). */
    static ModuleType injectableType(Header request) throws ProtocolException {
        String t = required(request, "type", "ISensor or IAdviser");
        ModuleType type = ModuleType.byConfigName(t).orElseThrow(() -> new ProtocolException(ErrorCode.BAD_REQUEST,
                "unknown module type '" + ClientText.value(t) + "': expected ISensor or IAdviser"));
        if (type.single()) {
            throw new ProtocolException(ErrorCode.REFUSED, "a system has exactly one " + type.configName()
                    + ": it cannot be injected, removed or replaced at run time (only ISensor and IAdviser modules can)");
        }
        return type;
    }

    static String className(Header request) throws ProtocolException {
        String c = required(request, "class", "the module's fully qualified class name");
        if (!CLASS_NAME.matcher(c).matches()) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "'" + ClientText.value(c) + "' is not a Java class name");
        }
        return c;
    }

    static String moduleName(Header request) throws ProtocolException {
        String n = required(request, "name", "the module's instance name");
        if (!MODULE_NAME.matcher(n).matches()) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "'" + ClientText.value(n) + "' is not a module name (letters, digits"
                    + " and _ $ . # -, at most 100)");
        }
        return n;
    }

    static String simpleName(String className) {
        return className.substring(className.lastIndexOf('.') + 1);
    }

    /** The {@code param=key=value} fields as key and value pairs. */
    static List<String[]> params(Header request) throws ProtocolException {
        List<String[]> out = new ArrayList<>();
        for (String p : request.all("param")) {
            int eq = p.indexOf('=');
            if (eq <= 0) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, "param=" + ClientText.value(p) + " is not key=value");
            }
            String key = p.substring(0, eq).strip();
            if (key.isEmpty() || key.chars().anyMatch(Character::isWhitespace) || key.startsWith(".") || key.endsWith(".")) {
                throw new ProtocolException(ErrorCode.BAD_REQUEST, "param=" + ClientText.value(p) + ": '"
                        + ClientText.value(key) + "' is not a parameter key");
            }
            out.add(new String[] {key, p.substring(eq + 1).strip()});
        }
        return out;
    }

    /** Parameter lines for a loaded module: a key without a dot is the module's own, as in declareParameters. */
    static List<ConfigFile.ParameterLine> lines(ModuleSpec spec, List<String[]> params) {
        List<ConfigFile.ParameterLine> out = new ArrayList<>();
        for (String[] p : params) {
            String key = p[0].indexOf('.') < 0 ? spec.namespace() + "." + p[0] : p[0];
            out.add(new ConfigFile.ParameterLine(out.size() + 1, key, p[1]));
        }
        return out;
    }

    /** {@code jar_bytes=}: at least one byte and at most {@code maxUploadBytes}, checked before a byte is read. */
    static int uploadSize(Header request, int maxUploadBytes) throws ProtocolException {
        String t = required(request, "jar_bytes", "the size of the jar in bytes");
        long size;
        try {
            size = Long.parseLong(t);
        } catch (NumberFormatException e) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "jar_bytes=" + ClientText.value(t) + " is not a number of bytes");
        }
        if (size <= 0) {
            throw new ProtocolException(ErrorCode.BAD_REQUEST, "jar_bytes=" + ClientText.value(t)
                    + ": an upload has at least one byte");
        }
        if (size > maxUploadBytes) {
            throw new ProtocolException(ErrorCode.TOO_LARGE, "the jar is " + size + " bytes; this server accepts at most "
                    + maxUploadBytes + " (injection.max_upload_bytes); nothing was read");
        }
        return (int) size;
    }
}
