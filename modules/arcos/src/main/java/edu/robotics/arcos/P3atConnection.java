package edu.robotics.arcos;

import edu.robotics.framework.ControlLoopStatus;
import edu.robotics.io.driver.LinkEffects;
import edu.robotics.io.driver.LinkProtocol;
import java.time.Duration;
import java.util.function.BooleanSupplier;
import org.slf4j.Logger;

/**
 * The P3AT's link as the shared {@link edu.robotics.io.driver.DriverLoop} runs it, sans-IO: the
 * {@link P3atDriver} (sessions, odometry, motion and safety, kept by the base across reconnections)
 * plus what a connection needs around it. It opens the link, starts a session on it, ticks the
 * driver every {@link #TICK} with the task's newest drive command and the control loop's health,
 * carries out the driver's {@link LinkAction}s, and after a lost or dropped link opens it again
 * after a back-off that doubles from {@link #FIRST_BACKOFF} to {@code p3at.reconnect_max_s} (reset by
 * a session that reached OPEN; a permanent failure waits the longest). On a close request it has the
 * driver queue STOP, ENABLE 0 and CLOSE, writes them, and ends: no command or reconnection follows,
 * and the loop lingers before it closes the link (the robot answers CLOSE with nothing).
 *
 * <p>Made afresh each time the loop's worker starts; not thread-safe (the loop thread calls it).
 */
final class P3atConnection implements LinkProtocol {
    /**
     * How often the driver is ticked while a link is open (keep-alive, command timeout); a new drive
     * command does not wait for it: the drive wakes the loop ({@link #onWake}).
     */
    static final Duration TICK = Duration.ofMillis(20);
    static final Duration FIRST_BACKOFF = Duration.ofMillis(250);

    /** What the connection reports to the base, on the loop thread. */
    interface Events {
        /** The link's state for the health post: {@code "syncing"}, {@code "reconnecting in 250 ms: ..."}. */
        void linkState(String state);

        /** Why the link is not (or no longer) up: {@code "cannot open ..."}, a lost link, a refused robot. */
        void failed(String reason);

        /** The first connection did not come before the connect deadline. */
        void connectTimedOut();
    }

    private final LinkEffects link;
    private final P3atDriver driver;
    private final P3atConfig config;
    private final P3atDrive drive;
    private final ControlLoopStatus controlLoop;
    private final BooleanSupplier systemActive;
    private final BooleanSupplier stopping;
    private final Events events;
    private final Logger log;

    private long connectDeadline;
    private long backoffNanos = FIRST_BACKOFF.toNanos();
    private boolean lastFailurePermanent;
    private boolean linkUp;
    private long sessionsOpenedBefore;
    private long nextTick = Long.MAX_VALUE;
    private long reopenAt = Long.MAX_VALUE;
    private boolean closeRequested;
    private boolean closed;

    /**
     * @param systemActive    whether the system has become active (motors may be enabled); read each tick
     * @param stopping        whether shutdown has begun: from then on nothing but the stop sequence is
     *                        written, even before the loop has seen its close request
     * @param connectDeadline clock time by which the first connection must have come, or
     *                        {@link Long#MAX_VALUE} when nothing waits for it
     */
    P3atConnection(LinkEffects link, P3atDriver driver, P3atConfig config, P3atDrive drive,
                   ControlLoopStatus controlLoop, BooleanSupplier systemActive, BooleanSupplier stopping,
                   long connectDeadline, Events events,
                   Logger log) {
        this.link = link;
        this.driver = driver;
        this.config = config;
        this.drive = drive;
        this.controlLoop = controlLoop;
        this.systemActive = systemActive;
        this.stopping = stopping;
        this.connectDeadline = connectDeadline;
        this.events = events;
        this.log = log;
    }

    @Override
    public void start(long nowNanos) {
        link.openLink(config.baud());
    }

    @Override
    public void onLinkOpened(String description, boolean hasBaudRate, int baudRate, long nowNanos) {
        if (closeRequested) {
            link.closeLink();
            closed = true;
            return;
        }
        linkUp = true;
        link.discardInput();
        sessionsOpenedBefore = driver.sessionsOpened();
        events.linkState("syncing");
        driver.linkOpened(description, hasBaudRate, baudRate, hasBaudRate ? baudRate : config.baud(), nowNanos);
        perform(nowNanos);
        nextTick = nowNanos + TICK.toNanos();
    }

    @Override
    public void onLinkOpenFailed(String reason, long nowNanos) {
        if (closeRequested) {
            closed = true;
            return;
        }
        String why = "cannot open " + reason;
        log.warn("p3at: {}", why);
        lastFailurePermanent = false;
        events.failed(why);
        scheduleReopen(why, nowNanos);
    }

    @Override
    public void onLinkLost(String reason, long nowNanos) {
        if (!linkUp) {
            return;
        }
        if (!closeRequested) {
            log.warn("p3at: link lost: {}", reason);
        }
        lastFailurePermanent = false;
        dropLink(reason, nowNanos);
    }

    @Override
    public void onBytes(byte[] data, int offset, int length, long nowNanos) {
        if (linkUp) {
            driver.received(data, offset, length, nowNanos);
            step(nowNanos);
        }
    }

    @Override
    public void onTick(long nowNanos) {
        if (nowNanos >= connectDeadline) {
            connectDeadline = Long.MAX_VALUE;
            events.connectTimedOut();
        }
        if (linkUp && nowNanos >= nextTick) {
            step(nowNanos);
        } else if (!linkUp && nowNanos >= reopenAt) {
            reopenAt = Long.MAX_VALUE;
            link.openLink(config.baud());
        }
    }

    /** A new drive command (or the system became active): it goes out now, not at the next tick. */
    @Override
    public void onWake(long nowNanos) {
        if (linkUp) {
            step(nowNanos);
        }
    }

    @Override
    public long nextDeadlineNanos() {
        return Math.min(connectDeadline, linkUp ? nextTick : reopenAt);
    }

    /** Queues and writes STOP, ENABLE 0 and CLOSE if a session is open, then ends; never reconnects. */
    @Override
    public void requestClose(long nowNanos) {
        if (closeRequested) {
            return;
        }
        closeRequested = true;
        reopenAt = Long.MAX_VALUE;
        boolean sent = false;
        if (linkUp) {
            driver.shutdown("system stopping", nowNanos);
            sent = perform(nowNanos) > 0;
            if (linkUp) {
                dropLink("system stopping", nowNanos);
            }
        }
        closed = true;
        events.linkState("stopped");
        log.info(sent ? "p3at: stop sequence sent" : "p3at: stopped (no open connection)");
    }

    @Override
    public boolean isClosed() {
        return closed;
    }

    /** A tick of the driver: motors enabled once the system is active, the newest command, the timers. */
    private void step(long nowNanos) {
        if (stopping.getAsBoolean()) {
            requestClose(nowNanos);
            return;
        }
        if (systemActive.getAsBoolean() && !driver.isSystemActive()) {
            driver.systemActive(nowNanos);
        }
        driver.tick(nowNanos, drive.latest(), controlLoop.healthy(nowNanos, config.loopStall()));
        perform(nowNanos);
        nextTick = nowNanos + TICK.toNanos();
    }

    /** Carries out the driver's actions; returns how many writes there were. */
    private int perform(long nowNanos) {
        int writes = 0;
        for (LinkAction a : driver.drainActions()) {
            if (!linkUp) {
                break;
            }
            if (a instanceof LinkAction.Write w) {
                link.write(w.bytes());
                writes++;
            } else if (a instanceof LinkAction.ChangeBaud b) {
                link.setBaudRate(b.baud());
            } else if (a instanceof LinkAction.Disconnect d) {
                lastFailurePermanent = d.permanent();
                dropLink(d.reason(), nowNanos);
            }
        }
        return writes;
    }

    /**
     * Ends the session and closes the link, then opens it again after the back-off. When closing, the
     * link is left to the loop, which lingers so the stop sequence reaches the robot.
     */
    private void dropLink(String reason, long nowNanos) {
        linkUp = false;
        nextTick = Long.MAX_VALUE;
        driver.linkLost(reason, nowNanos);
        driver.drainActions();
        if (closeRequested) {
            closed = true;
            return;
        }
        link.closeLink();
        events.failed(reason);
        if (driver.sessionsOpened() > sessionsOpenedBefore) {
            backoffNanos = FIRST_BACKOFF.toNanos();
        }
        scheduleReopen(reason, nowNanos);
    }

    private void scheduleReopen(String reason, long nowNanos) {
        long max = config.reconnectMax().toNanos();
        long wait = lastFailurePermanent ? max : backoffNanos;
        reopenAt = nowNanos + wait;
        backoffNanos = Math.min(max, backoffNanos * 2);
        events.linkState("reconnecting in " + wait / 1_000_000 + " ms: " + reason);
    }
}
