package edu.robotics.framework.runtime;

import edu.robotics.framework.IModule;
import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.List;

/**
 * Creates a module instance from a class, checking first that it can be one of the declared type:
 * implements the type's interface, is concrete and public, has a public no-argument constructor.
 * Used by the configuration loader and by run-time injection, so both refuse the same things with
 * the same words.
 */
public final class ModuleFactory {
    private ModuleFactory() {
    }

    /** Why a class cannot be created as a module of a type. */
    public static final class RefusedException extends Exception {
        public RefusedException(String message) {
            super(message);
        }
    }

    /** Instantiates {@code c} as a module of {@code type}, or says precisely why not. */
    public static IModule create(Class<?> c, ModuleType type) throws RefusedException {
        String className = c.getName();
        if (!type.api().isAssignableFrom(c)) {
            List<String> roles = new ArrayList<>();
            for (ModuleType t : ModuleType.values()) {
                if (t.api().isAssignableFrom(c)) {
                    roles.add(t.configName());
                }
            }
            throw new RefusedException(className + " " + (roles.isEmpty()
                    ? "is not a framework module (it implements no module type)"
                    : "is an " + String.join(" and ", roles) + ", not an " + type.configName()
                    + " (write " + roles.get(0) + "=" + className + ")"));
        }
        if (c.isInterface() || Modifier.isAbstract(c.getModifiers())) {
            throw new RefusedException(className + " is abstract: name a concrete class");
        }
        if (!Modifier.isPublic(c.getModifiers())) {
            throw new RefusedException(className + " is not public");
        }
        Constructor<?> ctor;
        try {
            ctor = c.getConstructor();
        } catch (NoSuchMethodException e) {
            throw new RefusedException(className + " has no public no-argument constructor");
        }
        try {
            return (IModule) ctor.newInstance();
        } catch (InvocationTargetException e) {
            throw new RefusedException("constructor of " + className + " threw " + e.getCause());
        } catch (ReflectiveOperationException | LinkageError e) {
            throw new RefusedException("cannot instantiate " + className + ": " + e);
        }
    }
}
