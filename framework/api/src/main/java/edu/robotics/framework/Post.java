package edu.robotics.framework;

/**
 * One value posted to the collaboration space, stamped by the space.
 *
 * @param key      the key it was posted under
 * @param value    the (immutable) value
 * @param timeNanos clock time of the post ({@link Clock#nanos()})
 * @param sequence space-wide sequence number: strictly increasing across all posts of one space
 * @param keyIndex index of this post among the posts of its key: 0, 1, 2, ... without gaps
 * @param source   name of the posting module (or device)
 * @param <T>      value type
 */
public record Post<T>(Key<T> key, T value, long timeNanos, long sequence, long keyIndex, String source) {
}
