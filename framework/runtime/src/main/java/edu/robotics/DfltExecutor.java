package edu.robotics;

import edu.robotics.framework.ITaskExecutor;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.Resource;
import edu.robotics.framework.task.ActiveTask;
import edu.robotics.framework.task.ExecutionEnvironment;
import edu.robotics.framework.task.Proposal;
import edu.robotics.framework.task.TaskContext;
import edu.robotics.framework.task.TaskState;
import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.Iterator;
import java.util.List;
import java.util.Set;
import org.slf4j.Logger;

/**
 * The default task executor. Each control cycle it first ends the tasks the arbiter interrupted
 * (so a displaced task stops the drive before its successor starts), then starts newly committed
 * tasks, then steps every running task in commit order, ending those that finished, timed out or
 * threw. A task's {@code end} runs exactly once after its {@code start}; a task that threw ends with
 * {@code interrupted=true} and is reported as FAILED with the adviser's and task's names.
 */
public final class DfltExecutor implements ITaskExecutor {
    private final List<Entry> entries = new ArrayList<>();
    private ExecutionEnvironment environment;
    private Logger log;
    private long nextId = 1;

    @Override
    public void configure(ModuleContext context) {
        this.log = context.logger();
    }

    @Override
    public void bind(ExecutionEnvironment environment) {
        this.environment = environment;
    }

    @Override
    public void commit(Proposal proposal) {
        for (Entry e : entries) {
            if (e.proposal.task() == proposal.task()) {
                // WPILib semantics: committing a task instance that is already scheduled is a no-op
                return;
            }
        }
        Entry e = new Entry(nextId++, proposal, Set.copyOf(proposal.task().requirements()),
                environment.nowNanos());
        e.context = environment.contextFor(e);
        entries.add(e);
        environment.stateChanged(e, TaskState.COMMITTED, "");
    }

    @Override
    public void interrupt(ActiveTask task, String reason) {
        for (Entry e : entries) {
            if (e.id == task.id()) {
                e.interruptReason = reason == null ? "interrupted" : reason;
            }
        }
    }

    @Override
    public void step(long nowNanos) {
        // 1. interruptions first: the displaced task releases its actuators before anything starts
        for (Iterator<Entry> it = entries.iterator(); it.hasNext(); ) {
            Entry e = it.next();
            if (e.interruptReason != null) {
                it.remove();
                finish(e, TaskState.INTERRUPTED, e.interruptReason);
            }
        }
        // 2. start new tasks, then 3. step everything that runs, in commit order
        for (Iterator<Entry> it = entries.iterator(); it.hasNext(); ) {
            Entry e = it.next();
            TaskContext ctx = e.context;
            try {
                if (!e.started) {
                    e.started = true;
                    e.startedNanos = nowNanos;
                    e.state = TaskState.RUNNING;
                    environment.stateChanged(e, TaskState.RUNNING, "");
                    e.proposal.task().start(ctx);
                }
                if (e.proposal.timeout() != null && nowNanos - e.startedNanos >= e.proposal.timeout().toNanos()) {
                    it.remove();
                    finish(e, TaskState.TIMED_OUT, "timeout of " + e.proposal.timeout().toMillis() + " ms elapsed");
                    continue;
                }
                e.proposal.task().step(ctx);
                if (e.proposal.task().finished(ctx)) {
                    it.remove();
                    finish(e, TaskState.FINISHED, "");
                }
            } catch (Exception | LinkageError | AssertionError | StackOverflowError ex) {
                it.remove();
                finish(e, TaskState.FAILED, ex.toString());
                reportFailure(e, "threw", ex);
            }
        }
    }

    /** Ends a removed entry: {@code end} once if it started, then reports the final state. */
    private void finish(Entry e, TaskState outcome, String detail) {
        String why = detail;
        if (e.started) {
            try {
                e.proposal.task().end(e.context, outcome != TaskState.FINISHED);
            } catch (Exception | LinkageError | AssertionError | StackOverflowError ex) {
                why = (detail.isEmpty() ? "" : detail + "; ") + "end() threw " + ex;
                if (outcome != TaskState.FAILED) {
                    reportFailure(e, "end() threw", ex);
                }
                if (outcome == TaskState.FINISHED) {
                    outcome = TaskState.FAILED;
                }
            }
        }
        e.state = outcome;
        environment.stateChanged(e, outcome, why);
    }

    /**
     * Logs a task failure: the first of a kind (adviser, task type, exception) with its stack trace,
     * repeats only every hundredth time, so a task an adviser keeps proposing cannot flood the log.
     */
    private void reportFailure(Entry e, String what, Throwable ex) {
        if (log == null) {
            return;
        }
        String kind = e.proposal.adviser() + "|" + e.proposal.task().getClass().getName() + "|" + ex;
        int n = failureCounts.merge(kind, 1, Integer::sum);
        if (n == 1) {
            log.warn("task {} from {} {}: {}", e.proposal.task().name(), e.proposal.adviser(), what, ex.toString(), ex);
        } else if (n % 100 == 0) {
            log.warn("task {} from {} {} again ({} times so far): {}", e.proposal.task().name(), e.proposal.adviser(),
                    what, n, ex.toString());
        }
    }

    private final java.util.Map<String, Integer> failureCounts = new java.util.HashMap<>();

    @Override
    public List<ActiveTask> running() {
        List<ActiveTask> out = new ArrayList<>(entries.size());
        for (Entry e : entries) {
            out.add(new Snapshot(e.id, e.proposal, e.requirements, e.committedNanos,
                    e.started ? TaskState.RUNNING : TaskState.COMMITTED));
        }
        return Collections.unmodifiableList(out);
    }

    @Override
    public void interruptAll(String reason) {
        List<Entry> all = new ArrayList<>(entries);
        entries.clear();
        Collections.reverse(all);
        for (Entry e : all) {
            finish(e, TaskState.INTERRUPTED, reason);
        }
    }

    @Override
    public void deactivate() {
        interruptAll("executor deactivated");
    }

    private static final class Entry implements ActiveTask {
        final long id;
        final Proposal proposal;
        final Set<Resource> requirements;
        final long committedNanos;
        TaskContext context;
        boolean started;
        long startedNanos;
        String interruptReason;
        TaskState state = TaskState.COMMITTED;

        Entry(long id, Proposal proposal, Set<Resource> requirements, long committedNanos) {
            this.id = id;
            this.proposal = proposal;
            this.requirements = requirements;
            this.committedNanos = committedNanos;
        }

        @Override
        public long id() {
            return id;
        }

        @Override
        public Proposal proposal() {
            return proposal;
        }

        @Override
        public Set<Resource> requirements() {
            return requirements;
        }

        @Override
        public long committedNanos() {
            return committedNanos;
        }

        @Override
        public TaskState state() {
            return state;
        }
    }

    /** An immutable view of an entry for the arbiter and telemetry. */
    private record Snapshot(long id, Proposal proposal, Set<Resource> requirements, long committedNanos,
                            TaskState state) implements ActiveTask {
    }
}
