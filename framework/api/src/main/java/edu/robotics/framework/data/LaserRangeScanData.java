package edu.robotics.framework.data;

import edu.robotics.framework.Key;
import java.util.Arrays;
import java.util.Objects;
import java.util.Optional;

/**
 * One laser range scan, as every laser sensor posts it (LMS200, Hokuyo, replay): ranges in
 * millimetres with a per-reading {@link RangeState}, in the laser frame (x forward, y left, angles
 * counter-clockwise from x). Immutable: arrays are copied in, and read through accessors that copy or
 * index.
 *
 * <p>Reading {@code i} lies at angle {@code startAngleRad + i * angleStepRad}. Its measurement time
 * is {@code acquisitionNanos + i * timeIncrementNanos}, plus {@code interlaceOffsetNanos} for odd
 * {@code i} when the device interlaces two rotations (LMS200 0.5 deg mode: odd indices come from the
 * next rotation, 13.32 ms later).
 *
 * <p>A driver that knows where its laser sits on the robot carries that with every scan: {@link #mount()}
 * is the {@code base_link -> laser} transform (mm, rad; from the device parameter {@code lms200.mount}
 * or {@code hokuyo.mount}), which the detector, the localiser and the recorder read. Scans from files
 * that do not say (CARMEN logs, older recordings) have none.
 */
public final class LaserRangeScanData {

    /** Default key under which laser sensors post. */
    public static final Key<LaserRangeScanData> KEY = Key.of("laser/scan", LaserRangeScanData.class);

    private final String frameId;
    private final long scanCounter;
    private final long acquisitionNanos;
    private final double startAngleRad;
    private final double angleStepRad;
    private final int[] rangesMm;
    private final byte[] states;
    private final int maxRangeMm;
    private final long timeIncrementNanos;
    private final long interlaceOffsetNanos;
    private final Pose2D mount;

    private LaserRangeScanData(Builder b) {
        this.frameId = Objects.requireNonNull(b.frameId, "frameId");
        this.scanCounter = b.scanCounter;
        this.acquisitionNanos = b.acquisitionNanos;
        this.startAngleRad = b.startAngleRad;
        this.angleStepRad = b.angleStepRad;
        this.rangesMm = Objects.requireNonNull(b.rangesMm, "ranges").clone();
        this.maxRangeMm = b.maxRangeMm;
        this.timeIncrementNanos = b.timeIncrementNanos;
        this.interlaceOffsetNanos = b.interlaceOffsetNanos;
        this.mount = b.mount;
        if (b.states == null) {
            this.states = new byte[rangesMm.length];
        } else {
            if (b.states.length != rangesMm.length) {
                throw new IllegalArgumentException("states (" + b.states.length + ") and ranges ("
                        + rangesMm.length + ") differ in length");
            }
            this.states = new byte[rangesMm.length];
            for (int i = 0; i < rangesMm.length; i++) {
                this.states[i] = (byte) b.states[i].ordinal();
            }
        }
        if (!(angleStepRad > 0) || !Double.isFinite(startAngleRad)) {
            throw new IllegalArgumentException("angle step must be positive and start finite");
        }
        for (int i = 0; i < rangesMm.length; i++) {
            if (states[i] == 0 && rangesMm[i] < 0) {
                throw new IllegalArgumentException("reading " + i + " is VALID with a negative range");
            }
        }
    }

    public static Builder builder() {
        return new Builder();
    }

    /** A builder holding everything this scan holds, to change a field or two (e.g. restamp it). */
    public Builder toBuilder() {
        Builder b = new Builder().frameId(frameId).scanCounter(scanCounter).acquisitionNanos(acquisitionNanos)
                .startAngleRad(startAngleRad).angleStepRad(angleStepRad).rangesMm(rangesMm).states(states())
                .maxRangeMm(maxRangeMm).timeIncrementNanos(timeIncrementNanos)
                .interlaceOffsetNanos(interlaceOffsetNanos);
        return b.mount(mount);
    }

    /**
     * Where the laser sits on the robot: the {@code base_link -> laser} transform (x forward, y left,
     * mm; heading counter-clockwise, rad), when the driver knows it.
     */
    public Optional<Pose2D> mount() {
        return Optional.ofNullable(mount);
    }

    /** Name of the laser's coordinate frame, e.g. {@code "laser"}. */
    public String frameId() {
        return frameId;
    }

    /** The device's scan counter (or the sensor's own count), increasing. */
    public long scanCounter() {
        return scanCounter;
    }

    /** Clock time at which reading 0 was measured. */
    public long acquisitionNanos() {
        return acquisitionNanos;
    }

    public double startAngleRad() {
        return startAngleRad;
    }

    public double angleStepRad() {
        return angleStepRad;
    }

    /** Number of readings. */
    public int count() {
        return rangesMm.length;
    }

    /** Range of reading {@code i} in mm; meaningful only when {@link #state(int)} is VALID. */
    public int rangeMm(int i) {
        return rangesMm[i];
    }

    public RangeState state(int i) {
        return RangeState.ofOrdinal(states[i]);
    }

    public boolean isValid(int i) {
        return states[i] == 0;
    }

    /** Angle of reading {@code i} in the laser frame, radians. */
    public double angleRad(int i) {
        return startAngleRad + i * angleStepRad;
    }

    /** A copy of all ranges (mm). */
    public int[] rangesMm() {
        return rangesMm.clone();
    }

    /** Copies the ranges into {@code dest} (no allocation; for detectors with preallocated buffers). */
    public void copyRangesMm(int[] dest) {
        System.arraycopy(rangesMm, 0, dest, 0, rangesMm.length);
    }

    /** A copy of all states. */
    public RangeState[] states() {
        RangeState[] out = new RangeState[states.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = RangeState.ofOrdinal(states[i]);
        }
        return out;
    }

    /** Maximum measurable range of the device in this mode, mm. */
    public int maxRangeMm() {
        return maxRangeMm;
    }

    public long timeIncrementNanos() {
        return timeIncrementNanos;
    }

    public long interlaceOffsetNanos() {
        return interlaceOffsetNanos;
    }

    /** Measurement time of reading {@code i}. */
    public long readingTimeNanos(int i) {
        return acquisitionNanos + i * timeIncrementNanos + ((i & 1) == 1 ? interlaceOffsetNanos : 0);
    }

    /**
     * The scan's reference time: when its middle beam was measured (interlaced halves straddle it). A
     * scan placed with one pose is best placed with the pose at this time.
     */
    public long middleTimeNanos() {
        return acquisitionNanos + Math.round((rangesMm.length - 1) / 2.0 * timeIncrementNanos) + interlaceOffsetNanos / 2;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof LaserRangeScanData s && s.scanCounter == scanCounter
                && s.acquisitionNanos == acquisitionNanos && s.frameId.equals(frameId)
                && s.startAngleRad == startAngleRad && s.angleStepRad == angleStepRad
                && s.maxRangeMm == maxRangeMm && s.timeIncrementNanos == timeIncrementNanos
                && s.interlaceOffsetNanos == interlaceOffsetNanos && Objects.equals(s.mount, mount)
                && Arrays.equals(s.rangesMm, rangesMm) && Arrays.equals(s.states, states);
    }

    @Override
    public int hashCode() {
        return Objects.hash(scanCounter, acquisitionNanos, frameId, Arrays.hashCode(rangesMm));
    }

    @Override
    public String toString() {
        return "LaserRangeScanData[" + frameId + " #" + scanCounter + ", " + rangesMm.length + " readings from "
                + Math.toDegrees(startAngleRad) + " deg step " + Math.toDegrees(angleStepRad) + " deg]";
    }

    /** Builds a scan; the arrays are copied when {@link #build()} runs. */
    public static final class Builder {
        private String frameId = "laser";
        private long scanCounter;
        private long acquisitionNanos;
        private double startAngleRad = -Math.PI / 2;
        private double angleStepRad = Math.toRadians(0.5);
        private int[] rangesMm;
        private RangeState[] states;
        private int maxRangeMm = 8183;
        private long timeIncrementNanos;
        private long interlaceOffsetNanos;
        private Pose2D mount;

        public Builder frameId(String v) {
            frameId = v;
            return this;
        }

        public Builder scanCounter(long v) {
            scanCounter = v;
            return this;
        }

        public Builder acquisitionNanos(long v) {
            acquisitionNanos = v;
            return this;
        }

        public Builder startAngleRad(double v) {
            startAngleRad = v;
            return this;
        }

        public Builder angleStepRad(double v) {
            angleStepRad = v;
            return this;
        }

        /** Ranges in mm; with no states given, every reading is VALID. */
        public Builder rangesMm(int[] v) {
            rangesMm = v;
            return this;
        }

        public Builder states(RangeState[] v) {
            states = v;
            return this;
        }

        public Builder maxRangeMm(int v) {
            maxRangeMm = v;
            return this;
        }

        public Builder timeIncrementNanos(long v) {
            timeIncrementNanos = v;
            return this;
        }

        public Builder interlaceOffsetNanos(long v) {
            interlaceOffsetNanos = v;
            return this;
        }

        /** The {@code base_link -> laser} transform (mm, rad); null: not known. */
        public Builder mount(Pose2D v) {
            mount = v;
            return this;
        }

        public LaserRangeScanData build() {
            return new LaserRangeScanData(this);
        }
    }
}
