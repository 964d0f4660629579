package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.ApiVersion;
import edu.robotics.framework.runtime.loading.TestJars;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Module jars for the injection tests, compiled from the sources below inside the test run (no
 * committed binaries) and built once per test JVM.
 */
final class ModuleJars {
    private static final Map<String, byte[]> BUILT = new ConcurrentHashMap<>();
    private static Path workDir;

    private ModuleJars() {
    }

    /** A passive sensor posting {@code injected/ticks} (a counter) and {@code injected/label} (its label + version). */
    static byte[] tickSensor(String version) {
        return build("tick-" + version, tickSensorSource(version), TestJars.declaringCurrentApi());
    }

    /**
     * The tick sensor in a jar whose manifest declares {@code Robot-Api-Version: apiVersion}, or nothing
     * when {@code apiVersion} is null (a plugin built before the declaration existed).
     */
    static byte[] tickSensorDeclaring(String apiVersion) {
        return build("tick-api-" + apiVersion, tickSensorSource("v1"),
                apiVersion == null ? Map.of() : Map.of(ApiVersion.MANIFEST_ATTRIBUTE, apiVersion));
    }

    private static Map<String, String> tickSensorSource(String version) {
        return Map.of("injected.TickSensor", """
                package injected;
                import edu.robotics.framework.*;
                public class TickSensor implements ISensor {
                    public static final Key<Long> TICKS = Key.of("injected/ticks", Long.class);
                    public static final Key<String> LABEL = Key.of("injected/label", String.class);
                    private ModuleContext context;
                    private long ticks;
                    public void declareParameters(ParameterDeclarations p) {
                        p.realAbove("rate_hz", 50, 0, 1000, "how often to tick, Hz");
                        p.string("label", "tick", "a word posted with every tick");
                    }
                    public void configure(ModuleContext c) { context = c; }
                    public SensorSchedule schedule() { return SensorSchedule.atRate(context.parameters().real("rate_hz")); }
                    public void sense() {
                        context.space().post(TICKS, ++ticks);
                        context.space().post(LABEL, context.parameters().string("label") + " VERSION");
                    }
                }
                """.replace("VERSION", version));
    }

    /** An adviser that proposes nothing and posts how often it was asked, under {@code injected/advice}. */
    static byte[] countingAdviser() {
        return build("adviser", Map.of("injected.CountingAdviser", """
                package injected;
                import edu.robotics.framework.*;
                import edu.robotics.framework.task.Plan;
                public class CountingAdviser implements IAdviser {
                    public static final Key<Long> ADVICE = Key.of("injected/advice", Long.class);
                    private ModuleContext context;
                    private long calls;
                    public void configure(ModuleContext c) { context = c; }
                    public Plan advise(AdviserContext ctx) {
                        context.space().post(ADVICE, ++calls);
                        return Plan.none();
                    }
                }
                """));
    }

    /** A sensor whose configure() throws. */
    static byte[] failsToConfigure() {
        return build("configure-throws", Map.of("injected.ConfigureThrows", """
                package injected;
                import edu.robotics.framework.*;
                public class ConfigureThrows implements ISensor {
                    public void configure(ModuleContext c) { throw new IllegalStateException("no gizmo on /dev/ttyUSB7"); }
                    public SensorSchedule schedule() { return SensorSchedule.atRate(1); }
                    public void sense() { }
                }
                """));
    }

    /** A sensor whose activate() throws. */
    static byte[] failsToActivate() {
        return build("activate-throws", Map.of("injected.ActivateThrows", """
                package injected;
                import edu.robotics.framework.*;
                public class ActivateThrows implements ISensor {
                    public void configure(ModuleContext c) { }
                    public void activate() { throw new IllegalStateException("gizmo did not answer"); }
                    public SensorSchedule schedule() { return SensorSchedule.atRate(1); }
                    public void sense() { }
                }
                """));
    }

    /** A sensor whose constructor never returns (it ignores interrupts): the thread that runs it is lost. */
    static byte[] constructorNeverReturns() {
        return build("constructor-hangs", Map.of("injected.ConstructorHangs", """
                package injected;
                import edu.robotics.framework.*;
                public class ConstructorHangs implements ISensor {
                    public ConstructorHangs() {
                        while (true) {
                            java.util.concurrent.locks.LockSupport.park(); Thread.interrupted(); // an interrupt ends the park: hostile, it clears the flag and parks again
                        }
                    }
                    public void configure(ModuleContext c) { }
                    public SensorSchedule schedule() { return SensorSchedule.atRate(1); }
                    public void sense() { }
                }
                """));
    }

    /** A sensor whose configure() never returns (it ignores interrupts). */
    static byte[] configureNeverReturns() {
        return build("configure-hangs", Map.of("injected.ConfigureHangs", """
                package injected;
                import edu.robotics.framework.*;
                public class ConfigureHangs implements ISensor {
                    public void configure(ModuleContext c) {
                        c.logger().info("configure entered");
                        while (true) {
                            java.util.concurrent.locks.LockSupport.park(); Thread.interrupted(); // an interrupt ends the park: hostile, it clears the flag and parks again
                        }
                    }
                    public SensorSchedule schedule() { return SensorSchedule.atRate(1); }
                    public void sense() { }
                }
                """));
    }

    /** A sensor whose constructor runs out of memory (it throws the error; nothing is allocated). */
    static byte[] constructorRunsOutOfMemory() {
        return build("constructor-oom", Map.of("injected.ConstructorOutOfMemory", """
                package injected;
                import edu.robotics.framework.*;
                public class ConstructorOutOfMemory implements ISensor {
                    public ConstructorOutOfMemory() { throw new OutOfMemoryError("Java heap space (thrown by the module)"); }
                    public void configure(ModuleContext c) { }
                    public SensorSchedule schedule() { return SensorSchedule.atRate(1); }
                    public void sense() { }
                }
                """));
    }

    /** A sensor that starts a thread of its own in activate() ({@code own-worker}), stopped on close. */
    static byte[] startsItsOwnThread() {
        return build("own-thread", Map.of("injected.OwnThread", """
                package injected;
                import edu.robotics.framework.*;
                public class OwnThread implements ISensor {
                    private Thread worker;
                    public void configure(ModuleContext c) { }
                    public void activate() {
                        worker = new Thread(() -> {
                            while (!Thread.currentThread().isInterrupted()) { java.util.concurrent.locks.LockSupport.park(); }
                        }, "own-worker");
                        worker.setDaemon(true);
                        worker.start();
                    }
                    public void close() { if (worker != null) worker.interrupt(); }
                    public SensorSchedule schedule() { return SensorSchedule.atRate(1); }
                    public void sense() { }
                }
                """));
    }

    /** A jar whose only class is no module. */
    static byte[] notAModule() {
        return build("plain", Map.of("injected.Plain", """
                package injected;
                public class Plain { }
                """));
    }

    private static byte[] build(String name, Map<String, String> sources) {
        return build(name, sources, TestJars.declaringCurrentApi());
    }

    private static synchronized byte[] build(String name, Map<String, String> sources, Map<String, String> manifest) {
        return BUILT.computeIfAbsent(name, n -> {
            try {
                if (workDir == null) {
                    // under Maven's target/, so a clean removes it
                    workDir = Files.createDirectories(Path.of("target", "injection-test-jars"));
                }
                return TestJars.build(Files.createTempDirectory(workDir, n), null, sources, manifest, List.of());
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        });
    }
}
