package edu.robotics.lms200;

import edu.robotics.framework.data.RangeState;

/**
 * A decoded BFh telegram: the mean values of a sub-range of the scan over n scans, the reply to
 * {@code 3F n first last} and the stream of operating mode {@code 20 28} (TL Table 7-69; the layout is
 * in docs/lms200.md and sim/README.md). Payload offsets from the reply code: 0 {@code BF}; 1 n, the
 * scans averaged; 2-3 the first value index (1-based); 4-5 the last; 6-7 the count word (bits 0-13
 * k = last - first + 1, bits 14-15 the unit); then k values without flag bits; then, only when LEN
 * says so (LEN = 11 + 2k instead of 9 + 2k), the scan and telegram index; last the status byte.
 * Values of {@code mask - 8} and above (mask by the measuring mode) are codes, as in B0h. Immutable.
 */
public final class MeanSubrangeValues implements Lms200Reply {
    /** Reply code of mean sub-range values. */
    public static final int CODE = 0xBF;
    /** LEN of the shortest BFh: one value, no indices. */
    public static final int MIN_LENGTH = 11;

    private static final RangeState[] STATES = RangeState.values();

    private final int scansAveraged;
    private final int first;
    private final int countWord;
    private final MeasuringMode mode;
    private final int[] values;
    private final byte[] states;
    private final int scanIndex;
    private final int telegramIndex;
    private final int status;

    private MeanSubrangeValues(int scansAveraged, int first, int countWord, MeasuringMode mode, int[] values,
                               byte[] states, int scanIndex, int telegramIndex, int status) {
        this.scansAveraged = scansAveraged;
        this.first = first;
        this.countWord = countWord;
        this.mode = mode;
        this.values = values;
        this.states = states;
        this.scanIndex = scanIndex;
        this.telegramIndex = telegramIndex;
        this.status = status;
    }

    /**
     * Decodes a BFh telegram.
     *
     * @param mode the configured measuring mode: it sets which values are codes (the telegram does not say)
     * @throws TelegramFormatException when LEN, the indices and the count word do not agree
     */
    public static MeanSubrangeValues decode(Telegram t, MeasuringMode mode) {
        int len = t.length();
        if (t.code() != CODE) {
            throw new TelegramFormatException("not a BFh telegram");
        }
        if (len < MIN_LENGTH) {
            throw new TelegramFormatException("BFh has at least LEN " + MIN_LENGTH + " (n, first, last, count, one"
                    + " value, status), not " + len);
        }
        int n = t.u8(1);
        int first = t.u16(2);
        int last = t.u16(4);
        int countWord = t.u16(6);
        int k = countWord & 0x3FFF;
        if (first < 1 || last < first) {
            throw new TelegramFormatException("BFh sub-range " + first + ".." + last + " is empty or not 1-based");
        }
        if (k != last - first + 1) {
            throw new TelegramFormatException("BFh count word says " + k + " values, but " + first + ".." + last
                    + " holds " + (last - first + 1));
        }
        // the index bytes are there when LEN says so, whatever the configuration claims
        boolean indices;
        if (len == 9 + 2 * k) {
            indices = false;
        } else if (len == 11 + 2 * k) {
            indices = true;
        } else {
            throw new TelegramFormatException("BFh with " + k + " values needs LEN " + (9 + 2 * k) + " (or "
                    + (11 + 2 * k) + " with real-time indices), not " + len);
        }
        int mask = mode.distanceMask();
        boolean distances = mode.measuresDistance() && DistanceUnit.ofCode(countWord >>> 14) != DistanceUnit.RESERVED;
        int[] values = new int[k];
        byte[] states = new byte[k];
        for (int i = 0; i < k; i++) {
            int w = t.u16(8 + 2 * i);
            values[i] = w;
            RangeState s;
            if (!distances || w > mask) {
                s = RangeState.INVALID; // a value above the mode's distance bits cannot be a mean distance
            } else if (w >= mode.firstCode()) {
                s = MeasuredValues.codeState(mask - w);
            } else {
                s = RangeState.VALID;
            }
            states[i] = (byte) s.ordinal();
        }
        int scanIndex = indices ? t.u8(8 + 2 * k) : -1;
        int telegramIndex = indices ? t.u8(9 + 2 * k) : -1;
        return new MeanSubrangeValues(n, first, countWord, mode, values, states, scanIndex, telegramIndex, t.status());
    }

    @Override
    public int code() {
        return CODE;
    }

    @Override
    public int status() {
        return status;
    }

    /** n: how many scans were averaged (2..250). */
    public int scansAveraged() {
        return scansAveraged;
    }

    /** The 1-based index in the scan of the first value. */
    public int first() {
        return first;
    }

    /** The 1-based index in the scan of the last value. */
    public int last() {
        return first + values.length - 1;
    }

    /** Number of values. */
    public int count() {
        return values.length;
    }

    /** The raw count word. */
    public int countWord() {
        return countWord;
    }

    /** The unit of the values (count word bits 15-14). */
    public DistanceUnit unit() {
        return DistanceUnit.ofCode(countWord >>> 14);
    }

    /** The measuring mode the values were decoded with. */
    public MeasuringMode measuringMode() {
        return mode;
    }

    /** Value {@code i} (0 = the value at index {@link #first()}) as sent, in device units. */
    public int value(int i) {
        return values[i];
    }

    public RangeState state(int i) {
        return STATES[states[i]];
    }

    /** Value {@code i} in millimetres when it is a distance, else 0. */
    public int rangeMm(int i) {
        return states[i] == 0 ? values[i] * unit().millimetres() : 0;
    }

    /** Whether the telegram carried real-time indices (told by LEN). */
    public boolean hasRealTimeIndices() {
        return scanIndex >= 0;
    }

    /** Scan index (mod 256), or -1 when absent. */
    public int scanIndex() {
        return scanIndex;
    }

    /** Telegram index (mod 256), or -1 when absent. */
    public int telegramIndex() {
        return telegramIndex;
    }

    @Override
    public String toString() {
        return "MeanSubrangeValues[" + count() + " values " + first + ".." + last() + ", mean of " + scansAveraged
                + " scans, " + unit().symbol() + ", status " + Integer.toHexString(status) + "]";
    }
}
