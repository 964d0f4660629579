package edu.robotics.framework.runtime;

import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.params.DeclarationCollector;
import edu.robotics.framework.runtime.params.ParameterTable;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Validates the parameters of a module injected at run time against its declarations and the
 * running system's table: only its own keys or not-yet-set device keys may be given, values must be
 * valid, required ones present, and nothing already configured can change under a running module.
 */
final class InjectedParameters {
    private InjectedParameters() {
    }

    static ParameterTable extend(ParameterTable table, ModuleSpec spec, List<ConfigFile.ParameterLine> lines)
            throws ModuleChangeException {
        DeclarationCollector c = new DeclarationCollector(spec.namespace());
        try {
            spec.instance().declareParameters(c);
        } catch (RuntimeException | LinkageError e) {
            throw new ModuleChangeException(spec.name() + ".declareParameters threw " + e, e);
        }
        List<String> errors = new ArrayList<>(c.problems());
        Map<String, ParameterSpec> newSpecs = new LinkedHashMap<>();
        for (ParameterSpec s : c.specs().values()) {
            ParameterSpec existing = table.specs().get(s.key());
            if (existing != null && existing.type() != s.type()) {
                errors.add(s.key() + " is declared as " + s.type() + " but the running system has it as " + existing.type());
            } else if (existing == null) {
                newSpecs.put(s.key(), s);
            }
        }
        Map<String, ParameterTable.Value> newValues = new LinkedHashMap<>();
        for (ConfigFile.ParameterLine line : lines) {
            ParameterSpec s = c.specs().get(line.key());
            if (s == null) {
                errors.add("unknown parameter " + line.key() + ": " + spec.name() + " accepts "
                        + String.join(", ", c.specs().keySet()));
                continue;
            }
            String invalid = s.validate(line.value());
            if (invalid != null) {
                errors.add(invalid);
                continue;
            }
            ParameterTable.Value current = table.values().get(line.key());
            if (current != null && !current.text().strip().equals(line.value().strip())) {
                errors.add(line.key() + " is already " + current.text() + " (" + current.origin()
                        + "): a running system's parameter cannot change");
                continue;
            }
            if (newValues.put(line.key(), new ParameterTable.Value(line.value(), spec.origin())) != null) {
                errors.add(line.key() + " is given twice");
            }
        }
        for (ParameterSpec s : c.specs().values()) {
            if (s.required() && !newValues.containsKey(s.key()) && !table.values().containsKey(s.key())) {
                errors.add(spec.name() + " needs " + s.key() + "=...: " + s.description());
            }
        }
        if (!errors.isEmpty()) {
            throw new ModuleChangeException(String.join("; ", errors));
        }
        return table.plus(newSpecs, newValues);
    }
}
