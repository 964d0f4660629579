package edu.robotics.framework.runtime.loading;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * Finds module classes: first on the runtime's class path (the built-in modules), then in each
 * plugin jar of the configured plugin directory, in file-name order.
 */
public final class ModuleClassFinder implements AutoCloseable {
    private final ClassLoader application;
    private final ApiOnlyClassLoader apiLoader;
    private final List<PluginJar> plugins = new ArrayList<>();

    public ModuleClassFinder(ClassLoader application) {
        this.application = application;
        this.apiLoader = new ApiOnlyClassLoader(application);
    }

    /** The loader plugin jars get as parent. */
    public ApiOnlyClassLoader apiLoader() {
        return apiLoader;
    }

    /**
     * Opens every {@code *.jar} in a directory.
     *
     * @return one message per jar that could not be opened (the rest are still used)
     */
    public List<String> addPluginDirectory(Path dir) throws IOException {
        List<Path> jars = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, "*.jar")) {
            ds.forEach(jars::add);
        }
        jars.sort(null);
        List<String> problems = new ArrayList<>();
        for (Path jar : jars) {
            try {
                plugins.add(PluginJar.open(jar, apiLoader, false));
            } catch (IOException e) {
                problems.add(e.getMessage());
            }
        }
        return problems;
    }

    public List<PluginJar> plugins() {
        return List.copyOf(plugins);
    }

    /** A located class and the plugin jar it came from (empty for the class path). */
    public record Found(Class<?> type, Optional<PluginJar> plugin) {
    }

    /** Finds a class by name: class path first, then plugins. */
    public Optional<Found> find(String className) {
        try {
            return Optional.of(new Found(Class.forName(className, false, application), Optional.empty()));
        } catch (ClassNotFoundException | LinkageError e) {
            // not built in: look in the plugins
        }
        for (PluginJar p : plugins) {
            if (p.contains(className)) {
                try {
                    return Optional.of(new Found(p.load(className), Optional.of(p)));
                } catch (ClassNotFoundException | LinkageError e) {
                    return Optional.empty();
                }
            }
        }
        return Optional.empty();
    }

    @Override
    public void close() {
        for (PluginJar p : plugins) {
            try {
                p.close();
            } catch (IOException ignored) {
                // a jar that cannot be closed only leaks a file handle until exit
            }
        }
        plugins.clear();
    }
}
