package edu.robotics.framework;

import java.util.List;
import java.util.Optional;

/**
 * A module's view of the collaboration space: posts are stamped with the module's name, and
 * listeners run on the module's own framework thread, never concurrently with its other callbacks.
 */
public interface Space {

    /** Posts a value under a key, stamped with this module as source. */
    <T> Post<T> post(Key<T> key, T value);

    <T> Optional<Post<T>> latest(Key<T> key);

    /** The newest value of a key, if any. */
    default <T> Optional<T> latestValue(Key<T> key) {
        return latest(key).map(Post::value);
    }

    <T> List<Post<T>> history(Key<T> key);

    <T> List<Post<T>> newerThan(Key<T> key, long sequence);

    List<Post<?>> latestWithPrefix(String prefix);

    /** Calls the listener, on this module's thread, for every new post of {@code key}. */
    Subscription subscribe(Key<?> key, PostListener listener);

    /** Calls the listener, on this module's thread, for every new post under a key prefix. */
    Subscription subscribePrefix(String prefix, PostListener listener);
}
