package edu.robotics.framework.runtime;

import edu.robotics.framework.Workers;
import edu.robotics.framework.runtime.schedule.Scheduler;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.BiConsumer;
import org.slf4j.Logger;

/**
 * The worker threads of one module or device. A worker that throws is reported with its owner's
 * name and restarted after a back-off that doubles from 100 ms to 10 s, and starts again from 100 ms
 * once the worker has run healthily for a while ({@link RestartPolicy}); all of them stop when the
 * owner closes. A worker that fails with a {@link VirtualMachineError} (out of memory, not a stack
 * overflow) is not restarted: its owner's fatal handler hears of it (a module is marked FAILED, a
 * device's or the runtime's failure stops the system).
 */
final class WorkerSet implements Workers {
    private final String owner;
    private final Scheduler scheduler;
    private final Logger log;
    private final List<WorkerThread> threads = new CopyOnWriteArrayList<>();
    private final ThreadGroup group;
    private final BiConsumer<String, Throwable> onFatal;
    private volatile boolean closed;

    WorkerSet(String owner, Scheduler scheduler, Logger log) {
        this(owner, scheduler, log, null, null);
    }

    /**
     * @param group   the group of the worker threads, or null for that of the thread starting them
     * @param onFatal told (worker name, error) of a worker that failed with a VirtualMachineError; null: logged only
     */
    WorkerSet(String owner, Scheduler scheduler, Logger log, ThreadGroup group, BiConsumer<String, Throwable> onFatal) {
        this.owner = owner;
        this.scheduler = scheduler;
        this.log = log;
        this.group = group;
        this.onFatal = onFatal;
    }

    /** Whether {@code t} is one of these workers' threads. */
    boolean owns(Thread t) {
        for (WorkerThread w : threads) {
            if (w.thread == t) {
                return true;
            }
        }
        return false;
    }

    @Override
    public WorkerHandle start(String name, Worker worker) {
        if (closed) {
            throw new IllegalStateException(owner + " is closed: no new workers");
        }
        WorkerThread t = new WorkerThread(owner + "/" + name, worker);
        threads.add(t);
        t.thread.start();
        return t;
    }

    /** Stops every worker, giving them {@code timeout} in total. */
    void stopAll(Duration timeout) {
        closed = true;
        long deadline = System.nanoTime() + timeout.toNanos();
        for (WorkerThread t : threads) {
            t.requestStop();
        }
        for (WorkerThread t : threads) {
            long left = Math.max(1, deadline - System.nanoTime());
            if (!t.stop(Duration.ofNanos(left))) {
                log.warn("worker {} did not stop within {} ms; abandoning it (daemon thread)", t.thread.getName(),
                        timeout.toMillis());
            }
        }
        threads.clear();
    }

    int count() {
        return threads.size();
    }

    /** The ids of the worker threads still running, for CPU-time accounting. */
    long[] threadIds() {
        return threads.stream().filter(t -> t.thread.isAlive()).mapToLong(t -> t.thread.getId()).toArray();
    }

    private final class WorkerThread implements WorkerHandle, WorkerControl {
        final Thread thread;
        final Worker worker;
        final AtomicLong restarts = new AtomicLong();
        volatile boolean stopRequested;

        WorkerThread(String name, Worker worker) {
            this.worker = worker;
            this.thread = new Thread(group, this::loop, "worker " + name);
            thread.setDaemon(true);
        }

        private void loop() {
            RestartPolicy policy = new RestartPolicy(Integer.MAX_VALUE); // a worker is never given up
            while (!stopRequested) {
                Duration backoff;
                try {
                    worker.run(this);
                    return;
                } catch (InterruptedException e) {
                    if (stopRequested) {
                        return;
                    }
                    backoff = policy.onFailure(scheduler.clock().nanos()).orElseThrow();
                    log.warn("worker {} was interrupted; restarting it in {} ms", thread.getName(), backoff.toMillis());
                } catch (Throwable e) {
                    if (stopRequested) {
                        return;
                    }
                    if (e instanceof VirtualMachineError && !(e instanceof StackOverflowError)) {
                        log.error("worker {} failed with {}; not restarting it", thread.getName(), e.toString(), e);
                        if (onFatal != null) {
                            onFatal.accept(thread.getName(), e);
                        }
                        return;
                    }
                    backoff = policy.onFailure(scheduler.clock().nanos()).orElseThrow();
                    long n = restarts.incrementAndGet();
                    log.error("worker {} failed (restart {}), restarting in {} ms: {}", thread.getName(), n,
                            backoff.toMillis(), e.toString(), e);
                }
                try {
                    pause(backoff);
                } catch (InterruptedException e) {
                    return;
                }
            }
        }

        void requestStop() {
            stopRequested = true;
            thread.interrupt();
        }

        @Override
        public boolean stopRequested() {
            return stopRequested || closed;
        }

        @Override
        public void pause(Duration d) throws InterruptedException {
            if (stopRequested()) {
                throw new InterruptedException("stopping");
            }
            scheduler.sleepUntil(scheduler.clock().nanos() + d.toNanos());
            if (stopRequested()) {
                throw new InterruptedException("stopping");
            }
        }

        @Override
        public boolean stop(Duration timeout) {
            requestStop();
            if (Thread.currentThread() == thread) {
                return true;
            }
            try {
                thread.join(Math.max(1, timeout.toMillis()));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            return !thread.isAlive();
        }

        @Override
        public long restarts() {
            return restarts.get();
        }

        @Override
        public boolean isRunning() {
            return thread.isAlive();
        }
    }
}
