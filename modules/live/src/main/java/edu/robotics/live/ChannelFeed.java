package edu.robotics.live;

import edu.robotics.framework.ICollaborationSpace;
import edu.robotics.framework.Post;
import edu.robotics.framework.Subscription;
import edu.robotics.recording.ChannelCatalogue;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Every post of the space as live channels, through the flight recorder's serialisation path: the
 * space's listener only offers the post to a bounded queue (posters never block; a full queue drops
 * and counts), and the feed's own thread translates it with a {@link ChannelCatalogue} of its own —
 * the same topics, schemas, encodings and bytes as the recording — advertises each new channel to
 * every viewer, keeps each channel's latest message (a new subscription starts with it: landmarks and
 * the laser mounting are posted once), and offers the message to every viewer's session.
 */
final class ChannelFeed implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger("robot.live");

    private final ChannelCatalogue catalogue;
    private final BlockingQueue<Post<?>> queue;
    private final Map<Integer, ChannelCatalogue.Channel> channels = new LinkedHashMap<>();
    private final Map<Integer, ChannelCatalogue.Message> latest = new ConcurrentHashMap<>();
    private final List<ClientSession> sessions = new CopyOnWriteArrayList<>();
    private final Set<Class<?>> failedTypes = new HashSet<>();
    private final AtomicLong seen = new AtomicLong();
    private final AtomicLong dropped = new AtomicLong();
    private final AtomicLong encodeFailures = new AtomicLong();
    private final Thread thread;
    private final Subscription subscription;
    private volatile boolean closing;

    ChannelFeed(ICollaborationSpace space, ChannelCatalogue catalogue, int queueCapacity) {
        this.catalogue = catalogue;
        this.queue = new ArrayBlockingQueue<>(queueCapacity);
        this.thread = new Thread(this::run, "live-feed");
        this.thread.setDaemon(true);
        this.thread.start();
        this.subscription = space.subscribe("", this::offer);
    }

    // on the poster's thread: must never block
    private void offer(Post<?> post) {
        if (closing) {
            return;
        }
        seen.incrementAndGet();
        if (!queue.offer(post)) {
            dropped.incrementAndGet();
        }
    }

    private void run() {
        List<Post<?>> batch = new ArrayList<>(256);
        try {
            while (!closing) {
                Post<?> first = queue.poll(100, TimeUnit.MILLISECONDS);
                if (first == null) {
                    continue;
                }
                batch.add(first);
                queue.drainTo(batch, 1024);
                for (Post<?> p : batch) {
                    publish(p);
                }
                batch.clear();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void publish(Post<?> post) {
        List<ChannelCatalogue.Message> messages;
        try {
            messages = catalogue.translate(post);
        } catch (RuntimeException e) {
            encodeFailures.incrementAndGet();
            if (failedTypes.add(post.value().getClass())) {
                LOG.warn("live: cannot encode {} posted under {}: {} (further failures of this type are only counted)",
                        post.value().getClass().getName(), post.key().name(), e.toString());
            }
            return;
        }
        for (ChannelCatalogue.Message m : messages) {
            ChannelCatalogue.Channel c = m.channel();
            if (!channels.containsKey(c.id())) { // only this thread adds: a read without the lock is safe
                synchronized (this) {
                    channels.put(c.id(), c);
                    String ad = Wire.advertise(List.of(c));
                    for (ClientSession s : sessions) {
                        s.sendText(ad);
                    }
                }
            }
            latest.put(c.id(), m);
            for (ClientSession s : sessions) {
                s.offer(m);
            }
        }
    }

    /** Adds a viewer and advertises every channel known so far to it (at least one advertise, maybe empty). */
    synchronized void join(ClientSession s) {
        s.sendText(Wire.advertise(channels.values()));
        sessions.add(s);
    }

    void leave(ClientSession s) {
        sessions.remove(s);
    }

    List<ClientSession> sessions() {
        return sessions;
    }

    synchronized Optional<ChannelCatalogue.Channel> channel(int id) {
        return Optional.ofNullable(channels.get(id));
    }

    synchronized List<ChannelCatalogue.Channel> channels() {
        return List.copyOf(channels.values());
    }

    /** The channel's latest message, if it had one. */
    Optional<ChannelCatalogue.Message> latest(int channelId) {
        return Optional.ofNullable(latest.get(channelId));
    }

    long seen() {
        return seen.get();
    }

    long dropped() {
        return dropped.get();
    }

    long encodeFailures() {
        return encodeFailures.get();
    }

    @Override
    public void close() {
        closing = true;
        subscription.close();
        thread.interrupt();
        try {
            thread.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
