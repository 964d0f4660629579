package edu.robotics.lms200;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/**
 * A CRC-valid telegram too short for its reply type — every reply type the driver knows, with every LEN
 * from 1 to one below its minimum, the rest of its bytes random — is a format error: the decoder says
 * so with {@link TelegramFormatException} and nothing else, and a streaming driver counts it as
 * malformed and decodes the intact scan that follows. (A {@code 90h} of LEN 1 used to throw
 * {@code IllegalArgumentException} and kill the driver's worker.)
 */
class ShortRepliesPropertyTest {
    /** Every reply code with a layout of its own, and one the driver keeps verbatim (B6h). */
    private static final int[] CODES = {0xA0, 0xBB, 0xBA, 0x90, 0x91, 0x92, 0xF4, 0xF7, 0xB2, 0xB0, 0xB1, 0xBF, 0xB6};

    /** One short telegram: its code, LEN and the bytes after the code. */
    record ShortReply(int code, int len, byte[] frame) {
        @Override
        public String toString() {
            return String.format("%02Xh LEN %d: %s", code, len, SpecFrames.hex(frame));
        }
    }

    @Provide
    Arbitrary<ShortReply> shortReplies() {
        List<int[]> pairs = new ArrayList<>();
        for (int code : CODES) {
            for (int len = 1; len < Lms200Replies.minimumLength(code); len++) {
                pairs.add(new int[] {code, len});
            }
        }
        return Arbitraries.of(pairs).flatMap(p -> Arbitraries.bytes().array(byte[].class).ofSize(p[1] - 1)
                .map(rest -> {
                    byte[] payload = new byte[p[1]];
                    payload[0] = (byte) p[0];
                    System.arraycopy(rest, 0, payload, 1, rest.length);
                    return new ShortReply(p[0], p[1], SpecFrames.frame(SpecFrames.DEVICE, payload));
                }));
    }

    @Example
    void everyReplyTypeHasAMinimumOfAtLeastItsCodeAndStatus() {
        for (int code : CODES) {
            assertThat(Lms200Replies.minimumLength(code)).as("%02Xh", code).isGreaterThanOrEqualTo(2);
        }
    }

    @Example
    void theFrameThatStoppedTheDecoderIsAFormatError() {
        Telegram t = Telegram.parse(SpecFrames.hex("02 80 01 00 90 BB 96"));
        assertThatThrownBy(() -> Lms200Replies.decode(t, MeasuringMode.MODE_00))
                .isInstanceOf(TelegramFormatException.class).hasMessageContaining("LEN 1");
    }

    @Property(tries = 400)
    void aShortReplyIsAFormatErrorAndNothingElse(@ForAll("shortReplies") ShortReply r) {
        Telegram t = Telegram.parse(r.frame());
        assertThatThrownBy(() -> Lms200Replies.decode(t, MeasuringMode.MODE_00))
                .isExactlyInstanceOf(TelegramFormatException.class);
    }

    @Property(tries = 60)
    void aStreamingDriverCountsAShortReplyAndDecodesTheScanAfterIt(@ForAll("shortReplies") ShortReply r,
                                                                  @ForAll("chunkSizes") int chunk) {
        DriverBench b = DriverBench.streamingOverTcp();
        b.device.streaming = false; // the device stops talking; the test speaks for it
        b.run(Duration.ofMillis(300));
        int scans = b.scans.size();
        long malformed = b.driver.health().malformed();
        byte[] scan = SpecFrames.scan361At1000Mm();
        byte[] bytes = new byte[r.frame().length + scan.length];
        System.arraycopy(r.frame(), 0, bytes, 0, r.frame().length);
        System.arraycopy(scan, 0, bytes, r.frame().length, scan.length);
        for (int off = 0; off < bytes.length; off += chunk) {
            b.driver.onBytes(bytes, off, Math.min(chunk, bytes.length - off), b.now());
        }
        b.driver.onTick(b.now());
        assertThat(b.driver.health().malformed()).as("the short reply is counted").isEqualTo(malformed + 1);
        assertThat(b.scans).as("the scan after it is decoded").hasSize(scans + 1);
        assertThat(b.values.get(b.values.size() - 1).count()).isEqualTo(361);
        assertThat(b.streaming()).isTrue();
    }

    @Provide
    Arbitrary<Integer> chunkSizes() {
        return Arbitraries.of(1, 7, 64, 4096);
    }
}
