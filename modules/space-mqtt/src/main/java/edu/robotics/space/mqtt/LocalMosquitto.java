package edu.robotics.space.mqtt;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;

/**
 * A private Mosquitto broker for tests and benchmarks: its own process on a free loopback port, with
 * a configuration generated in a directory of the caller's (no system service, no persistence unless
 * asked), killed with SIGKILL or restarted on the same port to test what robots do when their broker
 * dies. {@link #binary()} is empty when Mosquitto is not installed (Debian package {@code mosquitto});
 * callers skip with a message then.
 */
public final class LocalMosquitto implements AutoCloseable {
    private static final List<Path> PLACES = List.of(Path.of("/usr/sbin/mosquitto"), Path.of("/usr/local/sbin/mosquitto"),
            Path.of("/usr/bin/mosquitto"), Path.of("/usr/local/bin/mosquitto"), Path.of("/opt/homebrew/sbin/mosquitto"));

    private final Path binary;
    private final Path dir;
    private final Path config;
    private final int port;
    private Process process;
    private int starts;

    private LocalMosquitto(Path binary, Path dir, Path config, int port) {
        this.binary = binary;
        this.dir = dir;
        this.config = config;
        this.port = port;
    }

    /** The Mosquitto executable, if installed: {@code MOSQUITTO} in the environment, the usual places, or the PATH. */
    public static Optional<Path> binary() {
        String env = System.getenv("MOSQUITTO");
        if (env != null && !env.isBlank() && Files.isExecutable(Path.of(env))) {
            return Optional.of(Path.of(env));
        }
        for (Path p : PLACES) {
            if (Files.isExecutable(p)) {
                return Optional.of(p);
            }
        }
        String path = System.getenv("PATH");
        if (path != null) {
            for (String d : path.split(java.io.File.pathSeparator)) {
                Path p = Path.of(d, "mosquitto");
                if (Files.isExecutable(p)) {
                    return Optional.of(p);
                }
            }
        }
        return Optional.empty();
    }

    /** Why brokers cannot be started here, for skip messages; empty when they can. */
    public static Optional<String> unavailable() {
        return binary().isPresent() ? Optional.empty()
                : Optional.of("mosquitto is not installed (Debian: apt-get install mosquitto; .ci/prerequisites.sh installs it)");
    }

    /** Starts a broker with anonymous access on a free loopback port; {@code extraConfig} lines are appended. */
    public static LocalMosquitto start(Path dir, String... extraConfig) throws IOException {
        Path bin = binary().orElseThrow(() -> new IOException(unavailable().orElseThrow()));
        Files.createDirectories(dir);
        int port = freePort();
        StringBuilder conf = new StringBuilder();
        conf.append("# generated for one test run\n");
        conf.append("listener ").append(port).append(" 127.0.0.1\n");
        conf.append("allow_anonymous true\n");
        conf.append("persistence false\n");
        // run as root, mosquitto would switch to the user "mosquitto", who cannot write the caller's directory
        conf.append("user ").append(System.getProperty("user.name")).append('\n');
        conf.append("log_dest file ").append(dir.resolve("mosquitto.log").toAbsolutePath()).append('\n');
        conf.append("log_type error\nlog_type warning\nlog_type notice\n");
        for (String line : extraConfig) {
            conf.append(line).append('\n');
        }
        Path config = dir.resolve("mosquitto.conf");
        Files.writeString(config, conf.toString(), StandardCharsets.UTF_8);
        LocalMosquitto m = new LocalMosquitto(bin, dir, config, port);
        m.launch();
        return m;
    }

    private static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket()) {
            s.setReuseAddress(true);
            s.bind(new InetSocketAddress("127.0.0.1", 0));
            return s.getLocalPort();
        }
    }

    private void launch() throws IOException {
        starts++;
        ProcessBuilder pb = new ProcessBuilder(binary.toString(), "-c", config.toString())
                .redirectErrorStream(true)
                .redirectOutput(ProcessBuilder.Redirect.appendTo(dir.resolve("mosquitto.out").toFile()));
        process = pb.start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (System.nanoTime() < deadline) {
            if (!process.isAlive()) {
                throw new IOException("mosquitto exited with " + process.exitValue() + " (" + dir + "/mosquitto.out: "
                        + Files.readString(dir.resolve("mosquitto.out")).strip() + ")");
            }
            try (Socket s = new Socket()) {
                s.connect(new InetSocketAddress("127.0.0.1", port), 200);
                return;
            } catch (IOException notYet) {
                try {
                    Thread.sleep(20);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new IOException("interrupted while waiting for mosquitto", e);
                }
            }
        }
        process.destroyForcibly();
        throw new IOException("mosquitto did not listen on 127.0.0.1:" + port + " within 10 s");
    }

    public int port() {
        return port;
    }

    /** {@code mqtt://127.0.0.1:PORT}. */
    public String url() {
        return "mqtt://127.0.0.1:" + port;
    }

    /** The process id of the running broker. */
    public long pid() {
        return process.pid();
    }

    /** Kills the broker with SIGKILL (no goodbye, no persistence written) and waits until it is gone. */
    public void kill() throws InterruptedException {
        process.destroyForcibly();
        process.waitFor(10, TimeUnit.SECONDS);
    }

    /** Starts the broker again on the same port and configuration. */
    public void restart() throws IOException {
        if (process.isAlive()) {
            throw new IllegalStateException("mosquitto is still running");
        }
        launch();
    }

    /** How many times the broker was started. */
    public int starts() {
        return starts;
    }

    @Override
    public void close() {
        if (process != null && process.isAlive()) {
            process.destroy();
            try {
                if (!process.waitFor(5, TimeUnit.SECONDS)) {
                    process.destroyForcibly();
                }
            } catch (InterruptedException e) {
                process.destroyForcibly();
                Thread.currentThread().interrupt();
            }
        }
    }
}
