package edu.robotics.framework.runtime.params;

import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.ParameterType;
import edu.robotics.framework.Parameters;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.OptionalLong;

/**
 * {@link Parameters} of one module over the system's {@link ParameterTable}: relative keys resolve
 * in the module's namespace; values were validated when the system was assembled.
 */
public final class ModuleParameters implements Parameters {
    private final String namespace;
    private final ParameterTable table;

    /** @param namespace the module's simple class name, or {@code null} for full keys only (devices) */
    public ModuleParameters(String namespace, ParameterTable table) {
        this.namespace = namespace;
        this.table = table;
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
        ParameterTable.Value v = table.values().get(s.key());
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
        return requireText(spec(key, ParameterType.STRING, ParameterType.CHOICE));
    }

    @Override
    public Optional<String> optionalString(String key) {
        return Optional.ofNullable(text(spec(key, ParameterType.STRING, ParameterType.CHOICE)));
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
    public Optional<edu.robotics.framework.data.Pose2D> pose(String key) {
        String t = text(spec(key, ParameterType.POSE));
        return t == null ? Optional.empty() : Optional.of(edu.robotics.framework.data.Pose2D.parse(t));
    }

    @Override
    public boolean isSet(String key) {
        ParameterSpec s = spec(key, ParameterType.values());
        return table.values().containsKey(s.key());
    }

    @Override
    public String origin(String key) {
        ParameterSpec s = spec(key, ParameterType.values());
        ParameterTable.Value v = table.values().get(s.key());
        return v == null ? "default" : v.origin();
    }
}
