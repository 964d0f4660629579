package edu.robotics.framework.task;

import edu.robotics.DCS;
import edu.robotics.framework.Key;
import edu.robotics.framework.ManualClock;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Resource;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** A task context over a real DCS and a manual clock, for testing tasks without a runtime. */
final class FakeTaskContext implements TaskContext {
    final ManualClock clock = new ManualClock();
    final DCS dcs = new DCS(clock, 100);
    final Map<Resource, Object> actuators = new HashMap<>();

    @Override
    public Space space() {
        return new Space() {
            @Override
            public <T> Post<T> post(Key<T> key, T value) {
                return dcs.post("task", key, value);
            }

            @Override
            public <T> Optional<Post<T>> latest(Key<T> key) {
                return dcs.latest(key);
            }

            @Override
            public <T> List<Post<T>> history(Key<T> key) {
                return dcs.history(key);
            }

            @Override
            public <T> List<Post<T>> newerThan(Key<T> key, long sequence) {
                return dcs.newerThan(key, sequence);
            }

            @Override
            public List<Post<?>> latestWithPrefix(String prefix) {
                return dcs.latestWithPrefix(prefix);
            }

            @Override
            public Subscription subscribe(Key<?> key, PostListener listener) {
                return dcs.subscribe(key.name(), listener);
            }

            @Override
            public Subscription subscribePrefix(String prefix, PostListener listener) {
                return dcs.subscribe(prefix, listener);
            }
        };
    }

    @Override
    public long nowNanos() {
        return clock.nanos();
    }

    @Override
    public <A> A actuator(Resource resource, Class<A> type) {
        return type.cast(actuators.get(resource));
    }

    @Override
    public SensingRequest requestSensing(String sensorName) {
        throw new UnsupportedOperationException("no sensors in this fake");
    }

    @Override
    public Logger logger() {
        return LoggerFactory.getLogger("test");
    }
}
