package edu.robotics.replay;

import edu.robotics.ScanReplay;
import edu.robotics.framework.IModule;
import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.runtime.StartupException;
import edu.robotics.framework.testkit.TestSystem;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;

/**
 * Runs modules on a recording, for JUnit tests: a whole system ({@link TestSystem}, manual clock,
 * real runtime) with a {@link ScanReplay} that replays the recording, plus the modules under test; the
 * harness advances the clock until the recording is over (and a little longer, so that the last
 * scan's consequences are seen), collecting every post on the way. Deterministic: the same recording
 * and modules give the same posts on any machine.
 *
 * <pre>{@code
 * ReplayHarness.Result r = ReplayHarness.replay(Path.of("target/csail.mcap"))
 *         .module(new ObjectSensor()).module(new ObjectAdvisor())
 *         .parameter("ObjectSensor.lambda_deg", "10")
 *         .run();
 * assertThat(r.values(MapVectors.KEY)).isNotEmpty();
 * }</pre>
 *
 * <p>Lives in the launcher's artifact ({@code robot-app}, hence in {@code robot.jar}) because it needs
 * both the runtime's test kit and the modules; module authors add {@code robot.jar} (or robot-app) to
 * their test class path.
 */
public final class ReplayHarness {
    private final Path recording;
    private final List<IModule> modules = new ArrayList<>();
    private final List<String[]> parameters = new ArrayList<>();
    private final List<Consumer<TestSystem.Builder>> actuators = new ArrayList<>();
    private double speed = 1.0;
    private Duration step = Duration.ofMillis(5);
    private Duration settle = Duration.ofSeconds(1);
    private Duration limit = Duration.ofHours(1);

    private ReplayHarness(Path recording) {
        this.recording = Objects.requireNonNull(recording, "recording");
    }

    /** A harness for this recording (any file {@link ScanReplay} reads). */
    public static ReplayHarness replay(Path recording) {
        return new ReplayHarness(recording);
    }

    /** Adds a module under test (sensor, adviser, or a replacement arbiter/executor). */
    public ReplayHarness module(IModule module) {
        modules.add(Objects.requireNonNull(module, "module"));
        return this;
    }

    /** Sets a parameter as a configuration line would ({@code ObjectSensor.lambda_deg}, {@code "10"}). */
    public ReplayHarness parameter(String key, String value) {
        parameters.add(new String[] {key, value});
        return this;
    }

    /** Provides an actuator (e.g. a recording drive double) to the tasks that need it. */
    public <A> ReplayHarness actuator(Resource resource, Class<A> type, A actuator) {
        actuators.add(b -> b.actuator(resource, type, actuator));
        return this;
    }

    /** Replay speed on the manual clock: 1 (default) keeps the recorded pace; see {@link ScanReplay}. */
    public ReplayHarness speed(double v) {
        this.speed = v;
        return this;
    }

    /** How far the clock moves per step (default 5 ms); every timer due on the way runs in order. */
    public ReplayHarness step(Duration v) {
        this.step = positive(v, "step");
        return this;
    }

    /** How long to keep running after the recording ended (default 1 s). */
    public ReplayHarness settle(Duration v) {
        this.settle = Objects.requireNonNull(v, "settle");
        return this;
    }

    /** Clock time after which the run fails (default 1 h): a guard against a looping replay. */
    public ReplayHarness limit(Duration v) {
        this.limit = positive(v, "limit");
        return this;
    }

    private static Duration positive(Duration d, String what) {
        if (d.isNegative() || d.isZero()) {
            throw new IllegalArgumentException(what + " must be positive: " + d);
        }
        return d;
    }

    /**
     * Starts the system, replays the whole recording and returns what was posted.
     *
     * @throws StartupException      if a module fails to configure (e.g. the recording is unreadable)
     * @throws IllegalStateException if the replay has not ended within the {@link #limit}
     */
    public Result run() throws StartupException {
        TestSystem.Builder b = TestSystem.builder().sensor(new ScanReplay())
                .parameter("ScanReplay.file", recording.toString())
                .parameter("ScanReplay.speed", Double.toString(speed));
        for (IModule m : modules) {
            b.module(m);
        }
        for (String[] p : parameters) {
            b.parameter(p[0], p[1]);
        }
        for (Consumer<TestSystem.Builder> a : actuators) {
            a.accept(b);
        }
        List<Post<?>> posts = new ArrayList<>();
        try (TestSystem sys = b.build()) {
            // the manual scheduler runs every callback on this thread, so the list needs no lock
            sys.space().subscribe("", posts::add);
            long start = sys.clock().nanos();
            while (!ended(sys)) {
                if (sys.clock().nanos() - start > limit.toNanos()) {
                    throw new IllegalStateException("the replay of " + recording + " has not ended after "
                            + limit + " of clock time (ScanReplay.loop set?)");
                }
                sys.advance(step);
            }
            sys.advance(settle);
            long end = sys.clock().nanos();
            return new Result(posts, sys.latest(ScanReplay.HEALTH).orElseThrow(), end - start);
        }
    }

    private static boolean ended(TestSystem sys) {
        Optional<DeviceHealth> h = sys.latest(ScanReplay.HEALTH);
        return h.isPresent() && !h.get().connected();
    }

    /**
     * What a replay produced.
     *
     * @param posts         every post of the run, in sequence order (the replayed scans and poses too)
     * @param replay        the replay's final health: frames = messages replayed, bad_checksums = corrupt
     *                      messages skipped, state {@code finished} or {@code damaged}
     * @param durationNanos clock time the run took
     */
    public record Result(List<Post<?>> posts, DeviceHealth replay, long durationNanos) {
        public Result {
            posts = Collections.unmodifiableList(new ArrayList<>(posts));
        }

        /** The posts under a key, in order. */
        @SuppressWarnings("unchecked")
        public <T> List<Post<T>> posts(Key<T> key) {
            List<Post<T>> out = new ArrayList<>();
            for (Post<?> p : posts) {
                if (p.key().equals(key)) {
                    out.add((Post<T>) p);
                }
            }
            return out;
        }

        /** The values posted under a key, in order. */
        public <T> List<T> values(Key<T> key) {
            List<T> out = new ArrayList<>();
            for (Post<T> p : posts(key)) {
                out.add(p.value());
            }
            return out;
        }

        /** The posts whose key starts with {@code prefix} (e.g. {@code landmarks/}). */
        public List<Post<?>> postsWithPrefix(String prefix) {
            List<Post<?>> out = new ArrayList<>();
            for (Post<?> p : posts) {
                if (p.key().name().startsWith(prefix)) {
                    out.add(p);
                }
            }
            return out;
        }

        /** The posts made by one module. */
        public List<Post<?>> postsBy(String source) {
            List<Post<?>> out = new ArrayList<>();
            for (Post<?> p : posts) {
                if (p.source().equals(source)) {
                    out.add(p);
                }
            }
            return out;
        }
    }
}
