package edu.robotics.e2e;

import static java.nio.charset.StandardCharsets.UTF_8;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardWatchEventKinds;
import java.nio.file.WatchKey;
import java.nio.file.WatchService;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.extension.BeforeEachCallback;
import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.jupiter.api.extension.TestExecutionExceptionHandler;

/**
 * Runs the Python device emulator ({@code python -m sim}) for an end-to-end test: starts it from the
 * repository root, waits for its {@code READY} line, parses the {@code ENDPOINT <device> <uri>} and
 * {@code TRUTH <uri>} lines printed before it, and stops the process on {@link #close()}.
 *
 * <p>The repository root is the system property {@code robot.repo.root} (set by Maven surefire),
 * otherwise the nearest ancestor of {@code user.dir} that contains {@code sim/__main__.py}. The
 * interpreter is {@code robot.python} if set, otherwise {@code <root>/.venv/bin/python}. Tests call
 * {@link #assumeAvailable()} first: without a Python that can import pyserial they are skipped with a
 * message saying how to create the venv. Register {@link StderrOnFailure} to get the emulator's log
 * printed when a test fails.
 */
public final class EmulatorProcess implements AutoCloseable {

  private static final ObjectMapper TRUTH_JSON = new ObjectMapper();
  private static final Duration DEFAULT_READY_TIMEOUT = Duration.ofSeconds(20);
  private static final List<EmulatorProcess> STARTED_IN_CURRENT_TEST =
      Collections.synchronizedList(new ArrayList<>());
  private static volatile Optional<String> pythonProblem;

  private final Process process;
  private final Path stderrLog;
  private final Map<String, String> endpoints;
  private final List<String> truthSinks;
  private volatile String stderrAtClose;

  private EmulatorProcess(Process process, Path stderrLog, Map<String, String> endpoints, List<String> truthSinks) {
    this.process = process;
    this.stderrLog = stderrLog;
    this.endpoints = endpoints;
    this.truthSinks = truthSinks;
  }

  /** Starts building an emulator command line. */
  public static Builder builder() {
    return new Builder();
  }

  /** Skips the calling test (JUnit assumption) when no usable Python with pyserial is found. */
  public static void assumeAvailable() {
    Optional<String> problem = pythonProblem();
    Assumptions.assumeTrue(problem.isEmpty(), () -> "emulator tests skipped: " + problem.orElse(""));
  }

  /** The repository root (the directory holding {@code sim/}). */
  public static Path repoRoot() {
    String prop = System.getProperty("robot.repo.root");
    if (prop != null && !prop.isBlank() && Files.isRegularFile(Paths.get(prop, "sim", "__main__.py"))) {
      return Paths.get(prop).toAbsolutePath().normalize();
    }
    for (Path p = Paths.get(System.getProperty("user.dir")).toAbsolutePath(); p != null; p = p.getParent()) {
      if (Files.isRegularFile(p.resolve("sim").resolve("__main__.py"))) {
        return p;
      }
    }
    throw new IllegalStateException("cannot find the repository root (no sim/__main__.py above "
        + System.getProperty("user.dir") + "); set -Drobot.repo.root");
  }

  /** The Python interpreter used to run the emulator. */
  public static Path python() {
    String prop = System.getProperty("robot.python");
    if (prop != null && !prop.isBlank()) {
      return Paths.get(prop);
    }
    return repoRoot().resolve(".venv").resolve("bin").resolve("python");
  }

  private static synchronized Optional<String> pythonProblem() {
    if (pythonProblem == null) {
      pythonProblem = probePython();
    }
    return pythonProblem;
  }

  private static Optional<String> probePython() {
    Path root;
    try {
      root = repoRoot();
    } catch (IllegalStateException e) {
      return Optional.of(e.getMessage());
    }
    Path py = python();
    String howTo = " (create it with: python3 -m venv .venv && .venv/bin/pip install -r requirements.txt"
        + " in " + root + ", or set -Drobot.python)";
    if (!Files.isExecutable(py)) {
      return Optional.of("no Python interpreter at " + py + howTo);
    }
    try {
      Process p = new ProcessBuilder(py.toString(), "-c", "import serial")
          .directory(root.toFile()).redirectErrorStream(true).start();
      if (!p.waitFor(20, TimeUnit.SECONDS)) {
        p.destroyForcibly();
        return Optional.of(py + " did not answer within 20 s");
      }
      if (p.exitValue() != 0) {
        String out = new String(p.getInputStream().readAllBytes(), UTF_8).trim();
        return Optional.of(py + " cannot import pyserial: " + out + howTo);
      }
      return Optional.empty();
    } catch (IOException e) {
      return Optional.of("cannot run " + py + ": " + e.getMessage());
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      return Optional.of("interrupted while probing " + py);
    }
  }

  /** The endpoint URI the emulator reported for {@code device} ("lms200", "p3at"), e.g. {@code tcp://127.0.0.1:45123}. */
  public String endpoint(String device) {
    String uri = endpoints.get(device);
    if (uri == null) {
      throw new IllegalArgumentException("emulator has no endpoint for '" + device + "' (has " + endpoints.keySet() + ")");
    }
    return uri;
  }

  /** All reported endpoints, device to URI, in the order printed. */
  public Map<String, String> endpoints() {
    return Collections.unmodifiableMap(endpoints);
  }

  /** Host and port of a {@code tcp://} endpoint. */
  public InetSocketAddress tcpAddress(String device) {
    URI uri = URI.create(endpoint(device));
    if (!"tcp".equals(uri.getScheme())) {
      throw new IllegalArgumentException(device + " is not a TCP endpoint: " + uri);
    }
    return new InetSocketAddress(uri.getHost(), uri.getPort());
  }

  /** The path of a {@code pty:} endpoint's symlink. */
  public Path ptyPath(String device) {
    String uri = endpoint(device);
    if (!uri.startsWith("pty:")) {
      throw new IllegalArgumentException(device + " is not a pty endpoint: " + uri);
    }
    return Paths.get(uri.substring("pty:".length()));
  }

  /** The ground-truth file ({@code --truth FILE}), if one was requested. */
  public Optional<Path> truthFile() {
    return truthSinks.stream().filter(s -> s.startsWith("file:"))
        .map(s -> Paths.get(s.substring("file:".length()))).findFirst();
  }

  /**
   * The complete lines of the ground-truth file written so far (JSON, one record per line); a last
   * line the emulator is still writing is left out.
   */
  public List<String> truthLines() {
    Path p = truthFile().orElseThrow(() -> new IllegalStateException("no --truth file requested"));
    try {
      String text = Files.readString(p, UTF_8);
      String complete = text.substring(0, text.lastIndexOf('\n') + 1);
      return complete.isEmpty() ? List.of() : List.of(complete.split("\n"));
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** The newest complete {@code "type": "state"} record of the ground-truth file, if one was written yet. */
  public Optional<JsonNode> latestTruthState() {
    List<String> lines = truthLines();
    for (int i = lines.size() - 1; i >= 0; i--) {
      try {
        JsonNode n = TRUTH_JSON.readTree(lines.get(i));
        if ("state".equals(n.path("type").asText())) {
          return Optional.of(n);
        }
      } catch (IOException e) {
        throw new UncheckedIOException("truth line " + (i + 1) + " is not JSON", e);
      }
    }
    return Optional.empty();
  }

  /**
   * Waits until the newest truth state satisfies {@code condition} and returns it, re-checking each
   * time the emulator writes its truth file (every 100 ms; the file system reports it) rather than on
   * a timer; fails naming {@code what} and the last state after {@code timeout}.
   */
  public JsonNode awaitTruth(Predicate<JsonNode> condition, Duration timeout, String what)
      throws IOException, InterruptedException {
    Path file = truthFile().orElseThrow(() -> new IllegalStateException("no --truth file requested"));
    long deadline = System.nanoTime() + timeout.toNanos();
    try (WatchService watch = file.getFileSystem().newWatchService()) {
      file.toAbsolutePath().getParent().register(watch, StandardWatchEventKinds.ENTRY_MODIFY,
          StandardWatchEventKinds.ENTRY_CREATE);
      while (true) {
        Optional<JsonNode> state = latestTruthState();
        if (state.isPresent() && condition.test(state.get())) {
          return state.get();
        }
        long left = deadline - System.nanoTime();
        if (left <= 0) {
          throw new AssertionError("timed out after " + timeout.toSeconds() + " s waiting until " + what
              + "; last truth state: " + state.map(JsonNode::toString).orElse("none"));
        }
        WatchKey key = watch.poll(left, TimeUnit.NANOSECONDS);
        if (key != null) {
          key.pollEvents();
          key.reset();
        }
      }
    }
  }

  /** Whether the process is still running. */
  public boolean isAlive() {
    return process.isAlive();
  }

  /** The emulator's log (its standard error) so far. */
  public String stderr() {
    if (stderrAtClose != null) {
      return stderrAtClose;
    }
    try {
      return Files.readString(stderrLog, UTF_8);
    } catch (IOException e) {
      return "(cannot read emulator log " + stderrLog + ": " + e.getMessage() + ")";
    }
  }

  /** Prints the emulator's log to {@code System.err}. */
  public void dumpStderr() {
    System.err.println("---- emulator stderr ----");
    System.err.println(stderr());
    System.err.println("---- end of emulator stderr ----");
  }

  /** Stops the emulator (SIGTERM, then a forced kill after 10 s) and keeps its log for {@link #stderr()}. */
  @Override
  public void close() {
    if (process.isAlive()) {
      process.destroy();
      try {
        if (!process.waitFor(10, TimeUnit.SECONDS)) {
          process.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
        }
      } catch (InterruptedException e) {
        process.destroyForcibly();
        Thread.currentThread().interrupt();
      }
    }
    if (stderrAtClose == null) {
      stderrAtClose = stderr();
      try {
        Files.deleteIfExists(stderrLog);
      } catch (IOException ignored) {
        // a leftover temp file is harmless
      }
    }
  }

  /** The exit code once the process has ended. */
  public Optional<Integer> exitCode() {
    return process.isAlive() ? Optional.empty() : Optional.of(process.exitValue());
  }

  /** Command-line builder; {@link #start()} launches the emulator and waits for READY. */
  public static final class Builder {
    private final List<String> args = new ArrayList<>();
    private Duration readyTimeout = DEFAULT_READY_TIMEOUT;

    private Builder() {}

    /** {@code --world}; a relative path is resolved against the repository root. */
    public Builder world(String path) {
      return arg("--world", path);
    }

    /** {@code --lms200 ENDPOINT}, e.g. {@code tcp://127.0.0.1:0}. */
    public Builder lms200(String endpoint) {
      return arg("--lms200", endpoint);
    }

    /** {@code --p3at ENDPOINT}. */
    public Builder p3at(String endpoint) {
      return arg("--p3at", endpoint);
    }

    /** {@code --truth FILE}. */
    public Builder truthFile(Path file) {
      return arg("--truth", file.toAbsolutePath().toString());
    }

    /** {@code --seed N}. */
    public Builder seed(long seed) {
      return arg("--seed", Long.toString(seed));
    }

    /** Any further option and its values, e.g. {@code arg("--lms-boot-delay", "0")}. */
    public Builder arg(String... more) {
      Collections.addAll(args, more);
      return this;
    }

    /** How long to wait for READY (default 20 s). */
    public Builder readyTimeout(Duration timeout) {
      this.readyTimeout = timeout;
      return this;
    }

    /** Launches the emulator and returns once it printed READY; throws with its log otherwise. */
    public EmulatorProcess start() throws IOException {
      Path root = repoRoot();
      List<String> command = new ArrayList<>();
      command.add(python().toString());
      command.add("-m");
      command.add("sim");
      command.addAll(args);
      Path log = Files.createTempFile("emulator-", ".log");
      Process process = new ProcessBuilder(command).directory(root.toFile())
          .redirectError(log.toFile()).start();
      BlockingQueue<String> lines = new LinkedBlockingQueue<>();
      Thread reader = new Thread(() -> pumpLines(process, lines), "emulator-stdout");
      reader.setDaemon(true);
      reader.start();

      Map<String, String> endpoints = new LinkedHashMap<>();
      List<String> truth = new ArrayList<>();
      long deadline = System.nanoTime() + readyTimeout.toNanos();
      try {
        while (true) {
          long left = deadline - System.nanoTime();
          String line = left > 0 ? lines.poll(left, TimeUnit.NANOSECONDS) : null;
          if (line == null) {
            throw failure(process, log, "no READY within " + readyTimeout.toMillis() + " ms");
          }
          if (line.equals(EOF)) {
            throw failure(process, log, "emulator exited before READY");
          }
          if (line.equals("READY")) {
            break;
          }
          if (line.startsWith("ENDPOINT ")) {
            String[] parts = line.split(" ", 3);
            endpoints.put(parts[1], parts[2]);
          } else if (line.startsWith("TRUTH ")) {
            truth.add(line.substring("TRUTH ".length()));
          }
        }
      } catch (InterruptedException e) {
        process.destroyForcibly();
        Thread.currentThread().interrupt();
        throw new IOException("interrupted while waiting for the emulator", e);
      }
      EmulatorProcess emu = new EmulatorProcess(process, log, endpoints, truth);
      STARTED_IN_CURRENT_TEST.add(emu);
      return emu;
    }

    private static final String EOF = "\u0000EOF";

    private static void pumpLines(Process process, BlockingQueue<String> lines) {
      try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(), UTF_8))) {
        String line;
        while ((line = r.readLine()) != null) {
          lines.add(line.trim());
        }
      } catch (IOException ignored) {
        // the process went away; the EOF marker below tells the waiting thread
      }
      lines.add(EOF);
    }

    private static IllegalStateException failure(Process process, Path log, String why) {
      process.destroyForcibly();
      String text;
      try {
        process.waitFor(5, TimeUnit.SECONDS);
        text = Files.readString(log, UTF_8);
      } catch (IOException | InterruptedException e) {
        text = "(log unavailable: " + e + ")";
      }
      return new IllegalStateException("emulator start failed: " + why + "; its stderr:\n" + text);
    }
  }

  /** JUnit extension: when a test fails, prints the log of every emulator the test started. */
  public static final class StderrOnFailure implements BeforeEachCallback, TestExecutionExceptionHandler {
    @Override
    public void beforeEach(ExtensionContext context) {
      STARTED_IN_CURRENT_TEST.clear();
    }

    @Override
    public void handleTestExecutionException(ExtensionContext context, Throwable throwable) throws Throwable {
      synchronized (STARTED_IN_CURRENT_TEST) {
        for (EmulatorProcess emu : STARTED_IN_CURRENT_TEST) {
          emu.dumpStderr();
        }
      }
      throw throwable;
    }
  }
}
