package edu.robotics.arcos;

import edu.robotics.framework.Clock;
import edu.robotics.framework.DeviceContext;
import edu.robotics.framework.Key;
import edu.robotics.framework.Resource;
import edu.robotics.framework.SharedDevice;
import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.DeviceBytes;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;
import edu.robotics.io.ByteLinks;
import edu.robotics.io.driver.DriverLoop;
import java.io.IOException;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.function.Consumer;
import org.slf4j.Logger;

/**
 * The Pioneer P3AT base as a shared device: one ARCOS connection used by every module that needs
 * the robot ({@code P3ATSonar}, {@code P3ATBump}), opened by the first of them. It posts the
 * odometric {@link Pose2D} ({@code robot/pose}) and {@link BaseState} ({@code robot/state}) on
 * every SIP, hands each decoded SIP to its subscribers, provides the {@link DriveActuator}
 * ({@link P3atDrive}) under {@link Resource#DRIVE}, and posts link statistics under
 * {@code health/p3at}.
 *
 * <p>The link runs in the shared driver loop ({@link DriverLoop}, on a framework worker): the loop
 * opens the port ({@link P3atPorts}: the configured one, or TCP {@code localhost:8101} then the
 * serial device, ARIA's convention) and runs {@link P3atConnection}, which feeds the sans-IO
 * {@link P3atDriver} and reconnects with a doubling back-off when the link is lost, without ever
 * failing the framework. All link I/O happens on the loop's thread. {@link #systemStopping()} has
 * that thread write STOP, ENABLE 0 and CLOSE and waits until it has (at most {@link #STOP_LIMIT}):
 * a loop thread that is only slow to run (a loaded machine) is waited for, while a link stuck in a
 * write for {@link #WRITE_STALL} (it takes no bytes) is closed at once, and the robot's own watchdog
 * stops it.
 */
public final class P3atBase implements SharedDevice {
    /** The device name modules acquire it under. */
    public static final String DEVICE_NAME = "p3at";

    /**
     * The longest {@link #systemStopping()} waits for the loop thread to have written the stop
     * sequence. It takes a read slice and a write; the rest is for a machine so loaded that the
     * thread waits to be scheduled. (The framework calls it on a thread of its own and does not wait
     * for it beyond its own bound; the loop thread still writes the sequence when it runs.)
     */
    static final Duration STOP_LIMIT = Duration.ofSeconds(1);
    /** A write that has not returned for this long is stuck: the link takes no bytes, and is closed. */
    static final Duration WRITE_STALL = Duration.ofMillis(100);
    /** How often the wait for the stop sequence looks at the write in progress. */
    private static final Duration STALL_CHECK = Duration.ofMillis(10);
    /**
     * How long a serial link stays open after the stop sequence (unless the robot closes it first):
     * CLOSE gets no reply, and a serial line or pseudo-terminal closed at once can lose what the
     * robot has not read yet. A TCP link is closed at once.
     */
    private static final Duration LINGER = Duration.ofMillis(250);
    private static final Duration HEALTH_PERIOD = Duration.ofSeconds(1);
    // start-up also gives up after this much real time, in case the device clock does not advance
    private static final Duration OPEN_WAIT_MARGIN = Duration.ofSeconds(5);

    /** Where the bytes read from the robot are posted (for the flight recorder). */
    static final Key<DeviceBytes> RAW = DeviceBytes.key(DEVICE_NAME);

    private final DeviceContext context;
    private final Clock clock;
    private final Logger log;
    private final P3atConfig config;
    private final P3atDrive drive;
    private final P3atDriver driver;
    private final DriverLoop loop;
    private final List<Consumer<RobotStatus>> subscribers = new CopyOnWriteArrayList<>();
    private final CompletableFuture<Void> firstConnection = new CompletableFuture<>();
    private final long connectDeadline;

    // written on the loop thread, read from any
    private volatile boolean connected;
    private volatile RobotIdentity identity;
    private volatile String state = "connecting";
    private volatile String lastFailure = "";
    private volatile boolean activeRequested;
    private volatile boolean stopping;
    // loop thread only
    private long reconnects;
    private boolean everOpened;

    private P3atBase(DeviceContext context, P3atConfig config, ByteLinks.Opener opener) {
        this.context = context;
        this.clock = context.clock();
        this.log = context.logger();
        this.config = config;
        this.drive = new P3atDrive(clock, config.driver().limits());
        this.driver = new P3atDriver(config.driver(), new DriverEvents());
        this.connectDeadline = config.connectTimeout().isZero() ? Long.MAX_VALUE
                : clock.nanos() + config.connectTimeout().toNanos();
        this.loop = DriverLoop.builder(DEVICE_NAME, clock, log).link(new P3atPorts(config.ports(), opener, log))
                .readSlice(P3atConnection.TICK).lingerAfterClose(LINGER).health(HEALTH_PERIOD, this::postHealth)
                .postRawBytes(context.parameters().bool("p3at.post_raw") ? context.space() : null)
                .build(link -> new P3atConnection(link, driver, config, drive, context.controlLoop(),
                        () -> activeRequested, () -> stopping, connectDeadline, new ConnectionEvents(), log));
    }

    /** Opens the base with the real serial/TCP links: the factory modules pass to {@code devices().acquire}. */
    public static P3atBase open(DeviceContext context) throws Exception {
        return open(context, ByteLinks.system());
    }

    /**
     * Opens the base: reads the {@code p3at.*} parameters, provides the drive actuator, starts the
     * link and, unless {@code p3at.connect_timeout_s} is 0, waits for the first connection.
     *
     * @throws IllegalArgumentException for bad parameters
     * @throws IOException              if no robot answered in time, or the robot is not a P3AT
     */
    public static P3atBase open(DeviceContext context, ByteLinks.Opener opener) throws Exception {
        P3atConfig config = P3atConfig.from(context.parameters());
        P3atBase base = new P3atBase(context, config, opener);
        context.provideActuator(Resource.DRIVE, DriveActuator.class, base.drive);
        base.loop.start(context.workers(), "p3at-link");
        if (config.connectTimeout().isZero()) {
            return base;
        }
        try {
            base.firstConnection.get(config.connectTimeout().plus(OPEN_WAIT_MARGIN).toMillis(), TimeUnit.MILLISECONDS);
            return base;
        } catch (ExecutionException e) {
            base.close();
            throw e.getCause() instanceof Exception ex ? ex : e;
        } catch (TimeoutException e) {
            base.close();
            throw new IOException(base.noRobotMessage());
        }
    }

    /** Calls {@code subscriber} (on the link thread: be quick) with every decoded SIP; close to stop. */
    public AutoCloseable subscribe(Consumer<RobotStatus> subscriber) {
        subscribers.add(subscriber);
        return () -> subscribers.remove(subscriber);
    }

    /** The drive actuator (also provided under {@link Resource#DRIVE}). */
    public DriveActuator drive() {
        return drive;
    }

    /** The robot that answered the handshake, or null before. */
    public RobotIdentity identity() {
        return identity;
    }

    /** Whether a session is open now. */
    public boolean connected() {
        return connected;
    }

    /** The configuration in force. */
    public P3atConfig config() {
        return config;
    }

    /** Motors may be enabled now, and on every later connection; the loop thread sends ENABLE 1. */
    @Override
    public void systemActive() {
        activeRequested = true;
        loop.wake();
    }

    /**
     * Stops the robot now: has the loop thread write STOP, ENABLE 0 and CLOSE and waits until it has
     * (see {@link #awaitStopSequence}); no further commands or reconnections happen. Called again
     * (by {@link #close()}), it only waits.
     */
    @Override
    public void systemStopping() throws InterruptedException {
        boolean noLink = false;
        if (!stopping) {
            stopping = true;
            noLink = loop.requestClose();
        }
        if (!noLink) {
            awaitStopSequence();
        }
    }

    /**
     * Waits until the loop thread has written the stop sequence, at most {@link #STOP_LIMIT}; closes
     * the link at once if the thread is stuck in a write (nothing would get through).
     */
    private void awaitStopSequence() throws InterruptedException {
        long deadline = System.nanoTime() + STOP_LIMIT.toNanos();
        while (!loop.awaitClosed(STALL_CHECK)) {
            if (loop.writingForNanos() > WRITE_STALL.toNanos()) {
                if (loop.abortLink()) {
                    // a wedged USB adapter, a full socket: the loop thread is stuck in a write
                    log.error("p3at: the link is blocked (a write has not returned for {} ms); closing it without"
                            + " the stop sequence: the robot's watchdog stops it", WRITE_STALL.toMillis());
                }
                return;
            }
            if (System.nanoTime() > deadline) {
                log.warn("p3at: the link thread has not written the stop sequence within {} ms (a loaded machine?);"
                        + " it will when it runs", STOP_LIMIT.toMillis());
                return;
            }
        }
    }

    /** Stops the robot if that has not happened yet (a failing module, a config error), then ends the link. */
    @Override
    public void close() throws InterruptedException {
        systemStopping();
        if (!loop.awaitFinished(LINGER.plus(STOP_LIMIT))) {
            // closing the link also frees a loop thread stuck in a read or write
            loop.abortLink();
        }
        loop.stop(Duration.ZERO, Duration.ofSeconds(2));
        connected = false;
        postHealth(clock.nanos());
    }

    private String noRobotMessage() {
        return "no P3AT answered within " + config.connectTimeout().toMillis() / 1000.0 + " s (p3at.connect_timeout_s)"
                + " on " + config.ports() + (lastFailure.isEmpty() ? "" : ": " + lastFailure);
    }

    private void postHealth(long now) {
        context.space().post(DeviceHealth.key(DEVICE_NAME), new DeviceHealth(DEVICE_NAME, connected, state,
                driver.packets(), driver.badChecksums(), driver.junkBytes(), reconnects, driver.lastSipNanos()));
    }

    /** Posts pose and state and calls the subscribers for one SIP (loop thread). */
    private void publish(RobotStatus status) {
        context.space().post(Pose2D.ROBOT_POSE, status.pose());
        context.space().post(BaseState.KEY, status.state());
        for (Consumer<RobotStatus> s : subscribers) {
            try {
                s.accept(status);
            } catch (RuntimeException e) {
                log.warn("p3at: a status subscriber failed: {}", e.toString());
            }
        }
    }

    /** What the connection reports, on the loop thread. */
    private final class ConnectionEvents implements P3atConnection.Events {
        @Override
        public void linkState(String s) {
            state = s;
            loop.healthChanged();
        }

        @Override
        public void failed(String reason) {
            lastFailure = reason;
        }

        @Override
        public void connectTimedOut() {
            firstConnection.completeExceptionally(new IOException(noRobotMessage()));
        }
    }

    /** What the driver reports, inside its calls on the loop thread. */
    private final class DriverEvents implements P3atDriver.Listener {
        @Override
        public void connected(RobotIdentity id, RobotParameters parameters, ConfigPac robotConfig, DriveLimits limits) {
            identity = id;
            drive.updateLimits(limits);
            if (everOpened) {
                reconnects++;
            }
            everOpened = true;
            connected = true;
            state = "open";
            lastFailure = "";
            log.info("p3at: robot {} open{}; limits {} mm/s, {} deg/s{}", id,
                    robotConfig != null && robotConfig.isSimulator() ? " (simulator)" : "",
                    Math.round(limits.maxVelocityMmS()), Math.round(Math.toDegrees(limits.maxTurnRateRadS())),
                    robotConfig != null ? "; robot watchdog " + robotConfig.watchdogMs() + " ms" : "");
            firstConnection.complete(null);
            loop.healthChanged();
        }

        @Override
        public void status(RobotStatus status) {
            publish(status);
        }

        @Override
        public void disconnected(String reason, boolean permanent) {
            connected = false;
            lastFailure = reason;
            state = permanent ? "failed: " + reason : "disconnected: " + reason;
            if (permanent && !firstConnection.isDone()) {
                firstConnection.completeExceptionally(new IOException(reason));
            }
            loop.healthChanged();
        }
    }
}
