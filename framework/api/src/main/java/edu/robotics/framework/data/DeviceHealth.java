package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * Link statistics a device driver posts periodically under {@code health/<device>}, so operators
 * see corrupt bytes and reconnects. Counters are cumulative since start. Immutable.
 *
 * @param device        device name ({@code "lms200"}, {@code "p3at"})
 * @param connected     whether the link is up and the device answered
 * @param state         driver state in words ({@code "streaming"}, {@code "reconnecting"})
 * @param frames        intact frames/packets received
 * @param badChecksums  frames rejected for a bad CRC or checksum
 * @param junkBytes     bytes skipped while resynchronising
 * @param reconnects    times the link was lost and re-established
 * @param lastFrameNanos clock time of the last intact frame, or {@link Long#MIN_VALUE}
 */
public record DeviceHealth(String device, boolean connected, String state, long frames, long badChecksums,
                           long junkBytes, long reconnects, long lastFrameNanos) {

    /** The key for a device's health. */
    public static Key<DeviceHealth> key(String device) {
        return Key.of("health/" + device, DeviceHealth.class);
    }
}
