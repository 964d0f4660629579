package edu.robotics.live;

import edu.robotics.framework.Key;
import java.util.List;

/**
 * The live server's health, posted every second under {@code health/live} (so it is recorded and
 * is itself a live channel).
 *
 * @param clients           viewers connected now
 * @param refused           connections refused so far (too many viewers, no foxglove.websocket.v1)
 * @param postsSeen         posts the server received from the space
 * @param postsDropped      posts dropped before encoding because the feed could not keep up
 * @param encodeFailures    posts that could not be encoded
 * @param messagesSent      messages sent to viewers, all together
 * @param messagesDropped   messages dropped from viewers' queues (slow viewers), all together
 * @param protocolErrors    requests answered with an error status
 * @param viewers           each viewer: address, subscriptions, sent, dropped
 * @param timeNanos         clock time of this report
 */
public record LiveServerHealth(int clients, long refused, long postsSeen, long postsDropped, long encodeFailures,
                               long messagesSent, long messagesDropped, long protocolErrors, List<Viewer> viewers,
                               long timeNanos) {

    /** The key it is posted under. */
    public static final Key<LiveServerHealth> KEY = Key.of("health/live", LiveServerHealth.class);

    /**
     * One viewer.
     *
     * @param peer          its address
     * @param subscriptions channels it subscribed to
     * @param sent          messages sent to it
     * @param dropped       messages dropped because it read too slowly
     */
    public record Viewer(String peer, int subscriptions, long sent, long dropped) {
    }

    public LiveServerHealth {
        viewers = List.copyOf(viewers);
    }
}
