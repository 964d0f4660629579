package edu.robotics.detect.synthetic;

import edu.robotics.detect.CylinderDetector;
import edu.robotics.detect.DetectorSettings;
import edu.robotics.detect.ScanWorkspace;

/**
 * The seeded scenes the detector's published quality figures come from, scored the same way by the
 * benchmark ({@code bench --only detector}) and by the tests that enforce the targets, so the two
 * cannot drift apart.
 */
public final class BenchmarkScenes {
    /** Seed of the first world's benchmark scenes ({@link SyntheticCylinderWorld}; not the tuning seeds 1 and 2). */
    public static final long FIRST_WORLD_SEED = 2008L;
    /** Seed of the cluttered world's benchmark scenes ({@link ClutterWorld}; tuned on seed 1). */
    public static final long CLUTTER_SEED = 2019L;
    /** Scenes scored per world. */
    public static final int SCENES = 5000;

    private BenchmarkScenes() {
    }

    /** The detector's score on the first world's first {@code scenes} benchmark scenes. */
    public static DetectionScore firstWorld(int scenes, DetectorSettings settings) {
        SyntheticCylinderWorld world = new SyntheticCylinderWorld(FIRST_WORLD_SEED);
        CylinderDetector detector = new CylinderDetector(settings);
        ScanWorkspace workspace = new ScanWorkspace(361);
        DetectionScore score = new DetectionScore();
        for (int i = 0; i < scenes; i++) {
            SyntheticScene scene = world.next();
            detector.detect(scene.scan(), workspace);
            score.add(scene, workspace);
        }
        return score;
    }

    /** The detector's score on the cluttered world's first {@code scenes} benchmark scenes. */
    public static DetectionScore clutterWorld(int scenes, DetectorSettings settings) {
        return clutterWorld(CLUTTER_SEED, scenes, settings);
    }

    /** The detector's score on {@code scenes} cluttered scenes of a seed. */
    public static DetectionScore clutterWorld(long seed, int scenes, DetectorSettings settings) {
        ClutterWorld world = new ClutterWorld(seed);
        CylinderDetector detector = new CylinderDetector(settings);
        ScanWorkspace workspace = new ScanWorkspace(361);
        DetectionScore score = new DetectionScore();
        for (int i = 0; i < scenes; i++) {
            ClutterWorld.Scene scene = world.next();
            detector.detect(scene.scan(), workspace);
            score.add(scene, workspace);
        }
        return score;
    }
}
