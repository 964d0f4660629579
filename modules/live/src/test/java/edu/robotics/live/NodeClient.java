package edu.robotics.live;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;

/**
 * Runs {@code tools/interop/live_client.mjs} (the official {@code @foxglove/ws-protocol} client and
 * {@code @foxglove/schemas}, pinned in {@code tools/interop/package.json}). Aborts the test, saying
 * why, when node or the npm packages are absent.
 */
final class NodeClient implements AutoCloseable {
    private final Process process;
    private final BufferedReader out;
    private final Writer in;
    private final Path err;

    private NodeClient(Process process, Path err) {
        this.process = process;
        this.err = err;
        this.out = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8));
        this.in = new OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8);
    }

    static NodeClient start(Path tmp, String... args) throws IOException {
        Path root = Path.of(System.getProperty("robot.repo.root", System.getProperty("user.dir")));
        Path interop = root.resolve("tools/interop");
        Assumptions.assumeTrue(Files.isDirectory(interop.resolve("node_modules/@foxglove/ws-protocol"))
                        && Files.isDirectory(interop.resolve("node_modules/@foxglove/schemas"))
                        && Files.isDirectory(interop.resolve("node_modules/ajv"))
                        && Files.isDirectory(interop.resolve("node_modules/ws")),
                "npm packages absent: run `npm ci --prefix tools/interop` (run-tests does when npm is installed)");
        List<String> command = new ArrayList<>(List.of("node", "live_client.mjs"));
        command.addAll(List.of(args));
        Path err = Files.createTempFile(tmp, "node", ".err");
        try {
            return new NodeClient(new ProcessBuilder(command).directory(interop.toFile())
                    .redirectError(err.toFile()).start(), err);
        } catch (IOException e) {
            Assumptions.abort("node is not installed: " + e.getMessage());
            throw e;
        }
    }

    /** Waits for a line on standard output (null at its end). */
    String readLine() throws IOException {
        return out.readLine();
    }

    void writeLine(String line) throws IOException {
        in.write(line + "\n");
        in.flush();
    }

    /** The report: the last line, once node has ended with status 0. */
    JsonNode report() throws Exception {
        String last = null;
        for (String line = out.readLine(); line != null; line = out.readLine()) {
            last = line;
        }
        if (!process.waitFor(120, TimeUnit.SECONDS)) {
            process.destroyForcibly();
            throw new AssertionError("node did not finish: " + Files.readString(err));
        }
        if (process.exitValue() != 0 || last == null) {
            throw new AssertionError("node failed (" + process.exitValue() + "): " + Files.readString(err));
        }
        return new ObjectMapper().readTree(last);
    }

    @Override
    public void close() {
        process.destroyForcibly();
    }
}
