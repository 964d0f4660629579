package edu.robotics.space.mqtt;

import java.nio.charset.StandardCharsets;
import java.util.Optional;

/**
 * Where things live on the broker (docs/shared-space.md, "Topics"):
 * <ul>
 *   <li>{@code <root>/<robot>/space/<key>}: the newest value robot {@code <robot>} posted under
 *       {@code <key>} (key levels are topic levels), retained, QoS 1;</li>
 *   <li>{@code <root>/<robot>/presence}: the robot's liveness, retained, QoS 1, also its MQTT will.</li>
 * </ul>
 * The root ({@code space.topic_root}, default {@value #DEFAULT_ROOT}) carries the layout's version,
 * so a later incompatible layout can run beside this one on the same broker. Immutable.
 */
public final class TopicLayout {
    /** The default root. */
    public static final String DEFAULT_ROOT = "robot-space/v1";
    static final String SPACE_LEVEL = "space";
    static final String PRESENCE_LEVEL = "presence";
    /** MQTT's limit for a topic name, in UTF-8 bytes. */
    private static final int MAX_TOPIC_BYTES = 65_535;

    private final String root;

    /** @param root the root; {@link IllegalArgumentException} when it is not a valid topic prefix */
    public TopicLayout(String root) {
        String problem = rootProblem(root);
        if (problem != null) {
            throw new IllegalArgumentException(problem);
        }
        this.root = root;
    }

    public String root() {
        return root;
    }

    /** The topic of one robot's key. */
    public String keyTopic(String robot, String keyName) {
        return root + "/" + robot + "/" + SPACE_LEVEL + "/" + keyName;
    }

    /** The topic of one robot's presence. */
    public String presenceTopic(String robot) {
        return root + "/" + robot + "/" + PRESENCE_LEVEL;
    }

    /** The subscription to every robot's keys. */
    public String everyKeyFilter() {
        return root + "/+/" + SPACE_LEVEL + "/#";
    }

    /** The subscription to every robot's presence. */
    public String everyPresenceFilter() {
        return root + "/+/" + PRESENCE_LEVEL;
    }

    /** What a received topic names: a robot's key, or a robot's presence (key {@code null}). */
    public record Address(String robot, String keyName) {
        public boolean isPresence() {
            return keyName == null;
        }
    }

    /** The robot and key of a topic under this root, empty when the topic is not one of ours or malformed. */
    public Optional<Address> parse(String topic) {
        if (!topic.startsWith(root + "/")) {
            return Optional.empty();
        }
        String rest = topic.substring(root.length() + 1);
        int slash = rest.indexOf('/');
        if (slash <= 0) {
            return Optional.empty();
        }
        String robot = rest.substring(0, slash);
        String tail = rest.substring(slash + 1);
        if (robotProblem(robot) != null) {
            return Optional.empty();
        }
        if (tail.equals(PRESENCE_LEVEL)) {
            return Optional.of(new Address(robot, null));
        }
        if (!tail.startsWith(SPACE_LEVEL + "/")) {
            return Optional.empty();
        }
        String key = tail.substring(SPACE_LEVEL.length() + 1);
        return keyProblem(key) == null ? Optional.of(new Address(robot, key)) : Optional.empty();
    }

    /**
     * Why a robot name cannot be used, or {@code null}: it is one topic level of letters, digits,
     * {@code - _ .}, at most 64 characters (so it is also a readable client id and file name).
     */
    public static String robotProblem(String robot) {
        if (robot == null || robot.isEmpty()) {
            return "a robot name is required";
        }
        if (robot.length() > 64) {
            return "robot name '" + robot + "' is longer than 64 characters";
        }
        for (char c : robot.toCharArray()) {
            if (!(c < 128 && Character.isLetterOrDigit(c) || c == '-' || c == '_' || c == '.')) {
                return "robot name '" + robot + "' may hold only letters, digits, '-', '_' and '.', not '" + c + "'";
            }
        }
        return null;
    }

    /** Why a key name cannot be a topic's tail, or {@code null}. */
    public static String keyProblem(String key) {
        if (key.isEmpty()) {
            return "empty key";
        }
        if (key.startsWith("/") || key.endsWith("/") || key.contains("//")) {
            return "key '" + key + "' has an empty level (leading, trailing or double '/')";
        }
        for (char c : key.toCharArray()) {
            if (c == '+' || c == '#' || c == 0) {
                return "key '" + key + "' holds '" + (c == 0 ? "NUL" : String.valueOf(c))
                        + "', which MQTT reserves in topics";
            }
        }
        if (key.getBytes(StandardCharsets.UTF_8).length > MAX_TOPIC_BYTES / 2) {
            return "key '" + key.substring(0, 40) + "...' is too long for a topic";
        }
        return null;
    }

    private static String rootProblem(String root) {
        if (root == null || root.isEmpty()) {
            return "the topic root must not be empty";
        }
        if (root.startsWith("$")) {
            return "topic root '" + root + "' starts with '$', which brokers reserve ($SYS)";
        }
        String problem = keyProblem(root);
        return problem == null ? null : "topic root: " + problem.replace("key", "root");
    }
}
