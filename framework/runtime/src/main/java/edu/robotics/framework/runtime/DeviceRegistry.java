package edu.robotics.framework.runtime;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.DeviceContext;
import edu.robotics.framework.Devices;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Resource;
import edu.robotics.framework.SharedDevice;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.Workers;
import edu.robotics.framework.runtime.schedule.DisposableCall;
import edu.robotics.framework.runtime.schedule.Scheduler;
import edu.robotics.framework.runtime.schedule.Strand;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.function.BiConsumer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The shared devices of a system, opened on first acquisition and closed when the last module that
 * acquired one closes. A device's users are the modules' hosts, by identity: a replacement that
 * shares its old version's name but fails to configure releases only what it acquired itself. Each
 * device gets its own strand (for its listeners and {@code execute}) and its own workers, in the
 * runtime's thread group for devices (they are no module's own threads).
 *
 * <p>The registry's lock is never held while device code runs: a device that takes long to open
 * (a robot's handshake) does not delay the stop path, which tells every open device to stop
 * motion, each on a thread of its own and all at once, and carries on after its bound whether or not
 * they returned; a device still opening is told as soon as it is open. Devices are closed the same
 * way. On a manual scheduler (tests) those calls run on the calling thread.
 */
final class DeviceRegistry {
    private static final Logger LOG = LoggerFactory.getLogger("robot.runtime");

    private final Scheduler scheduler;
    private final ICollaborationSpace space;
    private final java.util.function.Supplier<Parameters> parameters;
    private final ControlLoopStatus control;
    private final ActuatorRegistry actuators;
    private final ThreadGroup threads;
    private final BiConsumer<String, Throwable> fatal;
    // guarded by this
    private final Map<String, Entry> devices = new LinkedHashMap<>();
    private boolean stopping;
    private boolean closed;

    /** @param fatal told of a device worker that failed with a VirtualMachineError (the system then stops) */
    DeviceRegistry(Scheduler scheduler, ICollaborationSpace space, java.util.function.Supplier<Parameters> parameters,
                   ControlLoopStatus control, ActuatorRegistry actuators, BiConsumer<String, Throwable> fatal) {
        this.scheduler = scheduler;
        this.space = space;
        this.parameters = parameters;
        this.control = control;
        this.actuators = actuators;
        this.fatal = fatal;
        this.threads = scheduler.isManual() ? null : new ThreadGroup("robot devices");
    }

    /** The {@link Devices} facet for one module; {@code owner} (its host) is who holds what it acquires. */
    Devices forModule(Object owner, String moduleName) {
        return new Devices() {
            @Override
            public <D extends SharedDevice> D acquire(String name, Class<D> type, DeviceFactory<D> factory)
                    throws Exception {
                return DeviceRegistry.this.acquire(owner, moduleName, name, type, factory);
            }
        };
    }

    private <D extends SharedDevice> D acquire(Object owner, String by, String name, Class<D> type,
                                              Devices.DeviceFactory<D> factory) throws Exception {
        Entry e;
        boolean opener;
        synchronized (this) {
            if (closed) {
                throw new IllegalStateException("the system is stopping: device " + name + " is not opened");
            }
            e = devices.get(name);
            opener = e == null;
            if (opener) {
                e = new Entry(name);
                devices.put(name, e);
            }
        }
        SharedDevice device = opener ? open(e, by, factory) : awaitOpened(e);
        if (!type.isInstance(device)) {
            throw new IllegalStateException("device " + name + " is a " + device.getClass().getName()
                    + ", not a " + type.getName());
        }
        boolean closeNow;
        boolean tellStop;
        synchronized (this) {
            closeNow = closed || devices.get(name) != e;
            tellStop = stopping;
            if (!closeNow) {
                e.users.add(owner);
            }
        }
        if (closeNow) {
            if (opener) {
                close(List.of(e), Duration.ofSeconds(1));
            }
            throw new IllegalStateException("the system is stopping: device " + name + " was closed");
        }
        if (opener && tellStop) {
            // opened while the system was stopping: it stops motion at once, like the others did
            stopMotion(List.of(e), Duration.ofSeconds(1));
        }
        return type.cast(device);
    }

    /** Opens a device for the first module that asked (no lock held: opening may take a handshake). */
    private <D extends SharedDevice> D open(Entry e, String by, Devices.DeviceFactory<D> factory) throws Exception {
        D device;
        try {
            device = factory.open(e.context);
            if (device == null) {
                throw new IllegalStateException("the factory of device " + e.name + " returned null");
            }
        } catch (Throwable t) {
            synchronized (this) {
                devices.remove(e.name, e);
            }
            e.opened.completeExceptionally(t);
            e.dispose(Duration.ofSeconds(1));
            throw t;
        }
        e.device = device;
        e.opened.complete(device);
        LOG.info("device {} opened for {}", e.name, by);
        return device;
    }

    /** Waits for another module's opening of the device (that module's configure is bounded). */
    private static SharedDevice awaitOpened(Entry e) throws Exception {
        try {
            return e.opened.get();
        } catch (ExecutionException ex) {
            Throwable cause = ex.getCause();
            if (cause instanceof Exception x) {
                throw x;
            }
            throw new IllegalStateException("device " + e.name + " failed to open: " + cause, cause);
        }
    }

    /** Releases every device a module acquired ({@code owner}: its host); devices nobody uses any more are closed. */
    void release(Object owner, Duration bound) {
        List<Entry> toClose = new ArrayList<>();
        synchronized (this) {
            for (Entry e : new ArrayList<>(devices.values())) {
                if (e.users.remove(owner) && e.users.isEmpty()) {
                    devices.remove(e.name);
                    toClose.add(e);
                }
            }
        }
        close(toClose, bound);
    }

    /** Tells every device the system is active (motors may be enabled); not once shutdown has begun. */
    void systemActive() {
        List<Entry> snapshot;
        synchronized (this) {
            if (stopping) {
                return;
            }
            snapshot = openEntries();
        }
        for (Entry e : snapshot) {
            try {
                e.device.systemActive();
            } catch (Throwable t) {
                LOG.error("device {} failed in systemActive(): {}", e.name, t.toString(), t);
            }
        }
    }

    /**
     * Tells every device shutdown began (stop motion now), all at once, each on a thread of its own,
     * and waits at most {@code bound} for them: a device that has not returned by then goes on
     * stopping by itself. No device is told the system is active after this.
     */
    void systemStopping(Duration bound) {
        List<Entry> snapshot;
        synchronized (this) {
            stopping = true;
            snapshot = openEntries();
        }
        stopMotion(snapshot, bound);
    }

    private void stopMotion(List<Entry> entries, Duration bound) {
        eachAtOnce(entries, "stop motion", bound, STOP_MOTION);
    }

    /** Closes every device left open (their modules failed to close them); no device opens after this. */
    void closeAll(Duration bound) {
        List<Entry> open;
        synchronized (this) {
            closed = true;
            open = openEntries();
            devices.clear();
        }
        close(open, bound);
    }

    synchronized Set<String> names() {
        Set<String> names = new LinkedHashSet<>();
        for (Entry e : devices.values()) {
            if (e.device != null) {
                names.add(e.name);
            }
        }
        return names;
    }

    private List<Entry> openEntries() {
        List<Entry> out = new ArrayList<>();
        for (Entry e : devices.values()) {
            if (e.device != null) {
                out.add(e);
            }
        }
        return out;
    }

    /** Closes devices (taken out of the registry already), all at once, within {@code bound} in all. */
    private void close(List<Entry> entries, Duration bound) {
        if (entries.isEmpty()) {
            return;
        }
        long deadline = System.nanoTime() + bound.toNanos();
        for (Entry e : entries) {
            for (Object a : e.provided) {
                actuators.remove(a);
            }
        }
        eachAtOnce(entries, "close", bound, CLOSE);
        for (Entry e : entries) {
            e.dispose(Duration.ofNanos(Math.max(1_000_000, deadline - System.nanoTime())));
            LOG.info("device {} closed", e.name);
        }
    }

    /** A step of device code ({@code systemStopping}, {@code close}). */
    @FunctionalInterface
    private interface DeviceStep {
        void run(Entry e) throws Exception;
    }

    // made when the class loads, with the system: the stop path's first use links nothing at run time
    private static final DeviceStep STOP_MOTION = e -> e.device.systemStopping();
    private static final DeviceStep CLOSE = e -> e.device.close();

    /** One device's step as a call for its disposable thread. */
    private static final class DeviceCall implements java.util.concurrent.Callable<Void> {
        private final DeviceStep step;
        private final Entry entry;

        DeviceCall(DeviceStep step, Entry entry) {
            this.step = step;
            this.entry = entry;
        }

        @Override
        public Void call() throws Exception {
            step.run(entry);
            return null;
        }
    }

    /**
     * Runs {@code step} for every entry, each on a disposable thread, all at once, and waits at most
     * {@code bound} in all; on a manual scheduler in order on this thread. Failures are logged.
     */
    private void eachAtOnce(List<Entry> entries, String what, Duration bound, DeviceStep step) {
        if (scheduler.isManual()) {
            for (Entry e : entries) {
                try {
                    step.run(e);
                } catch (Throwable t) {
                    LOG.error("device {} failed in {}: {}", e.name, what, t.toString(), t);
                }
            }
            return;
        }
        long deadline = System.nanoTime() + bound.toNanos();
        Map<Entry, DisposableCall<Void>> calls = new LinkedHashMap<>();
        for (Entry e : entries) {
            calls.put(e, DisposableCall.start(what + ": device " + e.name, threads, new DeviceCall(step, e)));
        }
        for (Map.Entry<Entry, DisposableCall<Void>> c : calls.entrySet()) {
            try {
                c.getValue().await(Duration.ofNanos(Math.max(0, deadline - System.nanoTime())));
            } catch (DisposableCall.CallAbandonedException ex) {
                LOG.error("device {} has not finished {} after {} ms; carrying on without it (it goes on by itself)",
                        c.getKey().name, what, bound.toMillis());
            } catch (Throwable t) {
                LOG.error("device {} failed in {}: {}", c.getKey().name, what, t.toString(), t);
            }
        }
    }

    /** Each open device's threads (its strand and workers), by name, for CPU-time accounting. */
    synchronized Map<String, long[]> threadIds() {
        Map<String, long[]> out = new LinkedHashMap<>();
        for (Entry e : devices.values()) {
            long[] workers = e.workers.threadIds();
            long[] ids = java.util.Arrays.copyOf(workers, workers.length + 1);
            ids[workers.length] = e.strand.threadId();
            out.put(e.name, ids);
        }
        return out;
    }

    private final class Entry {
        final String name;
        /** The hosts of the modules using it, by identity. */
        final Set<Object> users = Collections.newSetFromMap(new IdentityHashMap<>());
        final CompletableFuture<SharedDevice> opened = new CompletableFuture<>();
        final Strand strand;
        final WorkerSet workers;
        final List<Subscription> subscriptions = new CopyOnWriteArrayList<>();
        final List<Object> provided = new CopyOnWriteArrayList<>();
        final Logger log;
        final DeviceContext context;
        volatile SharedDevice device;

        Entry(String name) {
            this.name = name;
            this.strand = scheduler.strand("device " + name, threads);
            this.log = LoggerFactory.getLogger("device." + name);
            this.workers = new WorkerSet("device " + name, scheduler, log, threads, fatal);
            Space view = new SpaceView(space, name, (what, listener, post) -> strand.execute(() -> {
                try {
                    listener.onPost(post);
                } catch (Exception ex) {
                    log.warn("device {} listener failed: {}", name, ex.toString());
                }
            }), subscriptions::add);
            this.context = new DeviceContext() {
                @Override
                public String name() {
                    return name;
                }

                @Override
                public Space space() {
                    return view;
                }

                @Override
                public Clock clock() {
                    return scheduler.clock();
                }

                @Override
                public Parameters parameters() {
                    return parameters.get();
                }

                @Override
                public Logger logger() {
                    return log;
                }

                @Override
                public Workers workers() {
                    return workers;
                }

                @Override
                public void execute(Runnable action) {
                    strand.execute(() -> {
                        try {
                            action.run();
                        } catch (RuntimeException ex) {
                            log.warn("device {} action failed: {}", name, ex.toString(), ex);
                        }
                    });
                }

                @Override
                public ControlLoopStatus controlLoop() {
                    return control;
                }

                @Override
                public <A> void provideActuator(Resource resource, Class<A> type, A actuator) {
                    actuators.provide(resource, type, actuator);
                    provided.add(actuator);
                }
            };
        }

        /** Stops the device's workers and strand and closes its subscriptions, within {@code bound}. */
        void dispose(Duration bound) {
            long deadline = System.nanoTime() + bound.toNanos();
            workers.stopAll(bound);
            for (Subscription s : subscriptions) {
                s.close();
            }
            strand.shutdown(Duration.ofNanos(Math.max(1_000_000, deadline - System.nanoTime())));
        }
    }
}
