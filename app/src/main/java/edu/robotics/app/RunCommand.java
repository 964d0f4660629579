package edu.robotics.app;

import ch.qos.logback.classic.Level;
import edu.robotics.framework.runtime.ModuleSpec;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.StartupException;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.SystemPlan;
import edu.robotics.framework.runtime.config.ConfigError;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.config.InvalidConfigurationException;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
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
        exitCodeList = {"0:success (or valid configuration with --check)", "1:start-up or run-time failure",
                "2:invalid configuration or command line"})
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

    @Option(names = "--log-level", paramLabel = "LEVEL", defaultValue = "INFO",
            description = "log level: ERROR, WARN, INFO, DEBUG or TRACE (default: ${DEFAULT-VALUE})")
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
        setLogLevel(logLevel);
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
        RobotSystem system = new RobotSystem(plan, new ThreadScheduler());
        system.installShutdownHook();
        try {
            system.start();
        } catch (StartupException e) {
            err.println("robot: " + e.getMessage());
            err.flush();
            return 1;
        }
        if (duration != null) {
            if (!system.awaitStop(Duration.ofMillis(Math.round(duration * 1000)))) {
                system.stop();
            }
        } else {
            system.awaitStop(Duration.ofDays(36500));
        }
        return 0;
    }

    private static void setLogLevel(String level) {
        if (LoggerFactory.getILoggerFactory() instanceof ch.qos.logback.classic.LoggerContext ctx) {
            ctx.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME).setLevel(Level.toLevel(level, Level.INFO));
        }
    }
}
