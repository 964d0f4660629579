package edu.robotics.lms200;

import java.nio.charset.StandardCharsets;

/**
 * Encoders for every host-to-LMS telegram the driver sends (spec §5.1, §7-§16). Each method returns a
 * complete frame, checksum included, addressed to one device. Immutable.
 */
public final class Lms200Commands {
    /** Command codes. */
    public static final int RESET = 0x10;
    public static final int SWITCH_MODE = 0x20;
    public static final int REQUEST_VALUES = 0x30;
    public static final int REQUEST_STATUS = 0x31;
    public static final int REQUEST_ERRORS = 0x32;
    public static final int REQUEST_TYPE = 0x3A;
    public static final int REQUEST_MEAN_SUBRANGE = 0x3F;
    public static final int SET_VARIANT = 0x3B;
    public static final int READ_CONFIGURATION = 0x74;
    public static final int WRITE_CONFIGURATION = 0x77;

    /** {@code 20h} sub-commands (operating modes). */
    public static final int MODE_INSTALLATION = 0x00;
    public static final int MODE_STREAM_ALL_VALUES = 0x24;
    public static final int MODE_VALUES_ON_REQUEST = 0x25;
    public static final int MODE_STREAM_PARTIAL_SCANS = 0x2A;
    public static final int MODE_STREAM_MEAN_SUBRANGE = 0x28;

    /** The factory installation password. */
    public static final String DEFAULT_PASSWORD = "SICK_LMS";

    private final int address;

    /**
     * @param address the device address: 0 (broadcast, what every known driver sends) or 1..127
     */
    public Lms200Commands(int address) {
        if (address < 0 || address > 0x7F) {
            throw new IllegalArgumentException("LMS address must be 0..127, not " + address);
        }
        this.address = address;
    }

    /** Commands for the broadcast address 0. */
    public static Lms200Commands broadcast() {
        return new Lms200Commands(0);
    }

    public int address() {
        return address;
    }

    /** {@code 20 25}: values on request only; stops a running stream. Also the baud-detection probe. */
    public byte[] valuesOnRequest() {
        return frame(SWITCH_MODE, MODE_VALUES_ON_REQUEST);
    }

    /** {@code 20 24}: continuous output of all values of every scan (B0h stream). */
    public byte[] streamAllValues() {
        return frame(SWITCH_MODE, MODE_STREAM_ALL_VALUES);
    }

    /** {@code 20 2A}: continuous interlaced partial scans, one per mirror rotation. */
    public byte[] streamPartialScans() {
        return frame(SWITCH_MODE, MODE_STREAM_PARTIAL_SCANS);
    }

    /**
     * {@code 20 28 n first last}: continuous mean values of values {@code first..last} (1-based) over
     * blocks of {@code n} scans, as BFh telegrams ({@link MeanSubrangeValues}). TL Table 7-13 prints n
     * as a WORD; this sends it as a BYTE (LEN 7), as sicktoolbox does against real units.
     */
    public byte[] streamMeanSubrange(int n, int first, int last) {
        checkMeanSubrange(n, first, last);
        return frame(SWITCH_MODE, MODE_STREAM_MEAN_SUBRANGE, n, first & 0xFF, first >>> 8, last & 0xFF, last >>> 8);
    }

    /** {@code 3F n first last} (TL Table 7-66): one BFh with the mean values of {@code first..last} over n scans. */
    public byte[] requestMeanSubrange(int n, int first, int last) {
        checkMeanSubrange(n, first, last);
        return frame(REQUEST_MEAN_SUBRANGE, n, first & 0xFF, first >>> 8, last & 0xFF, last >>> 8);
    }

    private static void checkMeanSubrange(int n, int first, int last) {
        if (n < 2 || n > 250) {
            throw new IllegalArgumentException("mean values are taken over 2..250 scans, not " + n);
        }
        if (first < 1 || last < first || last > 0x3FFF) {
            throw new IllegalArgumentException("a sub-range needs 1 <= first <= last (1-based value indices), not "
                    + first + ".." + last);
        }
    }

    /** {@code 20 4x}: switch the serial rate (the reply still comes at the old rate). */
    public byte[] switchBaud(BaudRate baud) {
        return frame(SWITCH_MODE, baud.modeCode());
    }

    /** {@code 20 00 <password>}: enter installation mode, needed before writing the configuration. */
    public byte[] installationMode(String password) {
        byte[] pw = password.getBytes(StandardCharsets.US_ASCII);
        if (pw.length != 8 || !password.matches("[0-9A-Za-z_]{8}")) {
            throw new IllegalArgumentException("the LMS password is exactly 8 characters from [0-9A-Za-z_]");
        }
        byte[] p = new byte[10];
        p[0] = SWITCH_MODE;
        p[1] = MODE_INSTALLATION;
        System.arraycopy(pw, 0, p, 2, 8);
        return Telegram.encodeFrame(address, p);
    }

    /** {@code 3B angle res}: select a variant (switch to values-on-request first, spec §8). */
    public byte[] setVariant(ScanVariant variant) {
        return Telegram.encodeFrame(address, new byte[] {SET_VARIANT,
            (byte) variant.angleDeg(), (byte) (variant.angleDeg() >>> 8),
            (byte) variant.resolutionCentiDeg(), (byte) (variant.resolutionCentiDeg() >>> 8)});
    }

    /** {@code 30 01}: request all values of one scan. */
    public byte[] requestScan() {
        return frame(REQUEST_VALUES, 0x01);
    }

    /** {@code 31}: request the 152-byte status block (B1h). */
    public byte[] requestStatus() {
        return frame(REQUEST_STATUS);
    }

    /** {@code 32}: request the error list (B2h). */
    public byte[] requestErrors() {
        return frame(REQUEST_ERRORS);
    }

    /** {@code 3A}: request the type string (BAh). */
    public byte[] requestType() {
        return frame(REQUEST_TYPE);
    }

    /** {@code 74}: read configuration part 1 (F4h). */
    public byte[] readConfiguration() {
        return frame(READ_CONFIGURATION);
    }

    /** {@code 77 <block>}: write configuration part 1 (installation mode only; an EEPROM cycle). */
    public byte[] writeConfiguration(ConfigurationBlock block) {
        byte[] bytes = block.bytes();
        byte[] p = new byte[bytes.length + 1];
        p[0] = WRITE_CONFIGURATION;
        System.arraycopy(bytes, 0, p, 1, bytes.length);
        return Telegram.encodeFrame(address, p);
    }

    /** {@code 10}: reset (replies 91h, then 90h after the restart, at 9600 Bd). */
    public byte[] reset() {
        return frame(RESET);
    }

    private byte[] frame(int... bytes) {
        byte[] p = new byte[bytes.length];
        for (int i = 0; i < bytes.length; i++) {
            p[i] = (byte) bytes[i];
        }
        return Telegram.encodeFrame(address, p);
    }
}
