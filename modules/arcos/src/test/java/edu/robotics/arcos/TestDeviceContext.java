package edu.robotics.arcos;

import edu.robotics.framework.testkit.Eventually;
import edu.robotics.framework.Clock;
import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.framework.DeviceContext;
import edu.robotics.framework.Key;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Resource;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import edu.robotics.framework.Workers;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A device context for tests of {@link P3atBase} with real threads and, unless a test sets
 * {@link #clock} (a manual clock that never moves, say), the system clock; the link I/O is real.
 * Posts are recorded, workers are plain threads, the control loop counts as healthy unless told
 * otherwise.
 */
final class TestDeviceContext implements DeviceContext {
    final TestParameters parameters = new TestParameters();
    final RecordingSpace space = new RecordingSpace();
    final Map<Resource, Object> actuators = new ConcurrentHashMap<>();
    final List<Thread> threads = new CopyOnWriteArrayList<>();
    final List<Throwable> workerFailures = new CopyOnWriteArrayList<>();
    volatile boolean loopHealthy = true;
    /** The device's clock; set before the device is opened. */
    volatile Clock clock = Clock.system();

    TestDeviceContext() {
        P3atConfig.declare(parameters);
    }

    @Override
    public String name() {
        return P3atBase.DEVICE_NAME;
    }

    @Override
    public Space space() {
        return space;
    }

    @Override
    public Clock clock() {
        return clock;
    }

    @Override
    public Parameters parameters() {
        return parameters;
    }

    @Override
    public Logger logger() {
        return LoggerFactory.getLogger("p3at");
    }

    @Override
    public Workers workers() {
        return (name, worker) -> {
            Object monitor = new Object();
            boolean[] stop = {false};
            Workers.WorkerControl control = new Workers.WorkerControl() {
                @Override
                public boolean stopRequested() {
                    synchronized (monitor) {
                        return stop[0];
                    }
                }

                @Override
                public void pause(Duration d) throws InterruptedException {
                    long end = System.nanoTime() + d.toNanos();
                    synchronized (monitor) {
                        long left;
                        while (!stop[0] && (left = end - System.nanoTime()) > 0) {
                            monitor.wait(Math.max(1, left / 1_000_000));
                        }
                    }
                }
            };
            Thread t = new Thread(() -> {
                try {
                    worker.run(control);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (Throwable e) {
                    workerFailures.add(e);
                }
            }, name);
            t.setDaemon(true);
            threads.add(t);
            t.start();
            return new Workers.WorkerHandle() {
                @Override
                public boolean stop(Duration timeout) {
                    synchronized (monitor) {
                        stop[0] = true;
                        monitor.notifyAll();
                    }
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
    }

    @Override
    public void execute(Runnable action) {
        action.run();
    }

    @Override
    public ControlLoopStatus controlLoop() {
        AtomicLong cycles = new AtomicLong();
        return new ControlLoopStatus() {
            @Override
            public long lastCycleNanos() {
                return loopHealthy ? clock.nanos() : Long.MIN_VALUE;
            }

            @Override
            public long cycles() {
                return cycles.incrementAndGet();
            }
        };
    }

    @Override
    public <A> void provideActuator(Resource resource, Class<A> type, A actuator) {
        actuators.put(resource, type.cast(actuator));
    }

    /** Records posts; only what the device uses is implemented. */
    static final class RecordingSpace implements Space {
        final List<Post<?>> posts = new CopyOnWriteArrayList<>();
        private final AtomicLong sequence = new AtomicLong();
        private final Map<Key<?>, Post<?>> latest = new ConcurrentHashMap<>();
        private final Map<Key<?>, AtomicLong> perKey = new ConcurrentHashMap<>();

        @Override
        public <T> Post<T> post(Key<T> key, T value) {
            long index = perKey.computeIfAbsent(key, k -> new AtomicLong()).getAndIncrement();
            Post<T> p = new Post<>(key, key.cast(value), System.nanoTime(), sequence.incrementAndGet(), index,
                    P3atBase.DEVICE_NAME);
            posts.add(p);
            latest.put(key, p);
            Eventually.changed();
            return p;
        }

        @Override
        @SuppressWarnings("unchecked")
        public <T> Optional<Post<T>> latest(Key<T> key) {
            return Optional.ofNullable((Post<T>) latest.get(key));
        }

        @Override
        @SuppressWarnings("unchecked")
        public <T> List<Post<T>> history(Key<T> key) {
            List<Post<T>> out = new ArrayList<>();
            for (Post<?> p : posts) {
                if (p.key().equals(key)) {
                    out.add((Post<T>) p);
                }
            }
            return out;
        }

        @Override
        public <T> List<Post<T>> newerThan(Key<T> key, long seq) {
            return history(key).stream().filter(p -> p.sequence() > seq).toList();
        }

        @Override
        public List<Post<?>> latestWithPrefix(String prefix) {
            return latest.values().stream().filter(p -> p.key().name().startsWith(prefix)).toList();
        }

        @Override
        public Subscription subscribe(Key<?> key, PostListener listener) {
            throw new UnsupportedOperationException("not needed by the device");
        }

        @Override
        public Subscription subscribePrefix(String prefix, PostListener listener) {
            throw new UnsupportedOperationException("not needed by the device");
        }
    }
}
