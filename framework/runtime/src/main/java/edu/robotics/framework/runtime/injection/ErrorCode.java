package edu.robotics.framework.runtime.injection;

import java.util.Optional;

/**
 * The error codes of the injection protocol ({@code status=ERROR}, {@code code=...}). A fatal error
 * ends the connection after the reply, because the byte stream can no longer be trusted (or the
 * peer is not allowed to continue); after a non-fatal one the same connection takes the next
 * request. docs/injection.md lists when each is sent.
 */
public enum ErrorCode {
    /** A frame's length prefix is zero or above {@link Frames#MAX_REQUEST_HEADER_BYTES}. */
    BAD_FRAME("bad_frame", true),
    /** A header is not strict UTF-8 {@code key=value} lines. */
    BAD_HEADER("bad_header", true),
    /** No {@code op=hello} first, or a missing or wrong token. */
    UNAUTHORIZED("unauthorized", true),
    /** The client speaks a protocol version this server does not. */
    UNSUPPORTED_PROTOCOL("unsupported_protocol", true),
    /** A request did not arrive completely within the read deadline. */
    TIMEOUT("timeout", true),
    /** The connection ended inside a frame or an upload. */
    TRUNCATED("truncated", true),
    /** Every connection slot is taken; try again later. */
    BUSY("busy", true),
    /** Something unexpected went wrong in the server; the message says what. */
    INTERNAL("internal", true),
    /** Unknown operation, missing, unknown or repeated field, or a malformed value. */
    BAD_REQUEST("bad_request", false),
    /** The announced upload is larger than {@code injection.max_upload_bytes}; nothing was read. */
    TOO_LARGE("too_large", false),
    /** The system refused the change (the jar, the class, its parameters, configure or activate). */
    REFUSED("refused", false),
    /** The system is starting or stopping and takes no changes. */
    NOT_RUNNING("not_running", false);

    private final String wire;
    private final boolean fatal;

    ErrorCode(String wire, boolean fatal) {
        this.wire = wire;
        this.fatal = fatal;
    }

    /** The code as it appears on the wire, e.g. {@code bad_request}. */
    public String wire() {
        return wire;
    }

    /** Whether the server closes the connection after replying with this code. */
    public boolean fatal() {
        return fatal;
    }

    /** The code with this wire name. */
    public static Optional<ErrorCode> byWire(String wire) {
        for (ErrorCode c : values()) {
            if (c.wire.equals(wire)) {
                return Optional.of(c);
            }
        }
        return Optional.empty();
    }
}
