package edu.robotics.framework.runtime;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The modules the system gave up on ({@link AbandonedModule}): a change refused because a module's
 * constructor, configure or activate did not return within {@code runtime.configure_bound_ms}, or a
 * module removed while stuck in a callback. An entry stays while its call is still running and is
 * dropped (with a log line) once the call returns.
 */
final class AbandonedModules {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    private record Entry(String name, String className, String origin, String activity, long sinceNanos,
                         BooleanSupplier running) {
    }

    private final List<Entry> entries = new CopyOnWriteArrayList<>();

    /** A module host given up on while in {@code activity}. */
    void add(ModuleHost h, String activity) {
        entries.add(new Entry(h.name(), h.module().getClass().getName(), h.spec().origin(), activity, System.nanoTime(),
                h::abandonedCallRunning));
    }

    /** A module given up on before it had a host (its constructor did not return); {@code thread} is stuck in it. */
    void add(String name, String className, String origin, String activity, Thread thread) {
        entries.add(new Entry(name, className, origin, activity, System.nanoTime(), thread::isAlive));
    }

    /** The abandoned modules whose calls are still running, oldest first. */
    List<AbandonedModule> list() {
        long now = System.nanoTime();
        List<AbandonedModule> out = new ArrayList<>();
        for (Entry e : entries) {
            if (!e.running().getAsBoolean()) {
                entries.remove(e);
                LOG.info("the abandoned {}() of module {} returned after {} ms", e.activity(), e.name(),
                        (now - e.sinceNanos()) / 1_000_000);
                continue;
            }
            out.add(new AbandonedModule(e.name(), e.className(), e.origin(), e.activity(),
                    (now - e.sinceNanos()) / 1_000_000));
        }
        return out;
    }
}
