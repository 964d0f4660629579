package edu.robotics.framework.runtime.loading;

import java.io.IOException;
import java.net.URL;
import java.util.Collections;
import java.util.Enumeration;

/**
 * The parent of every plugin class loader: it exposes the Java platform, SLF4J and the framework
 * API ({@code edu.robotics.framework.*}) and nothing else, so a plugin cannot reach into the
 * runtime or other modules, and two plugins cannot see each other's classes.
 */
public final class ApiOnlyClassLoader extends ClassLoader {
    private static final String[] VISIBLE = {"edu.robotics.framework.", "org.slf4j."};
    private static final String[] HIDDEN = {"edu.robotics.framework.runtime.", "edu.robotics.framework.testkit."};

    static {
        registerAsParallelCapable();
    }

    private final ClassLoader application;

    /** @param application the loader that holds the framework API (the runtime's own loader) */
    public ApiOnlyClassLoader(ClassLoader application) {
        super("framework-api", ClassLoader.getPlatformClassLoader());
        this.application = application;
    }

    /** Whether a class or resource name (dotted or slashed) belongs to the exposed API. */
    public static boolean visible(String name) {
        String dotted = name.replace('/', '.');
        for (String h : HIDDEN) {
            if (dotted.startsWith(h)) {
                return false;
            }
        }
        for (String v : VISIBLE) {
            if (dotted.startsWith(v)) {
                return true;
            }
        }
        return false;
    }

    @Override
    protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
        if (visible(name)) {
            Class<?> c = application.loadClass(name);
            if (resolve) {
                resolveClass(c);
            }
            return c;
        }
        return super.loadClass(name, resolve);
    }

    @Override
    public URL getResource(String name) {
        return visible(name) ? application.getResource(name) : super.getResource(name);
    }

    @Override
    public Enumeration<URL> getResources(String name) throws IOException {
        return visible(name) ? application.getResources(name) : Collections.emptyEnumeration();
    }
}
