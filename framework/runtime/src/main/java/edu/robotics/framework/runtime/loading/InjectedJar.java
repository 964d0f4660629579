package edu.robotics.framework.runtime.loading;

import edu.robotics.framework.IModule;
import edu.robotics.framework.runtime.ModuleChangeException;
import edu.robotics.framework.runtime.ModuleFactory;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.schedule.DisposableCall;
import java.io.IOException;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Enumeration;
import java.util.List;
import java.util.Optional;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Turns the bytes of a module jar received over the network into a module instance: the bytes go
 * to a private temporary file (no path from the client is ever used), the jar must declare a
 * framework API version this runtime supports (as a plugin in {@code modules.dir} must, see
 * {@link ApiCompatibility}), it gets its own class loader over the framework API, and the named
 * class must be in that jar and be a valid module of the declared type. The jar is checked against
 * the {@link JarLimits} before any class is read (a zip bomb is refused, not unpacked). Its
 * constructor runs on a thread of its own, within a bound: one that does not return in time is
 * abandoned there (its thread is left to it) and the upload refused, so a hostile constructor holds
 * no lock of the server's. On any failure the loader is closed and the file deleted; no message for
 * the client names a path on the server.
 */
public final class InjectedJar {
    private static final Logger LOG = LoggerFactory.getLogger("robot.injection");
    /** The constructor bound of {@link #load(byte[], String, ModuleType, String, String, ApiOnlyClassLoader, Path)}. */
    private static final Duration DEFAULT_CONSTRUCT_BOUND = Duration.ofSeconds(30);

    private InjectedJar() {
    }

    /**
     * Loads {@code className} from jar bytes as a module of {@code type}.
     *
     * @param name      the instance name to give it (null: its simple class name)
     * @param origin    where it came from, for logs and listings ({@code "injected from 10.0.0.5:40012"})
     * @param directory a private directory for the temporary jar files
     */
    public static ModuleSpec load(byte[] jar, String className, ModuleType type, String name, String origin,
                                  ApiOnlyClassLoader api, Path directory) throws ModuleChangeException {
        return load(jar, className, type, name, origin, api, directory, DEFAULT_CONSTRUCT_BOUND);
    }

    /**
     * As {@link #load(byte[], String, ModuleType, String, String, ApiOnlyClassLoader, Path)}, with the
     * longest the module's constructor may take.
     *
     * @throws ModuleChangeException also when the constructor did not return within
     *                               {@code constructBound}; its cause is then a
     *                               {@link DisposableCall.CallAbandonedException} naming the stuck thread
     */
    public static ModuleSpec load(byte[] jar, String className, ModuleType type, String name, String origin,
                                  ApiOnlyClassLoader api, Path directory, Duration constructBound)
            throws ModuleChangeException {
        if (!className.matches("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*")) {
            throw new ModuleChangeException("'" + className + "' is not a Java class name");
        }
        Path file;
        try {
            Files.createDirectories(directory);
            file = Files.createTempFile(directory, "injected-", ".jar");
        } catch (IOException e) {
            LOG.error("cannot store an uploaded jar in {}: {}", directory, e.toString());
            throw new ModuleChangeException("the server cannot store the uploaded jar (its log says why)", e);
        }
        // from here on the file is deleted on every way out but success, errors included
        boolean handedOver = false;
        try {
            try {
                if (FileSystems.getDefault().supportedFileAttributeViews().contains("posix")) {
                    Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rw-------"));
                }
                Files.write(file, jar);
            } catch (IOException e) {
                LOG.error("cannot store an uploaded jar as {}: {}", file, e.toString());
                throw new ModuleChangeException("the server cannot store the uploaded jar (its log says why)", e);
            }
            ModuleSpec spec = open(file, className, type, name, origin, api, directory, constructBound);
            handedOver = true;
            return spec;
        } finally {
            if (!handedOver) {
                deleteQuietly(file);
            }
        }
    }

    private static ModuleSpec open(Path file, String className, ModuleType type, String name, String origin,
                                   ApiOnlyClassLoader api, Path directory, Duration constructBound)
            throws ModuleChangeException {
        Plugin plugin;
        try {
            plugin = Plugin.openJar(file, "the jar uploaded for " + className + " (" + origin + ")", api, true);
        } catch (IOException e) {
            throw new ModuleChangeException("the upload is not a usable jar: " + withoutServerPaths(e.getMessage(),
                    file, directory), e);
        } catch (PluginRefusedException e) {
            throw new ModuleChangeException(withoutServerPaths(e.getMessage(), file, directory), e);
        }
        plugin.apiWarning().ifPresent(LOG::warn);
        try {
            if (!plugin.contains(className)) {
                throw new ModuleChangeException("the jar has no class " + className + " (it has: " + classesIn(file) + ")");
            }
            Class<?> c;
            try {
                c = plugin.load(className);
            } catch (ClassNotFoundException | LinkageError e) {
                throw new ModuleChangeException("cannot load " + className + " from the jar: "
                        + withoutServerPaths(e.toString(), file, directory), e);
            }
            IModule module = construct(c, type, constructBound);
            String instanceName = name == null || name.isBlank() ? c.getSimpleName() : name;
            return new ModuleSpec(type, instanceName, module, origin, Optional.of(plugin));
        } catch (ModuleChangeException | RuntimeException | Error e) {
            try {
                plugin.close();
            } catch (IOException ignored) {
                // deleting a temporary file we own failed: the caller deletes it again
            }
            throw e;
        }
    }

    /** A message for the client: the server's own paths (the private upload directory) are not its business. */
    private static String withoutServerPaths(String message, Path file, Path directory) {
        if (message == null) {
            return "";
        }
        return message.replace(file.toAbsolutePath().toString(), "the uploaded jar").replace(file.toString(),
                "the uploaded jar").replace(directory.toAbsolutePath().toString(), "the upload directory")
                .replace(directory.toString(), "the upload directory");
    }

    /** Runs the constructor on a disposable thread within {@code bound}. */
    private static IModule construct(Class<?> c, ModuleType type, Duration bound) throws ModuleChangeException {
        try {
            return DisposableCall.call("constructor of " + c.getName(), bound, () -> ModuleFactory.create(c, type));
        } catch (ModuleFactory.RefusedException e) {
            throw new ModuleChangeException(e.getMessage(), e);
        } catch (DisposableCall.CallAbandonedException e) {
            throw new ModuleChangeException("the constructor of " + c.getName() + " did not return within "
                    + bound.toMillis() + " ms: the module is abandoned (its thread is left running) and not injected", e);
        } catch (Exception | LinkageError e) {
            throw new ModuleChangeException("cannot instantiate " + c.getName() + ": " + e, e);
        } catch (Error e) {
            throw new ModuleChangeException("the constructor of " + c.getName() + " threw " + e, e);
        }
    }

    private static String classesIn(Path jar) {
        List<String> names = new ArrayList<>();
        try (ZipFile z = new ZipFile(jar.toFile())) {
            Enumeration<? extends ZipEntry> en = z.entries();
            while (en.hasMoreElements() && names.size() < 10) {
                String n = en.nextElement().getName();
                if (n.endsWith(".class") && !n.contains("$")) {
                    names.add(n.substring(0, n.length() - 6).replace('/', '.'));
                }
            }
        } catch (IOException e) {
            return "unreadable";
        }
        return names.isEmpty() ? "no classes" : String.join(", ", names);
    }

    private static void deleteQuietly(Path p) {
        try {
            Files.deleteIfExists(p);
        } catch (IOException ignored) {
            // a leftover in our private temporary directory
        }
    }
}
