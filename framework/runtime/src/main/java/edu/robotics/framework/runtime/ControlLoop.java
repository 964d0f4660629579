package edu.robotics.framework.runtime;

import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.IArbiter;
import edu.robotics.framework.ITaskExecutor;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.Space;
import edu.robotics.framework.task.ActiveTask;
import edu.robotics.framework.task.Decision;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.task.Proposal;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskState;
import edu.robotics.framework.runtime.schedule.Strand;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Function;
import java.util.function.Supplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The control loop, in the order ARIA's cycle taught us: every adviser emits its plan, the arbiter
 * decides, the executor interrupts, commits and steps tasks. It runs at a fixed rate on its own
 * strand and also soon after any key an adviser watches is posted. Each call into a module is
 * bounded: an adviser that does not answer in time is skipped this cycle, and a cycle that could not
 * step the executor does not count as healthy, so drivers stop their keep-alive.
 */
final class ControlLoop implements ControlLoopStatus {
    private static final Logger LOG = LoggerFactory.getLogger("robot.control");

    private final Strand strand;
    private final Supplier<List<ModuleHost>> advisers;
    private final ModuleHost arbiterHost;
    private final ModuleHost executorHost;
    private final TaskEnvironment tasks;
    private final Function<ModuleHost, Space> spaceOf;
    private final java.util.function.Predicate<edu.robotics.framework.Resource> provided;
    private final Set<String> warnedMissing = java.util.concurrent.ConcurrentHashMap.newKeySet();
    private final edu.robotics.framework.Clock clock;
    private final long periodNanos;
    private final Duration callBound;
    private final AtomicBoolean extraPending = new AtomicBoolean();
    private final AtomicLong cycles = new AtomicLong();
    private volatile long lastCycleNanos = Long.MIN_VALUE;
    private volatile long cycleNanos;
    private volatile boolean running;
    private volatile boolean stopped;
    private volatile int generation;
    private volatile List<ActiveTask> runningSnapshot = List.of();

    ControlLoop(Strand strand, Supplier<List<ModuleHost>> advisers, ModuleHost arbiterHost, ModuleHost executorHost,
                TaskEnvironment tasks, Function<ModuleHost, Space> spaceOf,
                java.util.function.Predicate<edu.robotics.framework.Resource> provided, edu.robotics.framework.Clock clock,
                Duration period, Duration callBound) {
        this.strand = strand;
        this.advisers = advisers;
        this.arbiterHost = arbiterHost;
        this.executorHost = executorHost;
        this.tasks = tasks;
        this.spaceOf = spaceOf;
        this.provided = provided;
        this.clock = clock;
        this.periodNanos = period.toNanos();
        this.callBound = callBound;
    }

    @Override
    public long lastCycleNanos() {
        return lastCycleNanos;
    }

    @Override
    public long cycles() {
        return cycles.get();
    }

    /** Clock time of the cycle in progress (or the last one). */
    long cycleNanos() {
        return cycleNanos;
    }

    /** The committed tasks as of the last cycle. */
    List<ActiveTask> runningTasks() {
        return runningSnapshot;
    }

    /** The strand the cycles run on (for CPU-time accounting). */
    Strand strand() {
        return strand;
    }

    double periodHz() {
        return 1e9 / periodNanos;
    }

    void start() {
        if (stopped) {
            return; // the system began to stop while it was starting
        }
        running = true;
        int gen = ++generation;
        long first = clock.nanos() + periodNanos;
        strand.schedule(first, () -> tick(gen, first));
    }

    /** Stops scheduling cycles, for good; a cycle in progress completes. */
    void stop() {
        stopped = true;
        running = false;
        generation++;
    }

    /** Asks for an extra cycle as soon as possible (watched key posted); coalesces. */
    void requestCycle() {
        if (running && extraPending.compareAndSet(false, true)) {
            strand.execute(() -> {
                extraPending.set(false);
                if (running) {
                    cycle();
                }
            });
        }
    }

    private void tick(int gen, long deadline) {
        if (gen != generation || !running) {
            return;
        }
        cycle();
        long now = clock.nanos();
        long next = deadline + periodNanos;
        if (next <= now) {
            next += ((now - next) / periodNanos + 1) * periodNanos;
        }
        long at = next;
        strand.schedule(at, () -> tick(gen, at));
    }

    /** One control cycle; runs on the control strand. */
    void cycle() {
        long now = clock.nanos();
        cycleNanos = now;
        List<ActiveTask> before = executorHost.call("running", () -> ((ITaskExecutor) executorHost.module()).running(),
                callBound).orElse(runningSnapshot);
        List<Proposal> proposals = new ArrayList<>();
        for (ModuleHost h : advisers.get()) {
            if (h.state() != ModuleState.ACTIVE) {
                continue;
            }
            IAdviser adviser = (IAdviser) h.module();
            AdviserContext ctx = adviserContext(h, now, before);
            Optional<Plan> plan = h.call("advise", () -> adviser.advise(ctx), callBound);
            if (plan.isPresent()) {
                h.setBlockedReported(false);
                for (Proposal p : plan.get().proposals()) {
                    Proposal attributed = p.from(h.name());
                    tasks.proposed(attributed);
                    String missing = missingResource(attributed);
                    if (missing != null) {
                        tasks.rejected(attributed, missing);
                        continue;
                    }
                    proposals.add(attributed);
                }
            }
        }
        Decision decision = proposals.isEmpty() ? Decision.builder().build() : arbitrate(proposals, before);
        Optional<List<ActiveTask>> after = executorHost.call("step", () -> {
            ITaskExecutor executor = (ITaskExecutor) executorHost.module();
            for (Decision.Interruption i : decision.interrupted()) {
                executor.interrupt(i.task(), i.reason());
            }
            for (Proposal p : decision.committed()) {
                executor.commit(p);
            }
            executor.step(now);
            return executor.running();
        }, callBound);
        if (after.isPresent()) {
            runningSnapshot = after.get();
            lastCycleNanos = clock.nanos();
            cycles.incrementAndGet();
            executorHost.setBlockedReported(false);
        }
    }

    /** Why a proposal cannot run (a resource nobody provides), or null. Warns once per adviser and resource. */
    private String missingResource(Proposal p) {
        for (edu.robotics.framework.Resource r : p.task().requirements()) {
            if (!provided.test(r)) {
                String why = "no module provides resource '" + r + "' (is the base driver, e.g. P3ATSonar or"
                        + " P3ATBump, in the configuration?)";
                if (warnedMissing.add(p.adviser() + "/" + r)) {
                    LOG.warn("{} proposes {}, which needs resource '{}': {}; rejecting such tasks", p.adviser(),
                            p.task().name(), r, why);
                }
                return why;
            }
        }
        return null;
    }

    private Decision arbitrate(List<Proposal> proposals, List<ActiveTask> running) {
        IArbiter arbiter = (IArbiter) arbiterHost.module();
        Space space = spaceOf.apply(arbiterHost);
        Optional<Decision> d = arbiterHost.call("arbitrate", () -> arbiter.arbitrate(
                Collections.unmodifiableList(proposals), running, space), callBound);
        Decision.Builder checked = Decision.builder();
        Map<Proposal, Boolean> decided = new IdentityHashMap<>();
        if (d.isEmpty()) {
            for (Proposal p : proposals) {
                tasks.rejected(p, "the arbiter is not available");
            }
            return checked.build();
        }
        Set<Proposal> offered = Collections.newSetFromMap(new IdentityHashMap<>());
        offered.addAll(proposals);
        for (Proposal p : d.get().committed()) {
            if (!offered.contains(p)) {
                LOG.warn("arbiter committed a task that was not proposed this cycle ({}); ignored", p);
                continue;
            }
            if (decided.putIfAbsent(p, Boolean.TRUE) == null) {
                checked.commit(p);
            }
        }
        for (Decision.Rejection r : d.get().rejected()) {
            if (offered.contains(r.proposal()) && decided.putIfAbsent(r.proposal(), Boolean.FALSE) == null) {
                tasks.rejected(r.proposal(), r.reason());
            }
        }
        for (Proposal p : proposals) {
            if (!decided.containsKey(p)) {
                tasks.rejected(p, "the arbiter made no decision on it");
            }
        }
        for (Decision.Interruption i : d.get().interrupted()) {
            checked.interrupt(i.task(), i.reason());
        }
        return checked.build();
    }

    private AdviserContext adviserContext(ModuleHost h, long now, List<ActiveTask> running) {
        TaskEnvironment.AdviserBook book = tasks.book(h.name());
        Space space = spaceOf.apply(h);
        return new AdviserContext() {
            @Override
            public Space space() {
                return space;
            }

            @Override
            public long nowNanos() {
                return now;
            }

            @Override
            public List<Task> activeTasks() {
                return book.active();
            }

            @Override
            public TaskState stateOf(Task task) {
                return book.get(task);
            }
        };
    }
}
