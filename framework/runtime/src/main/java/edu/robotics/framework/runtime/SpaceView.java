package edu.robotics.framework.runtime;

import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Space;
import edu.robotics.framework.Subscription;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;

/**
 * A {@link Space} over the system's collaboration space for one poster (module, device or task):
 * stamps posts with its name and hands listener calls to its strand through {@code dispatcher},
 * which also contains their failures.
 */
final class SpaceView implements Space {

    /** Runs a listener delivery on the owner's thread, containing failures. */
    interface Dispatcher {
        void dispatch(String activity, PostListener listener, Post<?> post);
    }

    private final ICollaborationSpace space;
    private final String source;
    private final Dispatcher dispatcher;
    private final Consumer<Subscription> tracker;

    SpaceView(ICollaborationSpace space, String source, Dispatcher dispatcher, Consumer<Subscription> tracker) {
        this.space = space;
        this.source = source;
        this.dispatcher = dispatcher;
        this.tracker = tracker;
    }

    @Override
    public <T> Post<T> post(Key<T> key, T value) {
        return space.post(source, key, value);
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
        String name = key.name();
        Subscription s = space.subscribe(name, post -> {
            if (post.key().name().equals(name)) {
                dispatcher.dispatch("listener(" + name + ")", listener, post);
            }
        });
        tracker.accept(s);
        return s;
    }

    @Override
    public Subscription subscribePrefix(String prefix, PostListener listener) {
        Subscription s = space.subscribe(prefix, post -> dispatcher.dispatch("listener(" + prefix + "*)", listener, post));
        tracker.accept(s);
        return s;
    }
}
