package edu.robotics.app;

import ch.qos.logback.classic.Level;
import edu.robotics.framework.ExitActions;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.StartupException;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.SystemPlan;
import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import edu.robotics.recording.ChannelCatalogue;
import edu.robotics.recording.FlightRecorder;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.StringJoiner;
import java.util.concurrent.Callable;
import org.slf4j.LoggerFactory;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code java -jar robot.jar CONFIG}: validates the configuration, then runs the system until SIGINT/SIGTERM. */
@Command(name = "robot", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
        description = "Runs a robot control system defined by a configuration file (Type=ClassName lines and"
                + " name.key=value parameters). Stop it with Ctrl-C or SIGTERM: motors stop first.",
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:success (or valid configuration with --check), also after --duration",
                "1:start-up or run-time failure (also: stopped after an internal error, motors first)",
                "2:invalid configuration or command line",
                "130:stopped by SIGINT (Ctrl-C), 143:stopped by SIGTERM (128 + the signal, the JVM's convention)"})
public final class RunCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "CONFIG", description = "the configuration file")
    Path config;

    @Option(names = "--check", description = "validate CONFIG and exit: 0 when valid, 2 when not; starts nothing")
    boolean check;

    @Option(names = "--duration", paramLabel = "SECONDS",
            description = "stop by itself after this many seconds (default: run until stopped)")
    Double duration;

    @Option(names = "--record", paramLabel = "FILE.mcap",
            description = "record every post to the space (scans, poses, objects, tasks, health) into this MCAP file;"
                    + " the file is finished on shutdown, also on SIGINT/SIGTERM")
    Path record;

    @Option(names = "--record-laser-mount", paramLabel = "X_MM,Y_MM,HEADING_DEG", defaultValue = "160,0,0",
            description = "laser position on the robot for the recorded base_link->laser transform"
                    + " (default: ${DEFAULT-VALUE}, the P3AT mounting)")
    String laserMount;

    @Option(names = "--record-format", paramLabel = "FORMAT", defaultValue = "foxglove",
            description = "message family of the recording: foxglove (Foxglove schemas; opens in Foxglove and"
                    + " Lichtblick) or ros2 (sensor_msgs/LaserScan, tf2_msgs/TFMessage, geometry_msgs/PoseStamped,"
                    + " visualization_msgs/MarkerArray in CDR, profile ros2: rosbag2 and the rosbags library open it)"
                    + " (default: ${DEFAULT-VALUE})")
    String recordFormat;

    @Option(names = "--record-encoding", paramLabel = "ENCODING", defaultValue = "protobuf",
            description = "encoding of the foxglove format: protobuf (the Foxglove SDK's default, 1.6 times as fast;"
                    + " readings without a distance as NaN/Inf, which the 3D panel does not draw) or json (readable"
                    + " anywhere, a tenth smaller, exact reading states, but invalid readings are drawn at the sensor)"
                    + " (default: ${DEFAULT-VALUE})")
    String recordEncoding;

    @Option(names = "--live", paramLabel = "PORT",
            description = "serve the running robot to Foxglove or Lichtblick (Foxglove WebSocket protocol) on this"
                    + " port, 0 for any free one; overrides live.port=. Changes (services, parameters) need the"
                    + " injection token (injection.token_file). See docs/live.md")
    Integer live;

    @Option(names = "--log-level", paramLabel = "LEVEL",
            description = "log level: ERROR, WARN, INFO, DEBUG or TRACE (default: INFO, from logback.xml)")
    String logLevel;

    @Override
    public Integer call() throws Exception {
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter out = spec.commandLine().getOut();
        if (config == null) {
            err.println("robot: name a configuration file, e.g. java -jar robot.jar config/robot.conf");
            spec.commandLine().usage(err);
            return 2;
        }
        if (logLevel != null) {
            setLogLevel(logLevel);
        }
        SystemPlan plan;
        try {
            plan = new SystemAssembler(RunCommand.class.getClassLoader()).assemble(ConfigFile.read(config));
        } catch (InvalidConfigurationException e) {
            for (ConfigError error : e.errors()) {
                err.println(error);
            }
            err.println(config + ": " + e.errors().size() + (e.errors().size() == 1 ? " error" : " errors")
                    + "; nothing was started");
            err.flush();
            return 2;
        }
        if (check) {
            StringJoiner names = new StringJoiner(", ");
            for (ModuleSpec m : plan.modules()) {
                names.add(m.type().configName() + " " + m.name());
            }
            out.println(config + ": OK (" + plan.modules().size() + " modules: " + names + ")");
            out.flush();
            plan.finder().close();
            return 0;
        }
        Pose2D mount;
        try {
            mount = parseMount(laserMount);
        } catch (IllegalArgumentException e) {
            err.println("robot: --record-laser-mount: " + e.getMessage());
            err.flush();
            return 2;
        }
        ChannelCatalogue.Settings channels;
        try {
            channels = channelSettings(recordFormat, recordEncoding, mount);
        } catch (IllegalArgumentException e) {
            err.println("robot: " + e.getMessage());
            err.flush();
            return 2;
        }
        if (live != null && (live < 0 || live > 65535)) {
            err.println("robot: --live " + live + ": expected a port in [0, 65535]");
            err.flush();
            return 2;
        }
        RobotSystem system = new RobotSystem(plan, new ThreadScheduler());
        system.installShutdownHook();
        RecorderShutdown recorder = null;
        if (record != null) {
            // The runtime's one hook runs the exit actions after RobotSystem.stop() (motors stop, the last posts
            // are made), so the recorder writes what is queued and finishes the file only then.
            recorder = new RecorderShutdown(system);
            recorder.exit = ExitActions.register("finish the recording " + record, recorder);
        }
        if (recorder != null) {
            // recording starts before the modules do, so the file also holds what start-up posted
            try {
                recorder.start(FlightRecorder.start(system.space(), system.scheduler().clock(), record,
                        recorderOptions(channels)));
            } catch (IOException e) {
                err.println("robot: cannot record to " + record + ": " + e.getMessage());
                err.flush();
                recorder.removeHook();
                system.stop();
                return 1;
            }
            LoggerFactory.getLogger("robot.recorder").info("recording every post to {}", record);
        }
        LiveView liveView;
        try {
            // before the modules start: a port in use stops the run before anything moved
            liveView = LiveView.open(plan, system, channels, live, config.getFileName().toString()).orElse(null);
        } catch (IOException e) {
            err.println("robot: live server: " + e.getMessage());
            err.flush();
            if (recorder != null) {
                recorder.run();
                recorder.removeHook();
            }
            system.stop();
            return 1;
        }
        if (liveView != null) {
            out.println("robot: live view at " + liveView.url() + " (Foxglove or Lichtblick: Open connection ->"
                    + " Foxglove WebSocket)" + (liveView.acceptsChanges() ? "" : "; changes are off (no injection token)"));
            out.flush();
        }
        try {
            system.start();
        } catch (StartupException e) {
            err.println("robot: " + e.getMessage());
            err.flush();
            if (liveView != null) {
                liveView.close();
            }
            if (recorder != null) {
                recorder.run();
                recorder.removeHook();
            }
            return 1;
        }
        if (duration != null) {
            if (!system.awaitStop(Duration.ofMillis(Math.round(duration * 1000)))) {
                system.stop();
            }
        } else {
            system.awaitStop(Duration.ofDays(36500));
        }
        if (liveView != null) {
            system.stop();
            liveView.close();
        }
        if (recorder != null) {
            recorder.run();
            recorder.removeHook();
            if (recorder.failed) {
                return 1;
            }
        }
        if (system.frameworkFailure().isPresent()) {
            err.println("robot: stopped after an internal error (" + system.frameworkFailure().get() + "); the motors"
                    + " were stopped first");
            err.flush();
            return 1;
        }
        return 0;
    }

    private FlightRecorder.Options recorderOptions(ChannelCatalogue.Settings channels) throws IOException {
        Map<String, String> meta = new LinkedHashMap<>();
        meta.put("config", config.toString());
        meta.put("robot_version", Main.version());
        return FlightRecorder.Options.DEFAULT.withChannels(channels).withMetadata(meta)
                .withAttachment(config.getFileName().toString(), Files.readAllBytes(config));
    }

    /** The recorder's message format from {@code --record-format} and {@code --record-encoding}. */
    ChannelCatalogue.Settings channelSettings(String format, String encoding, Pose2D mount) {
        boolean explicitEncoding = spec.commandLine().getParseResult().hasMatchedOption("--record-encoding");
        ChannelCatalogue.Format f;
        ChannelCatalogue.Encoding e;
        try {
            f = ChannelCatalogue.Format.of(format);
        } catch (IllegalArgumentException ex) {
            throw new IllegalArgumentException("--record-format: expected foxglove or ros2, got '" + format + "'");
        }
        try {
            e = ChannelCatalogue.Encoding.of(encoding);
        } catch (IllegalArgumentException ex) {
            throw new IllegalArgumentException("--record-encoding: expected json or protobuf, got '" + encoding + "'");
        }
        if (f == ChannelCatalogue.Format.ROS2 && explicitEncoding) {
            throw new IllegalArgumentException("--record-encoding applies to --record-format foxglove; ros2 is CDR");
        }
        return ChannelCatalogue.Settings.DEFAULT.withFormat(f).withEncoding(e).withLaserMount(mount);
    }

    static Pose2D parseMount(String text) {
        String[] parts = text.split(",");
        if (parts.length != 3) {
            throw new IllegalArgumentException("expected X_MM,Y_MM,HEADING_DEG (e.g. 160,0,0), got '" + text + "'");
        }
        try {
            return new Pose2D(Double.parseDouble(parts[0].trim()), Double.parseDouble(parts[1].trim()),
                    Math.toRadians(Double.parseDouble(parts[2].trim())));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("expected three numbers X_MM,Y_MM,HEADING_DEG, got '" + text + "'");
        }
    }

    /** Stops the system, then finishes the recording: as an exit action at shutdown, or from the main thread. */
    private static final class RecorderShutdown implements Runnable {
        final RobotSystem system;
        ExitActions.Registration exit;
        private volatile FlightRecorder recorder;
        volatile boolean failed;

        RecorderShutdown(RobotSystem system) {
            this.system = system;
        }

        void start(FlightRecorder r) {
            recorder = r;
        }

        @Override
        public synchronized void run() {
            system.stop();
            try {
                system.awaitStop(Duration.ofSeconds(30)); // stop() returns at once if another thread is stopping
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            FlightRecorder r = recorder;
            if (r != null) {
                try {
                    r.close();
                } catch (IOException | RuntimeException e) {
                    failed = true;
                    LoggerFactory.getLogger("robot.recorder").error("recording {} failed: {}", r.file(), e.toString());
                }
            }
        }

        void removeHook() {
            // if the JVM is shutting down already the exit action may run too (harmless: both steps are idempotent)
            exit.close();
        }
    }

    private static void setLogLevel(String level) {
        if (LoggerFactory.getILoggerFactory() instanceof ch.qos.logback.classic.LoggerContext ctx) {
            ctx.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME).setLevel(Level.toLevel(level, Level.INFO));
        }
    }
}
