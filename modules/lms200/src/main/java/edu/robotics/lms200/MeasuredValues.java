package edu.robotics.lms200;

import edu.robotics.framework.data.RangeState;

/**
 * A decoded B0h telegram (spec §12): the count word (number of values, partial-scan flag and raster,
 * unit), every value split into distance and flag bits according to the measuring mode, the special
 * codes mapped to explicit {@link RangeState}s, the optional real-time indices and the status byte.
 * Immutable; arrays are never exposed.
 */
public final class MeasuredValues implements Lms200Reply {
    /** Reply code of measured values. */
    public static final int CODE = 0xB0;

    private static final RangeState[] STATES = RangeState.values();

    private final int address;
    private final int countWord;
    private final MeasuringMode mode;
    private final int[] distances;
    private final byte[] flags;
    private final byte[] states;
    private final int scanIndex;
    private final int telegramIndex;
    private final int status;

    private MeasuredValues(int address, int countWord, MeasuringMode mode, int[] distances, byte[] flags,
                           byte[] states, int scanIndex, int telegramIndex, int status) {
        this.address = address;
        this.countWord = countWord;
        this.mode = mode;
        this.distances = distances;
        this.flags = flags;
        this.states = states;
        this.scanIndex = scanIndex;
        this.telegramIndex = telegramIndex;
        this.status = status;
    }

    /** Decodes a B0h telegram. */
    public static MeasuredValues decode(Telegram t, MeasuringMode mode) {
        byte[] p = t.payloadArray();
        return decodePayload(p, 0, p.length, t.address(), mode);
    }

    /**
     * Decodes a B0h payload in place ({@code a[off]} is the B0h code, {@code len} the LEN field),
     * for the streaming path that decodes straight from the parser's buffer.
     *
     * @throws TelegramFormatException when LEN does not fit the count word
     */
    public static MeasuredValues decodePayload(byte[] a, int off, int len, int address, MeasuringMode mode) {
        if (len < 4 || (a[off] & 0xFF) != CODE) {
            throw new TelegramFormatException("not a B0h telegram");
        }
        int countWord = (a[off + 1] & 0xFF) | (a[off + 2] & 0xFF) << 8;
        int n = countWord & 0x03FF;
        int withoutIndices = 1 + 2 + 2 * n + 1;
        boolean indices;
        if (len == withoutIndices) {
            indices = false;
        } else if (len == withoutIndices + 2) {
            indices = true;
        } else {
            throw new TelegramFormatException("B0h with " + n + " values needs LEN " + withoutIndices + " (or "
                    + (withoutIndices + 2) + " with real-time indices), not " + len);
        }
        DistanceUnit unit = DistanceUnit.ofCode(countWord >>> 14);
        int bits = mode.distanceBits();
        int mask = mode.distanceMask();
        int firstCode = mode.firstCode();
        boolean distancesUsable = mode.measuresDistance() && unit != DistanceUnit.RESERVED;
        boolean dazzleFlag = mode.hasDazzleFlag();
        int[] distances = new int[n];
        byte[] flags = new byte[n];
        byte[] states = new byte[n];
        int q = off + 3;
        for (int i = 0; i < n; i++, q += 2) {
            int w = (a[q] & 0xFF) | (a[q + 1] & 0xFF) << 8;
            int d = w & mask;
            int f = bits >= 16 ? 0 : w >>> bits;
            distances[i] = d;
            flags[i] = (byte) f;
            RangeState s;
            if (!distancesUsable) {
                s = RangeState.INVALID;
            } else if (d >= firstCode) {
                s = codeState(mask - d);
            } else if (dazzleFlag && (f & 0x4) != 0) {
                s = RangeState.DAZZLED;
            } else {
                s = RangeState.VALID;
            }
            states[i] = (byte) s.ordinal();
        }
        int scanIndex = -1;
        int telegramIndex = -1;
        if (indices) {
            scanIndex = a[q] & 0xFF;
            telegramIndex = a[q + 1] & 0xFF;
        }
        int status = a[off + len - 1] & 0xFF;
        return new MeasuredValues(address, countWord, mode, distances, flags, states, scanIndex, telegramIndex,
                status);
    }

    /** The state of a special code, given as {@code mask - value} (spec §12.4). */
    static RangeState codeState(int belowMask) {
        return switch (belowMask) {
            case 0 -> RangeState.NO_ECHO;     // 1FFF: no stop signal
            case 1 -> RangeState.DAZZLED;     // 1FFE: dazzling
            case 2 -> RangeState.OVERFLOW;    // 1FFD: operation overflow
            case 4 -> RangeState.LOW_SIGNAL;  // 1FFB: signal-to-noise ratio too small
            case 8 -> RangeState.TOO_FAR;     // 1FF7: value greater than maximum
            default -> RangeState.INVALID;    // 1FFA channel error, undocumented 1FF8/1FF9/1FFC
        };
    }

    @Override
    public int code() {
        return CODE;
    }

    @Override
    public int status() {
        return status;
    }

    /** The address byte of the sending device (80h for address 0). */
    public int address() {
        return address;
    }

    /** The raw count word (block A). */
    public int countWord() {
        return countWord;
    }

    /** Number of values (count word bits 9..0). */
    public int count() {
        return distances.length;
    }

    /** The unit of the distances (count word bits 15..14). */
    public DistanceUnit unit() {
        return DistanceUnit.ofCode(countWord >>> 14);
    }

    /** Count word bit 13: an interlaced partial scan of one mirror rotation. */
    public boolean partial() {
        return (countWord & 0x2000) != 0;
    }

    /** Count word bits 12..11: raster of a partial scan, 0..3 for x.00, x.25, x.50, x.75 deg. */
    public int raster() {
        return (countWord >>> 11) & 0x3;
    }

    /** The measuring mode the values were decoded with. */
    public MeasuringMode measuringMode() {
        return mode;
    }

    /** Value {@code i}'s distance bits in device units (meaningful when its state is not a code). */
    public int distance(int i) {
        return distances[i];
    }

    /** Value {@code i}'s flag bits (the bits above the distance), right-aligned. */
    public int flags(int i) {
        return flags[i] & 0xFF;
    }

    public RangeState state(int i) {
        return STATES[states[i]];
    }

    /** Whether value {@code i} is a usable distance. */
    public boolean isValid(int i) {
        return states[i] == 0;
    }

    /**
     * Value {@code i} in millimetres: the distance scaled by the unit when it is a distance (also for
     * dazzle-flagged values), 0 when it is a special code or the unit is reserved.
     */
    public int rangeMm(int i) {
        RangeState s = STATES[states[i]];
        if (s == RangeState.VALID || (s == RangeState.DAZZLED && distances[i] < mode.firstCode())) {
            return distances[i] * unit().millimetres();
        }
        return 0;
    }

    /** All ranges in mm ({@link #rangeMm(int)}). */
    public int[] rangesMm() {
        int[] out = new int[distances.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = rangeMm(i);
        }
        return out;
    }

    /** All states. */
    public RangeState[] states() {
        RangeState[] out = new RangeState[states.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = STATES[states[i]];
        }
        return out;
    }

    /** Whether the telegram carried real-time indices (77h block C bit 1). */
    public boolean hasRealTimeIndices() {
        return scanIndex >= 0;
    }

    /** Scan index (mod 256, +1 per mirror rotation), or -1 when absent. */
    public int scanIndex() {
        return scanIndex;
    }

    /** Telegram index (mod 256, +1 per B0h telegram), or -1 when absent. */
    public int telegramIndex() {
        return telegramIndex;
    }

    /** Largest distance this mode and unit can report, in mm. */
    public int maxRangeMm() {
        return mode.maxDistanceUnits() * Math.max(1, unit().millimetres());
    }

    @Override
    public String toString() {
        return "MeasuredValues[" + count() + " values, " + unit().symbol() + (partial() ? ", partial raster "
                + raster() : "") + ", mode " + mode + ", status " + Integer.toHexString(status) + "]";
    }
}
