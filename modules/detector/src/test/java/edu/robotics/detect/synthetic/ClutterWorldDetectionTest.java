package edu.robotics.detect.synthetic;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.detect.BreakpointRule;
import edu.robotics.detect.DetectorSettings;
import org.junit.jupiter.api.Test;

/**
 * The detector on the independent cluttered world ({@link ClutterWorld}), on the very scenes the
 * benchmark scores. The bounds are the published guarantees of docs/object-detector.md (what this
 * release reaches); the targets (recall 98 %, precision 99.5 %) are not met yet and the doc
 * says which cases remain.
 */
class ClutterWorldDetectionTest {
    private static final DetectionScore DEFAULTS =
            BenchmarkScenes.clutterWorld(BenchmarkScenes.SCENES, DetectorSettings.defaults());

    @Test
    void visibleCylindersAreFoundAndPlacedWithinOneCentimetre() {
        assertThat(DEFAULTS.eligible()).as(DEFAULTS.toString()).isGreaterThan(8_000);
        assertThat(DEFAULTS.recall()).as(DEFAULTS.toString()).isGreaterThanOrEqualTo(0.87);
        assertThat(DEFAULTS.medianCentreErrorM()).as(DEFAULTS.toString()).isLessThanOrEqualTo(0.01);
    }

    @Test
    void partlyHiddenCylindersAreReportedRatherThanDropped() {
        assertThat(DEFAULTS.partlyHidden()).as(DEFAULTS.toString()).isGreaterThan(1_000);
        assertThat(DEFAULTS.partlyHiddenRecall()).as(DEFAULTS.toString()).isGreaterThanOrEqualTo(0.75);
    }

    @Test
    void cornersBoardsPolesAndChairLegsRarelyPassAsCylinders() {
        assertThat(DEFAULTS.precision()).as(DEFAULTS.toString()).isGreaterThanOrEqualTo(0.992);
    }

    @Test
    void gaussNewtonRefinementPlacesCylindersCloserThanTheAlgebraicFit() {
        DetectionScore algebraic = BenchmarkScenes.clutterWorld(BenchmarkScenes.SCENES,
                DetectorSettings.builder().refine(false).build());

        assertThat(DEFAULTS.medianCentreErrorM()).as(DEFAULTS + " / without refinement: " + algebraic)
                .isLessThan(0.85 * algebraic.medianCentreErrorM());
    }

    @Test
    void repairAndBridgingBeatThePapersRuleOnTheseScenes() {
        DetectionScore paper = BenchmarkScenes.clutterWorld(BenchmarkScenes.SCENES, DetectorSettings.paper());

        assertThat(DEFAULTS.recall()).isGreaterThan(paper.recall() + 0.05);
        assertThat(DEFAULTS.precision()).isGreaterThan(paper.precision());
    }

    @Test
    void secondDerivativeBreakpointsComeCloseToTheEuclideanOnes() {
        DetectionScore sd = BenchmarkScenes.clutterWorld(BenchmarkScenes.SCENES,
                DetectorSettings.builder().breakpoints(BreakpointRule.SECOND_DERIVATIVE).build());

        assertThat(sd.recall()).as(sd.toString()).isGreaterThanOrEqualTo(0.84);
        assertThat(sd.precision()).as(sd.toString()).isGreaterThanOrEqualTo(0.99);
    }
}
