package edu.robotics.framework.runtime;

import edu.robotics.framework.ITaskExecutor;
import edu.robotics.framework.runtime.schedule.Strand;
import edu.robotics.framework.task.ActiveTask;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Advisers switched off at run time (the paper's SRVC team enabled or disabled IAdvisor modules by
 * how well they did in each environment). The control loop asks only the enabled ones to advise
 * ({@link #enabled(List)} filters its list). Disabling an adviser also interrupts the tasks it has
 * running, on the control loop's strand, so a cycle in progress finishes first and no later cycle
 * commits for it. The module itself stays active: its listeners and workers run on, only
 * {@code advise()} is not called. A switch is not persisted: a restarted system starts with every
 * adviser enabled.
 */
final class AdviserSwitches {
    private static final Logger LOG = LoggerFactory.getLogger("robot.control");

    private final Set<String> disabled = ConcurrentHashMap.newKeySet();

    /** The advisers of {@code all} that are enabled, in the same order (the list itself when none is off). */
    List<ModuleHost> enabled(List<ModuleHost> all) {
        if (disabled.isEmpty()) {
            return all;
        }
        List<ModuleHost> out = new ArrayList<>(all.size());
        for (ModuleHost h : all) {
            if (!disabled.contains(h.name())) {
                out.add(h);
            }
        }
        return out;
    }

    boolean isEnabled(String adviser) {
        return !disabled.contains(adviser);
    }

    /**
     * Switches an adviser on or off. Switching it off interrupts its running tasks on the control
     * strand and waits for that (at most {@code bound}).
     *
     * @return the tasks interrupted (empty when switching on, or when it had none)
     */
    List<ActiveTask> set(String adviser, boolean enabled, Strand control, ModuleHost executorHost, Duration bound)
            throws Exception {
        if (enabled) {
            if (disabled.remove(adviser)) {
                LOG.info("adviser {} enabled", adviser);
            }
            return List.of();
        }
        boolean changed = disabled.add(adviser);
        if (changed) {
            LOG.info("adviser {} disabled: it is not asked to advise; its running tasks are interrupted", adviser);
        }
        return control.call(() -> executorHost.call("interrupt tasks of " + adviser, () -> {
            ITaskExecutor executor = (ITaskExecutor) executorHost.module();
            List<ActiveTask> interrupted = new ArrayList<>();
            for (ActiveTask t : executor.running()) {
                if (t.adviser().equals(adviser)) {
                    executor.interrupt(t, adviser + " was disabled");
                    interrupted.add(t);
                }
            }
            return interrupted;
        }, bound).orElse(List.of()), bound.multipliedBy(2));
    }
}
