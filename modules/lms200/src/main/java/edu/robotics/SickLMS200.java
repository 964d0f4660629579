package edu.robotics;

import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.data.DeviceBytes;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.io.ByteLinks;
import edu.robotics.io.driver.DriverLog;
import edu.robotics.io.driver.DriverLoop;
import edu.robotics.io.driver.DriverSensor;
import edu.robotics.io.driver.PortParameters;
import edu.robotics.io.driver.SensorHandover;
import edu.robotics.lms200.BaudRate;
import edu.robotics.lms200.DriverState;
import edu.robotics.lms200.Lms200Commands;
import edu.robotics.lms200.Lms200Driver;
import edu.robotics.lms200.Lms200Health;
import edu.robotics.lms200.Lms200Settings;
import edu.robotics.lms200.MeasuredValues;
import edu.robotics.lms200.MeasuringMode;
import edu.robotics.lms200.ScanConverter;
import edu.robotics.lms200.ScanVariant;
import java.time.Duration;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

/**
 * The SICK LMS200 laser as a passive sensor: the shared driver loop ({@link DriverLoop}, on a
 * framework worker) runs the sans-IO driver ({@link Lms200Driver}) on the configured port, and every
 * scan it decodes is posted as {@link LaserRangeScanData} under {@code laser/scan}, with link
 * statistics as {@link DeviceHealth} under {@code health/lms200}.
 *
 * <p>A scanner that is absent or silent at start-up does not stop the system: configure() checks
 * only the parameters (a malformed port string fails there, naming the parameter), and the driver
 * keeps looking for the device in the background with back-off, reporting what it tries in the
 * health post and the log. The same happens when the device is lost later. Scans older than the
 * newest one are dropped if {@link #sense()} falls behind: fresh data over completeness.
 */
public final class SickLMS200 extends DriverSensor {
    /** The device name used for the health key and the worker thread. */
    public static final String DEVICE = "lms200";

    static final String PORT = "lms200.port";
    static final String BAUD = "lms200.baud";
    static final String VARIANT = "lms200.variant";
    static final String ADDRESS = "lms200.address";
    static final String UPSIDE_DOWN = "lms200.upside_down";
    static final String FRAME_ID = "lms200.frame_id";
    static final String MEASURING_MODE = "lms200.measuring_mode";
    static final String PASSWORD = "lms200.password";
    static final String STATUS_INTERVAL = "lms200.status_interval_s";
    static final String HEALTH_PERIOD = "lms200.health_period_s";
    static final String POST_RAW = "lms200.post_raw";
    /** Where the bytes read from the scanner are posted (for the flight recorder and raw replay). */
    static final edu.robotics.framework.Key<DeviceBytes> RAW = DeviceBytes.key(DEVICE);

    private static final List<String> MODES = List.of("keep", "8m", "16m", "32m");
    /** How long deactivate() and close() each wait for the close sequence. */
    private static final Duration CLOSE_WAIT = Duration.ofMillis(250);
    /** The hard limit on the close sequence (stop the stream, back to 9600 Bd). */
    private static final Duration CLOSE_LIMIT = Duration.ofSeconds(3);
    /** TL asks for at least 55 us between host bytes, and a UART sends them back to back (spec §18, §23.4). */
    private static final int PACED_FROM_BAUD = 500_000;
    private static final Duration FAST_BAUD_BYTE_PAUSE = Duration.ofNanos(75_000);

    private String port;
    private SensorHandover<LaserRangeScanData> handover;
    private ScanConverter converter;
    /** The driver of the loop's current run; confined to the loop thread. */
    private Lms200Driver driver;

    /** The module as the configuration file creates it: real serial ports and sockets. */
    public SickLMS200() {
        this(ByteLinks.system());
    }

    /** With another way of opening links (tests). */
    public SickLMS200(ByteLinks.Opener opener) {
        super(opener);
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        p.requiredString(PORT, "where the LMS200 is: a serial device (/dev/ttyUSB0, /dev/pts/N, a symlink to a pty)"
                + " or tcp://host:port (serial-to-TCP bridge, emulator)").check(PORT, PortParameters.SYNTAX);
        p.choice(BAUD, "38400", List.of("9600", "19200", "38400", "500000"),
                "serial rate to run at, Bd (the scanner is found at any rate and switched; 500000 needs RS-422 and an"
                        + " adapter that really does 500 kBd); on tcp:// only used to estimate wire time");
        p.choice(VARIANT, "180/0.5", Arrays.stream(ScanVariant.values()).map(ScanVariant::label).toList(),
                "scanning angle / angular resolution, degrees (set at every start)");
        p.integer(ADDRESS, 0, 0, 127, "LMS address; 0 = broadcast, answered by whichever single scanner is on the line");
        p.bool(UPSIDE_DOWN, false, "scanner mounted upside down: mirrors the scan so angles stay counter-clockwise"
                + " seen from above");
        p.string(FRAME_ID, "laser", "name of the coordinate frame the scans are in (x forward, y left)");
        p.choice(MEASURING_MODE, "keep", MODES, "distance range to configure: keep the scanner's own, 8m (mode 00h,"
                + " with dazzle flag), 16m (04h) or 32m (06h); written to EEPROM only when it differs");
        p.string(PASSWORD, Lms200Commands.DEFAULT_PASSWORD, "installation password (8 characters of [0-9A-Za-z_]),"
                + " needed only when the configuration must be written");
        p.real(STATUS_INTERVAL, 0, 0, 3600, "seconds between status polls while streaming (each costs one scan below"
                + " 500 kBd); 0 = never");
        p.real(HEALTH_PERIOD, 1, 0.1, 60, "seconds between health posts while nothing changes");
        p.bool(POST_RAW, true, "post the bytes read from the scanner under lms200/raw, so a flight recording can be"
                + " replayed through the telegram parser");
    }

    @Override
    public void configure(ModuleContext ctx) {
        Parameters p = ctx.parameters();
        port = p.string(PORT);
        PortParameters.parse(p, PORT, port); // a malformed port fails here, named, not at the first open
        BaudRate baud = BaudRate.of(Integer.parseInt(p.string(BAUD))).orElseThrow();
        ScanVariant variant = ScanVariant.ofLabel(p.string(VARIANT)).orElseThrow();
        String password = p.string(PASSWORD);
        if (!password.matches("[0-9A-Za-z_]{8}")) {
            throw new IllegalArgumentException(PASSWORD + " (" + p.origin(PASSWORD)
                    + "): the LMS password is exactly 8 characters from [0-9A-Za-z_]");
        }
        Optional<MeasuringMode> mode = switch (p.string(MEASURING_MODE)) {
            case "8m" -> Optional.of(MeasuringMode.MODE_00);
            case "16m" -> Optional.of(MeasuringMode.MODE_04);
            case "32m" -> Optional.of(MeasuringMode.MODE_06);
            default -> Optional.empty();
        };
        Lms200Settings settings = Lms200Settings.defaults()
                .withBaud(baud)
                .withVariant(variant)
                .withAddress((int) p.integer(ADDRESS))
                .withMeasuringMode(mode)
                .withPassword(password)
                .withStatusInterval(seconds(p.real(STATUS_INTERVAL)));
        converter = new ScanConverter(p.string(FRAME_ID), p.bool(UPSIDE_DOWN));
        handover = SensorHandover.newestWins(ctx, LaserRangeScanData.KEY);
        DriverLoop loop = DriverLoop.builder(DEVICE, ctx.clock(), ctx.logger()).link(port, opener())
                .closeLimit(CLOSE_LIMIT).pacedWrites(PACED_FROM_BAUD, FAST_BAUD_BYTE_PAUSE)
                .postRawBytes(p.bool(POST_RAW) ? ctx.space() : null)
                .health(seconds(p.real(HEALTH_PERIOD)),
                        now -> handover.offerHealth(toDeviceHealth(driver.health())))
                .build(link -> driver = new Lms200Driver(settings, link, new Session(ctx)));
        drive(ctx, DEVICE + " " + port, loop, handover);
    }

    private static Duration seconds(double s) {
        return Duration.ofNanos(Math.round(s * 1e9));
    }

    /** The framework's health record for a driver snapshot. */
    static DeviceHealth toDeviceHealth(Lms200Health h) {
        return new DeviceHealth(DEVICE, h.connected(), h.state().label() + ": " + h.detail(), h.frames(),
                h.badChecksums(), h.junkBytes(), h.reconnects(), h.lastFrameNanos());
    }

    /**
     * Starts the close sequence (stop the stream, back to 9600 Bd; typically 150-600 ms) and waits a
     * little for it. The framework's shutdown budget is short, so the sequence may go on after this
     * returns: the worker finishes it, and an open link holds the JVM's exit off until it has (at
     * most 3 s, see {@code edu.robotics.io.OpenLinks}).
     */
    @Override
    public void deactivate() throws InterruptedException {
        if (loop() != null && !loop().requestClose() && !loop().awaitFinished(CLOSE_WAIT)) {
            context().logger().debug("LMS200 close sequence continues in the background");
        }
    }

    @Override
    public void close() throws InterruptedException {
        if (loop() != null) {
            loop().stop(CLOSE_WAIT, Duration.ofMillis(100));
        }
    }

    /**
     * What the driver reports during one run of the loop: its scans, converted and numbered, go to
     * {@code sense()}, its messages to the log. Runs on the loop's thread.
     */
    private final class Session extends DriverLog implements Lms200Driver.Listener {
        private long scanCounter;

        Session(ModuleContext ctx) {
            super(ctx.logger(), "LMS200 on " + port, loop());
        }

        @Override
        public void scan(MeasuredValues values, long frameEndNanos, int frameBytes, int wireBaud) {
            handover.offer(converter.convert(values, frameEndNanos, frameBytes, wireBaud, scanCounter++));
        }

        @Override
        public void stateChanged(DriverState state, String detail) {
            stateChanged(state.label(), detail, state == DriverState.STREAMING || state == DriverState.CLOSED);
        }
    }
}
