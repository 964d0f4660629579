package edu.robotics.framework.runtime;

import edu.robotics.framework.ModuleState;
import edu.robotics.framework.ParameterSpec;
import edu.robotics.framework.runtime.params.ModuleParameters;
import edu.robotics.framework.runtime.params.ParameterTable;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Reading every declared parameter of a running system, and setting those a module declared
 * {@linkplain edu.robotics.framework.ParameterDeclarations#live() live}. A new value is validated
 * exactly like a configuration value ({@link ParameterSpec#validate}); an invalid one is refused with
 * the reason and the old value stays. An accepted value is applied on the strand of every module of
 * the key's namespace (repeated instances share it): it enters the live overlay that the modules'
 * {@code Parameters} read, then {@code parametersChanged} is called, so the module never sees a value
 * change in the middle of a callback. Values set live are not written back to the configuration file.
 */
final class LiveParameters {
    private static final Logger LOG = LoggerFactory.getLogger("robot.parameters");

    private final HostedModules modules;
    private final Duration bound;
    private final List<Consumer<LiveControls.Parameter>> listeners = new CopyOnWriteArrayList<>();

    LiveParameters(HostedModules modules, Duration bound) {
        this.modules = modules;
        this.bound = bound;
    }

    /** Every declared parameter with its current value, in declaration order. */
    List<LiveControls.Parameter> all() {
        List<LiveControls.Parameter> out = new ArrayList<>();
        for (ParameterSpec s : modules.parameters().specs().values()) {
            out.add(describe(s));
        }
        return out;
    }

    Optional<LiveControls.Parameter> get(String key) {
        ParameterSpec s = modules.parameters().specs().get(key);
        return s == null ? Optional.empty() : Optional.of(describe(s));
    }

    private LiveControls.Parameter describe(ParameterSpec s) {
        ParameterTable.Value v = null;
        if (s.live()) {
            List<ModuleHost> owners = owners(s.key());
            v = owners.isEmpty() ? null : parametersOf(owners.get(0)).liveValue(s.key()).orElse(null);
        }
        if (v == null) {
            v = modules.parameters().values().get(s.key());
        }
        return new LiveControls.Parameter(s, v == null ? s.defaultValue() : v.text().strip(),
                v == null ? "default" : v.origin());
    }

    /**
     * Sets a live parameter.
     *
     * @param origin who set it, for {@code Parameters.origin} and the log ({@code "live from 127.0.0.1:5321"})
     * @return the parameter with its new value
     * @throws LiveControls.RefusedException saying why: unknown key, not live, invalid value, or no
     *         module of its namespace is running
     */
    LiveControls.Parameter set(String key, String text, String origin) throws LiveControls.RefusedException {
        ParameterSpec s = modules.parameters().specs().get(key);
        if (s == null) {
            throw new LiveControls.RefusedException("unknown parameter " + key);
        }
        if (!s.live()) {
            throw new LiveControls.RefusedException(key + " is read at configuration only; its module does not"
                    + " declare it live");
        }
        String invalid = s.validate(text);
        if (invalid != null) {
            throw new LiveControls.RefusedException(invalid);
        }
        List<ModuleHost> owners = owners(key);
        if (owners.isEmpty()) {
            throw new LiveControls.RefusedException("no running module reads " + key);
        }
        ParameterTable.Value value = new ParameterTable.Value(text.strip(), origin);
        for (ModuleHost h : owners) {
            try {
                h.strand().call(() -> {
                    parametersOf(h).setLive(key, value);
                    h.invoke("parametersChanged", () -> h.module().parametersChanged(Set.of(key)));
                    return null;
                }, bound);
            } catch (Exception e) {
                // the value is in place (or will be once the strand runs the action); the module is late to hear it
                LOG.warn("module {} did not take {}={} within {} ms: {}", h.name(), key, text.strip(), bound.toMillis(),
                        e.toString());
            }
        }
        LOG.info("{}={} set live ({})", key, text.strip(), origin);
        LiveControls.Parameter now = describe(s);
        for (Consumer<LiveControls.Parameter> l : listeners) {
            try {
                l.accept(now);
            } catch (RuntimeException e) {
                LOG.warn("parameter listener failed: {}", e.toString());
            }
        }
        return now;
    }

    /** Calls {@code listener} (on the setting thread) after every accepted change. */
    edu.robotics.framework.Subscription onChange(Consumer<LiveControls.Parameter> listener) {
        listeners.add(listener);
        return () -> listeners.remove(listener);
    }

    /** The modules that read a key of their own namespace, and still run. */
    private List<ModuleHost> owners(String key) {
        String namespace = key.substring(0, key.indexOf('.'));
        List<ModuleHost> owners = new ArrayList<>();
        for (ModuleHost h : modules.all()) {
            if (h.spec().namespace().equals(namespace) && h.state() != ModuleState.FAILED
                    && h.state() != ModuleState.CLOSED) {
                owners.add(h);
            }
        }
        return owners;
    }

    private static ModuleParameters parametersOf(ModuleHost h) {
        return (ModuleParameters) h.context().parameters();
    }
}
