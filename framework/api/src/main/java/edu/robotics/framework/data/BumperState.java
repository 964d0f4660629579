package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * Which bumper segments are pressed. Bit {@code i} of {@code front} is front segment {@code i}
 * (numbered left to right as the robot reports them), likewise {@code rear}. Immutable.
 *
 * @param front         bit mask of pressed front segments
 * @param rear          bit mask of pressed rear segments
 * @param frontSegments number of front segments the robot has
 * @param rearSegments  number of rear segments
 * @param timeNanos     clock time of the status packet
 */
public record BumperState(int front, int rear, int frontSegments, int rearSegments, long timeNanos) {

    public static final Key<BumperState> KEY = Key.of("robot/bumpers", BumperState.class);

    public boolean anyPressed() {
        return front != 0 || rear != 0;
    }

    public boolean frontPressed(int segment) {
        return (front & (1 << segment)) != 0;
    }

    public boolean rearPressed(int segment) {
        return (rear & (1 << segment)) != 0;
    }
}
