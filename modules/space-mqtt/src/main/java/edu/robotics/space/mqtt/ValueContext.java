package edu.robotics.space.mqtt;

/**
 * What encoding and decoding a value needs besides the value: the frames (positions leave in the
 * shared frame and arrive in the local one) and the local clock's epoch offset (clock times leave as
 * Unix times of the poster's wall clock and arrive as local clock times). Immutable.
 *
 * @param frame             this robot's frame in the shared frame
 * @param epochOffsetNanos  this robot's {@code Clock.epochOffsetNanos()}
 */
public record ValueContext(SharedFrame frame, long epochOffsetNanos) {

    /** A local clock time as a Unix time, ns. */
    long toUnix(long clockNanos) {
        return clockNanos + epochOffsetNanos;
    }

    /** A Unix time (from another robot's wall clock) as a local clock time, ns. */
    long toClock(long unixNanos) {
        return unixNanos - epochOffsetNanos;
    }
}
