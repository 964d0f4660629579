package edu.robotics;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.Devices;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Signal;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.Workers;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.OptionalLong;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.LockSupport;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Just enough of a {@link ModuleContext} to run one module in a test, until the runtime's TestSystem
 * is available here: declared parameters with overrides, a recording space, real worker threads on
 * the system clock, and a counting sensor signal.
 */
final class FakeModuleContext implements ModuleContext {

    /** Records declarations: default values and kinds. */
    static final class Declarations implements ParameterDeclarations {
        final Map<String, String> defaults = new HashMap<>();
        final Map<String, String> kinds = new HashMap<>();
        final Map<String, List<String>> choices = new HashMap<>();
        final Map<String, String> descriptions = new HashMap<>();

        private ParameterDeclarations add(String key, String kind, String def, String description) {
            kinds.put(key, kind);
            if (def != null) {
                defaults.put(key, def);
            }
            descriptions.put(key, description);
            return this;
        }

        @Override
        public ParameterDeclarations string(String key, String defaultValue, String description) {
            return add(key, "string", defaultValue, description);
        }

        @Override
        public ParameterDeclarations requiredString(String key, String description) {
            return add(key, "required", null, description);
        }

        @Override
        public ParameterDeclarations integer(String key, long d, long min, long max, String description) {
            return add(key, "integer[" + min + "," + max + "]", Long.toString(d), description);
        }

        @Override
        public ParameterDeclarations optionalInteger(String key, long min, long max, String description) {
            return add(key, "integer?", null, description);
        }

        @Override
        public ParameterDeclarations real(String key, double d, double min, double max, String description) {
            return add(key, "real[" + min + "," + max + "]", Double.toString(d), description);
        }

        @Override
        public ParameterDeclarations realAbove(String key, double d, double min, double max, String description) {
            return add(key, "real(" + min + "," + max + "]", Double.toString(d), description);
        }

        @Override
        public ParameterDeclarations optionalReal(String key, double min, double max, String description) {
            return add(key, "real?", null, description);
        }

        @Override
        public ParameterDeclarations bool(String key, boolean d, String description) {
            return add(key, "boolean", Boolean.toString(d), description);
        }

        @Override
        public ParameterDeclarations choice(String key, String d, List<String> c, String description) {
            choices.put(key, List.copyOf(c));
            return add(key, "choice", d, description);
        }
    }

    final Declarations declarations = new Declarations();
    final Map<String, String> values = new HashMap<>();
    final List<Post<?>> posts = new CopyOnWriteArrayList<>();
    final AtomicInteger signals = new AtomicInteger();
    final List<Thread> workerThreads = new ArrayList<>();
    private long sequence;

    private final Parameters parameters = new Parameters() {
        private String value(String key) {
            if (!declarations.kinds.containsKey(key)) {
                throw new IllegalArgumentException("undeclared parameter " + key);
            }
            String v = values.getOrDefault(key, declarations.defaults.get(key));
            if (v == null) {
                throw new IllegalArgumentException(key + " has no value");
            }
            return v;
        }

        @Override
        public String string(String key) {
            return value(key);
        }

        @Override
        public Optional<String> optionalString(String key) {
            return Optional.ofNullable(values.getOrDefault(key, declarations.defaults.get(key)));
        }

        @Override
        public long integer(String key) {
            return Long.parseLong(value(key));
        }

        @Override
        public OptionalLong optionalInteger(String key) {
            return optionalString(key).map(s -> OptionalLong.of(Long.parseLong(s))).orElse(OptionalLong.empty());
        }

        @Override
        public double real(String key) {
            return Double.parseDouble(value(key));
        }

        @Override
        public OptionalDouble optionalReal(String key) {
            return optionalString(key).map(s -> OptionalDouble.of(Double.parseDouble(s))).orElse(OptionalDouble.empty());
        }

        @Override
        public boolean bool(String key) {
            return Boolean.parseBoolean(value(key));
        }

        @Override
        public boolean isSet(String key) {
            return values.containsKey(key);
        }

        @Override
        public String origin(String key) {
            return values.containsKey(key) ? "test.conf:1" : "default";
        }
    };

    private final Space space = new Space() {
        @Override
        public <T> Post<T> post(Key<T> key, T value) {
            Post<T> p = new Post<>(key, value, Clock.system().nanos(), sequence++, 0, "SickLMS200");
            posts.add(p);
            return p;
        }

        @Override
        public <T> Optional<Post<T>> latest(Key<T> key) {
            for (int i = posts.size() - 1; i >= 0; i--) {
                if (posts.get(i).key().equals(key)) {
                    @SuppressWarnings("unchecked")
                    Post<T> p = (Post<T>) posts.get(i);
                    return Optional.of(p);
                }
            }
            return Optional.empty();
        }

        @Override
        public <T> List<Post<T>> history(Key<T> key) {
            throw new UnsupportedOperationException();
        }

        @Override
        public <T> List<Post<T>> newerThan(Key<T> key, long seq) {
            throw new UnsupportedOperationException();
        }

        @Override
        public List<Post<?>> latestWithPrefix(String prefix) {
            throw new UnsupportedOperationException();
        }

        @Override
        public Subscription subscribe(Key<?> key, PostListener listener) {
            throw new UnsupportedOperationException();
        }

        @Override
        public Subscription subscribePrefix(String prefix, PostListener listener) {
            throw new UnsupportedOperationException();
        }
    };

    private final Workers workers = (name, worker) -> {
        final boolean[] stop = {false};
        Workers.WorkerControl control = new Workers.WorkerControl() {
            @Override
            public boolean stopRequested() {
                return stop[0] || Thread.currentThread().isInterrupted();
            }

            @Override
            public void pause(Duration d) {
                LockSupport.parkNanos(d.toNanos());
            }
        };
        Thread t = new Thread(() -> {
            try {
                worker.run(control);
            } catch (Exception e) {
                LoggerFactory.getLogger(FakeModuleContext.class).error("worker {} failed", name, e);
            }
        }, name);
        t.setDaemon(true);
        t.start();
        workerThreads.add(t);
        return new Workers.WorkerHandle() {
            @Override
            public boolean stop(Duration timeout) {
                stop[0] = true;
                t.interrupt();
                try {
                    t.join(timeout.toMillis());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                return !t.isAlive();
            }

            @Override
            public long restarts() {
                return 0;
            }

            @Override
            public boolean isRunning() {
                return t.isAlive();
            }
        };
    };

    @Override
    public String name() {
        return "SickLMS200";
    }

    @Override
    public Space space() {
        return space;
    }

    @Override
    public Clock clock() {
        return Clock.system();
    }

    @Override
    public Parameters parameters() {
        return parameters;
    }

    @Override
    public Logger logger() {
        return LoggerFactory.getLogger("SickLMS200");
    }

    @Override
    public void execute(Runnable action) {
        action.run();
    }

    @Override
    public Workers workers() {
        return workers;
    }

    @Override
    public Devices devices() {
        throw new UnsupportedOperationException("no shared devices in this test");
    }

    @Override
    public Signal sensorSignal() {
        return signals::incrementAndGet;
    }

    @Override
    public ControlLoopStatus controlLoop() {
        throw new UnsupportedOperationException("no control loop in this test");
    }
}
