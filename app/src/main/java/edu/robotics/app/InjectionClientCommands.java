package edu.robotics.app;

import edu.robotics.framework.runtime.AbandonedModule;
import edu.robotics.framework.runtime.ModuleView;
import edu.robotics.framework.runtime.injection.InjectionClient;
import edu.robotics.framework.runtime.injection.ProtocolException;
import edu.robotics.framework.runtime.injection.SharedSecret;
import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * The client side of run-time module injection: {@code robot.jar modules | inject | replace | remove}
 * talk to a running system's injection server (docs/injection.md). Exit codes: 0 done, 1 the server
 * refused (its message is printed) or could not be reached, 2 the command line is wrong.
 */
public final class InjectionClientCommands {
    private static final Duration CONNECT_TIMEOUT = Duration.ofSeconds(10);

    private InjectionClientCommands() {
    }

    /** Adds the subcommands to the launcher's command line (skipping any already there). */
    public static CommandLine register(CommandLine cli) {
        Map<String, Object> commands = new LinkedHashMap<>();
        commands.put("modules", new Modules());
        commands.put("inject", new Inject());
        commands.put("replace", new Replace());
        commands.put("remove", new Remove());
        for (Map.Entry<String, Object> c : commands.entrySet()) {
            if (!cli.getSubcommands().containsKey(c.getKey())) {
                cli.addSubcommand(c.getKey(), c.getValue());
            }
        }
        return cli;
    }

    /** Where the server is and the secret to present: options every subcommand takes. */
    static final class Connection {
        @Option(names = "--to", required = true, paramLabel = "HOST:PORT",
                description = "the robot's injection server, e.g. 127.0.0.1:7010 (through an SSH tunnel for a remote"
                        + " robot: the protocol is not encrypted)")
        String to;

        @Option(names = "--token-file", required = true, paramLabel = "FILE",
                description = "file holding the shared secret (a copy of the robot's injection.token_file)")
        Path tokenFile;

        @Option(names = "--timeout", paramLabel = "SECONDS", defaultValue = "120",
                description = "longest wait for a reply; an injection waits for the module's configure and activate"
                        + " (default: ${DEFAULT-VALUE})")
        double timeoutSeconds;
    }

    /** What every subcommand does: check the command line, connect, authenticate, run one operation. */
    abstract static class ClientCommand implements Callable<Integer> {
        @Spec
        CommandSpec spec;

        @Mixin
        Connection connection;

        /** Checks the operation's own arguments; a message means a command-line error (exit 2). */
        String checkArguments() {
            return null;
        }

        /** Runs the operation on an authenticated connection; returns the exit code. */
        abstract int run(InjectionClient client, PrintWriter out) throws IOException, ProtocolException;

        @Override
        public Integer call() {
            PrintWriter out = spec.commandLine().getOut();
            PrintWriter err = spec.commandLine().getErr();
            String name = spec.name();
            InetSocketAddress address;
            try {
                address = address(connection.to);
            } catch (IllegalArgumentException e) {
                return usageError(err, "--to " + connection.to + ": " + e.getMessage());
            }
            if (!(connection.timeoutSeconds > 0) || connection.timeoutSeconds > 86_400) {
                return usageError(err, "--timeout must be above 0 and at most 86400 seconds");
            }
            String token;
            try {
                token = SharedSecret.readToken(connection.tokenFile);
            } catch (IOException e) {
                return usageError(err, "--token-file " + connection.tokenFile + ": " + e.getMessage());
            }
            String problem = checkArguments();
            if (problem != null) {
                return usageError(err, problem);
            }
            Duration timeout = Duration.ofMillis(Math.round(connection.timeoutSeconds * 1000));
            try (InjectionClient client = InjectionClient.connect(address, token, CONNECT_TIMEOUT, timeout)) {
                int rc = run(client, out);
                out.flush();
                return rc;
            } catch (ProtocolException e) {
                err.println("robot " + name + ": the server refused (" + e.code().wire() + "): " + e.getMessage());
                err.flush();
                return 1;
            } catch (IOException e) {
                err.println("robot " + name + ": no answer from the injection server at " + connection.to + ": " + e);
                err.flush();
                return 1;
            }
        }

        private int usageError(PrintWriter err, String message) {
            err.println("robot " + spec.name() + ": " + message);
            err.flush();
            return 2;
        }
    }

    /** Options of the two subcommands that upload a jar. */
    abstract static class UploadCommand extends ClientCommand {
        @Option(names = "--type", required = true, paramLabel = "TYPE",
                description = "ISensor or IAdviser (also spelt IAdvisor, as the paper does; only these can be injected"
                        + " at run time)")
        String type;

        @Option(names = "--class", required = true, paramLabel = "CLASS", description = "the module's fully qualified class name")
        String className;

        @Option(names = "--param", paramLabel = "KEY=VALUE",
                description = "a parameter of the module (a key without a dot is its own, like rate_hz); repeatable")
        Map<String, String> params = new LinkedHashMap<>();

        byte[] jar;

        abstract Path jarFile();

        @Override
        String checkArguments() {
            if (!type.equals("ISensor") && !type.equals("IAdviser") && !type.equals("IAdvisor")) {
                return "--type " + type + ": expected ISensor or IAdviser (a system's ICollaborationSpace, IArbiter"
                        + " and ITaskExecutor cannot change at run time)";
            }
            try {
                jar = Files.readAllBytes(jarFile());
            } catch (IOException e) {
                return "cannot read the jar " + jarFile() + ": " + e;
            }
            return jar.length == 0 ? "the jar " + jarFile() + " is empty" : null;
        }
    }

    /** {@code robot modules}: lists the modules of the running system. */
    @Command(name = "modules", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
            description = "Lists the modules of a running system: name, type, state, rate, failures, origin, the"
                    + " threads each started itself, and the modules given up on that are still stuck in a call.")
    static final class Modules extends ClientCommand {
        @Override
        int run(InjectionClient client, PrintWriter out) throws IOException, ProtocolException {
            out.print(table(client.list()));
            out.print(abandoned(client.abandoned()));
            return 0;
        }
    }

    /** {@code robot inject}: adds a sensor or adviser from a jar to the running system. */
    @Command(name = "inject", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
            description = "Adds a sensor or adviser from a jar to a running system, without a restart.")
    static final class Inject extends UploadCommand {
        @Option(names = "--name", paramLabel = "NAME", description = "instance name (default: the class's simple name)")
        String name;

        @Parameters(index = "0", paramLabel = "JAR", description = "the module jar")
        Path jarPath;

        @Override
        Path jarFile() {
            return jarPath;
        }

        @Override
        int run(InjectionClient client, PrintWriter out) throws IOException, ProtocolException {
            ModuleView v = client.inject(type, className, name, params, jar);
            out.println("injected " + describe(v));
            return 0;
        }
    }

    /** {@code robot replace}: hot-swaps a sensor or adviser for a new implementation. */
    @Command(name = "replace", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
            description = "Replaces a running sensor or adviser by a new implementation from a jar (hot swap: the"
                    + " space keeps what the old one posted; if the new one fails, the old one keeps running).")
    static final class Replace extends UploadCommand {
        @Parameters(index = "0", paramLabel = "NAME", description = "the module to replace")
        String name;

        @Parameters(index = "1", paramLabel = "JAR", description = "the new module jar")
        Path jarPath;

        @Override
        Path jarFile() {
            return jarPath;
        }

        @Override
        int run(InjectionClient client, PrintWriter out) throws IOException, ProtocolException {
            ModuleView v = client.replace(name, type, className, params, jar);
            out.println("replaced " + describe(v));
            return 0;
        }
    }

    /** {@code robot remove}: deactivates and closes a sensor or adviser. */
    @Command(name = "remove", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
            description = "Removes a sensor or adviser from a running system (its tasks are interrupted; the space"
                    + " keeps what it posted).")
    static final class Remove extends ClientCommand {
        @Parameters(index = "0", paramLabel = "NAME", description = "the module to remove")
        String name;

        @Override
        int run(InjectionClient client, PrintWriter out) throws IOException, ProtocolException {
            out.println(client.remove(name));
            return 0;
        }
    }

    // ---- rendering ------------------------------------------------------------------------------------

    private static String describe(ModuleView v) {
        return v.name() + " (" + v.type().configName() + " " + v.className() + "): " + v.state();
    }

    /** The module list as an aligned table, then the last error of each module that has one. */
    static String table(List<ModuleView> modules) {
        List<String[]> rows = new ArrayList<>();
        rows.add(new String[] {"NAME", "TYPE", "STATE", "RATE_HZ", "CPU_%", "CALLBACKS", "FAILURES", "RESTARTS", "CLASS",
            "ORIGIN"});
        for (ModuleView m : modules) {
            rows.add(new String[] {m.name(), m.type().configName(), m.state().name(),
                String.format(Locale.ROOT, "%.1f", m.rateHz()),
                Double.isNaN(m.cpuPercent()) ? "-" : String.format(Locale.ROOT, "%.1f", m.cpuPercent()),
                Long.toString(m.callbacks()),
                Long.toString(m.failures()), Long.toString(m.restarts()), m.className(), m.origin()});
        }
        int[] width = new int[rows.get(0).length];
        for (String[] r : rows) {
            for (int i = 0; i < r.length; i++) {
                width[i] = Math.max(width[i], r[i].length());
            }
        }
        StringBuilder sb = new StringBuilder();
        for (String[] r : rows) {
            StringBuilder line = new StringBuilder();
            for (int i = 0; i < r.length; i++) {
                line.append(String.format(Locale.ROOT, "%-" + width[i] + "s", r[i]));
                if (i < r.length - 1) {
                    line.append("  ");
                }
            }
            sb.append(line.toString().stripTrailing()).append('\n');
        }
        for (ModuleView m : modules) {
            if (!m.lastError().isEmpty()) {
                sb.append(m.name()).append(" last error: ").append(m.lastError().replace('\n', ' ')).append('\n');
            }
        }
        for (ModuleView m : modules) {
            if (!m.threads().isEmpty()) {
                sb.append(m.name()).append(" runs threads of its own: ").append(String.join(", ", m.threads()))
                        .append('\n');
            }
        }
        return sb.toString();
    }

    /** The modules the system gave up on, one line each (nothing when there are none). */
    static String abandoned(List<AbandonedModule> abandoned) {
        StringBuilder sb = new StringBuilder();
        for (AbandonedModule a : abandoned) {
            sb.append("abandoned: ").append(a.name()).append(" (").append(a.className()).append(", ").append(a.origin())
                    .append(") is stuck in ").append(a.activity()).append("() for ").append(a.stuckForMs() / 1000)
                    .append(" s; it is no part of the system, but its thread still runs\n");
        }
        return sb.toString();
    }

    /** Parses {@code HOST:PORT} (IPv6 as {@code [::1]:PORT}). */
    static InetSocketAddress address(String text) {
        int colon = text.lastIndexOf(':');
        if (colon <= 0 || colon == text.length() - 1) {
            throw new IllegalArgumentException("expected HOST:PORT, e.g. 127.0.0.1:7010");
        }
        String host = text.substring(0, colon);
        if (host.startsWith("[") && host.endsWith("]")) {
            host = host.substring(1, host.length() - 1);
        } else if (host.contains(":")) {
            throw new IllegalArgumentException("write an IPv6 address in brackets, e.g. [::1]:7010");
        }
        int port;
        try {
            port = Integer.parseInt(text.substring(colon + 1));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("the port '" + text.substring(colon + 1) + "' is not a number");
        }
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("the port must be 1..65535, not " + port);
        }
        if (host.isEmpty()) {
            throw new IllegalArgumentException("expected HOST:PORT, e.g. 127.0.0.1:7010");
        }
        return new InetSocketAddress(host, port);
    }
}
