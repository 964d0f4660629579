package edu.robotics.space.mqtt;

import edu.robotics.framework.fleet.RobotPresence;
import edu.robotics.framework.fleet.RobotPresence.State;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * The other robots' liveness as this robot sees it, on this robot's clock only. A robot is
 * {@code LIVE} while messages from it arrive as they are sent; {@code STALE} when none arrived for
 * the timeout (killed, partitioned, its broker link down); {@code OFFLINE} when it said goodbye or
 * the broker published its will. Retained messages (handed out on subscribing, possibly long after
 * they were sent) make a robot known but never live. Thread-safe.
 */
public final class Presences {
    private final long staleAfterNanos;
    private final Map<String, RobotPresence> robots = new HashMap<>();

    /** @param staleAfterNanos silence after which a live robot is stale */
    public Presences(long staleAfterNanos) {
        this.staleAfterNanos = staleAfterNanos;
    }

    /**
     * Notes a message from a robot; returns the robot's new presence when it changed.
     *
     * @param retained whether the broker delivered it from its retained store (not as it was sent)
     * @param offline  whether it is a presence message saying {@code offline}
     */
    public synchronized Optional<RobotPresence> heard(String robot, long nowNanos, boolean retained, boolean offline) {
        RobotPresence old = robots.get(robot);
        RobotPresence now;
        if (offline) {
            now = new RobotPresence(robot, State.OFFLINE, old == null ? Long.MIN_VALUE : old.lastHeardNanos(),
                    retained ? "offline when this robot joined" : "went offline");
        } else if (retained) {
            if (old != null) {
                return Optional.empty();
            }
            now = new RobotPresence(robot, State.STALE, Long.MIN_VALUE, "known only from retained state");
        } else {
            now = new RobotPresence(robot, State.LIVE, nowNanos, "heard from");
        }
        robots.put(robot, now);
        return old != null && old.state() == now.state() ? Optional.empty() : Optional.of(now);
    }

    /** Marks live robots silent for longer than the timeout as stale; returns those that changed. */
    public synchronized List<RobotPresence> check(long nowNanos) {
        List<RobotPresence> changed = new ArrayList<>();
        for (RobotPresence p : List.copyOf(robots.values())) {
            if (p.state() == State.LIVE && nowNanos - p.lastHeardNanos() > staleAfterNanos) {
                RobotPresence stale = new RobotPresence(p.robot(), State.STALE, p.lastHeardNanos(),
                        String.format(Locale.ROOT, "no message for %.1f s", (nowNanos - p.lastHeardNanos()) / 1e9));
                robots.put(p.robot(), stale);
                changed.add(stale);
            }
        }
        return changed;
    }

    /** The presence of every robot heard of. */
    public synchronized List<RobotPresence> all() {
        return List.copyOf(robots.values());
    }
}
