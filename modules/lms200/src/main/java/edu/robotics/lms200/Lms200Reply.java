package edu.robotics.lms200;

/**
 * A decoded LMS-to-host telegram. Every reply ends with the status byte (spec §17); {@link #code()}
 * is the reply code (command + 80h, or 90h/91h/92h). Decode with {@link Lms200Replies#decode}.
 */
public sealed interface Lms200Reply permits MeasuredValues, MeanSubrangeValues, Lms200Replies.ModeSwitch, Lms200Replies.Variant,
        StatusBlock, Lms200Replies.TypeString, Lms200Replies.PowerOn, Lms200Replies.ResetAcknowledged,
        Lms200Replies.CommandRejected, Lms200Replies.Configuration, Lms200Replies.ConfigurationWritten,
        Lms200Replies.ErrorList, Lms200Replies.Other {

    /** The reply code. */
    int code();

    /** The status byte. */
    int status();

    /** The status byte decoded. */
    default DeviceStatus deviceStatus() {
        return new DeviceStatus(status());
    }
}
