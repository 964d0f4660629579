package edu.robotics.space.mqtt;

import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.fleet.RobotPresence;
import java.util.ArrayList;
import java.util.List;

/**
 * Which keys of the local space are shared with the other robots ({@code space.share}): a list of
 * entries separated by commas. An entry ending in {@code /} is a subtree ({@code landmarks/} shares
 * every landmark); any other entry is one key and its subtree ({@code robot/pose} shares
 * {@code robot/pose} and {@code robot/pose/...}, not {@code robot/pose_estimate}). Every other key
 * stays local. Immutable.
 */
public final class SharedKeys {
    /** The default list: what ObjectAdvisor needs to share targets, plus the robot's pose and detections. */
    public static final String DEFAULT = "landmarks/,claims/,objects/vectors,robot/pose";

    private final List<String> entries;

    private SharedKeys(List<String> entries) {
        this.entries = List.copyOf(entries);
    }

    /**
     * Parses the list; {@link IllegalArgumentException} names the first bad entry and why: empty
     * entries, MQTT wildcards ({@code + #}), a leading {@code /}, and the keys where the shared space
     * puts what other robots post ({@code fleet/}, {@code presence/}: sharing them again would echo).
     */
    public static SharedKeys parse(String text) {
        List<String> out = new ArrayList<>();
        for (String raw : text.split(",", -1)) {
            String e = raw.strip();
            if (e.isEmpty()) {
                throw new IllegalArgumentException("empty entry in '" + text + "': list key prefixes separated by commas,"
                        + " e.g. " + DEFAULT);
            }
            String problem = TopicLayout.keyProblem(e.endsWith("/") ? e + "x" : e);
            if (problem != null) {
                throw new IllegalArgumentException("'" + e + "': " + problem);
            }
            if (reaches(e, Fleet.PREFIX) || reaches(e, RobotPresence.PREFIX)) {
                throw new IllegalArgumentException("'" + e + "' would share what other robots posted ("
                        + Fleet.PREFIX + ", " + RobotPresence.PREFIX + "): only this robot's own keys can be shared");
            }
            out.add(e);
        }
        return new SharedKeys(out);
    }

    /** Whether the entry would share keys under {@code prefix} (which ends in {@code /}). */
    private static boolean reaches(String entry, String prefix) {
        if (entry.endsWith("/")) {
            return entry.startsWith(prefix) || prefix.startsWith(entry);
        }
        return entry.startsWith(prefix) || (entry + "/").equals(prefix);
    }

    /** Whether a key of this name is shared. */
    public boolean shares(String keyName) {
        for (String e : entries) {
            if (e.endsWith("/") ? keyName.startsWith(e)
                    : keyName.equals(e) || keyName.startsWith(e) && keyName.charAt(e.length()) == '/') {
                return true;
            }
        }
        return false;
    }

    public List<String> entries() {
        return entries;
    }

    @Override
    public String toString() {
        return String.join(",", entries);
    }
}
