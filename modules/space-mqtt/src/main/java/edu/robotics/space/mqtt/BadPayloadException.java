package edu.robotics.space.mqtt;

/** A message on a shared topic that cannot be taken into the space; {@link #reason} says which kind, for counting. */
public final class BadPayloadException extends Exception {
    private final BadPayloadReason reason;

    public BadPayloadException(BadPayloadReason reason, String message) {
        super(message, null, false, false);
        this.reason = reason;
    }

    public BadPayloadReason reason() {
        return reason;
    }
}
