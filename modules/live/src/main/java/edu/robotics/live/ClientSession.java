package edu.robotics.live;

import edu.robotics.recording.ChannelCatalogue;
import io.netty.buffer.ByteBuf;
import io.netty.channel.Channel;
import io.netty.handler.codec.http.websocketx.BinaryWebSocketFrame;
import io.netty.handler.codec.http.websocketx.CloseWebSocketFrame;
import io.netty.handler.codec.http.websocketx.TextWebSocketFrame;
import io.netty.handler.codec.http.websocketx.WebSocketCloseStatus;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One connected viewer: its subscriptions, its parameter subscriptions, whether it presented the
 * token, and what waits to be sent to it. <b>A slow or stalled viewer never slows anything else:</b>
 * messages wait in a bounded queue per subscribed channel, and when one is full its oldest message is
 * dropped and counted; the queues are drained on the connection's event loop only while the socket
 * accepts data (Netty's writability, bounded by the write-buffer water marks). Protocol messages
 * (advertisements, replies, status) wait in their own queue, bounded too: a viewer that lets
 * {@value #CONTROL_LIMIT} of them pile up is not reading at all and is disconnected.
 *
 * <p>Threads: the feed thread offers messages, the event loop subscribes, unsubscribes and drains; the
 * queues are guarded by this object's lock (held only to move a message in or out).
 */
final class ClientSession {
    private static final Logger LOG = LoggerFactory.getLogger("robot.live");
    static final int CONTROL_LIMIT = 4096;

    private record Pending(long sequence, ChannelCatalogue.Message message) {
    }

    private final Channel channel;
    private final String peer;
    private final int queuePerTopic;
    /** Channel id to the client's subscription id. */
    private final Map<Integer, Integer> subscriptionOfChannel = new ConcurrentHashMap<>();
    /** Subscription id to channel id (event loop only). */
    private final Map<Integer, Integer> channelOfSubscription = new HashMap<>();
    private final Map<Integer, ArrayDeque<Pending>> pending = new HashMap<>();
    private final ArrayDeque<Object> control = new ArrayDeque<>();
    private final Set<String> parameterSubscriptions = ConcurrentHashMap.newKeySet();
    private final AtomicBoolean drainScheduled = new AtomicBoolean();
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong dropped = new AtomicLong();
    private long sequence;
    private volatile boolean authenticated;
    private volatile boolean closed;
    private int wrongTokens;

    ClientSession(Channel channel, String peer, int queuePerTopic) {
        this.channel = channel;
        this.peer = peer;
        this.queuePerTopic = queuePerTopic;
    }

    String peer() {
        return peer;
    }

    long sent() {
        return sent.get();
    }

    long dropped() {
        return dropped.get();
    }

    int subscriptions() {
        return subscriptionOfChannel.size();
    }

    boolean authenticated() {
        return authenticated;
    }

    void authenticate() {
        authenticated = true;
    }

    /** Counts a wrong token; true when the viewer has had enough tries (3) and is to be disconnected. */
    synchronized boolean wrongToken() {
        return ++wrongTokens >= 3;
    }

    Set<String> parameterSubscriptions() {
        return parameterSubscriptions;
    }

    boolean isSubscribedTo(int channelId) {
        return subscriptionOfChannel.containsKey(channelId);
    }

    /** Whether the client's subscription id is in use. */
    boolean hasSubscription(int subscriptionId) {
        return channelOfSubscription.containsKey(subscriptionId);
    }

    /** Subscribes (event loop); the caller checked the ids. */
    void subscribe(int subscriptionId, int channelId) {
        channelOfSubscription.put(subscriptionId, channelId);
        subscriptionOfChannel.put(channelId, subscriptionId);
    }

    /** Unsubscribes (event loop) and drops what waits for that channel; false when the id is unknown. */
    boolean unsubscribe(int subscriptionId) {
        Integer channelId = channelOfSubscription.remove(subscriptionId);
        if (channelId == null) {
            return false;
        }
        subscriptionOfChannel.remove(channelId);
        synchronized (this) {
            pending.remove(channelId);
        }
        return true;
    }

    /** Offers a message of a channel (feed thread); ignored unless subscribed. Never blocks. */
    void offer(ChannelCatalogue.Message m) {
        int id = m.channel().id();
        if (closed || !subscriptionOfChannel.containsKey(id)) {
            return;
        }
        synchronized (this) {
            ArrayDeque<Pending> q = pending.computeIfAbsent(id, k -> new ArrayDeque<>(queuePerTopic));
            if (q.size() >= queuePerTopic) {
                q.pollFirst();
                dropped.incrementAndGet();
            }
            q.addLast(new Pending(sequence++, m));
        }
        scheduleDrain();
    }

    /** Queues a JSON text message (any thread). */
    void sendText(String json) {
        queueControl(json);
    }

    /** Queues a binary protocol message (any thread); the session releases it. */
    void sendBinary(ByteBuf frame) {
        if (!queueControl(frame)) {
            frame.release();
        }
    }

    void status(int level, String message) {
        sendText(Wire.status(level, message));
    }

    private boolean queueControl(Object item) {
        if (closed) {
            return false;
        }
        boolean overflow;
        synchronized (this) {
            overflow = control.size() >= CONTROL_LIMIT;
            if (!overflow) {
                control.addLast(item);
            }
        }
        if (overflow) {
            LOG.warn("live viewer {} does not read: {} protocol messages wait; disconnecting it", peer, CONTROL_LIMIT);
            close(WebSocketCloseStatus.POLICY_VIOLATION, "not reading: " + CONTROL_LIMIT + " messages wait");
            return false;
        }
        scheduleDrain();
        return true;
    }

    /** The latest server time, sent only when the socket takes it at once (a late time message is no use). */
    void sendTime(long epochNanos) {
        if (!closed && channel.isWritable()) {
            channel.writeAndFlush(new BinaryWebSocketFrame(Wire.time(channel.alloc(), epochNanos)), channel.voidPromise());
        }
    }

    private void scheduleDrain() {
        if (drainScheduled.compareAndSet(false, true)) {
            channel.eventLoop().execute(this::drain);
        }
    }

    /** Writes what waits while the socket accepts data (event loop). */
    void drain() {
        drainScheduled.set(false);
        boolean wrote = false;
        while (channel.isActive() && channel.isWritable()) {
            Object next = next();
            if (next == null) {
                break;
            }
            if (next instanceof String text) {
                channel.write(new TextWebSocketFrame(text), channel.voidPromise());
            } else if (next instanceof ByteBuf binary) {
                channel.write(new BinaryWebSocketFrame(binary), channel.voidPromise());
            } else {
                ChannelCatalogue.Message m = (ChannelCatalogue.Message) next;
                Integer sub = subscriptionOfChannel.get(m.channel().id());
                if (sub == null) {
                    continue;
                }
                channel.write(new BinaryWebSocketFrame(Wire.messageData(channel.alloc(), sub, m.logTimeNanos(),
                        m.data())), channel.voidPromise());
                sent.incrementAndGet();
            }
            wrote = true;
        }
        if (wrote) {
            channel.flush();
        }
    }

    /** The next thing to send: protocol messages first, then the oldest waiting message of any channel. */
    private synchronized Object next() {
        Object c = control.pollFirst();
        if (c != null) {
            return c;
        }
        ArrayDeque<Pending> oldest = null;
        for (ArrayDeque<Pending> q : pending.values()) {
            Pending head = q.peekFirst();
            if (head != null && (oldest == null || head.sequence() < oldest.peekFirst().sequence())) {
                oldest = q;
            }
        }
        return oldest == null ? null : oldest.pollFirst().message();
    }

    /** Closes the connection with a WebSocket close code and reason (any thread). */
    void close(WebSocketCloseStatus status, String reason) {
        closed = true;
        channel.eventLoop().execute(() -> {
            if (channel.isActive()) {
                channel.writeAndFlush(new CloseWebSocketFrame(status.code(), reason))
                        .addListener(f -> channel.close());
            }
        });
    }

    /** Releases what waits (the connection ended). */
    void released() {
        closed = true;
        List<Object> rest;
        synchronized (this) {
            rest = new ArrayList<>(control);
            control.clear();
            pending.clear();
        }
        for (Iterator<Object> it = rest.iterator(); it.hasNext(); ) {
            if (it.next() instanceof ByteBuf b) {
                b.release();
            }
        }
    }
}
