package edu.robotics.framework.runtime;

import edu.robotics.framework.Resource;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;

/** Actuators provided by devices, looked up by resource and interface type. Thread-safe. */
final class ActuatorRegistry {
    private final Map<Resource, Map<Class<?>, Object>> actuators = new ConcurrentHashMap<>();

    <A> void provide(Resource resource, Class<A> type, A actuator) {
        if (!type.isInstance(actuator)) {
            throw new IllegalArgumentException(actuator + " is not a " + type.getName());
        }
        actuators.computeIfAbsent(resource, r -> new ConcurrentHashMap<>()).put(type, actuator);
    }

    <A> Optional<A> find(Resource resource, Class<A> type) {
        Map<Class<?>, Object> m = actuators.get(resource);
        return m == null ? Optional.empty() : Optional.ofNullable(type.cast(m.get(type)));
    }

    /** Whether any actuator is provided under this resource. */
    boolean provides(Resource resource) {
        Map<Class<?>, Object> m = actuators.get(resource);
        return m != null && !m.isEmpty();
    }

    void remove(Object actuator) {
        for (Map<Class<?>, Object> m : actuators.values()) {
            m.values().removeIf(a -> a == actuator);
        }
    }
}
