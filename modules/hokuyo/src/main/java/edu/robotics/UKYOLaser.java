package edu.robotics;

import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.hokuyo.DriverState;
import edu.robotics.hokuyo.HokuyoDriver;
import edu.robotics.hokuyo.HokuyoHealth;
import edu.robotics.hokuyo.HokuyoScan;
import edu.robotics.hokuyo.HokuyoSettings;
import edu.robotics.hokuyo.ScanCommand;
import edu.robotics.hokuyo.ScanConverter;
import edu.robotics.io.ByteLinks;
import edu.robotics.io.driver.DriverLog;
import edu.robotics.io.driver.DriverLoop;
import edu.robotics.io.driver.DriverSensor;
import edu.robotics.io.driver.PortParameters;
import edu.robotics.io.driver.SensorHandover;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.OptionalInt;

/**
 * The Hokuyo URG laser (URG-04LX class, SCIP 2.0; the UTM-30LX works too) as a passive sensor, the
 * {@code ISensor=edu.robotics.UKYOLaser} of the paper's example configuration. The shared driver loop
 * ({@link DriverLoop}, on a framework worker) runs the sans-IO driver ({@link HokuyoDriver}) on
 * {@code hokuyo.port}, and every scan it
 * decodes is posted as {@link LaserRangeScanData} under {@code laser/scan} (configurable), exactly as
 * the LMS200 sensor posts, so ObjectSensor works on either laser; link statistics go to
 * {@link DeviceHealth} under {@code health/hokuyo}.
 *
 * <p>A scanner that is absent at start-up does not stop the system: configure() checks only the
 * parameters, and the driver keeps looking for the device in the background with back-off, reporting
 * what it tries in the health post and the log; the same when the device is lost later. The laser is
 * switched off (QT) when the module is deactivated. If {@link #sense()} falls behind, only the newest
 * scan is posted: fresh data over completeness.
 */
public final class UKYOLaser extends DriverSensor {
    /** The device name used for the health key and the worker thread. */
    public static final String DEVICE = "hokuyo";

    static final String PORT = "hokuyo.port";
    static final String BAUD = "hokuyo.baud";
    static final String ACQUISITION = "hokuyo.acquisition";
    static final String START_STEP = "hokuyo.start_step";
    static final String END_STEP = "hokuyo.end_step";
    static final String CLUSTER = "hokuyo.cluster";
    static final String SKIP = "hokuyo.skip";
    static final String FRAME_ID = "hokuyo.frame_id";
    static final String UPSIDE_DOWN = "hokuyo.upside_down";
    static final String SCAN_KEY = "hokuyo.scan_key";
    static final String LATENCY = "hokuyo.latency_ms";
    static final String MAX_BAD_SCANS = "hokuyo.max_bad_scans";
    static final String RECONNECT_MAX = "hokuyo.reconnect_max_s";
    static final String HEALTH_PERIOD = "hokuyo.health_period_s";

    /** Where a URG on USB appears on Linux when it is the only ACM device. */
    static final String DEFAULT_PORT = "/dev/ttyACM0";
    static final String USB = "usb";

    /** The driver's own close sequence takes at most about 3 s (QT, drain); this is the hard stop. */
    private static final Duration CLOSE_LIMIT = Duration.ofSeconds(4);

    private String port;
    private SensorHandover<LaserRangeScanData> handover;
    private ScanConverter converter;
    /** The driver of the loop's current run; confined to the loop thread. */
    private HokuyoDriver driver;

    /** The module as the configuration file creates it: real serial ports and sockets. */
    public UKYOLaser() {
        this(ByteLinks.system());
    }

    /** With another way of opening links (tests). */
    public UKYOLaser(ByteLinks.Opener opener) {
        super(opener);
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        List<String> rates = new ArrayList<>();
        rates.add(USB);
        HokuyoSettings.SERIAL_RATES.forEach(r -> rates.add(Integer.toString(r)));
        p.string(PORT, DEFAULT_PORT, "where the URG is: a serial device (/dev/ttyACM0; better a stable name such as"
                + " /dev/serial/by-id/usb-Hokuyo_...) or tcp://host:port (serial-to-TCP bridge, emulator)")
                .check(PORT, PortParameters.SYNTAX);
        p.choice(BAUD, USB, rates, "usb for a URG on USB (the ACM port ignores bit rates), else the RS-232C bit rate"
                + " to run at, bit/s (the sensor is found at any rate and switched with SS)");
        p.choice(ACQUISITION, "md", List.of("md", "ms", "gd", "gs"), "md streams 3-character distances (full range),"
                + " ms streams 2-character ones (4094 mm at most, half the bytes), gd/gs poll single scans");
        p.optionalInteger(START_STEP, 0, 9999, "first step to measure, sensor steps (URG-04LX: 44..725, front 384);"
                + " default the sensor's first usable step");
        p.optionalInteger(END_STEP, 0, 9999, "last step to measure, sensor steps; default the sensor's last usable step");
        p.integer(CLUSTER, 1, 1, 99, "adjacent steps merged into one reading (the sensor keeps the nearest), steps");
        p.integer(SKIP, 0, 0, 9, "scans skipped between two delivered scans (SCIP scan interval), scans");
        p.string(FRAME_ID, "laser", "name of the coordinate frame the scans are in (x forward, y left)");
        p.bool(UPSIDE_DOWN, false, "scanner mounted upside down: mirrors the scan so angles stay counter-clockwise"
                + " seen from above");
        p.string(SCAN_KEY, LaserRangeScanData.KEY.name(), "collaboration-space key the scans are posted under");
        p.real(LATENCY, 0, 0, 100, "sensor delay between measuring the last requested step and sending the scan, ms"
                + " (subtracted from the acquisition time estimate; not documented by Hokuyo)");
        p.integer(MAX_BAD_SCANS, 4, 0, 1000, "corrupt scans in a row tolerated before the sensor is reset, scans");
        p.real(RECONNECT_MAX, 8, 1, 300, "longest wait between attempts to find a missing sensor, seconds");
        p.real(HEALTH_PERIOD, 1, 0.1, 60, "seconds between health posts while nothing changes");
    }

    @Override
    public void configure(ModuleContext ctx) {
        Parameters p = ctx.parameters();
        port = p.string(PORT);
        PortParameters.parse(p, PORT, port); // a malformed port fails here, named, not at the first open
        OptionalInt start = optional(p, START_STEP);
        OptionalInt end = optional(p, END_STEP);
        if (start.isPresent() && end.isPresent() && start.getAsInt() > end.getAsInt()) {
            throw new IllegalArgumentException(START_STEP + "=" + start.getAsInt() + " (" + p.origin(START_STEP)
                    + ") is after " + END_STEP + "=" + end.getAsInt() + " (" + p.origin(END_STEP)
                    + "): the first step must not come after the last");
        }
        String keyName = p.string(SCAN_KEY).trim();
        if (keyName.isEmpty()) {
            throw new IllegalArgumentException(SCAN_KEY + " (" + p.origin(SCAN_KEY) + ") is empty: give a key such as "
                    + LaserRangeScanData.KEY.name());
        }
        Key<LaserRangeScanData> scanKey = Key.of(keyName, LaserRangeScanData.class);
        String baud = p.string(BAUD);
        HokuyoSettings settings = HokuyoSettings.defaults()
                .withAcquisition(ScanCommand.ofCode(p.string(ACQUISITION).toUpperCase(Locale.ROOT)).orElseThrow())
                .withSteps(start, end)
                .withCluster((int) p.integer(CLUSTER))
                .withInterval((int) p.integer(SKIP))
                .withSerialBaud(baud.equals(USB) ? 0 : Integer.parseInt(baud))
                .withLatency(Duration.ofNanos(Math.round(p.real(LATENCY) * 1e6)))
                .withMaxBadScans((int) p.integer(MAX_BAD_SCANS))
                .withReconnect(Duration.ofSeconds(1), seconds(p.real(RECONNECT_MAX)));
        converter = new ScanConverter(p.string(FRAME_ID), p.bool(UPSIDE_DOWN));
        handover = SensorHandover.newestWins(ctx, scanKey);
        DriverLoop loop = DriverLoop.builder(DEVICE, ctx.clock(), ctx.logger()).link(port, opener())
                .closeLimit(CLOSE_LIMIT).health(seconds(p.real(HEALTH_PERIOD)),
                        now -> handover.offerHealth(toDeviceHealth(driver.health())))
                .build(link -> driver = new HokuyoDriver(settings, link, new Session(ctx)));
        drive(ctx, DEVICE + " " + port, loop, handover);
    }

    private static OptionalInt optional(Parameters p, String key) {
        return p.optionalInteger(key).isPresent() ? OptionalInt.of((int) p.optionalInteger(key).getAsLong())
                : OptionalInt.empty();
    }

    private static Duration seconds(double s) {
        return Duration.ofNanos(Math.round(s * 1e9));
    }

    /** The framework's health record for a driver snapshot. */
    static DeviceHealth toDeviceHealth(HokuyoHealth h) {
        StringBuilder state = new StringBuilder(h.state().label()).append(": ").append(h.detail());
        if (h.badScans() > 0 || h.missedScans() > 0 || h.resets() > 0) {
            state.append(" (").append(h.badScans()).append(" bad scans, ").append(h.missedScans())
                    .append(" missed, ").append(h.resets()).append(" resets)");
        }
        return new DeviceHealth(DEVICE, h.connected(), state.toString(), h.messages(), h.badChecksums(),
                h.junkBytes(), h.reconnects(), h.lastMessageNanos());
    }

    /** Switches the laser off (QT) and waits for the sensor's reply, at most 5 s. */
    @Override
    public void deactivate() throws InterruptedException {
        if (loop() != null && !loop().stop(Duration.ofSeconds(5), Duration.ofSeconds(1))) {
            context().logger().warn("Hokuyo driver did not finish its close sequence in 5 s");
        }
    }

    @Override
    public void close() throws InterruptedException {
        if (loop() != null) {
            loop().stop(Duration.ZERO, Duration.ofSeconds(5));
        }
    }

    /**
     * What the driver reports during one run of the loop: its scans, converted and numbered, go to
     * {@code sense()}, its messages to the log. Runs on the loop's thread.
     */
    private final class Session extends DriverLog implements HokuyoDriver.Listener {
        private long scanCounter;

        Session(ModuleContext ctx) {
            super(ctx.logger(), "Hokuyo on " + port, loop());
        }

        @Override
        public void scan(HokuyoScan scan) {
            handover.offer(converter.convert(scan, scanCounter++));
        }

        @Override
        public void stateChanged(DriverState state, String detail) {
            stateChanged(state.label(), detail,
                    state == DriverState.ACQUIRING || state == DriverState.CLOSED || state == DriverState.REFUSED);
        }
    }
}
