package edu.robotics.approach;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * Follows detected objects across scans in the world frame, so that an object seen once in noise
 * is not chased. Every scan's detections are associated with the tracks by nearest distance
 * within a gating radius (each detection to at most one track and back); unmatched detections
 * start tentative tracks. A track is confirmed once it was detected in at least N of the last M
 * scans; a tentative track with no detection in the last M scans is dropped. Confirmed tracks are
 * kept: they are the memory of where objects are. Not thread-safe.
 */
public final class ObjectTracker {
    private final double gateM;
    private final int hitsNeeded;
    private final int windowMask;
    private final List<TrackedObject> tracks = new ArrayList<>();
    private long nextId = 1;

    /**
     * @param gateM      largest distance between a detection and a track's centre to be the same object, m
     * @param hitsNeeded N: detections needed within the window
     * @param window     M: the window, in scans (at most 30)
     */
    public ObjectTracker(double gateM, int hitsNeeded, int window) {
        if (!(gateM > 0) || window < 1 || window > 30 || hitsNeeded < 1 || hitsNeeded > window) {
            throw new IllegalArgumentException("need gate > 0 and 1 <= N <= M <= 30: gate " + gateM + ", N "
                    + hitsNeeded + ", M " + window);
        }
        this.gateM = gateM;
        this.hitsNeeded = hitsNeeded;
        this.windowMask = (1 << window) - 1;
    }

    /** A detection in the world frame. */
    public record Detection(double xM, double yM, double radiusM) {
    }

    /** Adds one scan's detections (possibly none: a scan without the objects counts against tentative tracks). */
    public void update(List<Detection> detections) {
        for (TrackedObject t : tracks) {
            t.startScan(windowMask);
        }
        int d = detections.size();
        boolean[] used = new boolean[d];
        boolean[] matched = new boolean[tracks.size()];
        // greedy association, closest pairs first: with a gate well below the object spacing this equals the optimum
        List<double[]> pairs = new ArrayList<>();
        for (int i = 0; i < d; i++) {
            Detection det = detections.get(i);
            for (int j = 0; j < tracks.size(); j++) {
                TrackedObject t = tracks.get(j);
                // every confirmed landmark stays tracked, so this loop grows with the mission: reject the
                // far ones on one coordinate first, without a square root (the replay profile showed
                // Math.hypot here as the replay path's largest cost)
                double dx = t.xM() - det.xM();
                double dy = t.yM() - det.yM();
                if (Math.abs(dx) > gateM || Math.abs(dy) > gateM) {
                    continue;
                }
                double dist = Math.sqrt(dx * dx + dy * dy);
                if (dist <= gateM) {
                    pairs.add(new double[] {dist, i, j});
                }
            }
        }
        pairs.sort((a, b) -> Double.compare(a[0], b[0]));
        for (double[] p : pairs) {
            int i = (int) p[1];
            int j = (int) p[2];
            if (used[i] || matched[j]) {
                continue;
            }
            used[i] = true;
            matched[j] = true;
            Detection det = detections.get(i);
            tracks.get(j).hit(det.xM(), det.yM(), det.radiusM());
        }
        for (int i = 0; i < d; i++) {
            if (!used[i]) {
                Detection det = detections.get(i);
                tracks.add(new TrackedObject(nextId++, det.xM(), det.yM(), det.radiusM()));
            }
        }
        for (TrackedObject t : tracks) {
            t.confirmIf(hitsNeeded);
        }
        tracks.removeIf(t -> !t.confirmed() && t.windowEmpty());
    }

    /** Every track, tentative and confirmed, oldest first. */
    public List<TrackedObject> tracks() {
        return Collections.unmodifiableList(tracks);
    }

    /** The confirmed tracks, oldest first. */
    public List<TrackedObject> confirmed() {
        List<TrackedObject> c = new ArrayList<>();
        for (TrackedObject t : tracks) {
            if (t.confirmed()) {
                c.add(t);
            }
        }
        return c;
    }
}
