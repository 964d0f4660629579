package edu.robotics.lms200;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.HexFormat;

/**
 * LMS200 telegrams built by hand from the protocol spec ({@code docs/lms200-protocol.md} in the shared
 * reference: §3 framing, §4 the CRC, §12 B0h, §14 the B1h status block, §15 the configuration block),
 * for the fake devices and the tests that feed the driver. Nothing here uses the production encoder
 * ({@link Telegram}, {@link Lms200Crc}) or the vector file, so the fakes work without {@code ../shared}
 * and a bug in the encoder cannot hide in a fake built on it; {@code SpecFramesTest} cross-checks
 * these frames against the real device's vectors when the file is there. Public, in the test-jar.
 */
public final class SpecFrames {
    /** Address byte of device 0's replies. */
    public static final int DEVICE = 0x80;
    /** The status byte a healthy LMS200 sends (spec §17: no error, a type-6 device). */
    public static final int STATUS_OK = 0x10;
    /** Configuration part 1 of the spec's example (TL Table 6-8): mode 00h, unit mm, no real-time indices. */
    public static final String DEFAULT_CONFIGURATION = "00 00 70 00 00 00 01 00 00 02 02 00 00 00 00 00 00 00 00 00"
            + " 00 00 00 00 00 00 00 00 00 00 00 00 02 00";
    /** The type string of the spec's power-on example (an LMS200 with firmware V02.10). */
    public static final String TYPE = "LMS200;301063;V02.10 ";

    private SpecFrames() {
    }

    /**
     * The checksum of spec §4, written out as the spec gives it: a 16-bit register shifted one bit per
     * byte (polynomial 8005h) with the window (previous byte, current byte) XORed in.
     */
    public static int crc(byte[] bytes, int off, int len) {
        int crc = 0;
        int previous = 0;
        for (int i = off; i < off + len; i++) {
            int b = bytes[i] & 0xFF;
            crc = (crc & 0x8000) != 0 ? ((crc & 0x7FFF) << 1) ^ 0x8005 : (crc << 1) & 0xFFFF;
            crc ^= (previous << 8) | b;
            previous = b;
        }
        return crc & 0xFFFF;
    }

    /** {@code 02 ADR LEN_lo LEN_hi payload CRC_lo CRC_hi}. */
    public static byte[] frame(int address, byte[] payload) {
        byte[] f = new byte[payload.length + 6];
        f[0] = 0x02;
        f[1] = (byte) address;
        f[2] = (byte) payload.length;
        f[3] = (byte) (payload.length >>> 8);
        System.arraycopy(payload, 0, f, 4, payload.length);
        int c = crc(f, 0, payload.length + 4);
        f[payload.length + 4] = (byte) c;
        f[payload.length + 5] = (byte) (c >>> 8);
        return f;
    }

    /** A reply of device 0: the reply code, {@code data}, the status byte 10h. */
    public static byte[] reply(int code, byte... data) {
        byte[] p = new byte[data.length + 2];
        p[0] = (byte) code;
        System.arraycopy(data, 0, p, 1, data.length);
        p[p.length - 1] = STATUS_OK;
        return frame(DEVICE, p);
    }

    /** A reply of device 0 with text after the code (BAh type string, 90h power-on message). */
    public static byte[] textReply(int code, String text) {
        return reply(code, text.getBytes(StandardCharsets.US_ASCII));
    }

    /**
     * The payload of a complete frame (STX through CRC) whose framing and checksum hold, or null when
     * they do not (what a device answers with NAK).
     */
    public static byte[] payloadOf(byte[] frame) {
        if (frame.length < 7 || (frame[0] & 0xFF) != 0x02) {
            return null;
        }
        int len = (frame[2] & 0xFF) | (frame[3] & 0xFF) << 8;
        if (len + 6 != frame.length) {
            return null;
        }
        int stored = (frame[len + 4] & 0xFF) | (frame[len + 5] & 0xFF) << 8;
        return stored == crc(frame, 0, len + 4) ? Arrays.copyOfRange(frame, 4, len + 4) : null;
    }

    /**
     * A B0h scan (spec §12): the count word (value count in bits 0-9, the unit in bits 14-15), the value
     * words, the status byte.
     *
     * @param unit 0 cm, 1 mm
     */
    public static byte[] scan(int[] words, int unit) {
        int countWord = words.length | unit << 14;
        byte[] d = new byte[2 + 2 * words.length];
        d[0] = (byte) countWord;
        d[1] = (byte) (countWord >>> 8);
        for (int i = 0; i < words.length; i++) {
            d[2 + 2 * i] = (byte) words[i];
            d[3 + 2 * i] = (byte) (words[i] >>> 8);
        }
        return reply(0xB0, d);
    }

    /** A 361-value scan in mm, every value 1000 (1 m). */
    public static byte[] scan361At1000Mm() {
        int[] w = new int[361];
        Arrays.fill(w, 1000);
        return scan(w, 1);
    }

    /** The fields of a B1h status block a fake fills in; the rest are those of the real unit of spec §14. */
    public record Status(int operatingMode, int measuringMode, int angleDeg, int resolutionCentiDeg, int baudCode,
                         int unit) {
        /** What the real LMS200 of spec §14 reported: values on request, mode 04h, 180/0.5, 38400, mm. */
        public static Status ofTheRealUnit() {
            return new Status(0x25, 0x04, 180, 50, 0x8019, 1);
        }
    }

    /**
     * The 152 status bytes of a B1h telegram, {@code result[i - 1]} being payload[i] of spec §14's
     * table: firmware "V02.19 ", serial "05270497", motor 148 µs per 1/90 rotation, restart mode 2,
     * evaluation number 2, field set 1, laser on, boot PROM "V02.02 ", and the fields of {@code s}.
     */
    public static byte[] statusBytes(Status s) {
        byte[] b = new byte[152];
        put(b, 1, "V02.19 ");
        b[8 - 1] = (byte) s.operatingMode();
        b[9 - 1] = 0;                          // C: not defective
        put(b, 10, "05270497");
        word(b, 67, 148);                      // J: motor period
        b[102 - 1] = (byte) s.measuringMode(); // A2
        word(b, 107, s.angleDeg());            // A5
        word(b, 109, s.resolutionCentiDeg()); // A6
        b[111 - 1] = 2;                        // A7: restart mode
        word(b, 116, s.baudCode());            // B2
        b[118 - 1] = 2;                        // B3: evaluation number
        b[119 - 1] = 0;                        // B4: 9600 after power-on
        b[120 - 1] = 0;                        // B5: address
        b[121 - 1] = 1;                        // B6: active field set
        b[122 - 1] = (byte) s.unit();          // B7
        b[123 - 1] = 1;                        // B8: laser on
        put(b, 124, "V02.02 ");               // B9
        return b;
    }

    /** A complete B1h telegram. */
    public static byte[] status(Status s) {
        return reply(0xB1, statusBytes(s));
    }

    /** Spec §14 B2 codes of the active baud rate. */
    public static int baudCode(int baud) {
        return switch (baud) {
            case 9600 -> 0x8067;
            case 19200 -> 0x8033;
            case 38400 -> 0x8019;
            case 500_000 -> 0x8001;
            default -> throw new IllegalArgumentException("no LMS200 baud rate: " + baud);
        };
    }

    /** Bytes from hex text, {@code "02 80 03"}. */
    public static byte[] hex(String text) {
        return HexFormat.ofDelimiter(" ").parseHex(text);
    }

    /** Hex text of bytes, {@code "20 25"}. */
    public static String hex(byte[] bytes) {
        return HexFormat.ofDelimiter(" ").withUpperCase().formatHex(bytes);
    }

    private static void put(byte[] b, int payloadOffset, String text) {
        byte[] t = text.getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(t, 0, b, payloadOffset - 1, t.length);
    }

    private static void word(byte[] b, int payloadOffset, int value) {
        b[payloadOffset - 1] = (byte) value;
        b[payloadOffset] = (byte) (value >>> 8);
    }
}
