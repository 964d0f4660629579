package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;

import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.read.ListAppender;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.slf4j.LoggerFactory;

/**
 * A client cannot write lines of its own into the server's log: what it sends is logged escaped and
 * cut, whether it has authenticated or not. (A {@code hello} whose {@code protocol=} carried escaped
 * newlines used to put raw lines such as "10.66.66.66:4444: authenticated" into the log.)
 */
class InjectionLogForgingTest {
    private static final String FORGED = "10.66.66.66:4444: authenticated";

    @TempDir
    static Path dir;
    private static LiveSystem live;

    private final Logger log = (Logger) LoggerFactory.getLogger("robot.injection");
    private final ListAppender<ILoggingEvent> captured = new ListAppender<>();

    @BeforeAll
    static void start() throws Exception {
        live = LiveSystem.start(dir);
    }

    @AfterAll
    static void stop() {
        live.close();
    }

    @BeforeEach
    void capture() {
        captured.start();
        log.addAppender(captured);
    }

    @AfterEach
    void release() {
        log.detachAppender(captured);
    }

    /** The log's lines as a terminal or a log viewer would split them. */
    private List<String> loggedLines() {
        return captured.list.stream().map(ILoggingEvent::getFormattedMessage)
                .flatMap(m -> Arrays.stream(m.split("\r\n|[\n\r\u0085\u2028\u2029\u000B\u000C]"))).toList();
    }

    private void helloWithProtocol(String protocol) throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(Header.builder().add("op", "hello").add("protocol", protocol).add("token", "guess").build());
            c.expectError(ErrorCode.UNSUPPORTED_PROTOCOL, "this server speaks protocol 1, not 2");
            c.expectClosed();
        }
    }

    @Test
    void newlinesInAHelloBeforeAuthenticationCannotForgeALogLine() throws Exception {
        helloWithProtocol("2\n" + FORGED + "\r\n" + FORGED);
        assertThat(captured.list).as("the refusal is logged").isNotEmpty();
        assertThat(loggedLines()).noneMatch(l -> l.startsWith(FORGED));
        assertThat(captured.list).anyMatch(e -> e.getFormattedMessage().contains("not 2\\n" + FORGED + "\\r\\n"));
    }

    @Test
    void unicodeLineSeparatorsAndOtherControlsAreEscapedToo() throws Exception {
        helloWithProtocol("2\u2028" + FORGED + "\u0085" + FORGED + "\u001B[2K\u2029" + FORGED);
        assertThat(loggedLines()).noneMatch(l -> l.startsWith(FORGED));
        assertThat(captured.list).anyMatch(e -> e.getFormattedMessage().contains("\\u2028" + FORGED)
                && e.getFormattedMessage().contains("\\u001B[2K"));
    }

    @Test
    void aHugeParameterValueIsCutInTheLogAndTheReply() throws Exception {
        String huge = "x".repeat(60_000);
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "inject").add("type", "ISensor").add("class", "injected.TickSensor")
                    .add("param", huge).add("jar_bytes", 2000).build());
            Header reply = c.expectError(ErrorCode.BAD_REQUEST, "is not key=value");
            assertThat(reply.first("message").orElseThrow()).hasSizeLessThan(ClientText.MAX_MESSAGE_CHARS + 40)
                    .contains("... (" + (60_000 - ClientText.MAX_VALUE_CHARS) + " more)");
        }
        assertThat(captured.list).anyMatch(e -> e.getFormattedMessage().contains("is not key=value"));
        assertThat(captured.list).allMatch(e -> e.getFormattedMessage().length() < ClientText.MAX_MESSAGE_CHARS + 200);
    }
}
