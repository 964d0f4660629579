package edu.robotics.framework.runtime.params;

import edu.robotics.framework.ParameterSpec;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The system's validated parameters: every declaration with its configured value (or none, so the
 * default applies) and where the value came from. Immutable once built.
 */
public final class ParameterTable {

    /** A configured value and its origin ({@code robot.conf:12}). */
    public record Value(String text, String origin) {
    }

    private final Map<String, ParameterSpec> specs;
    private final Map<String, Value> values;

    public ParameterTable(Map<String, ParameterSpec> specs, Map<String, Value> values) {
        this.specs = Collections.unmodifiableMap(new LinkedHashMap<>(specs));
        this.values = Collections.unmodifiableMap(new LinkedHashMap<>(values));
    }

    public Map<String, ParameterSpec> specs() {
        return specs;
    }

    public Map<String, Value> values() {
        return values;
    }

    /** A copy with more declarations and values (a module injected at run time). */
    public ParameterTable plus(Map<String, ParameterSpec> moreSpecs, Map<String, Value> moreValues) {
        Map<String, ParameterSpec> s = new LinkedHashMap<>(specs);
        s.putAll(moreSpecs);
        Map<String, Value> v = new LinkedHashMap<>(values);
        v.putAll(moreValues);
        return new ParameterTable(s, v);
    }
}
