package edu.robotics.lms200;

/**
 * The SICK LMS2xx telegram checksum (TL §9, spec §4): polynomial 8005h, seed 0, no reflection, no
 * final XOR, but the register shifts one bit per byte and a 16-bit window of (previous byte, current
 * byte) is XORed in. It is not any of the standard CRC-16 variants, so no library implements it.
 */
public final class Lms200Crc {

    private Lms200Crc() {
    }

    /** The checksum of {@code len} bytes starting at {@code off} (a frame from STX through the status byte). */
    public static int compute(byte[] data, int off, int len) {
        int crc = 0;
        int prev = 0;
        int end = off + len;
        for (int i = off; i < end; i++) {
            int b = data[i] & 0xFF;
            // Branch-free form of "if the top bit is set, shift and XOR 8005h": the top bit of a
            // checksum register is random, so a branch would be mispredicted half of the time.
            crc = ((crc << 1) & 0xFFFE) ^ (-(crc >>> 15) & 0x8005);
            crc ^= (prev << 8) | b;
            prev = b;
        }
        return crc & 0xFFFF;
    }

    /** The checksum of a whole array. */
    public static int compute(byte[] data) {
        return compute(data, 0, data.length);
    }
}
