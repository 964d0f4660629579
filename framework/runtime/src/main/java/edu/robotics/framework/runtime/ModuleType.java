package edu.robotics.framework.runtime;

import edu.robotics.framework.IAdviser;
import edu.robotics.framework.IArbiter;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.IModule;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.ITaskExecutor;
import java.util.Optional;

/**
 * The module types a configuration line can name, in start-up order: the space first, so every
 * other module can post while it configures; advisers last, so everything they read exists.
 */
public enum ModuleType {
    /** {@code ICollaborationSpace=...}: exactly one per system. */
    SPACE("ICollaborationSpace", ICollaborationSpace.class, true, "edu.robotics.DCS"),
    /** {@code ITaskExecutor=...}: exactly one. */
    EXECUTOR("ITaskExecutor", ITaskExecutor.class, true, "edu.robotics.DfltExecutor"),
    /** {@code IArbiter=...}: exactly one. */
    ARBITER("IArbiter", IArbiter.class, true, "edu.robotics.DfltArbiter"),
    /** {@code ISensor=...}: any number. */
    SENSOR("ISensor", ISensor.class, false, null),
    /** {@code IAdviser=...} (or {@code IAdvisor=...}, as the paper also writes it): any number. */
    ADVISER("IAdviser", IAdviser.class, false, null);

    /** The paper writes both IAdviser and IAdvisor: the second spelling names the same type. */
    private static final String ADVISOR_SPELLING = "IAdvisor";

    private final String configName;
    private final Class<? extends IModule> api;
    private final boolean single;
    private final String defaultClass;

    ModuleType(String configName, Class<? extends IModule> api, boolean single, String defaultClass) {
        this.configName = configName;
        this.api = api;
        this.single = single;
        this.defaultClass = defaultClass;
    }

    /** The name used in configuration files, e.g. {@code ISensor}. */
    public String configName() {
        return configName;
    }

    /** The interface a module of this type implements. */
    public Class<? extends IModule> api() {
        return api;
    }

    /** Whether a system has exactly one module of this type. */
    public boolean single() {
        return single;
    }

    /** The stock implementation used when a configuration leaves a single type out, or null. */
    public String defaultClass() {
        return defaultClass;
    }

    /**
     * The type with this configuration name (case-sensitive, as the paper writes them); {@code IAdvisor}
     * is taken for {@code IAdviser}.
     */
    public static Optional<ModuleType> byConfigName(String name) {
        if (ADVISOR_SPELLING.equals(name)) {
            return Optional.of(ADVISER);
        }
        for (ModuleType t : values()) {
            if (t.configName.equals(name)) {
                return Optional.of(t);
            }
        }
        return Optional.empty();
    }

    /** The type a module instance implements, preferring the most specific role. */
    public static Optional<ModuleType> of(IModule module) {
        for (ModuleType t : values()) {
            if (t.api.isInstance(module)) {
                return Optional.of(t);
            }
        }
        return Optional.empty();
    }

    /** All configuration names, for error messages. */
    public static String allConfigNames() {
        StringBuilder sb = new StringBuilder();
        for (ModuleType t : values()) {
            if (sb.length() > 0) {
                sb.append(", ");
            }
            sb.append(t.configName);
        }
        return sb.toString();
    }
}
