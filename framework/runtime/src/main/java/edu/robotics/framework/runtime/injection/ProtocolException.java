package edu.robotics.framework.runtime.injection;

/**
 * A request or reply of the injection protocol was refused or could not be exchanged: carries the
 * protocol's {@link ErrorCode} and a message meant for the person at the other end.
 */
public final class ProtocolException extends Exception {
    private final ErrorCode code;

    public ProtocolException(ErrorCode code, String message) {
        super(message);
        this.code = code;
    }

    public ProtocolException(ErrorCode code, String message, Throwable cause) {
        super(message, cause);
        this.code = code;
    }

    public ErrorCode code() {
        return code;
    }
}
