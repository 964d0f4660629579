package edu.robotics.framework.data;

/**
 * What a single laser reading means. Only {@link #VALID} readings carry a distance; every other
 * state is an explicit code from the device, never to be used as a range.
 */
public enum RangeState {
    /** A measured distance. */
    VALID,
    /** No echo came back (LMS200 code 0x1FFF "no stop signal"): nothing within range. */
    NO_ECHO,
    /** The target is farther than the maximum range (LMS200 0x1FF7). */
    TOO_FAR,
    /** Closer than the minimum range (Hokuyo error codes for near readings). */
    TOO_CLOSE,
    /** The receiver was dazzled (LMS200 0x1FFE, or the dazzle flag bit). */
    DAZZLED,
    /** The device reported an operation overflow (LMS200 0x1FFD). */
    OVERFLOW,
    /** Signal-to-noise ratio too small (LMS200 0x1FFB). */
    LOW_SIGNAL,
    /** Any other device error code (LMS200 0x1FFA channel error, unknown codes, Hokuyo errors). */
    INVALID;

    private static final RangeState[] VALUES = values();

    /** The state with this ordinal (compact storage in {@link LaserRangeScanData}). */
    public static RangeState ofOrdinal(int ordinal) {
        return VALUES[ordinal];
    }
}
