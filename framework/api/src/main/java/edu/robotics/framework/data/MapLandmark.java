package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * A place the robot has visited and marked, world frame, metres. ObjectAdvisor posts one after
 * driving to an object, so it does not go there again. Immutable.
 *
 * @param id         stable identifier, e.g. {@code "object-3"}
 * @param xM         x, m (world)
 * @param yM         y, m (world)
 * @param radiusM    radius of the marked object, m (0 if not an object)
 * @param label      what is there, e.g. {@code "cylinder"}
 * @param visitedNanos clock time of the visit
 */
public record MapLandmark(String id, double xM, double yM, double radiusM, String label, long visitedNanos) {

    /** Key prefix; each landmark is posted under {@code landmarks/<id>}. */
    public static final String PREFIX = "landmarks/";

    /** The key of a landmark with this id. */
    public static Key<MapLandmark> key(String id) {
        return Key.of(PREFIX + id, MapLandmark.class);
    }

    public Key<MapLandmark> key() {
        return key(id);
    }
}
