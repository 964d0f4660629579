package edu.robotics.space.mqtt;

import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import java.util.List;
import java.util.Optional;

/** A module's view of a space for tests that read it from outside a module (posts as "test"). */
final class SpaceOnCollaborationSpace implements Space {
    private final ICollaborationSpace space;

    SpaceOnCollaborationSpace(ICollaborationSpace space) {
        this.space = space;
    }

    @Override
    public <T> Post<T> post(Key<T> key, T value) {
        return space.post("test", key, value);
    }

    @Override
    public <T> Optional<Post<T>> latest(Key<T> key) {
        return space.latest(key);
    }

    @Override
    public <T> List<Post<T>> history(Key<T> key) {
        return space.history(key);
    }

    @Override
    public <T> List<Post<T>> newerThan(Key<T> key, long sequence) {
        return space.newerThan(key, sequence);
    }

    @Override
    public List<Post<?>> latestWithPrefix(String prefix) {
        return space.latestWithPrefix(prefix);
    }

    @Override
    public Subscription subscribe(Key<?> key, PostListener listener) {
        return space.subscribe(key.name(), listener);
    }

    @Override
    public Subscription subscribePrefix(String prefix, PostListener listener) {
        return space.subscribe(prefix, listener);
    }
}
