package edu.robotics.detect.synthetic;

import edu.robotics.detect.ScanWorkspace;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Predicate;

/**
 * Scores detections against a scene's ground truth. A detection matches the nearest true cylinder
 * whose centre is within {@link #MATCH_GATE_M}. A match with a {@link Kind#VISIBLE} or
 * {@link Kind#PARTLY_HIDDEN} cylinder not matched before is a true positive of that kind; a match
 * with a {@link Kind#NEUTRAL} one (hit by too few beams, or too little of it seen to expect a
 * detection) is neither credited nor penalised; anything else (no target near: a box corner, a pole,
 * a pillar; or a second detection of the same cylinder) is a false positive. Visible and partly
 * hidden cylinders without a true positive are misses of their kind. Which cylinders count is the
 * scene's rule ({@link Truth#kind}), never the detector's settings.
 *
 * <p>Every true cylinder's outcome is kept ({@link #outcomes}), so that recall can also be reported
 * by radius and range ({@link #recallTable}); every false positive is kept with what its beams hit
 * ({@link #falsePositivesBySurface}) when the scene says so. Not thread-safe.
 */
public final class DetectionScore {
    /** How far a detection's centre may be from the true axis to count as the same cylinder, m. */
    public static final double MATCH_GATE_M = 0.15;

    /** What a detector can be expected to do with a true cylinder. */
    public enum Kind {
        /** Fully visible and hit by enough beams: must be found. */
        VISIBLE,
        /** Partly hidden by a closer object or the field-of-view edge, but enough of it seen: should be found. */
        PARTLY_HIDDEN,
        /** Not counted either way (too few beams on it, or too little of it seen). */
        NEUTRAL
    }

    /** Fewest beams on a fully visible cylinder for it to count: three points always lie on a circle. */
    public static final int MIN_VISIBLE_BEAMS = 3;
    /** Fewest beams on a partly hidden cylinder for it to count. */
    public static final int MIN_PARTLY_HIDDEN_BEAMS = 5;
    /** Smallest share of its silhouette a partly hidden cylinder must show to count. */
    public static final double MIN_SEEN_FRACTION = 0.6;

    /**
     * A true cylinder, laser frame, with what the detector must do with it.
     *
     * @param x               centre x, m
     * @param y               centre y, m
     * @param radius          radius, m
     * @param hits            beams whose noise-free centre ray hits the cylinder first
     * @param silhouetteBeams beams inside the cylinder's silhouette, counting those the field of view cuts
     *                        off ({@code hits == silhouetteBeams}: fully visible)
     * @param kind            what a detector should do with it
     */
    public record Truth(double x, double y, double radius, int hits, int silhouetteBeams, Kind kind) {
        /**
         * A cylinder scored by the beams that see it: {@link Kind#VISIBLE} when nothing hides it and at
         * least {@link #MIN_VISIBLE_BEAMS} beams hit it; {@link Kind#PARTLY_HIDDEN} when part is hidden
         * or beyond the field of view but at least {@link #MIN_PARTLY_HIDDEN_BEAMS} beams hit it and
         * they cover at least {@link #MIN_SEEN_FRACTION} of its silhouette; otherwise neutral. The rule
         * is the scene's, not the detector's: changing the detector's settings does not change it.
         */
        public Truth(double x, double y, double radius, int hits, int silhouetteBeams) {
            this(x, y, radius, hits, silhouetteBeams, kindOf(hits, silhouetteBeams));
        }

        private static Kind kindOf(int hits, int silhouetteBeams) {
            boolean whole = hits >= silhouetteBeams;
            if (whole && hits >= MIN_VISIBLE_BEAMS) {
                return Kind.VISIBLE;
            }
            if (!whole && hits >= MIN_PARTLY_HIDDEN_BEAMS && hits >= MIN_SEEN_FRACTION * silhouetteBeams) {
                return Kind.PARTLY_HIDDEN;
            }
            return Kind.NEUTRAL;
        }

        /** Share of the silhouette's beams that hit the cylinder, 0-1. */
        public double visibleFraction() {
            return silhouetteBeams == 0 ? 0 : Math.min(1.0, (double) hits / silhouetteBeams);
        }

        /** Distance of the axis from the laser, m. */
        public double range() {
            return Math.hypot(x, y);
        }
    }

    /**
     * What happened to one true cylinder.
     *
     * @param truth          the cylinder
     * @param kind           its kind
     * @param found          whether a detection matched it first (also for neutral ones)
     * @param centreErrorM   distance of that detection's centre from the axis, m (NaN when not found)
     */
    public record Outcome(Truth truth, Kind kind, boolean found, double centreErrorM) {
    }

    /**
     * A false positive.
     *
     * @param surface what most of the detection's fitted beams hit (null when the scene does not say,
     *                or they hit nothing)
     * @param points  readings the detection was fitted to
     * @param rangeM  range of the detected centre, m
     * @param radiusM fitted radius, m
     */
    public record FalsePositive(ClutterWorld.SurfaceKind surface, int points, double rangeM, double radiusM) {
    }

    private long scenes;
    private final long[] expected = new long[2];
    private final long[] found = new long[2];
    private long falsePositiveCount;
    private long neutral;
    private final List<Double> centreErrors = new ArrayList<>();
    private final List<Double> partialCentreErrors = new ArrayList<>();
    private final List<Double> radiusErrors = new ArrayList<>();
    private final List<Outcome> outcomes = new ArrayList<>();
    private final List<FalsePositive> falsePositives = new ArrayList<>();

    /**
     * Adds one scene of the first benchmark world: eligible cylinders are visible, the others neutral
     * (that world gives no silhouette beam counts).
     */
    public void add(SyntheticScene scene, ScanWorkspace detected) {
        List<Truth> truth = new ArrayList<>(scene.cylinders().size());
        for (SyntheticScene.TrueCylinder t : scene.cylinders()) {
            Shape.Circle c = t.circle();
            truth.add(new Truth(c.x(), c.y(), c.radius(), t.hits(), t.hits(), t.eligible() ? Kind.VISIBLE : Kind.NEUTRAL));
        }
        add(truth, detected, null);
    }

    /** Adds one cluttered scene with its per-beam surfaces. */
    public void add(ClutterWorld.Scene scene, ScanWorkspace detected) {
        add(scene.targets(), detected, scene.surface());
    }

    /**
     * Adds one scene: its true cylinders and the detector's results for its scan (the workspace after
     * detection); {@code surface} (may be null) says per beam what was hit, for the false positives.
     */
    public void add(List<Truth> truth, ScanWorkspace detected, List<ClutterWorld.SurfaceKind> surface) {
        scenes++;
        int[] matchedBy = new int[truth.size()];
        Arrays.fill(matchedBy, -1);
        double[] error = new double[truth.size()];
        Kind[] kinds = new Kind[truth.size()];
        for (int j = 0; j < truth.size(); j++) {
            kinds[j] = truth.get(j).kind();
            if (kinds[j] != Kind.NEUTRAL) {
                expected[kinds[j].ordinal()]++;
            }
        }
        for (int k = 0; k < detected.objectCount(); k++) {
            double x = detected.objectXM(k);
            double y = detected.objectYM(k);
            int best = -1;
            double bestDistance = MATCH_GATE_M;
            for (int j = 0; j < truth.size(); j++) {
                Truth t = truth.get(j);
                double d = Math.hypot(t.x() - x, t.y() - y);
                if (d <= bestDistance) {
                    bestDistance = d;
                    best = j;
                }
            }
            if (best < 0 || matchedBy[best] >= 0 && kinds[best] != Kind.NEUTRAL) {
                falsePositiveCount++;
                falsePositives.add(new FalsePositive(majoritySurface(detected, k, surface), detected.objectPoints(k),
                        Math.hypot(x, y), detected.objectRadiusM(k)));
                continue;
            }
            if (matchedBy[best] >= 0) {
                neutral++;
                continue;
            }
            matchedBy[best] = k;
            error[best] = bestDistance;
            Kind kind = kinds[best];
            if (kind == Kind.NEUTRAL) {
                neutral++;
            } else {
                found[kind.ordinal()]++;
                if (kind == Kind.VISIBLE) {
                    centreErrors.add(bestDistance);
                    radiusErrors.add(Math.abs(detected.objectRadiusM(k) - truth.get(best).radius()));
                } else {
                    partialCentreErrors.add(bestDistance);
                }
            }
        }
        for (int j = 0; j < truth.size(); j++) {
            boolean hit = matchedBy[j] >= 0;
            outcomes.add(new Outcome(truth.get(j), kinds[j], hit, hit ? error[j] : Double.NaN));
        }
    }

    /** What most of detection {@code k}'s fitted beams hit, or null when unknown. */
    private static ClutterWorld.SurfaceKind majoritySurface(ScanWorkspace ws, int k,
                                                            List<ClutterWorld.SurfaceKind> surface) {
        if (surface == null) {
            return null;
        }
        Map<ClutterWorld.SurfaceKind, Integer> votes = new EnumMap<>(ClutterWorld.SurfaceKind.class);
        for (int i = ws.objectFirstFittedBeam(k); i <= ws.objectLastFittedBeam(k); i++) {
            ClutterWorld.SurfaceKind s = surface.get(i);
            if (s != null) {
                votes.merge(s, 1, Integer::sum);
            }
        }
        return votes.entrySet().stream().max(Map.Entry.comparingByValue()).map(Map.Entry::getKey).orElse(null);
    }

    public long scenes() {
        return scenes;
    }

    /** Fully visible cylinders (the ones the headline recall is measured on). */
    public long eligible() {
        return expected[Kind.VISIBLE.ordinal()];
    }

    /** Partly hidden cylinders a detector should still find. */
    public long partlyHidden() {
        return expected[Kind.PARTLY_HIDDEN.ordinal()];
    }

    /** True positives on fully visible cylinders. */
    public long truePositives() {
        return found[Kind.VISIBLE.ordinal()];
    }

    /** True positives on partly hidden cylinders. */
    public long partlyHiddenFound() {
        return found[Kind.PARTLY_HIDDEN.ordinal()];
    }

    public long falsePositives() {
        return falsePositiveCount;
    }

    /** Detections of neutral cylinders, not counted either way. */
    public long neutral() {
        return neutral;
    }

    /** Fully visible cylinders found, as a fraction (1 when there were none). */
    public double recall() {
        return ratio(truePositives(), eligible());
    }

    /** Partly hidden cylinders found, as a fraction (1 when there were none). */
    public double partlyHiddenRecall() {
        return ratio(partlyHiddenFound(), partlyHidden());
    }

    /** True positives (of both kinds) among true and false positives (1 when there were none). */
    public double precision() {
        long tp = truePositives() + partlyHiddenFound();
        return ratio(tp, tp + falsePositiveCount);
    }

    /** Every true cylinder's outcome, in the order the scenes were added. */
    public List<Outcome> outcomes() {
        return List.copyOf(outcomes);
    }

    /** Every false positive, in the order found. */
    public List<FalsePositive> falsePositiveList() {
        return List.copyOf(falsePositives);
    }

    /** False positives counted by what their beams hit (null key: unknown). */
    public Map<ClutterWorld.SurfaceKind, Long> falsePositivesBySurface() {
        Map<ClutterWorld.SurfaceKind, Long> out = new java.util.LinkedHashMap<>();
        for (FalsePositive f : falsePositives) {
            out.merge(f.surface(), 1L, Long::sum);
        }
        return out;
    }

    /** Recall (found / count) over the outcomes that pass a filter, with the count. */
    public record Recall(long count, long found) {
        /** found / count, NaN without any. */
        public double fraction() {
            return count == 0 ? Double.NaN : (double) found / count;
        }
    }

    /** Recall over the outcomes that satisfy {@code which}. */
    public Recall recall(Predicate<Outcome> which) {
        long n = 0;
        long f = 0;
        for (Outcome o : outcomes) {
            if (which.test(o)) {
                n++;
                f += o.found() ? 1 : 0;
            }
        }
        return new Recall(n, f);
    }

    /**
     * Recall by radius band (rows) and range band (columns) over the outcomes that satisfy {@code which}:
     * {@code [row][column]}, band {@code i} being {@code [edges[i], edges[i+1])}.
     */
    public Recall[][] recallTable(double[] radiusEdges, double[] rangeEdges, Predicate<Outcome> which) {
        Recall[][] out = new Recall[radiusEdges.length - 1][rangeEdges.length - 1];
        for (int a = 0; a < radiusEdges.length - 1; a++) {
            for (int b = 0; b < rangeEdges.length - 1; b++) {
                double r0 = radiusEdges[a];
                double r1 = radiusEdges[a + 1];
                double d0 = rangeEdges[b];
                double d1 = rangeEdges[b + 1];
                out[a][b] = recall(o -> which.test(o) && o.truth().radius() >= r0 && o.truth().radius() < r1
                        && o.truth().range() >= d0 && o.truth().range() < d1);
            }
        }
        return out;
    }

    private static double ratio(long a, long b) {
        return b == 0 ? 1 : (double) a / b;
    }

    /** Median distance of fully visible true-positive centres from the true axes, m (NaN without any). */
    public double medianCentreErrorM() {
        return quantile(centreErrors, 0.5);
    }

    /** Quantile of the fully visible cylinders' centre error, m. */
    public double centreErrorQuantileM(double q) {
        return quantile(centreErrors, q);
    }

    /** Median centre error of the partly hidden true positives, m. */
    public double medianPartlyHiddenCentreErrorM() {
        return quantile(partialCentreErrors, 0.5);
    }

    /** Median absolute radius error of fully visible true positives, m. */
    public double medianRadiusErrorM() {
        return quantile(radiusErrors, 0.5);
    }

    private static double quantile(List<Double> values, double q) {
        if (values.isEmpty()) {
            return Double.NaN;
        }
        double[] v = new double[values.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = values.get(i);
        }
        Arrays.sort(v);
        int idx = (int) Math.min(v.length - 1, Math.max(0, Math.round(q * (v.length - 1))));
        return v[idx];
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT,
                "%d scenes; %d fully visible: recall %.4f, precision %.4f"
                        + " (TP %d, FP %d, neutral %d), centre error median %.1f mm p95 %.1f mm, radius error"
                        + " median %.1f mm; %d partly hidden: recall %.4f, centre error median %.1f mm; FP by surface %s",
                scenes, eligible(), recall(), precision(),
                truePositives(), falsePositiveCount, neutral, medianCentreErrorM() * 1000,
                centreErrorQuantileM(0.95) * 1000, medianRadiusErrorM() * 1000, partlyHidden(), partlyHiddenRecall(),
                medianPartlyHiddenCentreErrorM() * 1000, falsePositivesBySurface());
    }
}
