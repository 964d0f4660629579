package edu.robotics.lms200;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.RangeState;

/**
 * Turns decoded B0h values into a {@link LaserRangeScanData} in the robot's laser frame (x forward,
 * y left): angles, mounting (upside down mirrors the scan), millimetres, per-reading states and
 * timestamps. Immutable and thread-safe.
 *
 * <p>Geometry (spec §10): value i of a complete scan lies at {@code first + i * step} in the sensor
 * frame (0 deg on the right, counter-clockwise), i.e. at {@code first - 90 deg + i * step} with x
 * forward: -90 deg for the 180 deg variants, -50 deg (the 40 deg offset) for the 100 deg ones. The
 * variant is recognised from the value count (181, 361, 101, 201, 401), which is unambiguous, so a
 * scanner that ignored a variant request is still decoded correctly. Partial scans (count-word bit 13)
 * are one rotation's 1 deg raster, shifted by 0.25 deg per raster step.
 *
 * <p>Timing (spec §11, §19): the LMS sends a scan after its last rotation ends, so reading 0 was
 * measured {@code transfer + rotations * 13.32 ms} before the last byte arrived; the transfer time
 * is the wire time at the link's baud rate, and at 500 kBd at most 508 bytes leave per rotation.
 * Within a rotation one degree takes 13.32 ms / 360. In the 0.5 deg variants odd indices come from
 * the second rotation: {@code interlaceOffsetNanos} = 13.32 ms. The 0.25 deg variant interlaces four
 * rotations, which the single odd-index offset cannot express: readings are then stamped with the
 * mean of their rotations (error up to +-13.32 ms, documented in docs/lms200.md).
 */
public final class ScanConverter {
    /** One mirror rotation: 75 Hz. */
    public static final long ROTATION_NANOS = 13_320_000L;
    /** At most this many bytes leave the LMS per rotation (TL p22). */
    public static final int BYTES_PER_ROTATION_CAP = 508;

    private final String frameId;
    private final boolean upsideDown;
    private final Pose2D mount;

    /**
     * @param frameId    the laser's coordinate frame name
     * @param upsideDown the scanner is mounted upside down: its counter-clockwise sweep is clockwise
     *                   seen from above
     */
    public ScanConverter(String frameId, boolean upsideDown) {
        this(frameId, upsideDown, null);
    }

    /**
     * @param frameId    the laser's coordinate frame name
     * @param upsideDown the scanner is mounted upside down (see above)
     * @param mount      where the laser sits on the robot ({@code base_link -> laser}, mm and rad), carried by
     *                   every scan; null: not known
     */
    public ScanConverter(String frameId, boolean upsideDown, Pose2D mount) {
        this.frameId = frameId;
        this.upsideDown = upsideDown;
        this.mount = mount;
    }

    /**
     * Converts one telegram.
     *
     * @param frameEndNanos clock time at which the last byte of the frame arrived
     * @param frameBytes    size of the whole frame on the wire, STX through checksum
     * @param wireBaud      the serial rate the frame travelled at (on TCP: the configured rate)
     * @param scanCounter   the sensor's running scan number
     * @throws TelegramFormatException when the count is no complete scan of a known variant
     */
    public LaserRangeScanData convert(MeasuredValues v, long frameEndNanos, int frameBytes, int wireBaud,
                                      long scanCounter) {
        int n = v.count();
        double firstSensorDeg;
        double stepDeg;
        int rotations;
        long increment;
        long interlace;
        if (v.partial()) {
            if (n != 181 && n != 180) {
                throw new TelegramFormatException("a partial scan has 181 or 180 values, not " + n);
            }
            firstSensorDeg = 0.25 * v.raster();
            stepDeg = 1.0;
            rotations = 1;
            increment = ROTATION_NANOS / 360;
            interlace = 0;
        } else {
            ScanVariant variant = variantOfCount(n);
            firstSensorDeg = variant.firstAngleSensorDeg();
            stepDeg = variant.stepDeg();
            rotations = variant.rotationsPerScan();
            increment = Math.round(ROTATION_NANOS / 360.0 * stepDeg);
            interlace = rotations == 1 ? 0 : ROTATION_NANOS;
        }
        long acquisition = frameEndNanos - transferNanos(frameBytes, wireBaud) - rotations * ROTATION_NANOS;
        if (rotations == 4) {
            // even indices come from rotations 1 and 3, odd ones from 2 and 4: stamp each group with its mean
            acquisition += ROTATION_NANOS;
        }
        double startRad = Math.toRadians(firstSensorDeg - 90.0);
        double stepRad = Math.toRadians(stepDeg);

        int[] ranges = new int[n];
        RangeState[] states = new RangeState[n];
        if (!upsideDown) {
            for (int i = 0; i < n; i++) {
                ranges[i] = v.rangeMm(i);
                states[i] = v.state(i);
            }
        } else {
            for (int i = 0; i < n; i++) {
                ranges[n - 1 - i] = v.rangeMm(i);
                states[n - 1 - i] = v.state(i);
            }
            // mirrored: the old last reading comes first; its time is the latest of the even group
            startRad = -(startRad + (n - 1) * stepRad);
            acquisition += (n - 1) * increment;
            increment = -increment;
            if (n % 2 == 0 && interlace != 0) {
                throw new IllegalStateException("an interlaced scan with an even count cannot be mirrored");
            }
        }
        return LaserRangeScanData.builder()
                .mount(mount)
                .frameId(frameId)
                .scanCounter(scanCounter)
                .acquisitionNanos(acquisition)
                .startAngleRad(startRad)
                .angleStepRad(stepRad)
                .rangesMm(ranges)
                .states(states)
                .maxRangeMm(v.maxRangeMm())
                .timeIncrementNanos(increment)
                .interlaceOffsetNanos(interlace)
                .build();
    }

    /**
     * Time from the first byte of a frame leaving the LMS to the last one arriving, at a serial rate.
     * Rates at or above 500 kBd are limited by the 508-bytes-per-rotation output cap.
     */
    public static long transferNanos(int frameBytes, int baud) {
        if (baud <= 0) {
            return 0;
        }
        if (baud < 500_000 || frameBytes <= BYTES_PER_ROTATION_CAP) {
            return BaudRate.wireNanos(frameBytes, baud);
        }
        int fullRotations = (frameBytes - 1) / BYTES_PER_ROTATION_CAP;
        int last = frameBytes - fullRotations * BYTES_PER_ROTATION_CAP;
        return fullRotations * ROTATION_NANOS + BaudRate.wireNanos(last, baud);
    }

    /** Whether {@link #convert} accepts these values: a partial scan or a complete scan of a known variant. */
    public static boolean isConvertible(MeasuredValues v) {
        if (v.partial()) {
            return v.count() == 181 || v.count() == 180;
        }
        for (ScanVariant s : ScanVariant.values()) {
            if (s.valueCount() == v.count()) {
                return true;
            }
        }
        return false;
    }

    /** The variant whose complete scan has {@code count} values. */
    public static ScanVariant variantOfCount(int count) {
        for (ScanVariant v : ScanVariant.values()) {
            if (v.valueCount() == count) {
                return v;
            }
        }
        throw new TelegramFormatException("B0h with " + count + " values is no complete scan of a known variant"
                + " (181, 361, 101, 201 or 401 values); sub-range output is not supported");
    }
}
