package edu.robotics.framework.data;

import edu.robotics.framework.Key;
import java.util.List;

/**
 * All objects detected in one scan (possibly none), posted as one value so readers see a consistent
 * set. Immutable.
 *
 * @param vectors         the detected objects
 * @param scanCounter     the scan they came from
 * @param acquisitionNanos that scan's acquisition time
 * @param robotPose       robot pose used for the world transform, or {@code null} without a pose
 */
public record MapVectors(List<MapVector> vectors, long scanCounter, long acquisitionNanos, Pose2D robotPose) {

    /** Key under which ObjectSensor posts. */
    public static final Key<MapVectors> KEY = Key.of("objects/vectors", MapVectors.class);

    public MapVectors {
        vectors = List.copyOf(vectors);
    }
}
