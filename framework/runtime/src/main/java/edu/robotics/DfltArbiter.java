package edu.robotics;

import edu.robotics.framework.IArbiter;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.Resource;
import edu.robotics.framework.Space;
import edu.robotics.framework.task.ActiveTask;
import edu.robotics.framework.task.Decision;
import edu.robotics.framework.task.Proposal;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;

/**
 * The default arbiter: resolves conflicts by resource requirements and priority, as WPILib's
 * scheduler does. Proposals are considered highest priority first (ties in adviser order). A
 * proposal is committed unless a task that shares a resource with it has a higher priority, or an
 * equal priority and comes from another adviser (first come keeps the resource). Running tasks it
 * displaces are interrupted. An adviser re-proposing a task instance that is already running is a
 * no-op; a task that requires nothing never conflicts.
 */
public final class DfltArbiter implements IArbiter {

    @Override
    public void configure(ModuleContext context) {
        // no parameters: priorities come with the proposals
    }

    @Override
    public Decision arbitrate(List<Proposal> proposals, List<ActiveTask> running, Space space) {
        Decision.Builder d = Decision.builder();
        List<Proposal> ordered = new ArrayList<>(proposals);
        // stable sort: equal priorities keep adviser (configuration) order
        ordered.sort(Comparator.comparingInt(Proposal::priority).reversed());

        Set<Object> runningTasks = Collections.newSetFromMap(new IdentityHashMap<>());
        List<Holder> holders = new ArrayList<>();
        for (ActiveTask t : running) {
            runningTasks.add(t.task());
            holders.add(new Holder(t.requirements(), t.priority(), t.adviser(), t, null));
        }
        for (Proposal p : ordered) {
            if (runningTasks.contains(p.task())) {
                d.reject(p, "already running");
                continue;
            }
            Set<Resource> needs = p.task().requirements();
            List<Holder> conflicts = new ArrayList<>();
            String blockedBy = null;
            for (Holder h : holders) {
                if (!intersects(needs, h.requirements)) {
                    continue;
                }
                boolean wins = p.priority() > h.priority
                        || (p.priority() == h.priority && h.running != null && h.adviser.equals(p.adviser()));
                if (!wins) {
                    blockedBy = h.describe();
                    break;
                }
                conflicts.add(h);
            }
            if (blockedBy != null) {
                d.reject(p, "resource held by " + blockedBy);
                continue;
            }
            // proposals are visited highest priority first, so only running tasks can be displaced
            for (Holder h : conflicts) {
                holders.remove(h);
                d.interrupt(h.running, "preempted by " + p.task().name() + " (priority " + p.priority()
                        + " from " + p.adviser() + ")");
            }
            holders.add(new Holder(needs, p.priority(), p.adviser(), null, p));
            d.commit(p);
        }
        return d.build();
    }

    private static boolean intersects(Set<Resource> a, Set<Resource> b) {
        if (a.isEmpty() || b.isEmpty()) {
            return false;
        }
        Set<Resource> small = a.size() <= b.size() ? a : b;
        Set<Resource> large = small == a ? b : a;
        for (Resource r : new HashSet<>(small)) {
            if (large.contains(r)) {
                return true;
            }
        }
        return false;
    }

    /** Who holds a set of resources: a running task or a proposal committed earlier this cycle. */
    private record Holder(Set<Resource> requirements, int priority, String adviser, ActiveTask running,
                          Proposal proposal) {
        String describe() {
            String name = running != null ? running.task().name() : proposal.task().name();
            return name + " (priority " + priority + " from " + adviser + ")";
        }
    }
}
