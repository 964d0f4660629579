package edu.robotics.framework.runtime;

import edu.robotics.framework.runtime.loading.ModuleClassFinder;
import edu.robotics.framework.runtime.params.ParameterTable;
import java.util.List;

/**
 * A validated system, ready to start: modules in start-up order and the parameter table. Made by
 * the {@link SystemAssembler} from a configuration file, or directly by the test kit.
 *
 * @param source     where it came from (the configuration file name) for messages
 * @param modules    modules in start-up order
 * @param parameters validated parameters
 * @param finder     the class finder whose plugin jars the modules came from (closed with the system)
 */
public record SystemPlan(String source, List<ModuleSpec> modules, ParameterTable parameters, ModuleClassFinder finder) {

    public SystemPlan {
        modules = List.copyOf(modules);
    }
}
