package edu.robotics.lms200;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayOutputStream;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * The resynchronising parser on frames built from the spec ({@link SpecFrames}, cross-checked against
 * the real device's vectors in {@code SpecFramesTest}), so these run without {@code ../shared}.
 */
class TelegramParserTest {
    private static final long MS = 1_000_000L;
    private static final byte[] A0_OK = SpecFrames.reply(0xA0, (byte) 0);

    private final RecordingParserListener out = new RecordingParserListener();
    private final TelegramParser parser = new TelegramParser(out);

    private static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            b.writeBytes(p);
        }
        return b.toByteArray();
    }

    private void feed(byte[] bytes, long at) {
        parser.feed(bytes, 0, bytes.length, at);
    }

    @Test
    void findsAFrameFedInOneChunk() {
        byte[] a0 = A0_OK;
        feed(a0, 0);
        assertThat(out.frames).containsExactly(a0);
        assertThat(parser.frames()).isEqualTo(1);
        assertThat(parser.hasPendingCandidate()).isFalse();
    }

    @Test
    void findsAFrameFedOneByteAtATime() {
        byte[] b0 = SpecFrames.scan361At1000Mm();
        for (int i = 0; i < b0.length; i++) {
            parser.feed(b0, i, 1, i * 1000L);
        }
        assertThat(out.frames).containsExactly(b0);
        assertThat(parser.junkBytes()).isZero();
    }

    @Test
    void reportsAckAndNakOutsideFrames() {
        feed(concat(SpecFrames.hex("06"), A0_OK, SpecFrames.hex("15")), 0);
        assertThat(out.significant()).containsExactly("ack", "frame A0", "nak");
        assertThat(parser.acks()).isEqualTo(1);
        assertThat(parser.naks()).isEqualTo(1);
    }

    @Test
    void countsBytesOutsideFramesAsJunk() {
        feed(concat(SpecFrames.hex("55 AA 00"), SpecFrames.reply(0xB2), SpecFrames.hex("FF")), 0);
        assertThat(out.frames).hasSize(1);
        assertThat(parser.junkBytes()).isEqualTo(4);
    }

    @Test
    void advancesOneByteAfterABadChecksumSoAFrameInsideTheFalseOneIsFound() {
        // a false header claiming 9 payload bytes, directly followed by a real 9-byte A0 frame: the
        // false candidate's 15 bytes swallow the real frame, which only a one-byte advance recovers
        byte[] a0 = A0_OK;
        feed(concat(SpecFrames.hex("02 80 09 00"), a0, SpecFrames.hex("00 00")), 0);
        assertThat(out.frames).containsExactly(a0);
        assertThat(parser.badChecksums()).isEqualTo(1);
    }

    @Test
    void treatsALengthAbove812AsJunk() {
        byte[] a0 = A0_OK;
        feed(concat(SpecFrames.hex("02 80 2D 03"), a0), 0);
        assertThat(out.frames).containsExactly(a0);
        assertThat(parser.badChecksums()).isZero();
        assertThat(parser.junkBytes()).isEqualTo(4);
    }

    @Test
    void treatsAHostAddressAsJunk() {
        byte[] a0 = A0_OK;
        feed(concat(SpecFrames.frame(0x00, new byte[] {0x31}), a0), 0);
        assertThat(out.frames).containsExactly(a0);
    }

    @Test
    void acceptsOnlyTheConfiguredAddressWhenGivenOne() {
        TelegramParser only1 = new TelegramParser(out, 0x81, TelegramParser.DEFAULT_INTER_BYTE_TIMEOUT_NANOS);
        byte[] fromAddress0 = A0_OK;
        byte[] fromAddress1 = SpecFrames.frame(0x81, SpecFrames.hex("A0 00 10"));
        byte[] both = concat(fromAddress0, fromAddress1);
        only1.feed(both, 0, both.length, 0);
        assertThat(out.frames).containsExactly(fromAddress1);
    }

    @Test
    void waitsForTheRestOfAFrameAcrossChunks() {
        byte[] ba = SpecFrames.textReply(0xBA, SpecFrames.TYPE);
        parser.feed(ba, 0, 10, 0);
        assertThat(out.frames).isEmpty();
        assertThat(parser.hasPendingCandidate()).isTrue();
        parser.feed(ba, 10, ba.length - 10, 5 * MS);
        assertThat(out.frames).containsExactly(ba);
    }

    @Test
    void givesUpATruncatedFrameAfterTheInterByteTimeoutAndFindsWhatFollows() {
        byte[] b0 = SpecFrames.scan361At1000Mm();
        byte[] a0 = A0_OK;
        // stream cut after 300 bytes, then the reply to 20 25, then silence
        feed(concat(Arrays.copyOf(b0, 300), SpecFrames.hex("06"), a0), 0);
        assertThat(out.frames).isEmpty();
        assertThat(parser.deadlineNanos()).isEqualTo(TelegramParser.DEFAULT_INTER_BYTE_TIMEOUT_NANOS);

        parser.onTick(TelegramParser.DEFAULT_INTER_BYTE_TIMEOUT_NANOS - 1);
        assertThat(out.frames).isEmpty();

        parser.onTick(TelegramParser.DEFAULT_INTER_BYTE_TIMEOUT_NANOS);
        assertThat(out.significant()).containsExactly("ack", "frame A0");
        assertThat(parser.timeouts()).isEqualTo(1);
        assertThat(parser.hasPendingCandidate()).isFalse();
    }

    @Test
    void flushGivesUpEveryPendingCandidate() {
        byte[] a0 = A0_OK;
        // two nested truncated headers before a short frame
        feed(concat(SpecFrames.hex("02 80 00 02 02 80 F0 01"), a0), 0);
        parser.flush();
        assertThat(out.frames).containsExactly(a0);
        assertThat(parser.timeouts()).isEqualTo(2);
        assertThat(parser.junkBytes()).isEqualTo(8);
    }

    @Test
    void recoversTheSpecResyncScenarioFedIn37ByteChunks() {
        // spec §20.2 "Resync unit test"
        byte[] b0 = SpecFrames.scan361At1000Mm();
        byte[] stream = concat(SpecFrames.hex("55 02 80 FF 13"), Arrays.copyOf(b0, 300), SpecFrames.hex("06"),
                SpecFrames.textReply(0xBA, SpecFrames.TYPE), SpecFrames.hex("15"),
                A0_OK, b0);
        for (int off = 0; off < stream.length; off += 37) {
            parser.feed(stream, off, Math.min(37, stream.length - off), off * 1000L);
        }
        assertThat(out.events.stream().filter(e -> e.startsWith("frame")).toList())
                .containsExactly("frame BA", "frame A0", "frame B0");
        assertThat(out.significant()).contains("ack", "nak");
        assertThat(parser.badChecksums() + parser.junkBytes()).isPositive();
        assertThat(out.frames.get(2)).isEqualTo(b0);
    }

    @Test
    void accountsForEveryByteExactlyOnce() {
        byte[] b0 = SpecFrames.scan361At1000Mm();
        byte[] stream = concat(SpecFrames.hex("55 02 80 FF 13 06"), Arrays.copyOf(b0, 123), b0,
                SpecFrames.hex("15 02 80"), SpecFrames.reply(0xB2), SpecFrames.hex("02"));
        feed(stream, 0);
        parser.flush();
        long inFrames = out.frames.stream().mapToLong(f -> f.length).sum();
        assertThat(inFrames + parser.acks() + parser.naks() + parser.junkBytes()).isEqualTo(stream.length);
        assertThat(out.junkBytes).isEqualTo(parser.junkBytes());
        assertThat(parser.position()).isEqualTo(stream.length);
    }

    @Test
    void reportsStreamPositionsOfFrames() {
        byte[] a0 = A0_OK;
        feed(SpecFrames.hex("00 00 00"), 0);
        feed(a0, 1);
        feed(a0, 2);
        assertThat(out.framePositions).containsExactly(3L, 12L);
    }

    @Test
    void handlesChunksLargerThanItsBuffer() {
        byte[] b0 = SpecFrames.scan361At1000Mm();
        int copies = 100; // 73 kB in one chunk
        byte[] stream = new byte[b0.length * copies];
        for (int i = 0; i < copies; i++) {
            System.arraycopy(b0, 0, stream, i * b0.length, b0.length);
        }
        feed(stream, 0);
        assertThat(out.frames).hasSize(copies);
        assertThat(parser.junkBytes()).isZero();
    }

    @Test
    void resetDiscardsBufferedBytesAsJunk() {
        byte[] ba = SpecFrames.textReply(0xBA, SpecFrames.TYPE);
        parser.feed(ba, 0, 10, 0);
        parser.reset();
        assertThat(parser.hasPendingCandidate()).isFalse();
        assertThat(parser.junkBytes()).isEqualTo(10);
        parser.feed(ba, 10, ba.length - 10, 1);
        assertThat(out.frames).isEmpty();
    }

    @Test
    void refusesReentrantCallsFromTheListener() {
        TelegramParser[] self = new TelegramParser[1];
        self[0] = new TelegramParser((frame, offset, length, position) -> self[0].reset());
        byte[] a0 = A0_OK;
        assertThatThrownBy(() -> self[0].feed(a0, 0, a0.length, 0)).isInstanceOf(IllegalStateException.class);
    }
}
