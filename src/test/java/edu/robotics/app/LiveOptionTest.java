package edu.robotics.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.io.Writer;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.WebSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code java -jar robot.jar CONFIG --live PORT}: the live server of a real (threaded) run. */
class LiveOptionTest {
    private static final Pattern URL = Pattern.compile("live view at (ws://\\S+)");

    @TempDir
    Path dir;

    /** Standard output that hands over the live URL as soon as it is printed. */
    private static final class UrlCatcher extends Writer {
        final StringBuilder text = new StringBuilder();
        final CompletableFuture<String> url = new CompletableFuture<>();

        @Override
        public synchronized void write(char[] c, int off, int len) {
            text.append(c, off, len);
            Matcher m = URL.matcher(text);
            if (m.find()) {
                url.complete(m.group(1));
            }
        }

        @Override
        public void flush() {
        }

        @Override
        public void close() {
        }
    }

    @Test
    void aRunWithLiveServesTheFoxgloveProtocolAndItsParameters() throws Exception {
        Path conf = dir.resolve("walk.conf");
        Files.writeString(conf, "IAdviser=edu.robotics.RandomWalkAdviser\nstatus.period_s=0.2\n");
        UrlCatcher out = new UrlCatcher();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        CommandLine cli = Main.commandLine();
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true, StandardCharsets.UTF_8));
        CompletableFuture<Integer> run = CompletableFuture.supplyAsync(
                () -> cli.execute(conf.toString(), "--live", "0", "--duration", "4"));
        String url = out.url.get(30, TimeUnit.SECONDS);
        assertThat(url).startsWith("ws://127.0.0.1:");
        assertThat(out.text.toString()).contains("changes are off (no injection token)");

        BlockingQueue<String> texts = new LinkedBlockingQueue<>();
        WebSocket ws = HttpClient.newHttpClient().newWebSocketBuilder().subprotocols("foxglove.websocket.v1")
                .buildAsync(URI.create(url), new WebSocket.Listener() {
                    private final StringBuilder sb = new StringBuilder();

                    @Override
                    public CompletionStage<?> onText(WebSocket w, CharSequence data, boolean last) {
                        sb.append(data);
                        if (last) {
                            texts.add(sb.toString());
                            sb.setLength(0);
                        }
                        w.request(1);
                        return null;
                    }
                }).get(10, TimeUnit.SECONDS);
        String info = texts.poll(10, TimeUnit.SECONDS);
        assertThat(info).contains("\"op\":\"serverInfo\"", "\"name\":\"robot walk.conf\"");
        ws.sendText("{\"op\":\"getParameters\",\"id\":\"g\",\"parameterNames\":[\"RandomWalkAdviser.speed_mm_s\"]}",
                true).join();
        String values = null;
        for (String t = texts.poll(10, TimeUnit.SECONDS); t != null; t = texts.poll(10, TimeUnit.SECONDS)) {
            if (t.contains("\"op\":\"parameterValues\"")) {
                values = t;
                break;
            }
        }
        assertThat(values).contains("\"name\":\"RandomWalkAdviser.speed_mm_s\"", "\"value\":250.0", "\"id\":\"g\"");
        ws.abort();
        assertThat(run.get(60, TimeUnit.SECONDS)).as(err.toString(StandardCharsets.UTF_8)).isZero();
    }

    @Test
    void aLivePortOutOfRangeIsRefused() throws Exception {
        Path conf = dir.resolve("walk.conf");
        Files.writeString(conf, "IAdviser=edu.robotics.RandomWalkAdviser\n");
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        CommandLine cli = Main.commandLine();
        cli.setOut(new PrintWriter(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
        cli.setErr(new PrintWriter(err, true, StandardCharsets.UTF_8));
        assertThat(cli.execute(conf.toString(), "--live", "70000")).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("--live 70000: expected a port in [0, 65535]");
    }
}
