package edu.robotics.arcos;

import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.motion.DriveLimits;
import edu.robotics.io.PortSpec;
import edu.robotics.io.driver.PortParameters;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.OptionalDouble;
import java.util.OptionalInt;

/**
 * The {@code p3at.*} parameters shared by every module that uses the base ({@code P3ATSonar},
 * {@code P3ATBump}), declared once here, and their validated values. Immutable.
 *
 * @param ports             links to try in order (the configured one, or the ARIA convention)
 * @param baud              serial baud rate
 * @param connectTimeout    how long start-up waits for the first connection (zero: do not wait)
 * @param loopStall         control-loop silence after which keep-alives stop
 * @param reconnectMax      longest back-off between reconnection attempts
 * @param driver            the driver's motion and safety settings
 */
public record P3atConfig(List<PortSpec> ports, int baud, Duration connectTimeout, Duration loopStall,
                         Duration reconnectMax, DriverSettings driver) {

    /** MobileSim / AMRISim's port for the first simulated robot. */
    public static final String SIMULATOR_PORT = "tcp://localhost:8101";
    static final List<String> BUMPSTALL_CHOICES = List.of("robot", "none", "front", "rear", "both");

    public P3atConfig {
        ports = List.copyOf(ports);
    }

    /** The serial device ARIA tries when none is given. */
    public static String defaultSerialDevice() {
        String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
        if (os.startsWith("windows")) {
            return "COM1";
        }
        return os.contains("mac") ? "/dev/tty.usbserial" : "/dev/ttyS0";
    }

    /** Declares every {@code p3at.*} parameter (call from each module's {@code declareParameters}). */
    public static void declare(ParameterDeclarations d) {
        d.string("p3at.port", null, "the robot's link: tcp://host:port or a serial device; unset: try "
                        + SIMULATOR_PORT + " (simulator) first, then p3at.serial_device")
                .check("p3at.port", PortParameters.SYNTAX)
                .string("p3at.serial_device", defaultSerialDevice(),
                        "serial device tried after the simulator port when p3at.port is unset")
                .check("p3at.serial_device", PortParameters.SYNTAX)
                .integer("p3at.baud", 9600, 300, 921_600, "serial baud rate, Bd (ARCOS starts at 9600)")
                .real("p3at.connect_timeout_s", 10, 0, 600,
                        "how long start-up waits for the robot to answer, s (0: connect in the background)")
                .realAbove("p3at.max_vel_mm_s", 500, 0, 1200, "translational speed limit, mm/s")
                .realAbove("p3at.max_rot_deg_s", 100, 0, 300, "rotational speed limit, deg/s")
                .optionalReal("p3at.accel_mm_s2", 1, 5000,
                        "translational acceleration sent as SETA, mm/s^2 (unset: the robot's FLASH value)")
                .optionalReal("p3at.decel_mm_s2", 1, 5000,
                        "translational deceleration sent as SETA -n, mm/s^2 (unset: the robot's FLASH value)")
                .optionalReal("p3at.rot_accel_deg_s2", 1, 1000,
                        "rotational acceleration sent as SETRA, deg/s^2 (unset: the robot's FLASH value)")
                .optionalReal("p3at.rot_decel_deg_s2", 1, 1000,
                        "rotational deceleration sent as SETRA -n, deg/s^2 (unset: the robot's FLASH value)")
                .real("p3at.command_timeout_s", 1.0, 0.05, 60,
                        "the robot is stopped when no task has commanded it for this long, s")
                .integer("p3at.keepalive_ms", 500, 50, 1500,
                        "period of command refresh or PULSE while the control loop runs, ms (robot watchdog: 2000)")
                .integer("p3at.loop_stall_ms", 500, 50, 10_000,
                        "control-loop silence after which keep-alives stop so the robot's watchdog halts it, ms")
                .real("p3at.sip_timeout_s", 2.0, 0.3, 60,
                        "the connection counts as lost when no status packet arrives for this long, s")
                .bool("p3at.sonar", true, "switch the sonar on after connecting")
                .bool("p3at.post_raw", true, "post the bytes read from the robot under p3at/raw, so a flight"
                        + " recording can be replayed through the packet parser")
                .integer("p3at.bumper_segments", 5, 0, 7, "bumper segments per ring (front and rear), count")
                .choice("p3at.bumpstall", "robot", BUMPSTALL_CHOICES,
                        "stall the motors on bumper contact: robot (FLASH default), none, front, rear or both")
                .real("p3at.reconnect_max_s", 5, 0.1, 300, "longest back-off between reconnection attempts, s");
    }

    /**
     * Reads and checks the values.
     *
     * @throws IllegalArgumentException naming the parameter and where it was set
     */
    public static P3atConfig from(Parameters p) {
        List<PortSpec> ports;
        var port = p.optionalString("p3at.port").filter(s -> !s.isBlank());
        if (port.isPresent()) {
            ports = List.of(PortParameters.parse(p, "p3at.port", port.get()));
        } else {
            ports = List.of(PortSpec.parse(SIMULATOR_PORT),
                    PortParameters.parse(p, "p3at.serial_device"));
        }
        DriveLimits limits = new DriveLimits(p.real("p3at.max_vel_mm_s"), Math.toRadians(p.real("p3at.max_rot_deg_s")));
        int bump = BUMPSTALL_CHOICES.indexOf(p.string("p3at.bumpstall")) - 1;
        DriverSettings driver = DriverSettings.defaults().withLimits(limits)
                .withKeepAlive(Duration.ofMillis(p.integer("p3at.keepalive_ms")))
                .withCommandTimeout(seconds(p.real("p3at.command_timeout_s")))
                .withAccelerations(whole(p.optionalReal("p3at.accel_mm_s2")), whole(p.optionalReal("p3at.decel_mm_s2")),
                        whole(p.optionalReal("p3at.rot_accel_deg_s2")), whole(p.optionalReal("p3at.rot_decel_deg_s2")))
                .withBumpStall(bump < 0 ? OptionalInt.empty() : OptionalInt.of(bump))
                .withSipTimeout(seconds(p.real("p3at.sip_timeout_s")))
                .withSonar(p.bool("p3at.sonar"))
                .withBumperSegments((int) p.integer("p3at.bumper_segments"));
        if (driver.keepAlive().compareTo(driver.sipTimeout()) >= 0) {
            throw new IllegalArgumentException("p3at.keepalive_ms (" + p.origin("p3at.keepalive_ms")
                    + ") must be shorter than p3at.sip_timeout_s (" + p.origin("p3at.sip_timeout_s") + ")");
        }
        return new P3atConfig(ports, (int) p.integer("p3at.baud"), seconds(p.real("p3at.connect_timeout_s")),
                Duration.ofMillis(p.integer("p3at.loop_stall_ms")), seconds(p.real("p3at.reconnect_max_s")), driver);
    }


    private static Duration seconds(double s) {
        return Duration.ofNanos(Math.round(s * 1e9));
    }

    private static OptionalInt whole(OptionalDouble d) {
        return d.isPresent() ? OptionalInt.of((int) Math.round(d.getAsDouble())) : OptionalInt.empty();
    }
}
