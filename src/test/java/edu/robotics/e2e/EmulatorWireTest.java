package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.lms200.SpecFrames;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.List;
import java.util.function.Predicate;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

/**
 * Talks to the Python emulator over its TCP endpoints with plain sockets and checks real protocol
 * exchanges byte for byte (LMS200 telegrams with the SICK CRC, ARCOS packets with their checksum).
 * Skipped when no Python with pyserial is available (see {@link EmulatorProcess}).
 */
@ExtendWith(EmulatorProcess.StderrOnFailure.class)
class EmulatorWireTest {

  private static final HexFormat HEX = HexFormat.ofDelimiter(" ");
  // a deadline, not a measurement: generous, so a loaded machine does not fail the test
  private static final Duration REPLY_TIMEOUT = Duration.ofSeconds(30);

  @TempDir Path tmp;

  @BeforeEach
  void requireEmulator() {
    EmulatorProcess.assumeAvailable();       // per test, so each skip is reported with its reason
  }

  private static final String POWER_ON_MESSAGE =
      "02 80 17 00 90 4c 4d 53 32 30 30 3b 33 30 31 30 36 33 3b 56 30 32 2e 31 30 20 10 63 5e";

  private static EmulatorProcess startLms() throws IOException {
    return EmulatorProcess.builder().world("sim/worlds/ied_course.world").lms200("tcp://127.0.0.1:0")
        .seed(1).arg("--lms-boot-delay", "0").start();
  }

  /** A TCP connection powers the LMS200 on: its 90h message comes first (at 9600 Bd pacing). */
  private static Socket connectLms(EmulatorProcess emu) throws IOException {
    Socket s = new Socket();
    s.connect(emu.tcpAddress("lms200"), 5000);
    assertThat(HEX.formatHex(readUntil(s, b -> b.length >= 29))).isEqualTo(POWER_ON_MESSAGE);
    return s;
  }

  @Test
  void lms200AnswersTheBaudProbeWithAckThenAnA0FrameWithAValidCrc() throws IOException {
    try (EmulatorProcess emu = startLms(); Socket s = connectLms(emu)) {
      send(s, "02 00 02 00 20 25 35 08");
      byte[] got = readUntil(s, b -> b.length >= 10);
      assertThat(HEX.formatHex(Arrays.copyOf(got, 10))).isEqualTo("06 02 80 03 00 a0 00 10 16 0a");
      assertThat(lmsCrc(got, 1, 8)).isEqualTo((got[8] & 0xFF) | (got[9] & 0xFF) << 8);
    }
  }

  @Test
  void lms200NaksABadCrcAndAnswersTheNextIntactTypeRequest() throws IOException {
    try (EmulatorProcess emu = startLms(); Socket s = connectLms(emu)) {
      send(s, "02 00 01 00 3A 1E 13");                       // CRC high byte wrong
      assertThat(readUntil(s, b -> b.length >= 1)).containsExactly(0x15);
      send(s, "02 00 01 00 3A 1E 12");
      byte[] got = readUntil(s, b -> b.length >= 30);
      assertThat(HEX.formatHex(Arrays.copyOf(got, 30))).isEqualTo(
          "06 02 80 17 00 ba 4c 4d 53 32 30 30 3b 33 30 31 30 36 33 3b 56 30 32 2e 31 30 20 10 22 61");
    }
  }

  @Test
  void lms200StreamsFullScansWithValidCrcAfterSwitchingTo38400() throws IOException {
    try (EmulatorProcess emu = startLms(); Socket s = connectLms(emu)) {
      send(s, "02 00 02 00 20 40 50 08");                    // 38400: reply still at 9600
      assertThat(HEX.formatHex(readUntil(s, b -> b.length >= 10))).isEqualTo("06 02 80 03 00 a0 00 10 16 0a");
      send(s, "02 00 05 00 3B B4 00 32 00 3B 1F");           // variant 180 deg / 0.5 deg
      assertThat(HEX.formatHex(readUntil(s, b -> b.length >= 14)))
          .isEqualTo("06 02 80 07 00 bb 01 b4 00 32 00 10 03 9d");
      send(s, "02 00 02 00 20 24 34 08");                    // stream
      byte[] stream = readUntil(s, b -> scanFrames(b).size() >= 3);
      List<byte[]> scans = scanFrames(stream);
      for (byte[] f : scans) {
        assertThat(f).hasSize(732);
        assertThat((f[5] & 0xFF) | (f[6] & 0xFF) << 8).isEqualTo(0x4169);   // 361 values, mm
        assertThat(lmsCrc(f, 0, 730)).isEqualTo((f[730] & 0xFF) | (f[731] & 0xFF) << 8);
      }
    }
  }

  @Test
  void p3atEchoesSyncSendsSipsAfterOpenAndClosesTheConnectionOnClose() throws IOException {
    Path truth = tmp.resolve("truth.jsonl");
    try (EmulatorProcess emu = EmulatorProcess.builder().world("sim/worlds/empty_room.world")
        .p3at("tcp://127.0.0.1:0").truthFile(truth).start(); Socket s = new Socket()) {
      assertThat(emu.truthFile()).contains(truth.toAbsolutePath());
      s.connect(emu.tcpAddress("p3at"), 5000);
      send(s, "FA FB 03 00 00 00");
      assertThat(HEX.formatHex(readUntil(s, b -> b.length >= 6))).isEqualTo("fa fb 03 00 00 00");
      send(s, "FA FB 03 01 00 01");
      assertThat(HEX.formatHex(readUntil(s, b -> b.length >= 6))).isEqualTo("fa fb 03 01 00 01");
      send(s, "FA FB 03 02 00 02");
      assertThat(HEX.formatHex(readUntil(s, b -> b.length >= 24))).isEqualTo(
          "fa fb 15 02 50 33 41 54 00 50 69 6f 6e 65 65 72 00 70 33 61 74 00 f2 74");
      send(s, "FA FB 06 01 3B 01 00 02 3B");                 // OPEN 1 (ARIA)
      byte[] sip = readUntil(s, b -> b.length >= 3 && b.length >= (b[2] & 0xFF) + 3);
      int n = (sip[2] & 0xFF) + 3;
      assertThat(sip[0] & 0xFF).isEqualTo(0xFA);
      assertThat(sip[3] & 0xFF).isEqualTo(0x32);              // stopped SIP
      assertThat(arcosChecksum(sip, 3, n - 2)).isEqualTo((sip[n - 2] & 0xFF) << 8 | (sip[n - 1] & 0xFF));
      send(s, "FA FB 06 02 3B 01 00 03 3B");                 // CLOSE 1
      assertThat(readsEndOfStream(s)).as("emulator closes the TCP session after CLOSE").isTrue();
      assertThat(emu.truthLines().get(0)).startsWith("{\"type\":\"world\"");
    }
  }

  // ------------------------------------------------------------------ wire helpers

  private static void send(Socket s, String hex) throws IOException {
    s.getOutputStream().write(HEX.parseHex(hex));
    s.getOutputStream().flush();
  }

  /** Reads until {@code done} holds for everything received, or fails after {@link #REPLY_TIMEOUT}. */
  private static byte[] readUntil(Socket s, Predicate<byte[]> done) throws IOException {
    ByteArrayOutputStream buf = new ByteArrayOutputStream();
    InputStream in = s.getInputStream();
    long deadline = System.nanoTime() + REPLY_TIMEOUT.toNanos();
    byte[] chunk = new byte[4096];
    while (!done.test(buf.toByteArray())) {
      long leftMs = (deadline - System.nanoTime()) / 1_000_000;
      if (leftMs <= 0) {
        throw new AssertionError("timed out; received so far: " + HEX.formatHex(buf.toByteArray()));
      }
      s.setSoTimeout((int) Math.max(1, leftMs));
      try {
        int n = in.read(chunk);
        if (n < 0) {
          throw new AssertionError("connection closed; received: " + HEX.formatHex(buf.toByteArray()));
        }
        buf.write(chunk, 0, n);
      } catch (SocketTimeoutException e) {
        // loop: the deadline check reports the failure
      }
    }
    return buf.toByteArray();
  }

  private static boolean readsEndOfStream(Socket s) throws IOException {
    long deadline = System.nanoTime() + REPLY_TIMEOUT.toNanos();
    byte[] chunk = new byte[4096];
    while (System.nanoTime() < deadline) {
      s.setSoTimeout(200);
      try {
        if (s.getInputStream().read(chunk) < 0) {
          return true;
        }
      } catch (SocketTimeoutException e) {
        // keep waiting until the deadline
      }
    }
    return false;
  }

  /** Complete B0h frames (02 80 D6 02 B0 ...) in a byte stream. */
  private static List<byte[]> scanFrames(byte[] b) {
    List<byte[]> out = new ArrayList<>();
    for (int i = 0; i + 732 <= b.length; i++) {
      if ((b[i] & 0xFF) == 0x02 && (b[i + 1] & 0xFF) == 0x80 && (b[i + 2] & 0xFF) == 0xD6
          && (b[i + 3] & 0xFF) == 0x02 && (b[i + 4] & 0xFF) == 0xB0) {
        out.add(Arrays.copyOfRange(b, i, i + 732));
        i += 731;
      }
    }
    return out;
  }

  /** SICK LMS2xx CRC (lms200-protocol.md §4) over {@code b[from .. to)}, written from the spec by the fakes. */
  static int lmsCrc(byte[] b, int from, int to) {
    return SpecFrames.crc(b, from, to - from);
  }

  /** ARCOS checksum (arcos-protocol.md §3) over {@code b[from .. to)}: ID and payload. */
  static int arcosChecksum(byte[] b, int from, int to) {
    int c = 0;
    int i = from;
    int n = to - from;
    while (n > 1) {
      c = (c + (((b[i] & 0xFF) << 8) | (b[i + 1] & 0xFF))) & 0xFFFF;
      n -= 2;
      i += 2;
    }
    if (n > 0) {
      c ^= b[i] & 0xFF;
    }
    return c;
  }
}
