package edu.robotics.detect;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.carmen.CarmenLogReader;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.scanfile.ScanRecord;
import edu.robotics.framework.testkit.SharedData;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;

/**
 * The detector on real SICK LMS logs (docs/laser-detection.md section 11.6). The segment statistics
 * match the reference implementation's anchors exactly; the pinned counts catch refactors that
 * change results (update them deliberately, with the reason, when the algorithm changes).
 */
class RealLogRegressionTest {

    /** Per-log results of the default detector. */
    private record Run(int scans, int minSegments, double meanSegments, int maxSegments, int objects,
                       String firstScanSegments, List<double[]> worldObjects) {
    }

    private static Run run(String log) throws Exception {
        return run(log, DetectorSettings.defaults());
    }

    private static Run run(String log, DetectorSettings settings) throws Exception {
        CylinderDetector detector = new CylinderDetector(settings);
        ScanWorkspace ws = new ScanWorkspace();
        int scans = 0;
        int min = Integer.MAX_VALUE;
        int max = 0;
        long total = 0;
        int objects = 0;
        String first = null;
        List<double[]> world = new ArrayList<>();
        try (CarmenLogReader reader = CarmenLogReader.open(SharedData.carmenLog(log), (a, b) -> {
            throw new AssertionError(a + ": " + b);
        })) {
            Optional<ScanRecord> next;
            while ((next = reader.next()).isPresent()) {
                ScanRecord r = next.get();
                detector.detect(r.scan(), ws);
                int segments = ws.segmentCount(3);
                min = Math.min(min, segments);
                max = Math.max(max, segments);
                total += segments;
                objects += ws.objectCount();
                if (first == null) {
                    first = ScanFixtures.segments(ws);
                }
                Pose2D laser = r.laserPose();
                for (int k = 0; k < ws.objectCount(); k++) {
                    double[] p = laser.transformPoint(ws.objectXM(k) * 1000, ws.objectYM(k) * 1000);
                    world.add(new double[] {p[0] / 1000, p[1] / 1000});
                }
                scans++;
            }
        }
        return new Run(scans, min, (double) total / scans, max, objects, first, world);
    }

    @Test
    void csailSegmentCountsMatchTheReferenceAnchors() throws Exception {
        // the anchors come from the paper's rule (sigma_r 5 mm, no repair)
        Run r = run("csail-corrected.log.gz", DetectorSettings.paper());

        assertThat(r.scans()).isEqualTo(406);
        assertThat(r.minSegments()).isEqualTo(2);
        assertThat(r.meanSegments()).isCloseTo(14.2, within(0.05));
        assertThat(r.maxSegments()).isEqualTo(32);
    }

    @Test
    void belgioiosoSegmentCountsMatchTheReferenceAnchors() throws Exception {
        Run r = run("belgioioso-corrected.log.gz", DetectorSettings.paper());

        assertThat(r.scans()).isEqualTo(395);
        assertThat(r.minSegments()).isEqualTo(2);
        assertThat(r.meanSegments()).isCloseTo(10.6, within(0.05));
        assertThat(r.maxSegments()).isEqualTo(26);
    }

    @Test
    void csailResultsArePinned() throws Exception {
        Run r = run("csail-corrected.log.gz");

        // with the defaults (datasheet sigma_r for cm mode, single-beam repair, bridged gaps): the
        // paper's rule gives [47-72] [73] [74] [75] [76] and [145-148] [149] [150] [151-156], where spurious
        // single readings and one-beam dropouts split the walls
        assertThat(r.firstScanSegments()).isEqualTo("[39-46] [47-76] [77-78] [79-84] [85-88] [89-96] [97-108]"
                + " [109-112] [113-142] [143-144] [145-148] [151-156] [157-158] [159-160] [163-164] [165-170]"
                + " [171-172] [173-200] [201-256] [257-266] [267-268] [269-270] [271-272] [273-274] [275-286]"
                + " [287-292] [293-304] [305-306] [307-358] [359-360]");
        // 181 before partly hidden cylinders were reported and gaps bridged; 163 before the silhouette
        // radius bounds, interior outliers and duplicate pieces (SegmentClassifier)
        assertThat(r.objects()).isEqualTo(196);
    }

    @Test
    void csailObjectsAtTheEdgeOfTheFieldOfViewAreFlaggedPartlyHidden() throws Exception {
        CylinderDetector detector = new CylinderDetector(DetectorSettings.defaults());
        ScanWorkspace ws = new ScanWorkspace();
        int atEdge = 0;
        try (CarmenLogReader reader = CarmenLogReader.open(SharedData.carmenLog("csail-corrected.log.gz"), (a, b) -> {
            throw new AssertionError(a + ": " + b);
        })) {
            Optional<ScanRecord> next;
            for (int scan = 0; (next = reader.next()).isPresent(); scan++) {
                detector.detect(next.get().scan(), ws);
                for (int k = 0; k < ws.objectCount(); k++) {
                    if (ws.objectFirstIndex(k) == 0 || ws.objectLastIndex(k) == ws.readingCount() - 1) {
                        atEdge++;
                        assertThat(ws.objectPartlyHidden(k)).as("scan %d object %d", scan, k).isTrue();
                    }
                }
            }
        }
        // scan 3 has one at beam 0
        assertThat(atEdge).isPositive();
    }

    @Test
    void otherLogsRunWithBoundedSegmentCounts() throws Exception {
        for (String log : new String[] {"intel-corrected.log.gz", "freiburg-079-corrected.log.gz"}) {
            Run r = run(log);
            assertThat(r.minSegments()).as(log).isPositive();
            assertThat(r.maxSegments()).as(log).isLessThan(60);
        }
    }

    @Test
    void aStaticObjectMapsToTheSameWorldPointAcrossScans() throws Exception {
        // Belgioioso's most re-detected object (a post near (2.5, -3.5) m) over the whole log
        List<double[]> near = new ArrayList<>();
        for (double[] p : run("belgioioso-corrected.log.gz").worldObjects()) {
            if (Math.hypot(p[0] - 2.52, p[1] + 3.48) < 0.3) {
                near.add(p);
            }
        }
        double mx = near.stream().mapToDouble(p -> p[0]).average().orElseThrow();
        double my = near.stream().mapToDouble(p -> p[1]).average().orElseThrow();
        double[] deviation = near.stream().mapToDouble(p -> Math.hypot(p[0] - mx, p[1] - my)).sorted().toArray();

        assertThat(near).hasSizeGreaterThanOrEqualTo(10);
        assertThat(deviation[deviation.length / 2]).as(Arrays.toString(deviation)).isLessThan(0.05);
    }
}
