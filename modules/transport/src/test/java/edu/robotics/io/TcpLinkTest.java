package edu.robotics.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

class TcpLinkTest {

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
    void passesBytesBothWaysAndTimesOutWithZero() throws Exception {
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             ByteLink link = ByteLinks.open("tcp://127.0.0.1:" + server.getLocalPort(), 9600);
             Socket peer = server.accept()) {
            byte[] all = new byte[256];
            for (int i = 0; i < 256; i++) {
                all[i] = (byte) i;
            }
            link.write(all);
            byte[] got = peer.getInputStream().readNBytes(256);
            assertThat(got).isEqualTo(all);

            byte[] buf = new byte[16];
            assertThat(link.read(buf, 0, buf.length, Duration.ofMillis(20))).isZero();

            peer.getOutputStream().write(new byte[] {0x06, 0x02});
            peer.getOutputStream().flush();
            int n = 0;
            long deadline = System.nanoTime() + Duration.ofSeconds(5).toNanos();
            while (n < 2 && System.nanoTime() < deadline) {
                n += link.read(buf, n, buf.length - n, Duration.ofMillis(100));
            }
            assertThat(buf[0]).isEqualTo((byte) 0x06);
            assertThat(buf[1]).isEqualTo((byte) 0x02);
        }
    }

    @Test
    void reportsAClosedPeerAsLinkLost() throws Exception {
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             ByteLink link = ByteLinks.open("tcp://127.0.0.1:" + server.getLocalPort(), 9600)) {
            server.accept().close();
            byte[] buf = new byte[4];
            assertThatThrownBy(() -> {
                long deadline = System.nanoTime() + Duration.ofSeconds(5).toNanos();
                while (System.nanoTime() < deadline) {
                    link.read(buf, 0, 4, Duration.ofMillis(100));
                }
            }).isInstanceOf(LinkLostException.class).hasMessageContaining("peer closed");
        }
    }

    @Test
    void aWakeUpEndsAReadThatWaitsForBytesThatDoNotCome() throws Exception {
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             ByteLink link = ByteLinks.open("tcp://127.0.0.1:" + server.getLocalPort(), 9600);
             Socket peer = server.accept()) {
            CompletableFuture<Integer> read = readForAnHour(link);
            link.wakeReader(); // while the read waits, or just before it: either way it returns
            assertThat(read.get(10, TimeUnit.SECONDS)).isZero();
            // and the link reads on after it
            peer.getOutputStream().write(0x42);
            byte[] buf = new byte[4];
            assertThat(link.read(buf, 0, 4, Duration.ofSeconds(10))).isEqualTo(1);
            assertThat(buf[0]).isEqualTo((byte) 0x42);
        }
    }

    @Test
    void aWakeUpWithNoReadWaitingEndsTheNextRead() throws Exception {
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             ByteLink link = ByteLinks.open("tcp://127.0.0.1:" + server.getLocalPort(), 9600);
             Socket peer = server.accept()) {
            link.wakeReader();
            assertThat(readForAnHour(link).get(10, TimeUnit.SECONDS)).isZero();
        }
    }

    @Test
    void closingTheLinkEndsAReadInProgress() throws Exception {
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             ByteLink link = ByteLinks.open("tcp://127.0.0.1:" + server.getLocalPort(), 9600);
             Socket peer = server.accept()) {
            CompletableFuture<Integer> read = readForAnHour(link);
            link.close();
            assertThatThrownBy(() -> read.get(10, TimeUnit.SECONDS)).hasCauseInstanceOf(java.io.UncheckedIOException.class)
                    .hasRootCauseInstanceOf(LinkLostException.class);
        }
    }

    @Test
    void tcpHasNoBaudRate() throws Exception {
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             ByteLink link = ByteLinks.open("tcp://127.0.0.1:" + server.getLocalPort(), 38400)) {
            assertThat(link.hasBaudRate()).isFalse();
            link.setBaudRate(500000);
            assertThat(link.baudRate()).isZero();
        }
    }
}
