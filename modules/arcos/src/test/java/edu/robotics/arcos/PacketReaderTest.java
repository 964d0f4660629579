package edu.robotics.arcos;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class PacketReaderTest {
    private final List<byte[]> got = new ArrayList<>();
    private final List<Integer> rejectedIds = new ArrayList<>();
    private final PacketReader reader = new PacketReader(
            (b, o, l) -> got.add(java.util.Arrays.copyOfRange(b, o, o + l)), (id, len) -> rejectedIds.add(id),
            100_000_000L);

    private static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            o.write(p, 0, p.length);
        }
        return o.toByteArray();
    }

    private void feed(byte[] b, long nanos) {
        reader.feed(b, 0, b.length, nanos);
    }

    @Test
    void skipsLeadingJunkSuchAsTheSerialWakeUpString() {
        feed(concat("WMS2\r".getBytes(), Commands.sync(0)), 0);
        assertThat(got).containsExactly(Commands.sync(0));
        assertThat(reader.junkBytes()).isEqualTo(5);
    }

    @Test
    void deliversPacketsSplitAcrossFeedsByteByByte() {
        byte[] all = concat(Commands.velocity(200), Commands.stop());
        for (int i = 0; i < all.length; i++) {
            reader.feed(all, i, 1, i);
        }
        assertThat(got).containsExactly(Commands.velocity(200), Commands.stop());
        assertThat(reader.junkBytes()).isZero();
    }

    @Test
    void afterABadChecksumTheNextIntactPacketIsFoundEvenInsideTheCorruptOne() {
        // a corrupt header whose COUNT swallows the following good packet
        byte[] corrupt = {(byte) 0xFA, (byte) 0xFB, 0x0A, 0x32, 0x01};
        byte[] good = Commands.velocity(-200);
        byte[] tail = Commands.pulse();
        feed(concat(corrupt, good, tail), 0);
        assertThat(got).containsExactly(good, tail);
        assertThat(reader.badChecksums()).isEqualTo(1);
        assertThat(rejectedIds).containsExactly(0x32);
        assertThat(reader.junkBytes()).isEqualTo(corrupt.length);
    }

    @Test
    void impossibleCountBytesAreSkippedWithoutWaiting() {
        byte[] bad = {(byte) 0xFA, (byte) 0xFB, 0x02, (byte) 0xFA, (byte) 0xFB, (byte) 0xF0};
        feed(concat(bad, Commands.stop()), 0);
        assertThat(got).containsExactly(Commands.stop());
        assertThat(reader.junkBytes()).isEqualTo(bad.length);
        assertThat(reader.badChecksums()).isZero();
    }

    @Test
    void anIncompletePacketIsAbandonedAfterTheInterByteTimeout() {
        byte[] p = Commands.velocity(200);
        reader.feed(p, 0, 5, 0);
        // the rest never comes; a new packet arrives 150 ms later
        feed(Commands.stop(), 150_000_000L);
        assertThat(got).containsExactly(Commands.stop());
        assertThat(reader.timeouts()).isEqualTo(1);
        assertThat(reader.junkBytes()).isEqualTo(5);
    }

    @Test
    void anIncompletePacketWithinTheTimeoutIsKept() {
        byte[] p = Commands.velocity(200);
        reader.feed(p, 0, 5, 0);
        reader.feed(p, 5, p.length - 5, 90_000_000L);
        assertThat(got).containsExactly(p);
        assertThat(reader.timeouts()).isZero();
    }

    @Test
    void finishCountsATruncatedTailAsJunk() {
        byte[] p = Commands.velocity(200);
        reader.feed(p, 0, 4, 0);
        assertThat(reader.pendingBytes()).isEqualTo(4);
        reader.finish();
        assertThat(reader.junkBytes()).isEqualTo(4);
        assertThat(reader.pendingBytes()).isZero();
    }

    @Test
    void finishRescansThePendingBytesAndDeliversAPacketBehindATruncatedHeader() {
        // FA FB 20 claims 32 bytes that never come; a PULSE (FA FB 03 00 00 00) follows inside them
        feed(PacketReaderTest.hex("FA FB 20 FA FB 03 00 00 00"), 0);
        assertThat(got).isEmpty();
        reader.finish();
        assertThat(got).containsExactly(PacketReaderTest.hex("FA FB 03 00 00 00"));
        assertThat(reader.junkBytes()).isEqualTo(3);
        assertThat(reader.pendingBytes()).isZero();
    }

    @Test
    void aPacketBehindATruncatedHeaderIsDeliveredOnTheFirstTickAfterTheTimeoutWhenNoMoreBytesCome() {
        byte[] stop = Commands.stop();
        feed(concat(PacketReaderTest.hex("FA FB 20"), stop), 0);
        reader.onTick(50_000_000L);
        assertThat(got).as("within the inter-byte timeout the long packet may still come").isEmpty();
        reader.onTick(100_000_001L);
        assertThat(got).containsExactly(stop);
        assertThat(reader.timeouts()).isEqualTo(1);
        assertThat(reader.junkBytes()).isEqualTo(3);
    }

    private static byte[] hex(String text) {
        return java.util.HexFormat.ofDelimiter(" ").parseHex(text);
    }

    @Test
    void aLoneHeaderByteAtTheEndWaitsForMore() {
        feed(new byte[] {0x11, (byte) 0xFA}, 0);
        assertThat(reader.pendingBytes()).isEqualTo(1);
        byte[] p = Commands.stop();
        reader.feed(p, 1, p.length - 1, 1);
        assertThat(got).containsExactly(p);
        assertThat(reader.junkBytes()).isEqualTo(1);
    }
}
