package edu.robotics.framework.runtime;

import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Space;
import edu.robotics.framework.runtime.params.ModuleParameters;
import edu.robotics.framework.runtime.params.ParameterTable;
import edu.robotics.framework.runtime.schedule.Scheduler;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicReference;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The modules of a system in start order, the parameter table they run with, and how a module gets
 * its host: its own strand, workers, view of the space and context. The list is copy-on-write, so
 * the control loop, the status reporter and the stop path iterate it without locks while a run-time
 * change ({@link ModuleChanges}) adds, replaces or removes one. The stop path seals the list
 * ({@link #seal}) before it tears the modules down: a change that finishes later cannot add a module
 * the teardown would miss. Every module gets a thread group of its own (with real threads), in which
 * its strand and workers run, and with them every thread its code starts.
 */
final class HostedModules {
    private final Scheduler scheduler;
    private final RuntimeSettings settings;
    private final ICollaborationSpace space;
    private final List<ModuleHost> hosts = new CopyOnWriteArrayList<>();
    private final DeviceRegistry devices;
    private final ControlLoopStatus controlStatus;
    private volatile ParameterTable parameters;
    private boolean sealed; // guarded by this

    HostedModules(Scheduler scheduler, RuntimeSettings settings, ICollaborationSpace space, ParameterTable parameters,
                  DeviceRegistry devices, ControlLoopStatus controlStatus) {
        this.scheduler = scheduler;
        this.settings = settings;
        this.space = space;
        this.parameters = parameters;
        this.devices = devices;
        this.controlStatus = controlStatus;
    }

    /** The system's parameters: the configuration's, extended by every module injected since. */
    /** The system's shared devices. */
    DeviceRegistry devices() {
        return devices;
    }

    ParameterTable parameters() {
        return parameters;
    }

    /** Makes {@code extended} the system's parameters (after a change that brought new keys succeeded). */
    void adoptParameters(ParameterTable extended) {
        parameters = extended;
    }

    /**
     * A host for a module, not yet listed: its strand, workers, space view and context, with
     * parameters read from {@code table}.
     */
    ModuleHost host(ModuleSpec m, ParameterTable table) {
        Logger log = LoggerFactory.getLogger("module." + m.name());
        ThreadGroup group = scheduler.isManual() ? null : new ThreadGroup("module " + m.name());
        AtomicReference<ModuleHost> self = new AtomicReference<>();
        WorkerSet workers = new WorkerSet(m.name(), scheduler, log, group, (worker, error) -> {
            ModuleHost owner = self.get();
            if (owner != null) {
                owner.workerFailed(worker, error);
            }
        });
        ModuleHost h = new ModuleHost(m, scheduler.strand("module " + m.name(), group), scheduler.clock(),
                settings.restartLimit(), workers, group);
        self.set(h);
        Space view = new SpaceView(space, m.name(), h::deliver, h::track);
        h.attach(new HostedModuleContext(h, view, new ModuleParameters(m.namespace(), table),
                devices.forModule(h, m.name()), controlStatus));
        return h;
    }

    /** Lists a module (start-up, before the list can be sealed). */
    synchronized void add(ModuleHost h) {
        hosts.add(h);
    }

    /** Lists a module unless the stop path sealed the list; whether it did. */
    synchronized boolean addUnlessSealed(ModuleHost h) {
        if (sealed) {
            return false;
        }
        hosts.add(h);
        return true;
    }

    synchronized void remove(ModuleHost h) {
        hosts.remove(h);
    }

    /** Puts {@code fresh} in the place of {@code old}, keeping the start order, unless the list is sealed. */
    synchronized boolean swapUnlessSealed(ModuleHost old, ModuleHost fresh) {
        int i = hosts.indexOf(old);
        if (sealed || i < 0) {
            return false;
        }
        hosts.set(i, fresh);
        return true;
    }

    /** No module is added or swapped in from now on (the stop path, before it tears the modules down). */
    synchronized void seal() {
        sealed = true;
    }

    /** Every module, in start order (a live, copy-on-write list: iterating it takes a snapshot). */
    List<ModuleHost> all() {
        return hosts;
    }

    /** Every module in reverse start order, as of now. */
    List<ModuleHost> reversed() {
        List<ModuleHost> r = new ArrayList<>(hosts);
        Collections.reverse(r);
        return r;
    }

    int size() {
        return hosts.size();
    }

    /** The module of this instance name, or null. */
    ModuleHost named(String name) {
        for (ModuleHost h : hosts) {
            if (h.name().equals(name)) {
                return h;
            }
        }
        return null;
    }

    /** The one module of a single type (space, executor, arbiter). */
    ModuleHost single(ModuleType type) {
        for (ModuleHost h : hosts) {
            if (h.type() == type) {
                return h;
            }
        }
        throw new IllegalArgumentException("no " + type.configName());
    }

    /** The advisers, in start order. */
    List<ModuleHost> advisers() {
        List<ModuleHost> out = new ArrayList<>();
        for (ModuleHost h : hosts) {
            if (h.type() == ModuleType.ADVISER) {
                out.add(h);
            }
        }
        return out;
    }

    /** The instance names, comma-separated, for messages. */
    String names() {
        List<String> n = new ArrayList<>();
        for (ModuleHost h : hosts) {
            n.add(h.name());
        }
        return String.join(", ", n);
    }
}
