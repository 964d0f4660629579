package edu.robotics.app;

import edu.robotics.app.arcos.ArcosCommand;
import edu.robotics.app.detect.DetectCommand;
import edu.robotics.app.lms200.Lms200Command;
import edu.robotics.app.space.BrokerCommand;
import edu.robotics.app.space.SpaceCommand;
import edu.robotics.bench.BenchCommand;
import java.util.Optional;
import picocli.CommandLine;

/**
 * Entry point of {@code robot.jar}: {@code java -jar robot.jar CONFIG} runs a system, {@code --check}
 * validates a configuration, and subcommands expose the tools (decoders, detector, benchmarks,
 * module injection client).
 */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        System.exit(run(args));
    }

    /** Runs the command line and returns the exit code (0 ok, 1 failure, 2 invalid input). */
    public static int run(String... args) {
        CommandLine cli = commandLine();
        return cli.execute(args);
    }

    /** The command tree, with every tool registered as a subcommand. */
    public static CommandLine commandLine() {
        CommandLine cli = new CommandLine(new RunCommand());
        cli.addSubcommand("bench", new BenchCommand());
        cli.addSubcommand("detect", new DetectCommand());
        cli.addSubcommand("arcos", new ArcosCommand());
        cli.addSubcommand("lms200", new Lms200Command());
        cli.addSubcommand("space", new SpaceCommand());
        cli.addSubcommand("broker", new BrokerCommand());
        InjectionClientCommands.register(cli);
        cli.setExitCodeExceptionMapper(e -> 1);
        cli.setParameterExceptionHandler((ex, a) -> {
            CommandLine c = ex.getCommandLine();
            c.getErr().println(ex.getMessage());
            c.usage(c.getErr());
            return 2;
        });
        return cli;
    }

    /** The version from the jar manifest, or "development build". */
    public static String version() {
        return Optional.ofNullable(Main.class.getPackage().getImplementationVersion()).orElse("development build");
    }

    /** Supplies {@code --version} text. */
    public static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {"robot " + version() + " (Java " + System.getProperty("java.version") + ")"};
        }
    }
}
