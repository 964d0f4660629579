package edu.robotics.framework.runtime;

import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Resource;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.TaskEvent;
import edu.robotics.framework.task.ActiveTask;
import edu.robotics.framework.task.ExecutionEnvironment;
import edu.robotics.framework.task.Proposal;
import edu.robotics.framework.task.SensingRequest;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import edu.robotics.framework.task.TaskState;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Function;
import java.util.function.LongSupplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The runtime side of task execution: builds each committed task's context (posting as its adviser,
 * actuators only for declared resources, active-sensor requests), and keeps per-adviser books of
 * what happened to their proposals, which {@code AdviserContext} reads. Every state change is also
 * posted as a {@link TaskEvent} for telemetry and the flight recorder.
 */
final class TaskEnvironment implements ExecutionEnvironment {
    private static final Logger LOG = LoggerFactory.getLogger("robot.tasks");
    private static final int REMEMBERED_OUTCOMES = 64;

    private final ICollaborationSpace space;
    private final ActuatorRegistry actuators;
    private final LongSupplier cycleTime;
    private final Function<String, SensingRequest> sensing;
    private final ModuleHost executorHost;
    private final Map<String, AdviserBook> books = new ConcurrentHashMap<>();
    private volatile String lastCommitted = "";

    TaskEnvironment(ICollaborationSpace space, ActuatorRegistry actuators, LongSupplier cycleTime,
                    Function<String, SensingRequest> sensing, ModuleHost executorHost) {
        this.space = space;
        this.actuators = actuators;
        this.cycleTime = cycleTime;
        this.sensing = sensing;
        this.executorHost = executorHost;
    }

    AdviserBook book(String adviser) {
        return books.computeIfAbsent(adviser, a -> new AdviserBook());
    }

    String lastCommitted() {
        return lastCommitted;
    }

    /** Records proposals and rejections (they never reach the executor). */
    void proposed(Proposal p) {
        book(p.adviser()).set(p.task(), TaskState.PROPOSED);
    }

    void rejected(Proposal p, String reason) {
        book(p.adviser()).set(p.task(), TaskState.REJECTED);
        LOG.debug("rejected {}: {}", p, reason);
        post(new TaskEvent(0, p.adviser(), p.task().name(), p.priority(), TaskState.REJECTED.name(), reason,
                cycleTime.getAsLong()));
    }

    @Override
    public long nowNanos() {
        return cycleTime.getAsLong();
    }

    @Override
    public TaskContext contextFor(ActiveTask task) {
        return new Context(task);
    }

    @Override
    public void stateChanged(ActiveTask task, TaskState state, String detail) {
        book(task.adviser()).set(task.task(), state);
        if (state == TaskState.COMMITTED) {
            lastCommitted = task.task().name() + " from " + task.adviser();
        }
        // failures are logged with their stack trace by the executor; here only the trace of states
        LOG.debug("task {} #{} from {}: {} {}", task.task().name(), task.id(), task.adviser(), state, detail);
        post(new TaskEvent(task.id(), task.adviser(), task.task().name(), task.priority(), state.name(),
                detail == null ? "" : detail, cycleTime.getAsLong()));
    }

    private void post(TaskEvent e) {
        try {
            space.post("runtime", TaskEvent.KEY, e);
        } catch (RuntimeException ex) {
            LOG.warn("could not post task event: {}", ex.toString());
        }
    }

    /** What happened to one adviser's proposals, by task instance; the newest outcomes are kept. */
    static final class AdviserBook {
        private final Map<Task, TaskState> states = new IdentityHashMap<>();
        private final ArrayDeque<Task> order = new ArrayDeque<>();

        synchronized void set(Task t, TaskState s) {
            if (states.put(t, s) == null) {
                order.addLast(t);
            }
            while (order.size() > REMEMBERED_OUTCOMES) {
                Task oldest = order.peekFirst();
                TaskState os = states.get(oldest);
                if (os != null && !os.isEnded() && os != TaskState.PROPOSED) {
                    // never forget a task that is still running
                    order.addLast(order.removeFirst());
                    if (order.peekFirst() == oldest) {
                        break;
                    }
                    continue;
                }
                states.remove(order.removeFirst());
            }
        }

        synchronized TaskState get(Task t) {
            return states.getOrDefault(t, TaskState.UNKNOWN);
        }

        synchronized List<Task> active() {
            List<Task> out = new ArrayList<>();
            for (Task t : order) {
                TaskState s = states.get(t);
                if (s == TaskState.COMMITTED || s == TaskState.RUNNING) {
                    out.add(t);
                }
            }
            return out;
        }
    }

    private final class Context implements TaskContext {
        private final ActiveTask task;
        private final Space view;
        private final Logger log;

        Context(ActiveTask task) {
            this.task = task;
            String source = task.adviser().isEmpty() ? "task" : task.adviser();
            this.view = new SpaceView(space, source, executorHost::deliver, executorHost::track);
            this.log = LoggerFactory.getLogger("task." + source);
        }

        @Override
        public Space space() {
            return view;
        }

        @Override
        public long nowNanos() {
            return cycleTime.getAsLong();
        }

        @Override
        public <A> A actuator(Resource resource, Class<A> type) {
            if (!task.requirements().contains(resource)) {
                throw new IllegalStateException("task " + task.task().name() + " from " + task.adviser()
                        + " did not declare resource '" + resource + "' in requirements()");
            }
            return actuators.find(resource, type).orElseThrow(() -> new IllegalStateException(
                    "no module provides resource '" + resource + "' as " + type.getSimpleName()
                            + " (is the base driver, e.g. P3ATSonar or P3ATBump, in the configuration?)"));
        }

        @Override
        public SensingRequest requestSensing(String sensorName) {
            return sensing.apply(sensorName);
        }

        @Override
        public Logger logger() {
            return log;
        }
    }
}
