package edu.robotics.hokuyo;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.RangeState;

/**
 * Turns a {@link HokuyoScan} into the {@link LaserRangeScanData} every laser sensor posts: ranges in
 * mm with a {@link RangeState} per reading ({@link ErrorCodeTable}), in the laser frame (x forward,
 * y left, angles counter-clockwise), each value at the angle and time of the first step of its group
 * (spec §6). Mounted upside down, the scan is mirrored so angles stay counter-clockwise seen from
 * above. Immutable and thread-safe.
 */
public final class ScanConverter {
    private final String frameId;
    private final boolean upsideDown;
    private final Pose2D mount;

    public ScanConverter(String frameId, boolean upsideDown) {
        this(frameId, upsideDown, null);
    }

    /**
     * @param mount where the laser sits on the robot ({@code base_link -> laser}, mm and rad), carried by every
     *              scan; null: not known
     */
    public ScanConverter(String frameId, boolean upsideDown, Pose2D mount) {
        this.frameId = frameId;
        this.upsideDown = upsideDown;
        this.mount = mount;
    }

    /** The scan as posted, numbered {@code scanCounter}. */
    public LaserRangeScanData convert(HokuyoScan scan, long scanCounter) {
        ScanReply reply = scan.reply();
        SensorParameters p = scan.parameters();
        ScanRequest request = reply.request();
        int width = request.command().width();
        ErrorCodeTable table = ErrorCodeTable.of(p);
        int n = reply.count();
        int group = request.groupSize();
        double startRad = p.angleRad(request.startStep());
        double stepRad = group * p.stepAngleRad();
        long increment = Math.round(group * p.stepPeriodNanos());
        long acquisition = scan.acquisitionNanos();

        int[] ranges = new int[n];
        RangeState[] states = new RangeState[n];
        for (int i = 0; i < n; i++) {
            int at = upsideDown ? n - 1 - i : i;
            int v = reply.value(i);
            ranges[at] = v;
            states[at] = table.classify(v, p, width);
        }
        if (upsideDown) {
            startRad = -(startRad + (n - 1) * stepRad);
            acquisition += (n - 1) * increment;
            increment = -increment;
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
                .maxRangeMm(ErrorCodeTable.maxValidMm(p, width))
                .timeIncrementNanos(increment)
                .build();
    }
}
