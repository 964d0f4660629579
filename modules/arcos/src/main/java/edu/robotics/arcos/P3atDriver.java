package edu.robotics.arcos;

import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.BumperState;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.SonarReadings;
import edu.robotics.framework.motion.DriveLimits;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The P3AT driver's logic across connections, sans-IO: one {@link ArcosSession} per link, the
 * odometry that survives reconnects, the sonar merge, and the motion and safety policy (motors
 * enabled only once the system is active, the keep-alive tied to control-loop health, the command
 * timeout, and STOP / ENABLE 0 / CLOSE on shutdown). An I/O loop feeds it bytes and time and
 * carries out its {@link LinkAction}s; tests drive it with a fake robot on a manual clock.
 *
 * <p>Not thread-safe: the owner serialises calls (the I/O loop and the shutdown path share one lock).
 */
public final class P3atDriver {
    private static final Logger LOG = LoggerFactory.getLogger(P3atDriver.class);

    /** What the driver reports. Callbacks run inside the driver's methods, under the owner's lock: be quick. */
    public interface Listener {
        /** A session opened; {@code limits} are the effective drive limits. */
        default void connected(RobotIdentity identity, RobotParameters parameters, ConfigPac config,
                               DriveLimits limits) {
        }

        /** One SIP, decoded and integrated. */
        default void status(RobotStatus status) {
        }

        /** The connection ended (or failed before opening). */
        default void disconnected(String reason, boolean permanent) {
        }
    }

    private final DriverSettings settings;
    private final Listener listener;
    private final OdometryIntegrator odometry = new OdometryIntegrator();
    private final List<LinkAction> actions = new ArrayList<>();

    private ArcosSession session;
    private String linkName;
    private SonarTracker sonar;
    private MotionCommander commander;
    private DriveLimits effectiveLimits;
    private boolean systemActive;
    private boolean shuttingDown;
    private boolean motorsEnabled;
    private boolean disconnectReported = true;
    private ConfigPac lastConfig;
    private long sessions;
    private long sessionsOpened;
    private long finishedPackets;
    private long finishedBadChecksums;
    private long finishedJunkBytes;
    private long finishedUnknownPackets;
    private long commandTimeouts;
    private long lastSipNanos = Long.MIN_VALUE;
    private int wireBaud = DEFAULT_WIRE_BAUD;

    /** The rate ARCOS starts at, and what SIP times assume when a link has none. */
    static final int DEFAULT_WIRE_BAUD = 9600;

    public P3atDriver(DriverSettings settings, Listener listener) {
        this.settings = settings;
        this.listener = listener;
        this.effectiveLimits = settings.limits();
    }

    /** A link is open: start a session (the handshake) on it; SIP times assume 9600 Bd on a link without a rate. */
    public void linkOpened(String name, boolean serial, int baud, long nowNanos) {
        linkOpened(name, serial, baud, baud > 0 ? baud : DEFAULT_WIRE_BAUD, nowNanos);
    }

    /**
     * A link is open: start a session (the handshake) on it.
     *
     * @param wireBaud the rate the robot's bytes travel at, for the SIP's measuring time: the serial rate,
     *                 or on TCP the configured {@code p3at.baud} (a serial-to-TCP bridge, the emulator)
     */
    public void linkOpened(String name, boolean serial, int baud, int wireBaud, long nowNanos) {
        this.wireBaud = wireBaud;
        if (shuttingDown) {
            actions.add(new LinkAction.Disconnect("shutting down", false, false));
            return;
        }
        retireSession();
        linkName = name;
        sessions++;
        session = new ArcosSession(settings.sessionSettings(serial, baud), new SessionEvents(), name);
        disconnectReported = false;
        motorsEnabled = false;
        commander = null;
        session.start(nowNanos);
        drainSession();
    }

    /** Bytes arrived from the robot. */
    public void received(byte[] data, int offset, int length, long nowNanos) {
        if (session != null) {
            session.received(data, offset, length, nowNanos);
            drainSession();
        }
    }

    /**
     * Advances time: session timers, then the motion policy.
     *
     * @param command     the newest task command (or null)
     * @param loopHealthy whether the control loop is running
     */
    public void tick(long nowNanos, DriveCommand command, boolean loopHealthy) {
        if (session == null) {
            return;
        }
        session.tick(nowNanos);
        if (session.phase() == ArcosSession.Phase.OPEN && commander != null && !shuttingDown) {
            boolean wasTimedOut = commander.commandTimedOut();
            for (byte[] p : commander.poll(nowNanos, command, loopHealthy, systemActive && motorsEnabled)) {
                session.send(p);
            }
            if (commander.commandTimedOut() && !wasTimedOut) {
                commandTimeouts++;
                LOG.warn("{}: no drive command for {} ms: stopping the robot", linkName,
                        settings.commandTimeout().toMillis());
            }
        }
        drainSession();
    }

    /** The whole system is active: motors may be enabled now (and on every later connection). */
    public void systemActive(long nowNanos) {
        systemActive = true;
        enableMotorsIfAllowed();
        drainSession();
    }

    /**
     * Shutdown: stop commanding, and if a session is open queue STOP, ENABLE 0, CLOSE and a final
     * disconnect. No session is started afterwards.
     */
    public void shutdown(String reason, long nowNanos) {
        shuttingDown = true;
        if (session != null) {
            session.close(reason);
            drainSession();
        }
    }

    /** The link went away (I/O error, or a disconnect was carried out): the session is over. */
    public void linkLost(String reason, long nowNanos) {
        if (session != null && session.phase() != ArcosSession.Phase.CLOSED) {
            // nothing can be written any more: end the session without the stop sequence
            reportDisconnect(reason, false);
        }
        retireSession();
    }

    /** The actions queued since the last call. */
    public List<LinkAction> drainActions() {
        if (actions.isEmpty()) {
            return List.of();
        }
        List<LinkAction> out = List.copyOf(actions);
        actions.clear();
        return out;
    }

    private void drainSession() {
        if (session != null) {
            actions.addAll(session.drainActions());
        }
    }

    private void retireSession() {
        if (session != null) {
            finishedPackets += session.packets();
            finishedBadChecksums += session.badChecksums();
            finishedJunkBytes += session.junkBytes();
            finishedUnknownPackets += session.unknownPackets();
            session = null;
        }
        commander = null;
        motorsEnabled = false;
    }

    private void enableMotorsIfAllowed() {
        if (session != null && session.phase() == ArcosSession.Phase.OPEN && systemActive && !shuttingDown
                && !motorsEnabled) {
            session.send(Commands.enableMotors(true));
            motorsEnabled = true;
            LOG.info("{}: motors enabled", linkName);
        }
    }

    private void reportDisconnect(String reason, boolean permanent) {
        if (!disconnectReported) {
            disconnectReported = true;
            listener.disconnected(reason, permanent);
        }
    }

    private final class SessionEvents implements ArcosSession.Events {
        @Override
        public void identified(RobotIdentity identity, RobotParameters parameters, long nowNanos) {
            odometry.beginSession(parameters);
            sonar = new SonarTracker(parameters.sonarDiscs());
        }

        @Override
        public void opened(RobotIdentity identity, RobotParameters parameters, ConfigPac config, long nowNanos) {
            sessionsOpened++;
            lastConfig = config;
            effectiveLimits = narrowLimits(config);
            commander = new MotionCommander(keepAliveFor(config), settings.commandTimeout(), nowNanos);
            session.send(Commands.maxVelocity((int) Math.floor(effectiveLimits.maxVelocityMmS())));
            session.send(Commands.maxRotationalVelocity(
                    (int) Math.floor(Math.toDegrees(effectiveLimits.maxTurnRateRadS()))));
            settings.acceleration().ifPresent(a -> session.send(Commands.acceleration(a)));
            settings.deceleration().ifPresent(d -> session.send(Commands.acceleration(-d)));
            settings.rotAcceleration().ifPresent(a -> session.send(Commands.rotationalAcceleration(a)));
            settings.rotDeceleration().ifPresent(d -> session.send(Commands.rotationalAcceleration(-d)));
            settings.bumpStall().ifPresent(b -> session.send(Commands.bumpStall(b)));
            enableMotorsIfAllowed();
            listener.connected(identity, parameters, config, effectiveLimits);
        }

        @Override
        public void config(ConfigPac config, long nowNanos) {
            lastConfig = config;
        }

        @Override
        public void sip(Sip sip, long nowNanos) {
            sip(sip, 0, nowNanos);
        }

        @Override
        public void sip(Sip sip, int wireBytes, long nowNanos) {
            lastSipNanos = nowNanos;
            // ARCOS samples the odometry when it composes the SIP, then sends it: the pose is as old as the
            // packet's wire time (about 50 ms at 9600 Bd, 1.4 deg of a 0.5 rad/s turn), which the pose
            // history must know to place a laser beam measured in between
            long measuredNanos = nowNanos - wireNanos(wireBytes, wireBaud);
            RobotParameters p = session.parameters();
            Pose2D pose = odometry.update(sip);
            BaseState state = new BaseState(pose, p.velocityMmS(sip), p.turnRateRadS(sip), p.batteryVolts(sip),
                    sip.leftStalled(), sip.rightStalled(), sip.motorsEnabled(), measuredNanos);
            SonarReadings readings = sonar.update(sip, p.rangeConvFactor(), nowNanos);
            int segMask = (1 << settings.bumperSegments()) - 1;
            BumperState bumpers = new BumperState(sip.frontBumpers() & segMask, sip.rearBumpers() & segMask,
                    settings.bumperSegments(), settings.bumperSegments(), nowNanos);
            listener.status(new RobotStatus(pose, state, readings, bumpers, sip));
        }

        @Override
        public void ended(String reason, boolean permanent, long nowNanos) {
            if (permanent) {
                LOG.error("{}: {}", linkName, reason);
            } else if (!shuttingDown) {
                LOG.warn("{}: connection ended: {}", linkName, reason);
            }
            reportDisconnect(reason, permanent);
        }
    }

    private DriveLimits narrowLimits(ConfigPac config) {
        DriveLimits l = settings.limits();
        double v = l.maxVelocityMmS();
        double w = l.maxTurnRateRadS();
        if (config != null && config.transVelTop() > 0 && config.transVelTop() < v) {
            LOG.warn("{}: p3at.max_vel_mm_s {} exceeds the robot's TransVelTop {}; using {}", linkName, v,
                    config.transVelTop(), config.transVelTop());
            v = config.transVelTop();
        }
        if (config != null && config.rotVelTop() > 0 && Math.toRadians(config.rotVelTop()) < w) {
            LOG.warn("{}: p3at.max_rot_deg_s {} exceeds the robot's RotVelTop {}; using {}", linkName,
                    Math.toDegrees(w), config.rotVelTop(), config.rotVelTop());
            w = Math.toRadians(config.rotVelTop());
        }
        return new DriveLimits(v, w);
    }

    private Duration keepAliveFor(ConfigPac config) {
        Duration k = settings.keepAlive();
        if (config != null && config.watchdogMs() > 0 && k.toMillis() * 2 > config.watchdogMs()) {
            Duration safer = Duration.ofMillis(Math.max(50, config.watchdogMs() / 4));
            LOG.warn("{}: keep-alive {} ms is not well inside the robot's {} ms watchdog; using {} ms", linkName,
                    k.toMillis(), config.watchdogMs(), safer.toMillis());
            return safer;
        }
        return k;
    }

    /** The session in progress, or null. */
    public ArcosSession session() {
        return session;
    }

    /** Whether a session is fully open. */
    public boolean isOpen() {
        return session != null && session.phase() == ArcosSession.Phase.OPEN;
    }

    /** Whether {@link #systemActive} was called. */
    public boolean isSystemActive() {
        return systemActive;
    }

    public boolean isShuttingDown() {
        return shuttingDown;
    }

    public boolean motorsEnabled() {
        return motorsEnabled;
    }

    /** The limits in force (configured, narrowed by the robot's CONFIGpac). */
    public DriveLimits effectiveLimits() {
        return effectiveLimits;
    }

    /** The last CONFIGpac received, or null. */
    public ConfigPac lastConfig() {
        return lastConfig;
    }

    /** The current world pose. */
    public Pose2D pose() {
        return odometry.pose();
    }

    /** The motion policy of the open session, or null. */
    public MotionCommander commander() {
        return commander;
    }

    /** Sessions started (links opened). */
    public long sessions() {
        return sessions;
    }

    /** Sessions that completed the handshake. */
    public long sessionsOpened() {
        return sessionsOpened;
    }

    public long packets() {
        return finishedPackets + (session == null ? 0 : session.packets());
    }

    public long badChecksums() {
        return finishedBadChecksums + (session == null ? 0 : session.badChecksums());
    }

    public long junkBytes() {
        return finishedJunkBytes + (session == null ? 0 : session.junkBytes());
    }

    public long unknownPackets() {
        return finishedUnknownPackets + (session == null ? 0 : session.unknownPackets());
    }

    /** Times a non-zero task command timed out and the robot was stopped. */
    public long commandTimeouts() {
        return commandTimeouts;
    }

    /** Clock time of the last SIP, or {@link Long#MIN_VALUE}. */
    /** Time for {@code bytes} to cross a serial line at {@code baud} (10 bits a byte: 8N1). */
    static long wireNanos(int bytes, int baud) {
        return baud <= 0 ? 0 : bytes * 10L * 1_000_000_000L / baud;
    }

    public long lastSipNanos() {
        return lastSipNanos;
    }
}
