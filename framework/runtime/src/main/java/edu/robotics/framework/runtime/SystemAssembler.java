package edu.robotics.framework.runtime;

import edu.robotics.framework.IModule;
import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.ParameterType;
import edu.robotics.framework.ValueCheck;
import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import edu.robotics.framework.runtime.loading.ModuleClassFinder;
import edu.robotics.framework.runtime.params.DeclarationCollector;
import edu.robotics.framework.runtime.params.ParameterTable;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;

/**
 * Turns a configuration file into a {@link SystemPlan}: resolves module types and classes (class
 * path and plugins), instantiates the modules, collects their parameter declarations and
 * validates every parameter line against them. It reports every error it finds, each naming file
 * and line, rather than stopping at the first; nothing is configured or started here, which is what
 * makes {@code --check} safe.
 */
public final class SystemAssembler {
    private final ClassLoader application;

    public SystemAssembler(ClassLoader application) {
        this.application = application;
    }

    public SystemAssembler() {
        this(SystemAssembler.class.getClassLoader());
    }

    /** Assembles a plan, or throws with all errors. */
    public SystemPlan assemble(ConfigFile config) throws InvalidConfigurationException {
        String file = config.name();
        List<ConfigError> errors = new ArrayList<>(config.errors());
        if (config.modules().isEmpty() && errors.isEmpty()) {
            // an empty file, or one of parameters only, would otherwise run the three core modules and nothing else
            errors.add(new ConfigError(file, 0, "names no module: a configuration has one Type=ClassName line"
                    + " per module (e.g. ISensor=edu.robotics.SickLMS200); to run only the core modules, e.g. to"
                    + " inject modules later, name one of them: ICollaborationSpace=edu.robotics.DCS"));
        }
        ModuleClassFinder finder = new ModuleClassFinder(application);
        try {
            addPluginDirectory(config, finder, errors);
            List<ModuleSpec> modules = resolveModules(config, finder, errors);
            ParameterTable table = resolveParameters(config.name(), config.directory(), config.parameters(), modules,
                    errors);
            InjectionSettings.check(config, table, errors);
            LiveSettings.check(config, table, errors);
            if (!errors.isEmpty()) {
                // in line order, whichever check found them; errors about the whole file (line 0) first
                errors.sort(Comparator.comparingInt(ConfigError::line));
                throw new InvalidConfigurationException(errors);
            }
            modules.sort(Comparator.comparingInt(m -> m.type().ordinal()));
            return new SystemPlan(file, modules, table, finder);
        } catch (InvalidConfigurationException | RuntimeException e) {
            finder.close();
            throw e;
        }
    }

    /**
     * Validates a system built from module instances rather than a file (test kit, embedding
     * applications): names the modules, checks the single types, collects declarations and validates
     * the parameters. Missing core modules are not added here.
     */
    public SystemPlan planFor(String source, List<ModuleSpec> instances, List<ConfigFile.ParameterLine> params)
            throws InvalidConfigurationException {
        List<ConfigError> errors = new ArrayList<>();
        Map<ModuleType, Integer> count = new EnumMap<>(ModuleType.class);
        Map<String, Integer> nameCount = new HashMap<>();
        List<ModuleSpec> named = new ArrayList<>();
        for (ModuleSpec s : instances) {
            int n = count.merge(s.type(), 1, Integer::sum);
            if (s.type().single() && n > 1) {
                errors.add(new ConfigError(source, 0, "second " + s.type().configName() + ": a system has exactly one"));
            }
            String simple = s.instance().getClass().getSimpleName();
            int k = nameCount.merge(simple, 1, Integer::sum);
            named.add(new ModuleSpec(s.type(), k == 1 ? simple : simple + "#" + k, s.instance(), s.origin(), s.plugin()));
        }
        for (ModuleType t : ModuleType.values()) {
            if (t.single() && !count.containsKey(t)) {
                errors.add(new ConfigError(source, 0, "no " + t.configName()));
            }
        }
        ConfigFile pseudo = ConfigFile.parse(source, null, "");
        ParameterTable table = resolveParameters(source, null, params, named, errors);
        if (!errors.isEmpty()) {
            throw new InvalidConfigurationException(errors);
        }
        named.sort(Comparator.comparingInt(m -> m.type().ordinal()));
        return new SystemPlan(pseudo.name(), named, table, new ModuleClassFinder(application));
    }

    private void addPluginDirectory(ConfigFile config, ModuleClassFinder finder, List<ConfigError> errors) {
        for (ConfigFile.ParameterLine p : config.parameters()) {
            if (!p.key().equals("modules.dir") || p.value().isBlank()) {
                continue; // a blank value is reported by the parameter check
            }
            Path dir = Path.of(resolvePath(config.directory(), p.value()));
            if (!Files.isDirectory(dir)) {
                errors.add(new ConfigError(config.name(), p.line(), "modules.dir=" + p.value() + ": " + dir
                        + " is not a directory (it is resolved relative to the configuration file)"));
                continue;
            }
            try {
                for (String problem : finder.addPluginDirectory(dir)) {
                    errors.add(new ConfigError(config.name(), p.line(), problem));
                }
            } catch (IOException e) {
                errors.add(new ConfigError(config.name(), p.line(), "cannot list plugin directory " + dir + ": " + e));
            }
        }
    }

    private List<ModuleSpec> resolveModules(ConfigFile config, ModuleClassFinder finder, List<ConfigError> errors) {
        String file = config.name();
        List<ModuleSpec> out = new ArrayList<>();
        Map<ModuleType, Integer> firstLine = new EnumMap<>(ModuleType.class);
        Map<String, Integer> nameCount = new HashMap<>();
        List<String> known = BuiltInModules.classNames(application);
        List<String> typeNames = new ArrayList<>();
        for (ModuleType t : ModuleType.values()) {
            typeNames.add(t.configName());
        }
        for (ConfigFile.ModuleLine line : config.modules()) {
            Optional<ModuleType> type = ModuleType.byConfigName(line.type());
            if (type.isEmpty()) {
                errors.add(new ConfigError(file, line.line(), "unknown module type '" + line.type()
                        + "': expected one of " + ModuleType.allConfigNames() + Suggestions.didYouMean(line.type(), typeNames)));
                continue;
            }
            ModuleType t = type.get();
            if (t.single()) {
                Integer first = firstLine.putIfAbsent(t, line.line());
                if (first != null) {
                    errors.add(new ConfigError(file, line.line(), "second " + t.configName() + " (the first is at line "
                            + first + "): a system has exactly one"));
                    continue;
                }
            }
            instantiate(file, line.line(), t, line.className(), finder, known, errors).ifPresent(spec -> {
                out.add(spec);
            });
        }
        for (ModuleType t : ModuleType.values()) {
            if (t.single() && !firstLine.containsKey(t)) {
                instantiate(file, 0, t, t.defaultClass(), finder, known, errors).ifPresent(out::add);
            }
        }
        // instance names: simple class names, with #2, #3 for repeats
        List<ModuleSpec> named = new ArrayList<>();
        for (ModuleSpec s : out) {
            String simple = s.instance().getClass().getSimpleName();
            int n = nameCount.merge(simple, 1, Integer::sum);
            named.add(new ModuleSpec(s.type(), n == 1 ? simple : simple + "#" + n, s.instance(), s.origin(), s.plugin()));
        }
        return named;
    }

    private Optional<ModuleSpec> instantiate(String file, int lineNo, ModuleType type, String className,
                                             ModuleClassFinder finder, List<String> known, List<ConfigError> errors) {
        Optional<ModuleClassFinder.Found> found = finder.find(className);
        if (found.isEmpty()) {
            List<String> simpleMatches = new ArrayList<>();
            String simple = className.substring(className.lastIndexOf('.') + 1);
            for (String k : known) {
                if (k.substring(k.lastIndexOf('.') + 1).equalsIgnoreCase(simple)) {
                    simpleMatches.add(k);
                }
            }
            String hint = !simpleMatches.isEmpty() ? " (did you mean " + simpleMatches.get(0) + "?)"
                    : Suggestions.didYouMean(className, known);
            errors.add(new ConfigError(file, lineNo, "class " + className + " not found on the class path"
                    + " or in modules.dir" + hint));
            return Optional.empty();
        }
        try {
            IModule m = ModuleFactory.create(found.get().type(), type);
            String origin = lineNo > 0 ? file + ":" + lineNo : "default";
            return Optional.of(new ModuleSpec(type, className, m, origin, found.get().plugin()));
        } catch (ModuleFactory.RefusedException e) {
            errors.add(new ConfigError(file, lineNo, e.getMessage()));
        }
        return Optional.empty();
    }

    /**
     * Validates the parameter lines against the declarations. A relative {@code PATH} value is resolved
     * against {@code directory}, the configuration file's (absolute) directory, as {@code modules.dir}
     * is; without a file ({@code null}: test kit, embedding applications) it stays as written.
     */
    private ParameterTable resolveParameters(String file, Path directory, List<ConfigFile.ParameterLine> lines,
                                             List<ModuleSpec> modules, List<ConfigError> errors) {
        Map<String, ParameterSpec> specs = new LinkedHashMap<>();
        Map<String, List<ValueCheck>> checks = new HashMap<>();
        Map<String, String> declaredBy = new HashMap<>();
        Map<String, Integer> declarerLine = new HashMap<>();
        DeclarationCollector runtime = new DeclarationCollector("runtime");
        RuntimeSettings.declare(runtime);
        merge(runtime, "the runtime", 0, specs, declaredBy, declarerLine, file, errors);
        runtime.checks().forEach((k, c) -> checks.computeIfAbsent(k, x -> new ArrayList<>()).add(c));
        for (ModuleSpec m : modules) {
            DeclarationCollector c = new DeclarationCollector(m.namespace());
            int line = lineOf(m.origin());
            try {
                m.instance().declareParameters(c);
            } catch (RuntimeException | LinkageError e) {
                errors.add(new ConfigError(file, line, m.name() + ".declareParameters threw " + e));
                continue;
            }
            for (String problem : c.problems()) {
                errors.add(new ConfigError(file, line, m.name() + ": " + problem));
            }
            merge(c, m.name(), line, specs, declaredBy, declarerLine, file, errors);
            c.checks().forEach((k, check) -> checks.computeIfAbsent(k, x -> new ArrayList<>()).add(check));
        }
        Map<String, ParameterTable.Value> values = new LinkedHashMap<>();
        Map<String, Integer> seenAt = new HashMap<>();
        for (ConfigFile.ParameterLine p : lines) {
            Integer first = seenAt.putIfAbsent(p.key(), p.line());
            if (first != null) {
                errors.add(new ConfigError(file, p.line(), p.key() + " is set twice (first at line " + first
                        + "): remove one"));
                continue;
            }
            ParameterSpec spec = specs.get(p.key());
            if (spec == null) {
                errors.add(new ConfigError(file, p.line(), unknownParameter(p.key(), specs, modules)));
                continue;
            }
            String invalid = spec.validate(p.value());
            for (ValueCheck check : checks.getOrDefault(p.key(), List.of())) {
                if (invalid == null) {
                    String problem = check.problem(p.value().strip());
                    invalid = problem == null ? null : p.key() + "=" + p.value() + ": " + problem;
                }
            }
            if (invalid != null) {
                errors.add(new ConfigError(file, p.line(), invalid));
                continue;
            }
            String value = spec.type() == ParameterType.PATH ? resolvePath(directory, p.value()) : p.value();
            values.put(p.key(), new ParameterTable.Value(value, file + ":" + p.line()));
        }
        for (ParameterSpec s : specs.values()) {
            if (s.required() && !values.containsKey(s.key()) && !seenAt.containsKey(s.key())) {
                errors.add(new ConfigError(file, declarerLine.getOrDefault(s.key(), 0), declaredBy.get(s.key())
                        + " needs " + s.key() + "=...: " + s.description()));
            }
        }
        return new ParameterTable(specs, values);
    }

    /** A path as written in a configuration file in {@code directory}: absolute ones as they are. */
    static String resolvePath(Path directory, String written) {
        Path path = Path.of(written.strip());
        return directory == null || path.isAbsolute() ? path.toString() : directory.resolve(path).toString();
    }

    private static void merge(DeclarationCollector c, String who, int line, Map<String, ParameterSpec> specs,
                              Map<String, String> declaredBy, Map<String, Integer> declarerLine, String file,
                              List<ConfigError> errors) {
        for (ParameterSpec s : c.specs().values()) {
            ParameterSpec old = specs.putIfAbsent(s.key(), s);
            if (old == null) {
                declaredBy.put(s.key(), who);
                declarerLine.put(s.key(), line);
            } else if (old.type() != s.type()) {
                errors.add(new ConfigError(file, line, who + " declares " + s.key() + " as " + s.type() + " but "
                        + declaredBy.get(s.key()) + " declares it as " + old.type()));
            }
        }
    }

    private static String unknownParameter(String key, Map<String, ParameterSpec> specs, List<ModuleSpec> modules) {
        String prefix = key.substring(0, key.indexOf('.') + 1);
        Set<String> samePrefix = new TreeSet<>();
        for (String k : specs.keySet()) {
            if (k.startsWith(prefix)) {
                samePrefix.add(k);
            }
        }
        String hint = Suggestions.didYouMean(key, specs.keySet());
        if (!samePrefix.isEmpty()) {
            return "unknown parameter " + key + hint + ": " + prefix.substring(0, prefix.length() - 1)
                    + " accepts " + String.join(", ", samePrefix);
        }
        Set<String> namespaces = new TreeSet<>();
        for (String k : specs.keySet()) {
            namespaces.add(k.substring(0, k.indexOf('.')));
        }
        return "unknown parameter " + key + hint + ": no module of this system declares parameters under '"
                + prefix.substring(0, prefix.length() - 1) + "' (known: " + String.join(", ", namespaces) + ")";
    }

    private static int lineOf(String origin) {
        int colon = origin.lastIndexOf(':');
        if (colon < 0) {
            return 0;
        }
        try {
            return Integer.parseInt(origin.substring(colon + 1));
        } catch (NumberFormatException e) {
            return 0;
        }
    }
}
