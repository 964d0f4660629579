package edu.robotics.framework.fleet;

import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.MapLandmark;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * How a module reads what other robots shared. A space shared between robots (MqttSpace) keeps this
 * robot's own keys as they are and puts every post robot {@code R} made under key {@code K} at
 * {@code fleet/R/K}, with {@code R} as the post's source; the other robots' liveness is at
 * {@link RobotPresence#key(String) presence/R}. On a space that is not shared these queries see only
 * this robot's own posts, so a module written against them works alone and in a fleet.
 */
public final class Fleet {

    /** Prefix of every key that holds another robot's post. */
    public static final String PREFIX = "fleet/";

    private Fleet() {
    }

    /** A remote post's key as seen here, as a name: {@code fleet/<robot>/<keyName>}. */
    public static String remoteKeyName(String robot, String keyName) {
        return PREFIX + robot + "/" + keyName;
    }

    /** A remote post's key as seen here: same type, name {@code fleet/<robot>/<key>}. */
    public static <T> Key<T> remoteKey(String robot, Key<T> key) {
        return Key.of(remoteKeyName(robot, key.name()), key.type());
    }

    /** A key name split into robot and the robot's own key name, if it is a remote key. */
    public record RemoteName(String robot, String keyName) {
    }

    /** The robot and original key of a remote key name; empty for this robot's own keys. */
    public static Optional<RemoteName> parse(String keyName) {
        if (!keyName.startsWith(PREFIX)) {
            return Optional.empty();
        }
        int slash = keyName.indexOf('/', PREFIX.length());
        if (slash <= PREFIX.length() || slash == keyName.length() - 1) {
            return Optional.empty();
        }
        return Optional.of(new RemoteName(keyName.substring(PREFIX.length(), slash), keyName.substring(slash + 1)));
    }

    /**
     * The newest post of every key under {@code prefix}, this robot's own first, then every other
     * robot's (their {@code fleet/R/<prefix>...} keys), each group in sequence order.
     */
    public static List<Post<?>> latestFromAnyRobot(Space space, String prefix) {
        List<Post<?>> out = new ArrayList<>(space.latestWithPrefix(prefix));
        for (Post<?> p : space.latestWithPrefix(PREFIX)) {
            Optional<RemoteName> name = parse(p.key().name());
            if (name.isPresent() && name.get().keyName().startsWith(prefix)) {
                out.add(p);
            }
        }
        return out;
    }

    /**
     * Has any robot visited this place: the nearest landmark, this robot's or another's, whose
     * centre is within {@code toleranceM} of (x, y) (metres, this robot's frame). The post's source
     * says who: a module name for this robot's own, the robot name for another's.
     */
    public static Optional<Post<MapLandmark>> landmarkNear(Space space, double xM, double yM, double toleranceM) {
        Post<MapLandmark> best = null;
        double bestDistance = Double.POSITIVE_INFINITY;
        for (Post<?> p : latestFromAnyRobot(space, MapLandmark.PREFIX)) {
            if (p.value() instanceof MapLandmark m) {
                double d = Math.hypot(m.xM() - xM, m.yM() - yM);
                if (d <= toleranceM && d < bestDistance) {
                    bestDistance = d;
                    @SuppressWarnings("unchecked")
                    Post<MapLandmark> typed = (Post<MapLandmark>) p;
                    best = typed;
                }
            }
        }
        return Optional.ofNullable(best);
    }

    /**
     * Whether another robot is heard from now. A robot the space has no presence for (a space that is
     * not shared, or one not heard of at all) is not live.
     */
    public static boolean isLive(Space space, String robot) {
        return space.latestValue(RobotPresence.key(robot)).map(RobotPresence::live).orElse(false);
    }
}
