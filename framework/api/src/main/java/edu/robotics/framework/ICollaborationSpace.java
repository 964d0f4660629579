package edu.robotics.framework;

import java.util.List;
import java.util.Optional;
import java.util.Set;

/**
 * The world knowledge of a running system: a key-value store that every other module posts into and
 * queries. A system has exactly one. Values are immutable; each post is stamped with the clock time,
 * a space-wide sequence number and the posting module. Implementations must let readers proceed
 * without ever blocking writers, keep posts of one key in sequence order, and deliver listener
 * callbacks of one key in sequence order.
 *
 * <p>Modules normally use their {@link Space} view instead, which fills in the source and runs
 * listeners on the module's own thread.
 */
public interface ICollaborationSpace extends IModule {

    /** Posts a value; returns the stamped post. Never blocks on readers. */
    <T> Post<T> post(String source, Key<T> key, T value);

    /** The newest post of a key, if any. */
    <T> Optional<Post<T>> latest(Key<T> key);

    /** The retained posts of a key, oldest first (bounded: old posts are dropped). */
    <T> List<Post<T>> history(Key<T> key);

    /** The retained posts of a key with a sequence number greater than {@code sequence}, oldest first. */
    <T> List<Post<T>> newerThan(Key<T> key, long sequence);

    /** The newest post of every key whose name starts with {@code prefix}, ordered by sequence. */
    List<Post<?>> latestWithPrefix(String prefix);

    /** Every key posted so far. */
    Set<Key<?>> keys();

    /**
     * Registers a listener for every post whose key name starts with {@code prefix} ({@code ""} for
     * all posts). It runs synchronously on the posting thread, in sequence order per key.
     */
    Subscription subscribe(String prefix, PostListener listener);
}
