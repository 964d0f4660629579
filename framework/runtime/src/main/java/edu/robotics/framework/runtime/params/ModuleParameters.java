package edu.robotics.framework.runtime.params;

import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.ParameterType;
import edu.robotics.framework.Parameters;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.OptionalLong;

/**
 * {@link Parameters} of one module over the system's {@link ParameterTable}: relative keys resolve
 * in the module's namespace; values were validated when the system was assembled. Values set while
 * the system runs (live parameters) come from an overlay that takes precedence over the table.
 */
public final class ModuleParameters implements Parameters {
    private final String namespace;
    private final ParameterTable table;
    /** Values set while the system runs, by full key; written on the module's strand ({@link #setLive}). */
    private final Map<String, ParameterTable.Value> live = new ConcurrentHashMap<>();

    /** @param namespace the module's simple class name, or {@code null} for full keys only (devices) */
    public ModuleParameters(String namespace, ParameterTable table) {
        this.namespace = namespace;
        this.table = table;
    }

    /**
     * Gives a live parameter a new value (validated by the caller against its declaration). The
     * runtime calls it on the module's own strand, so the module never sees a value change during a
     * callback.
     */
    public void setLive(String fullKey, ParameterTable.Value value) {
        live.put(fullKey, value);
    }

    /** The value set live for a full key, if any. */
    public java.util.Optional<ParameterTable.Value> liveValue(String fullKey) {
        return java.util.Optional.ofNullable(live.get(fullKey));
    }

    private ParameterTable.Value value(ParameterSpec s) {
        ParameterTable.Value v = live.get(s.key());
        return v != null ? v : table.values().get(s.key());
    }

    private ParameterSpec spec(String key, ParameterType... types) {
        String full = namespace == null ? key : DeclarationCollector.fullKey(namespace, key);
        ParameterSpec s = table.specs().get(full);
        if (s == null) {
            throw new IllegalArgumentException("parameter " + full + " was not declared"
                    + (namespace == null ? "" : " by " + namespace + " (declare it in declareParameters)"));
        }
        for (ParameterType t : types) {
            if (s.type() == t) {
                return s;
            }
        }
        throw new IllegalArgumentException("parameter " + full + " is " + s.type() + ", not read as " + types[0]);
    }

    private String text(ParameterSpec s) {
        ParameterTable.Value v = value(s);
        return v != null ? v.text().strip() : s.defaultValue();
    }

    private String requireText(ParameterSpec s) {
        String t = text(s);
        if (t == null) {
            throw new IllegalArgumentException("parameter " + s.key() + " has no value and no default; read it with an optional... getter");
        }
        return t;
    }

    @Override
    public String string(String key) {
        return requireText(spec(key, ParameterType.STRING, ParameterType.CHOICE, ParameterType.PATH));
    }

    @Override
    public Optional<String> optionalString(String key) {
        return Optional.ofNullable(text(spec(key, ParameterType.STRING, ParameterType.CHOICE, ParameterType.PATH)));
    }

    @Override
    public Path path(String key) {
        return Path.of(requireText(spec(key, ParameterType.PATH)));
    }

    @Override
    public Optional<Path> optionalPath(String key) {
        return Optional.ofNullable(text(spec(key, ParameterType.PATH))).map(Path::of);
    }

    @Override
    public long integer(String key) {
        return Long.parseLong(requireText(spec(key, ParameterType.INTEGER)));
    }

    @Override
    public OptionalLong optionalInteger(String key) {
        String t = text(spec(key, ParameterType.INTEGER));
        return t == null ? OptionalLong.empty() : OptionalLong.of(Long.parseLong(t));
    }

    @Override
    public double real(String key) {
        return Double.parseDouble(requireText(spec(key, ParameterType.REAL)));
    }

    @Override
    public OptionalDouble optionalReal(String key) {
        String t = text(spec(key, ParameterType.REAL));
        return t == null ? OptionalDouble.empty() : OptionalDouble.of(Double.parseDouble(t));
    }

    @Override
    public boolean bool(String key) {
        return Boolean.parseBoolean(requireText(spec(key, ParameterType.BOOLEAN)).toLowerCase(java.util.Locale.ROOT));
    }

    @Override
    public boolean isSet(String key) {
        ParameterSpec s = spec(key, ParameterType.values());
        return value(s) != null;
    }

    @Override
    public String origin(String key) {
        ParameterSpec s = spec(key, ParameterType.values());
        ParameterTable.Value v = value(s);
        return v == null ? "default" : v.origin();
    }
}
