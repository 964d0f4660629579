package edu.robotics;

import edu.robotics.framework.Clock;
import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Post;
import edu.robotics.framework.PostListener;
import edu.robotics.framework.Subscription;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReferenceArray;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The default collaboration space (the paper's "DCS"): an in-memory key-value store with a bounded
 * history per key.
 *
 * <p>Concurrency: writers of one key serialise on that key only (they take the sequence number,
 * append to the key's ring and notify listeners in one short critical section, so sequence order,
 * history order and listener order agree). Readers take no lock at all: they read a volatile post
 * count and validate each ring slot by its key index, so a reader racing a writer sees either the
 * old or the new post, never a torn or reordered one.
 */
public final class DCS implements ICollaborationSpace {
    private static final Logger LOG = LoggerFactory.getLogger(DCS.class);

    private final ConcurrentHashMap<String, Channel> channels = new ConcurrentHashMap<>();
    private final CopyOnWriteArrayList<PrefixSubscription> subscriptions = new CopyOnWriteArrayList<>();
    private final AtomicLong subscriptionVersion = new AtomicLong();
    private final AtomicLong sequence = new AtomicLong();
    private volatile Clock clock = Clock.system();
    private volatile int historyDepth = 100;
    private final AtomicLong listenerFailures = new AtomicLong();

    /** A space on the system clock with the default history depth (configure() may change both). */
    public DCS() {
    }

    /** A space for direct use (tests, tools) without a runtime. */
    public DCS(Clock clock, int historyDepth) {
        this.clock = Objects.requireNonNull(clock, "clock");
        if (historyDepth < 1) {
            throw new IllegalArgumentException("history depth must be >= 1");
        }
        this.historyDepth = historyDepth;
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        p.integer("history", 100, 1, 1_000_000, "posts kept per key (older ones are dropped)");
    }

    @Override
    public void configure(ModuleContext context) {
        this.clock = context.clock();
        this.historyDepth = (int) context.parameters().integer("history");
    }

    @Override
    public <T> Post<T> post(String source, Key<T> key, T value) {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(source, "source");
        T checked = key.cast(Objects.requireNonNull(value, () -> "null value for key " + key.name()));
        Channel ch = channels.computeIfAbsent(key.name(), n -> new Channel(key, historyDepth));
        if (!ch.key.type().equals(key.type())) {
            throw new IllegalArgumentException("key '" + key.name() + "' holds " + ch.key.type().getName()
                    + ", not " + key.type().getName());
        }
        Post<T> post;
        synchronized (ch) {
            long index = ch.count;
            post = new Post<>(key, checked, clock.nanos(), sequence.incrementAndGet(), index, source);
            ch.ring.set((int) (index % ch.ring.length()), post);
            ch.count = index + 1;
            for (PostListener l : ch.listeners(this)) {
                try {
                    l.onPost(post);
                } catch (Exception | LinkageError e) {
                    listenerFailures.incrementAndGet();
                    LOG.warn("listener for '{}' threw; post kept, other listeners still notified", key.name(), e);
                }
            }
        }
        return post;
    }

    @Override
    public <T> Optional<Post<T>> latest(Key<T> key) {
        Channel ch = channel(key);
        if (ch == null) {
            return Optional.empty();
        }
        while (true) {
            long n = ch.count;
            if (n == 0) {
                return Optional.empty();
            }
            Post<?> p = ch.ring.get((int) ((n - 1) % ch.ring.length()));
            if (p != null && p.keyIndex() >= n - 1) {
                // a newer post may already have replaced it: that is just as "latest"
                return Optional.of(cast(p));
            }
        }
    }

    @Override
    public <T> List<Post<T>> history(Key<T> key) {
        return newerThan(key, Long.MIN_VALUE);
    }

    @Override
    public <T> List<Post<T>> newerThan(Key<T> key, long afterSequence) {
        Channel ch = channel(key);
        if (ch == null) {
            return List.of();
        }
        long n = ch.count;
        int cap = ch.ring.length();
        List<Post<T>> out = new ArrayList<>((int) Math.min(n, cap));
        for (long i = Math.max(0, n - cap); i < n; i++) {
            Post<?> p = ch.ring.get((int) (i % cap));
            // a slot overwritten since we read the count holds a newer index: this one is gone
            if (p != null && p.keyIndex() == i && p.sequence() > afterSequence) {
                out.add(cast(p));
            }
        }
        return out;
    }

    @Override
    public List<Post<?>> latestWithPrefix(String prefix) {
        List<Post<?>> out = new ArrayList<>();
        for (Channel ch : channels.values()) {
            if (ch.key.name().startsWith(prefix)) {
                latest(ch.key).ifPresent(out::add);
            }
        }
        out.sort(Comparator.comparingLong(Post::sequence));
        return out;
    }

    @Override
    public Set<Key<?>> keys() {
        Set<Key<?>> out = new LinkedHashSet<>();
        for (Channel ch : channels.values()) {
            out.add(ch.key);
        }
        return out;
    }

    @Override
    public Subscription subscribe(String prefix, PostListener listener) {
        PrefixSubscription s = new PrefixSubscription(Objects.requireNonNull(prefix, "prefix"),
                Objects.requireNonNull(listener, "listener"));
        subscriptions.add(s);
        subscriptionVersion.incrementAndGet();
        return s;
    }

    /** Listener callbacks that threw (they are logged and otherwise ignored). */
    public long listenerFailures() {
        return listenerFailures.get();
    }

    /** Total number of posts so far. */
    public long postCount() {
        return sequence.get();
    }

    private Channel channel(Key<?> key) {
        Channel ch = channels.get(key.name());
        if (ch != null && !ch.key.type().equals(key.type())) {
            throw new IllegalArgumentException("key '" + key.name() + "' holds " + ch.key.type().getName()
                    + ", not " + key.type().getName());
        }
        return ch;
    }

    @SuppressWarnings("unchecked")
    private static <T> Post<T> cast(Post<?> p) {
        return (Post<T>) p;
    }

    /** Per-key storage: a ring of the newest posts and a cached list of matching listeners. */
    private static final class Channel {
        final Key<?> key;
        final AtomicReferenceArray<Post<?>> ring;
        volatile long count;
        private long cachedVersion = -1;
        private PostListener[] cached = new PostListener[0];

        Channel(Key<?> key, int depth) {
            this.key = key;
            this.ring = new AtomicReferenceArray<>(depth);
        }

        /** Listeners whose prefix matches this key; called with the channel's lock held. */
        PostListener[] listeners(DCS space) {
            long v = space.subscriptionVersion.get();
            if (v != cachedVersion) {
                List<PostListener> match = new ArrayList<>();
                for (PrefixSubscription s : space.subscriptions) {
                    if (key.name().startsWith(s.prefix)) {
                        match.add(s);
                    }
                }
                cached = match.toArray(new PostListener[0]);
                cachedVersion = v;
            }
            return cached;
        }
    }

    /** A listener on a key prefix; it stays in the list (inactive) only until closed. */
    private final class PrefixSubscription implements Subscription, PostListener {
        final String prefix;
        final PostListener listener;
        volatile boolean open = true;

        PrefixSubscription(String prefix, PostListener listener) {
            this.prefix = prefix;
            this.listener = listener;
        }

        @Override
        public void onPost(Post<?> post) throws Exception {
            if (open) {
                listener.onPost(post);
            }
        }

        @Override
        public void close() {
            if (open) {
                open = false;
                subscriptions.remove(this);
                subscriptionVersion.incrementAndGet();
            }
        }
    }
}
