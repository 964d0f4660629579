package edu.robotics.io.driver;

/**
 * A device protocol written sans-IO, as {@link DriverLoop} runs it: it is fed link events, received
 * bytes and the clock time, and acts only through the {@link LinkEffects} it was made with. It never
 * blocks, sleeps or reads a clock itself, so tests drive it on a manual clock against a scripted
 * device, and one loop serves every driver. Reconnecting (when, and with what back-off) is the
 * protocol's decision: it asks for {@link LinkEffects#openLink} again when it wants the link back.
 *
 * <p>Not thread-safe: one thread calls every method.
 */
public interface LinkProtocol {

    /** The loop has started; a protocol usually asks for the link here. */
    void start(long nowNanos);

    /**
     * The link asked for is open.
     *
     * @param description what it is connected to, for logs ({@code "/dev/ttyUSB0 @38400"})
     * @param hasBaudRate whether it is a serial port whose rate the host sets
     * @param baudRate    its rate, or 0 without one
     */
    void onLinkOpened(String description, boolean hasBaudRate, int baudRate, long nowNanos);

    /** The link asked for could not be opened. */
    void onLinkOpenFailed(String reason, long nowNanos);

    /** The open link failed (peer gone, device unplugged, a write failed); it is already closed. */
    void onLinkLost(String reason, long nowNanos);

    /** Bytes arrived, in order; {@code nowNanos} is when the read returned. */
    void onBytes(byte[] data, int offset, int length, long nowNanos);

    /** The time {@link #nextDeadlineNanos()} named has come. */
    void onTick(long nowNanos);

    /**
     * {@link DriverLoop#wake()} was called: something the protocol reads from another thread has
     * changed (a new command to send), so it may act now instead of at its next deadline. Called once
     * for any number of wake-ups since the last call; the default does nothing.
     */
    default void onWake(long nowNanos) {
    }

    /** When the protocol next needs {@link #onTick}; {@link Long#MAX_VALUE} when only bytes matter. */
    long nextDeadlineNanos();

    /** Begin the close sequence (stop the device, restore its defaults) and end in {@link #isClosed}. */
    void requestClose(long nowNanos);

    /** Whether the protocol has finished: the loop then closes the link and ends. */
    boolean isClosed();
}
