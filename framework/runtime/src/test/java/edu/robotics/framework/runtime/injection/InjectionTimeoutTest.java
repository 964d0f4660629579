package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.SocketTimeoutException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Clients too slow for the read deadline (set to 300 ms here) are dropped with a {@code timeout}
 * reply, and the server keeps serving. The deadline covers a whole request, so trickling a byte at
 * a time does not keep a connection alive.
 */
class InjectionTimeoutTest {
    @TempDir
    static Path dir;
    private static LiveSystem live;
    private static List<String> baseline;

    @BeforeAll
    static void start() throws Exception {
        live = LiveSystem.start(dir, "injection.read_timeout_ms=300");
        baseline = live.moduleNames();
    }

    @AfterAll
    static void stop() {
        live.close();
    }

    @AfterEach
    void theSystemIsUndisturbedAndTheServerKeepsServing() throws Exception {
        assertThat(live.moduleNames()).isEqualTo(baseline);
        live.awaitCounterAdvances(10);
        live.assertCounterGaplessAndNeverRestarted();
        try (InjectionClient c = live.client()) {
            assertThat(c.list()).hasSize(baseline.size());
        }
    }

    @Test
    void aSlowLorisIsDroppedAtTheDeadlineThoughItKeepsSending() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            // a frame announcing 1000 header bytes, then one byte at a time: each byte comes well within
            // the 300 ms, so only a deadline for the whole request can end this
            c.send(new byte[] {0, 0, 3, (byte) 0xE8});
            InputStream in = c.socket.getInputStream();
            // the 40 ms read timeout paces the trickle (the attacker's pace, not a synchronisation)
            c.socket.setSoTimeout(40);
            int sent = 0;
            int first = -1;
            while (sent < 1000) {
                try {
                    c.send(new byte[] {'a'});
                    sent++;
                } catch (IOException e) {
                    break;
                }
                try {
                    first = in.read();
                    break;
                } catch (SocketTimeoutException e) {
                    // no reply yet: send the next byte
                }
            }
            if (first < 0) {
                c.socket.setSoTimeout(20_000);
                first = in.read();
            }
            assertThat(first).as("a reply came (%d bytes trickled)", sent).isGreaterThanOrEqualTo(0);
            assertThat(sent).as("bytes trickled before the drop").isGreaterThan(1).isLessThan(1000);
            Header reply = rest(c, first);
            assertThat(reply.first("code")).contains(ErrorCode.TIMEOUT.wire());
            assertThat(reply.first("message").orElse("")).contains("did not arrive in time");
            c.expectClosed();
        }
    }

    /** The reply whose first byte was already read. */
    private static Header rest(RawClient c, int first) throws Exception {
        c.socket.setSoTimeout(20_000);
        DataInputStream in = new DataInputStream(c.socket.getInputStream());
        byte[] prefix = new byte[4];
        prefix[0] = (byte) first;
        in.readFully(prefix, 1, 3);
        int n = ((prefix[0] & 0xFF) << 24) | ((prefix[1] & 0xFF) << 16) | ((prefix[2] & 0xFF) << 8) | (prefix[3] & 0xFF);
        byte[] text = new byte[n];
        in.readFully(text);
        return Header.decode(text);
    }

    @Test
    void aClientThatSendsNothingIsDropped() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.expectError(ErrorCode.TIMEOUT, "a header did not arrive in time (0 bytes");
            c.expectClosed();
        }
    }

    @Test
    void aClientThatNeverSendsItsUploadIsDropped() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "inject").add("type", "ISensor").add("class", "injected.TickSensor")
                    .add("jar_bytes", 2000).build());
            assertThat(c.reply().first("status")).contains("CONTINUE");
            c.expectError(ErrorCode.TIMEOUT, "the upload did not arrive in time");
            c.expectClosed();
        }
    }
}
