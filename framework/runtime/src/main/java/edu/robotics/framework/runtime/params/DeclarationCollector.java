package edu.robotics.framework.runtime.params;

import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.ParameterType;
import edu.robotics.framework.ValueCheck;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Collects the parameter declarations of one module, turning relative keys into full ones
 * ({@code lambda_deg} declared by ObjectSensor becomes {@code ObjectSensor.lambda_deg}).
 */
public final class DeclarationCollector implements ParameterDeclarations {
    private final String namespace;
    private final Map<String, ParameterSpec> specs = new LinkedHashMap<>();
    private final Map<String, ValueCheck> checks = new LinkedHashMap<>();
    private final List<String> problems = new ArrayList<>();
    /** The full key of the last declaration, for {@link #live()}; null before the first or after a bad one. */
    private String last;

    /** @param namespace the prefix for relative keys: the module's simple class name */
    public DeclarationCollector(String namespace) {
        this.namespace = namespace;
    }

    /** The full key of a key as a module writes it. */
    public static String fullKey(String namespace, String key) {
        return key.indexOf('.') >= 0 ? key : namespace + "." + key;
    }

    private ParameterDeclarations add(String key, ParameterType type, String def, boolean required, double min,
                                      double max, boolean minExclusive, List<String> choices, String description) {
        last = null;
        if (key == null || key.isBlank() || key.startsWith(".") || key.endsWith(".")) {
            problems.add("malformed parameter key '" + key + "'");
            return this;
        }
        if (min > max) {
            problems.add("parameter " + key + ": min " + min + " > max " + max);
            return this;
        }
        String full = fullKey(namespace, key);
        ParameterSpec spec = new ParameterSpec(full, type, def, required, min, max, minExclusive, choices, description);
        if (def != null) {
            String invalid = spec.validate(def);
            if (invalid != null) {
                problems.add("default of " + full + " is invalid: " + invalid);
                return this;
            }
        }
        ParameterSpec old = specs.putIfAbsent(full, spec);
        if (old != null && old.type() != type) {
            problems.add("parameter " + full + " declared twice with different types");
            return this;
        }
        last = full;
        return this;
    }

    @Override
    public ParameterDeclarations live() {
        if (last == null) {
            problems.add("live() must follow the declaration of a parameter");
            return this;
        }
        if (!last.startsWith(namespace + ".") || last.indexOf('.', namespace.length() + 1) >= 0) {
            problems.add("parameter " + last + " cannot be live: only a module's own keys (without a dot) can");
            return this;
        }
        specs.computeIfPresent(last, (k, s) -> s.asLive());
        return this;
    }

    @Override
    public ParameterDeclarations string(String key, String defaultValue, String description) {
        return add(key, ParameterType.STRING, defaultValue, false, 0, 0, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations requiredString(String key, String description) {
        return add(key, ParameterType.STRING, null, true, 0, 0, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations integer(String key, long defaultValue, long min, long max, String description) {
        return add(key, ParameterType.INTEGER, Long.toString(defaultValue), false, min, max, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations optionalInteger(String key, long min, long max, String description) {
        return add(key, ParameterType.INTEGER, null, false, min, max, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations real(String key, double defaultValue, double min, double max, String description) {
        return add(key, ParameterType.REAL, Double.toString(defaultValue), false, min, max, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations realAbove(String key, double defaultValue, double min, double max, String description) {
        return add(key, ParameterType.REAL, Double.toString(defaultValue), false, min, max, true, List.of(), description);
    }

    @Override
    public ParameterDeclarations optionalReal(String key, double min, double max, String description) {
        return add(key, ParameterType.REAL, null, false, min, max, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations bool(String key, boolean defaultValue, String description) {
        return add(key, ParameterType.BOOLEAN, Boolean.toString(defaultValue), false, 0, 0, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations choice(String key, String defaultValue, List<String> choices, String description) {
        if (choices.isEmpty()) {
            problems.add("parameter " + key + " has no choices");
            return this;
        }
        return add(key, ParameterType.CHOICE, defaultValue, false, 0, 0, false, choices, description);
    }

    @Override
    public ParameterDeclarations path(String key, String defaultValue, String description) {
        return add(key, ParameterType.PATH, defaultValue, false, 0, 0, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations requiredPath(String key, String description) {
        return add(key, ParameterType.PATH, null, true, 0, 0, false, List.of(), description);
    }

    @Override
    public ParameterDeclarations check(String key, ValueCheck check) {
        String full = fullKey(namespace, key);
        ParameterSpec spec = specs.get(full);
        if (spec == null) {
            problems.add("check for parameter " + full + ", which is not declared (declare it first)");
            return this;
        }
        if (spec.defaultValue() != null) {
            String invalid = check.problem(spec.defaultValue().strip());
            if (invalid != null) {
                problems.add("default of " + full + " is invalid: " + invalid);
                return this;
            }
        }
        checks.merge(full, check, (a, b) -> v -> {
            String first = a.problem(v);
            return first != null ? first : b.problem(v);
        });
        return this;
    }

    /** The checks beyond the type, by full key. */
    public Map<String, ValueCheck> checks() {
        return checks;
    }

    /** The declarations, by full key, in declaration order. */
    public Map<String, ParameterSpec> specs() {
        return specs;
    }

    /** Programming errors in the declarations (reported as configuration errors against the module line). */
    public List<String> problems() {
        return problems;
    }
}
