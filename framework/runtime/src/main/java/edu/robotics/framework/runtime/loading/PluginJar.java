package edu.robotics.framework.runtime.loading;

import java.io.IOException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.ZipFile;

/**
 * One plugin jar with its own class loader (parent: {@link ApiOnlyClassLoader}). Closing it
 * closes the loader, so a removed module's classes can be garbage-collected once nothing else
 * refers to them.
 */
public final class PluginJar implements AutoCloseable {
    private final Path path;
    private final URLClassLoader loader;
    private final boolean deleteOnClose;

    private PluginJar(Path path, URLClassLoader loader, boolean deleteOnClose) {
        this.path = path;
        this.loader = loader;
        this.deleteOnClose = deleteOnClose;
    }

    /**
     * Opens a jar. It is checked to be a readable zip first, so a corrupt file gives a clear error
     * instead of a class-loading failure later.
     *
     * @param deleteOnClose whether the file is a private copy to delete on close (injected jars)
     */
    public static PluginJar open(Path jar, ClassLoader apiParent, boolean deleteOnClose) throws IOException {
        try (ZipFile zip = new ZipFile(jar.toFile())) {
            if (zip.size() == 0) {
                throw new IOException(jar + " is an empty jar");
            }
        } catch (java.util.zip.ZipException e) {
            throw new IOException(jar + " is not a jar (zip) file: " + e.getMessage(), e);
        }
        URLClassLoader loader = new URLClassLoader("plugin:" + jar.getFileName(), new URL[] {jar.toUri().toURL()},
                apiParent);
        return new PluginJar(jar, loader, deleteOnClose);
    }

    public Path path() {
        return path;
    }

    public ClassLoader loader() {
        return loader;
    }

    /** Loads a class from this jar only (the API comes from the parent), without initialising it. */
    public Class<?> load(String className) throws ClassNotFoundException {
        return Class.forName(className, false, loader);
    }

    /** Whether the jar contains this class file itself. */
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
