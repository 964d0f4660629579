package edu.robotics.framework.runtime.loading;

import edu.robotics.framework.ApiVersion;
import java.io.IOException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.jar.JarFile;
import java.util.zip.ZipException;

/**
 * One plugin with its own class loader (parent: {@link ApiOnlyClassLoader}): a single jar, or a
 * directory of jars (the plugin's own jar and the libraries it brings). The loader sees the
 * framework API and the plugin's jars and nothing else, so plugins cannot see each other's classes
 * and two plugins may bring different versions of the same library. Opening checks every jar (a
 * readable, non-empty zip within the {@link JarLimits}, so no zip bomb reaches the class loader) and
 * the API version the plugin declares ({@link ApiCompatibility}).
 * Closing closes the loader, so a removed module's classes can be garbage-collected once nothing
 * else refers to them.
 */
public final class Plugin implements AutoCloseable {
    private final Path path;
    private final List<Path> jars;
    private final URLClassLoader loader;
    private final boolean deleteOnClose;
    private final Optional<String> apiWarning;

    private Plugin(Path path, List<Path> jars, URLClassLoader loader, boolean deleteOnClose,
                   Optional<String> apiWarning) {
        this.path = path;
        this.jars = List.copyOf(jars);
        this.loader = loader;
        this.deleteOnClose = deleteOnClose;
        this.apiWarning = apiWarning;
    }

    /**
     * Opens a single-jar plugin.
     *
     * @param name          how to name the jar in messages (its path, or "the uploaded jar")
     * @param deleteOnClose whether the file is a private copy to delete on close (injected jars)
     * @throws IOException             when the file is not a usable jar
     * @throws PluginRefusedException when it declares an API version this runtime does not support
     */
    public static Plugin openJar(Path jar, String name, ClassLoader apiParent, boolean deleteOnClose)
            throws IOException, PluginRefusedException {
        Optional<String> declared = declarationOf(jar, name);
        Optional<String> warning = ApiCompatibility.check(name, declared, ApiVersion.CURRENT);
        return new Plugin(jar, List.of(jar), loader(jar, List.of(jar), apiParent), deleteOnClose, warning);
    }

    /** Opens a single-jar plugin, named by its path in messages. */
    public static Plugin openJar(Path jar, ClassLoader apiParent, boolean deleteOnClose)
            throws IOException, PluginRefusedException {
        return openJar(jar, jar.toString(), apiParent, deleteOnClose);
    }

    /**
     * Opens a directory plugin: every {@code *.jar} directly in {@code dir} is on its class path,
     * in file-name order. Every jar that declares an API version must declare a supported one; when
     * none declares any, the plugin is loaded with a warning (see {@link ApiCompatibility}).
     *
     * @throws IOException             when the directory holds no jar, or a jar is not usable
     * @throws PluginRefusedException when a jar declares an API version this runtime does not support
     */
    public static Plugin openDirectory(Path dir, ClassLoader apiParent) throws IOException, PluginRefusedException {
        List<Path> jars = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, "*.jar")) {
            for (Path p : ds) {
                if (Files.isRegularFile(p)) {
                    jars.add(p);
                }
            }
        }
        if (jars.isEmpty()) {
            throw new IOException(dir + " is a plugin directory with no jar in it (a plugin directory holds the"
                    + " plugin's jar and the jars it depends on)");
        }
        jars.sort(null);
        boolean anyDeclared = false;
        for (Path jar : jars) {
            Optional<String> declared = declarationOf(jar, jar.toString());
            if (declared.isPresent()) {
                anyDeclared = true;
                ApiCompatibility.check(jar.toString(), declared, ApiVersion.CURRENT);
            }
        }
        Optional<String> warning = anyDeclared ? Optional.empty()
                : ApiCompatibility.check("plugin directory " + dir, Optional.empty(), ApiVersion.CURRENT);
        return new Plugin(dir, jars, loader(dir, jars, apiParent), false, warning);
    }

    /**
     * Reads the jar's manifest declaration, after checking that it is a readable, non-empty jar within
     * the {@link JarLimits}; messages name it {@code name}.
     */
    private static Optional<String> declarationOf(Path jar, String name) throws IOException {
        JarLimits.check(jar, name);
        try (JarFile file = new JarFile(jar.toFile(), false)) {
            if (file.size() == 0) {
                throw new IOException(name + " is an empty jar");
            }
            return ApiCompatibility.declaration(file.getManifest());
        } catch (ZipException e) {
            throw new IOException(name + " is not a jar (zip) file: " + e.getMessage(), e);
        }
    }

    private static URLClassLoader loader(Path path, List<Path> jars, ClassLoader apiParent) throws IOException {
        URL[] urls = new URL[jars.size()];
        for (int i = 0; i < urls.length; i++) {
            urls[i] = jars.get(i).toUri().toURL();
        }
        return new URLClassLoader("plugin:" + path.getFileName(), urls, apiParent);
    }

    /** The plugin's jar, or its directory. */
    public Path path() {
        return path;
    }

    /** The jars on the plugin's class path, in order. */
    public List<Path> jars() {
        return jars;
    }

    public ClassLoader loader() {
        return loader;
    }

    /** The warning to log when the plugin declares no API version (empty when it declares a supported one). */
    public Optional<String> apiWarning() {
        return apiWarning;
    }

    /** Loads a class from this plugin only (the API comes from the parent), without initialising it. */
    public Class<?> load(String className) throws ClassNotFoundException {
        return Class.forName(className, false, loader);
    }

    /** Whether one of the plugin's jars contains this class file itself. */
    public boolean contains(String className) {
        return loader.findResource(className.replace('.', '/') + ".class") != null;
    }

    @Override
    public void close() throws IOException {
        try {
            loader.close();
        } finally {
            if (deleteOnClose) {
                Files.deleteIfExists(path);
            }
        }
    }
}
