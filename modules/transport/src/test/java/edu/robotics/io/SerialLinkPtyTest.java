package edu.robotics.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The serial link over a Linux pseudo-terminal, the way the emulator offers its LMS200 and P3AT: a
 * Python process holds the master side, echoes what it gets (reversed, so the test sees it is not
 * the local tty echo) and closes the master when told to. Skipped without python3 or /dev/ptmx.
 */
class SerialLinkPtyTest {
    private static final String PEER = String.join("\n",
            "import os, pty, select, sys, tty",
            "m, s = pty.openpty()",
            "tty.setraw(s)",
            "print(os.ttyname(s), flush=True)",
            "while True:",
            "    r, _, _ = select.select([m, sys.stdin], [], [], 10)",
            "    if not r: break",
            "    if sys.stdin in r:",
            "        sys.stdin.readline()",
            "        os.close(m)",
            "        sys.stdin.readline()",
            "        break",
            "    d = os.read(m, 1024)",
            "    os.write(m, d[::-1])");

    private Process peer;
    private String slave;

    @BeforeEach
    void startPeer() throws IOException {
        assumeTrue(Files.exists(Path.of("/dev/ptmx")), "no pseudo-terminals on this system");
        try {
            peer = new ProcessBuilder("python3", "-c", PEER).redirectErrorStream(true).start();
        } catch (IOException e) {
            Assumptions.abort("python3 is needed to create a pty pair: " + e.getMessage());
        }
        BufferedReader r = new BufferedReader(new InputStreamReader(peer.getInputStream(), StandardCharsets.UTF_8));
        slave = r.readLine();
        assumeTrue(slave != null && slave.startsWith("/dev/"), "the pty helper printed no device: " + slave);
    }

    @AfterEach
    void stopPeer() throws InterruptedException {
        if (peer != null) {
            peer.destroy();
            peer.waitFor(5, TimeUnit.SECONDS);
        }
    }

    private static int readFully(ByteLink link, byte[] buf, int want) throws IOException {
        int n = 0;
        long deadline = System.nanoTime() + Duration.ofSeconds(5).toNanos();
        while (n < want && System.nanoTime() < deadline) {
            n += link.read(buf, n, buf.length - n, Duration.ofMillis(100));
        }
        return n;
    }

    /** A read that waits up to an hour, on another thread. */
    private static CompletableFuture<Integer> readForAnHour(ByteLink link) {
        return CompletableFuture.supplyAsync(() -> {
            try {
                return link.read(new byte[16], 0, 16, Duration.ofHours(1));
            } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        });
    }

    @Test
    void passesBytesBothWaysAndChangesBaud() throws Exception {
        try (ByteLink link = ByteLinks.open(slave, 9600)) {
            assertThat(link.hasBaudRate()).isTrue();
            link.setBaudRate(38400);
            assertThat(link.baudRate()).isEqualTo(38400);
            link.write(new byte[] {0x02, (byte) 0x80, 0x15});
            byte[] buf = new byte[8];
            assertThat(readFully(link, buf, 3)).isEqualTo(3);
            assertThat(buf).startsWith((byte) 0x15, (byte) 0x80, (byte) 0x02);
        }
    }

    @Test
    void aWakeUpEndsAReadThatWaitsForBytesThatDoNotCome() throws Exception {
        try (ByteLink link = ByteLinks.open(slave, 9600)) {
            CompletableFuture<Integer> read = readForAnHour(link);
            link.wakeReader(); // while the read waits, or just before it: either way it returns
            assertThat(read.get(10, TimeUnit.SECONDS)).isZero();
            // and the link reads on after it
            link.write(new byte[] {0x01, 0x02});
            byte[] buf = new byte[8];
            assertThat(readFully(link, buf, 2)).isEqualTo(2);
            assertThat(buf).startsWith((byte) 0x02, (byte) 0x01);
        }
    }

    @Test
    void aWakeUpWithNoReadWaitingEndsTheNextRead() throws Exception {
        try (ByteLink link = ByteLinks.open(slave, 9600)) {
            link.wakeReader();
            assertThat(readForAnHour(link).get(10, TimeUnit.SECONDS)).isZero();
        }
    }

    @Test
    void reportsAClosedMasterAsLinkLost() throws Exception {
        try (ByteLink link = ByteLinks.open(slave, 9600)) {
            peer.getOutputStream().write("close\n".getBytes(StandardCharsets.US_ASCII));
            peer.getOutputStream().flush();
            byte[] buf = new byte[8];
            assertThatThrownBy(() -> {
                long deadline = System.nanoTime() + Duration.ofSeconds(5).toNanos();
                while (System.nanoTime() < deadline) {
                    link.read(buf, 0, buf.length, Duration.ofMillis(100));
                }
            }).isInstanceOf(LinkLostException.class).hasMessageContaining("device gone");
        }
    }

    @Test
    void aMissingDeviceFailsToOpenWithItsName() {
        assertThatThrownBy(() -> ByteLinks.open("/dev/does-not-exist-lms200", 9600)).isInstanceOf(IOException.class)
                .hasMessageContaining("/dev/does-not-exist-lms200");
    }
}
