package edu.robotics.framework.fleet;

import edu.robotics.framework.Key;

/**
 * What this robot knows of another robot sharing the collaboration space: whether it is heard from,
 * posted by the shared space under {@code presence/<robot>} whenever that changes. Times are this
 * robot's own clock (never the other robot's). Immutable.
 *
 * @param robot          the other robot's name
 * @param state          live, stale or offline
 * @param lastHeardNanos this robot's clock time when a live message from it last arrived
 *                       ({@link Long#MIN_VALUE}: never, only retained state of it is known)
 * @param detail         why the state changed, for logs ({@code "no message for 3.0 s"})
 */
public record RobotPresence(String robot, State state, long lastHeardNanos, String detail) {

    /** Key prefix; one key per robot. */
    public static final String PREFIX = "presence/";

    /** A robot's liveness as seen from here. */
    public enum State {
        /** messages from it arrive */
        LIVE,
        /** nothing heard from it for longer than the timeout: killed, partitioned or stuck; its last values stay */
        STALE,
        /** it said goodbye, or the broker said so for it (MQTT will message) */
        OFFLINE
    }

    /** The key of one robot's presence. */
    public static Key<RobotPresence> key(String robot) {
        return Key.of(PREFIX + robot, RobotPresence.class);
    }

    public boolean live() {
        return state == State.LIVE;
    }
}
