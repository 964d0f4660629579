package edu.robotics.space.mqtt;

import edu.robotics.framework.Key;
import java.util.Map;

/**
 * The shared space's link and counters, posted (locally, never shared) under {@link #KEY} when they
 * change, at most once per heartbeat. Immutable.
 *
 * @param robot        this robot's name
 * @param broker       the broker ({@code mqtt://host:port}, or {@code embedded on host:port})
 * @param protocol     MQTT version in use
 * @param connected    whether the link is up
 * @param connects     successful connections so far (1 + reconnects)
 * @param published    messages handed to the broker link
 * @param republished  of those, values re-sent after a reconnect
 * @param received     messages received on our topics from other robots
 * @param taken        of those, values taken into the space
 * @param duplicates   of those, redeliveries dropped (same robot, key, epoch and seq)
 * @param older        of those, values older than one already taken (dropped)
 * @param bad          dropped messages by reason ({@link BadPayloadReason} names), only reasons seen
 * @param notShareable posts under shared keys whose type has no codec (they stay local)
 * @param evicted      keys dropped from the re-send set because it was full ({@code space.max_shared_keys})
 */
public record SharedSpaceStatus(String robot, String broker, String protocol, boolean connected, long connects,
                                long published, long republished, long received, long taken, long duplicates,
                                long older, Map<String, Long> bad, long notShareable, long evicted) {

    public static final Key<SharedSpaceStatus> KEY = Key.of("space/status", SharedSpaceStatus.class);

    public SharedSpaceStatus {
        bad = Map.copyOf(bad);
    }

    /** Every bad message, whatever the reason. */
    public long badTotal() {
        return bad.values().stream().mapToLong(Long::longValue).sum();
    }
}
