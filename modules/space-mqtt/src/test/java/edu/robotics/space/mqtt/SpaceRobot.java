package edu.robotics.space.mqtt;

import edu.robotics.MqttSpace;
import edu.robotics.framework.IModule;
import edu.robotics.framework.Key;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Post;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.testkit.TestSystem;
import java.time.Duration;
import java.util.Optional;
import java.util.function.BooleanSupplier;

/** One robot's system with a shared space, on its own manual clock, for tests against a real broker. */
final class SpaceRobot implements AutoCloseable {
    static final Duration WAIT = Duration.ofSeconds(30);

    final String name;
    final TestSystem sys;
    final MqttSpace space;

    private SpaceRobot(String name, TestSystem sys, MqttSpace space) {
        this.name = name;
        this.sys = sys;
        this.space = space;
    }

    /** A robot on the broker with these extra parameters (key, value, ...) and modules. */
    static SpaceRobot start(String name, String broker, ManualClock clock, String[] parameters, IModule... modules)
            throws Exception {
        return startWith(name, broker, clock, parameters, b -> b, modules);
    }

    /** As above, with more set on the system's builder (actuators). */
    static SpaceRobot startWith(String name, String broker, ManualClock clock, String[] parameters,
                                java.util.function.UnaryOperator<TestSystem.Builder> more, IModule... modules)
            throws Exception {
        MqttSpace space = new MqttSpace();
        TestSystem.Builder b = TestSystem.builder().module(space).parameter("space.robot", name)
                .parameter("space.broker", broker).clock(clock);
        for (int i = 0; i < parameters.length; i += 2) {
            b.parameter(parameters[i], parameters[i + 1]);
        }
        for (IModule m : modules) {
            b.module(m);
        }
        return new SpaceRobot(name, more.apply(b).build(), space);
    }

    static SpaceRobot start(String name, String broker, String... parameters) throws Exception {
        return start(name, broker, new ManualClock(), parameters);
    }

    <T> Post<T> post(Key<T> key, T value) {
        return sys.post(key, value);
    }

    /** What another robot posted under a key, as this robot's space holds it. */
    <T> Optional<Post<T>> remote(String robot, Key<T> key) {
        return sys.space().latest(Fleet.remoteKey(robot, key));
    }

    void awaitUntil(BooleanSupplier condition, String what) throws InterruptedException {
        sys.awaitUntil(condition, WAIT, what);
    }

    /** Waits until this robot has taken everything {@code other} shared so far. */
    void awaitCaughtUpWith(SpaceRobot other) throws InterruptedException {
        long target = other.space.lastSeq();
        awaitUntil(() -> space.highestSeqFrom(other.name) >= target, name + " has " + other.name + "'s values up to seq "
                + target);
    }

    /** Waits until the space's link is up. */
    void awaitConnected() throws InterruptedException {
        awaitUntil(() -> space.status().connected(), name + " is connected");
    }

    @Override
    public void close() {
        sys.close();
    }
}
