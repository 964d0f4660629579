package edu.robotics.detect.synthetic;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.RangeState;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * A second, independent benchmark scene model for the cylinder detector: cluttered rooms seen by a
 * simulated SICK LMS200 (361 beams, 0.5 deg, mm mode, 8.183 m) with sensor effects the detector does
 * not assume. Written apart from {@link SyntheticCylinderWorld} and the detector (its own geometry,
 * ray casting and noise), so that a detector tuned on one does not pass the other by construction.
 *
 * <p>What a scene holds, laser at the origin looking along +x (every object 0.5-6 m away):
 * <ul>
 *   <li>targets: 1-5 cardboard cylinders, radius 0.05-0.30 m (the detector's whole accepted range),
 *       bearings up to 95 deg either side (so some are cut by the field of view), at least 0.5 m from
 *       any other surface;</li>
 *   <li>clutter: a rectangular room 7-16 m a side (sometimes with one inner wall), 0-3 boxes (sides
 *       0.2-0.8 m), 0-2 boards (18 mm thick, 0.3-1.5 m long), 0-2 chairs (four legs, square 25-40 mm or
 *       round 10-20 mm in radius, on a 0.40-0.50 m square), 0-3 thin poles (radius 8-35 mm), 0-1 pillar
 *       too big to be a target (radius 0.35-0.60 m), 0-2 pieces of curved wall (radius 0.4-2 m, convex
 *       or concave, 40-140 deg of arc).</li>
 * </ul>
 *
 * <p>The laser model, per beam (the scene model the issue asked for: deliberately not the detector's
 * own noise model, and unchanged since it was introduced so that figures stay comparable):
 * <ul>
 *   <li>a footprint of four sub-rays across half a step; where they hit surfaces more than 20 mm apart
 *       the return is a mixed pixel: 60 % the energy-weighted mean range of the sub-rays (a reading
 *       between the two surfaces), 30 % the nearest, 10 % no return;</li>
 *   <li>range noise that grows with range and with the incidence angle, with heavy tails: sigma =
 *       ({@link #SIGMA_AT_ZERO_M} + {@link #SIGMA_PER_M} per metre) x (1 + {@link #INCIDENCE_GAIN}
 *       (1 - cos incidence)), and one reading in {@link #TAIL_ONE_IN} drawn with {@link #TAIL_FACTOR}
 *       times that sigma; then rounded to whole millimetres;</li>
 *   <li>{@link #DROPOUT_RATE} of the returns dropped at random, and half of those at grazing incidence
 *       (cos below 0.1);</li>
 *   <li>{@link #SHORT_SPURIOUS_RATE} spurious short returns (dust, reflections): a range uniform between
 *       0.05 m and the true one.</li>
 * </ul>
 * Ground truth, from the noise-free centre rays: for every target the beams that hit it first and the
 * beams of its silhouette (also those beyond the field of view), from which {@link DetectionScore.Truth#kind}
 * decides what a detector must find; for every beam, the kind of surface its centre ray hits first
 * ({@link Scene#surfaceAt}), so that false positives can be told apart.
 * Seeded: the same seed always gives the same scenes.
 */
public final class ClutterWorld {
    /** Number of beams of the simulated LMS200. */
    public static final int BEAMS = 361;
    private static final double START = -Math.PI / 2;
    private static final double STEP = Math.toRadians(0.5);
    private static final int MAX_MM = 8183;
    private static final int SUB_RAYS = 4;
    private static final double FOOTPRINT = 0.5 * STEP;
    private static final double MIXED_DEPTH_M = 0.02;
    private static final double TARGET_CLEARANCE_M = 0.5;
    /** Range noise (1 sigma, before the tail) at zero range, m: with {@link #SIGMA_PER_M}, 4 mm at 1 m. */
    static final double SIGMA_AT_ZERO_M = 0.003;
    /** Growth of the range noise per metre of range. */
    static final double SIGMA_PER_M = 0.0015;
    /** Growth of the noise with the incidence angle: sigma times {@code 1 + this (1 - cos incidence)}. */
    static final double INCIDENCE_GAIN = 0.7;
    /** One reading in this many is drawn with {@link #TAIL_FACTOR} times the sigma (heavy tails). */
    static final int TAIL_ONE_IN = 25;
    static final double TAIL_FACTOR = 3.0;
    /** Returns dropped at random. */
    static final double DROPOUT_RATE = 0.02;
    /** Spurious short returns (dust, reflections). */
    static final double SHORT_SPURIOUS_RATE = 0.01;

    private final Random random;
    private long counter;

    /** A world whose scenes follow from the seed. */
    public ClutterWorld(long seed) {
        this.random = new Random(seed);
    }

    /** What a beam's centre ray hits first: the kinds of surface a scene is made of. */
    public enum SurfaceKind {
        /** A room wall or the inner wall. */
        WALL,
        /** A side of a box (0.2-0.8 m). */
        BOX,
        /** A side or the end of an 18 mm board. */
        BOARD,
        /** A chair leg (square or round). */
        CHAIR_LEG,
        /** A thin pole (radius 8-35 mm). */
        POLE,
        /** A round pillar too big to be a target (radius 0.35-0.60 m). */
        PILLAR,
        /** A piece of curved wall. */
        CURVED_WALL,
        /** A target cylinder. */
        TARGET
    }

    /**
     * One generated scan with what it contains.
     *
     * @param scan    the simulated scan
     * @param targets the target cylinders with their beam counts
     * @param surface for every beam, what its noise-free centre ray hits first (null: nothing within range)
     */
    public record Scene(LaserRangeScanData scan, List<DetectionScore.Truth> targets, List<SurfaceKind> surface) {
        public Scene {
            targets = List.copyOf(targets);
            surface = java.util.Collections.unmodifiableList(new ArrayList<>(surface));
        }

        /** What beam {@code i}'s centre ray hits first, or null when nothing is within range. */
        public SurfaceKind surfaceAt(int i) {
            return surface.get(i);
        }
    }

    /** Anything a ray can hit: returns the distance along the unit ray, or infinity. */
    private interface Surface {
        /** Hit distance along the unit direction (dx, dy) from the origin; sets {@link Hit#cosIncidence}. */
        double hit(double dx, double dy, Hit out);

        /** Distance from a point to the surface (for placement), m. */
        double distance(double px, double py);

        /** What the surface is part of. */
        SurfaceKind kind();
    }

    /** Scratch for the incidence of the last hit. */
    private static final class Hit {
        double cosIncidence;
    }

    private record Segment(double ax, double ay, double bx, double by, SurfaceKind kind) implements Surface {
        @Override
        public double hit(double dx, double dy, Hit out) {
            double ex = bx - ax;
            double ey = by - ay;
            double det = ex * dy - ey * dx;
            if (det == 0) {
                return Double.POSITIVE_INFINITY;
            }
            // ax + s ex = t dx, ay + s ey = t dy
            double t = (ex * ay - ey * ax) / det;
            double s = (dx * ay - dy * ax) / det;
            if (t <= 0 || s < 0 || s > 1) {
                return Double.POSITIVE_INFINITY;
            }
            double len = Math.hypot(ex, ey);
            out.cosIncidence = Math.abs(dx * ey - dy * ex) / len;
            return t;
        }

        @Override
        public double distance(double px, double py) {
            double ex = bx - ax;
            double ey = by - ay;
            double u = ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey);
            u = Math.max(0, Math.min(1, u));
            return Math.hypot(ax + u * ex - px, ay + u * ey - py);
        }
    }

    /** A full circle (a cylinder, leg, pole or pillar). */
    private record Disc(double cx, double cy, double r, SurfaceKind kind) implements Surface {
        @Override
        public double hit(double dx, double dy, Hit out) {
            double along = cx * dx + cy * dy;
            double across2 = cx * cx + cy * cy - along * along;
            double h2 = r * r - across2;
            if (h2 < 0) {
                return Double.POSITIVE_INFINITY;
            }
            double t = along - Math.sqrt(h2);
            if (t <= 0) {
                return Double.POSITIVE_INFINITY;
            }
            double nx = (t * dx - cx) / r;
            double ny = (t * dy - cy) / r;
            out.cosIncidence = Math.abs(nx * dx + ny * dy);
            return t;
        }

        @Override
        public double distance(double px, double py) {
            return Math.abs(Math.hypot(px - cx, py - cy) - r);
        }
    }

    /** Part of a circle's boundary, between two angles (counter-clockwise from {@code from}, {@code extent} rad). */
    private record Arc(double cx, double cy, double r, double from, double extent, SurfaceKind kind) implements Surface {
        @Override
        public double hit(double dx, double dy, Hit out) {
            double along = cx * dx + cy * dy;
            double h2 = r * r - (cx * cx + cy * cy - along * along);
            if (h2 < 0) {
                return Double.POSITIVE_INFINITY;
            }
            double root = Math.sqrt(h2);
            for (double t : new double[] {along - root, along + root}) {
                if (t > 0 && onArc(t * dx - cx, t * dy - cy)) {
                    double nx = (t * dx - cx) / r;
                    double ny = (t * dy - cy) / r;
                    out.cosIncidence = Math.abs(nx * dx + ny * dy);
                    return t;
                }
            }
            return Double.POSITIVE_INFINITY;
        }

        private boolean onArc(double vx, double vy) {
            double a = Math.atan2(vy, vx) - from;
            a -= 2 * Math.PI * Math.floor(a / (2 * Math.PI));
            return a <= extent;
        }

        @Override
        public double distance(double px, double py) {
            double best = Double.POSITIVE_INFINITY;
            for (int k = 0; k <= 32; k++) {
                double a = from + extent * k / 32;
                best = Math.min(best, Math.hypot(cx + r * Math.cos(a) - px, cy + r * Math.sin(a) - py));
            }
            return best;
        }
    }

    /** Generates the next scene. */
    public Scene next() {
        List<Surface> clutter = new ArrayList<>();
        room(clutter);
        repeat(random.nextInt(4), () -> box(clutter));
        repeat(random.nextInt(3), () -> board(clutter));
        repeat(random.nextInt(3), () -> chair(clutter));
        repeat(random.nextInt(4), () -> disc(clutter, between(0.008, 0.035), SurfaceKind.POLE));
        repeat(random.nextInt(2), () -> disc(clutter, between(0.35, 0.60), SurfaceKind.PILLAR));
        repeat(random.nextInt(3), () -> curvedWall(clutter));
        List<Disc> targets = new ArrayList<>();
        int wanted = 1 + random.nextInt(5);
        for (int t = 0; t < wanted; t++) {
            target(clutter, targets);
        }
        List<Surface> all = new ArrayList<>(clutter);
        all.addAll(targets);
        long index = counter++;
        LaserRangeScanData scan = scan(all, index);
        List<SurfaceKind> surface = new ArrayList<>(BEAMS);
        List<DetectionScore.Truth> truth = truth(all, clutter.size(), targets, surface);
        return new Scene(scan, truth, surface);
    }

    private static void repeat(int times, Runnable r) {
        for (int i = 0; i < times; i++) {
            r.run();
        }
    }

    private double between(double lo, double hi) {
        return lo + (hi - lo) * random.nextDouble();
    }

    /** A point 0.5-6 m away within the field of view (and a little beyond it). */
    private double[] place(double minRange) {
        double range = between(Math.max(0.5, minRange), 6.0);
        double bearing = between(-Math.toRadians(95), Math.toRadians(95));
        return new double[] {range * Math.cos(bearing), range * Math.sin(bearing)};
    }

    private void room(List<Surface> out) {
        double w = between(7, 16);
        double d = between(7, 16);
        // the laser somewhere inside, at least 1 m from the walls, looking any way
        double ox = between(1, w - 1);
        double oy = between(1, d - 1);
        double heading = between(-Math.PI, Math.PI);
        double[][] corners = {{0, 0}, {w, 0}, {w, d}, {0, d}};
        double c = Math.cos(heading);
        double s = Math.sin(heading);
        double[][] local = new double[4][2];
        for (int k = 0; k < 4; k++) {
            double px = corners[k][0] - ox;
            double py = corners[k][1] - oy;
            local[k][0] = c * px + s * py;
            local[k][1] = -s * px + c * py;
        }
        for (int k = 0; k < 4; k++) {
            out.add(new Segment(local[k][0], local[k][1], local[(k + 1) % 4][0], local[(k + 1) % 4][1], SurfaceKind.WALL));
        }
        if (random.nextInt(3) == 0) {
            double[] p = place(1.5);
            double a = between(0, Math.PI);
            double half = between(0.5, 2.5);
            Segment inner = new Segment(p[0] - half * Math.cos(a), p[1] - half * Math.sin(a),
                    p[0] + half * Math.cos(a), p[1] + half * Math.sin(a), SurfaceKind.WALL);
            if (inner.distance(0, 0) > 0.5) {
                out.add(inner);
            }
        }
    }

    /** A rectangle of the given half sizes around a point, rotated: its four sides. */
    private static List<Segment> rectangle(double cx, double cy, double halfW, double halfD, double angle,
                                           SurfaceKind kind) {
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        double[][] k = {{-halfW, -halfD}, {halfW, -halfD}, {halfW, halfD}, {-halfW, halfD}};
        List<Segment> sides = new ArrayList<>(4);
        for (int i = 0; i < 4; i++) {
            double[] a = k[i];
            double[] b = k[(i + 1) % 4];
            sides.add(new Segment(cx + c * a[0] - s * a[1], cy + s * a[0] + c * a[1],
                    cx + c * b[0] - s * b[1], cy + s * b[0] + c * b[1], kind));
        }
        return sides;
    }

    private void box(List<Surface> out) {
        double[] p = place(1.0);
        double hw = between(0.1, 0.4);
        double hd = between(0.1, 0.4);
        if (Math.hypot(p[0], p[1]) - Math.hypot(hw, hd) > 0.4) {
            out.addAll(rectangle(p[0], p[1], hw, hd, between(0, Math.PI), SurfaceKind.BOX));
        }
    }

    private void board(List<Surface> out) {
        double[] p = place(1.0);
        double half = between(0.15, 0.75);
        if (Math.hypot(p[0], p[1]) - half > 0.4) {
            out.addAll(rectangle(p[0], p[1], half, 0.009, between(0, Math.PI), SurfaceKind.BOARD));
        }
    }

    private void chair(List<Surface> out) {
        double[] p = place(0.8);
        double half = between(0.20, 0.25);
        double a = between(0, Math.PI);
        boolean square = random.nextBoolean();
        double size = square ? between(0.0125, 0.02) : between(0.010, 0.020);
        double c = Math.cos(a);
        double s = Math.sin(a);
        for (int[] corner : new int[][] {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
            double lx = p[0] + c * corner[0] * half - s * corner[1] * half;
            double ly = p[1] + s * corner[0] * half + c * corner[1] * half;
            if (Math.hypot(lx, ly) < 0.4) {
                continue;
            }
            if (square) {
                out.addAll(rectangle(lx, ly, size, size, a, SurfaceKind.CHAIR_LEG));
            } else {
                out.add(new Disc(lx, ly, size, SurfaceKind.CHAIR_LEG));
            }
        }
    }

    private void disc(List<Surface> out, double radius, SurfaceKind kind) {
        double[] p = place(0.5 + radius);
        out.add(new Disc(p[0], p[1], radius, kind));
    }

    private void curvedWall(List<Surface> out) {
        double r = between(0.4, 2.0);
        double[] p = place(1.0 + r);
        double extent = Math.toRadians(between(40, 140));
        // convex: the arc faces the laser; concave: the laser looks at its inside
        double towards = Math.atan2(-p[1], -p[0]);
        double middle = random.nextBoolean() ? towards : towards + Math.PI;
        Arc arc = new Arc(p[0], p[1], r, middle - extent / 2, extent, SurfaceKind.CURVED_WALL);
        if (arc.distance(0, 0) > 0.5) {
            out.add(arc);
        }
    }

    private void target(List<Surface> clutter, List<Disc> targets) {
        for (int attempt = 0; attempt < 60; attempt++) {
            double radius = between(0.05, 0.30);
            double[] p = place(0.5);
            Disc d = new Disc(p[0], p[1], radius, SurfaceKind.TARGET);
            if (Math.hypot(p[0], p[1]) - radius < 0.3 || !inside(clutter, d)) {
                continue;
            }
            boolean clear = true;
            for (Surface s : clutter) {
                clear &= s.distance(d.cx(), d.cy()) - radius >= TARGET_CLEARANCE_M;
            }
            for (Disc o : targets) {
                clear &= Math.hypot(o.cx() - d.cx(), o.cy() - d.cy()) - o.r() - radius >= TARGET_CLEARANCE_M;
            }
            if (clear) {
                targets.add(d);
                return;
            }
        }
    }

    /** Whether a disc stands inside the room (the first four surfaces: the room's walls, counter-clockwise). */
    private static boolean inside(List<Surface> clutter, Disc d) {
        for (int k = 0; k < 4; k++) {
            Segment w = (Segment) clutter.get(k);
            double cross = (w.bx() - w.ax()) * (d.cy() - w.ay()) - (w.by() - w.ay()) * (d.cx() - w.ax());
            if (cross < 0) {
                return false;
            }
        }
        return true;
    }

    /** Index of the nearest surface along a ray and its distance (noise-free). */
    private static int nearest(List<Surface> all, double angle, double[] distance, Hit hit) {
        double dx = Math.cos(angle);
        double dy = Math.sin(angle);
        int best = -1;
        double bestT = Double.POSITIVE_INFINITY;
        double bestCos = 1;
        for (int k = 0; k < all.size(); k++) {
            double t = all.get(k).hit(dx, dy, hit);
            if (t < bestT) {
                bestT = t;
                best = k;
                bestCos = hit.cosIncidence;
            }
        }
        hit.cosIncidence = bestCos;
        distance[0] = bestT;
        return best;
    }

    private LaserRangeScanData scan(List<Surface> all, long index) {
        int[] mm = new int[BEAMS];
        RangeState[] states = new RangeState[BEAMS];
        Hit hit = new Hit();
        double[] t = new double[1];
        double[] sub = new double[SUB_RAYS];
        for (int i = 0; i < BEAMS; i++) {
            double angle = START + i * STEP;
            nearest(all, angle, t, hit);
            double centre = t[0];
            double cosIncidence = hit.cosIncidence;
            double lo = Double.POSITIVE_INFINITY;
            double hiRange = 0;
            for (int k = 0; k < SUB_RAYS; k++) {
                nearest(all, angle + FOOTPRINT * ((k + 0.5) / SUB_RAYS - 0.5), t, hit);
                sub[k] = t[0];
                lo = Math.min(lo, t[0]);
                hiRange = Math.max(hiRange, t[0]);
            }
            double r = centre;
            boolean dropped = false;
            if (hiRange - lo > MIXED_DEPTH_M) {
                double u = random.nextDouble();
                if (u < 0.6) {
                    // energy falls with the square of the range; a miss returns nothing
                    double w = 0;
                    double sum = 0;
                    for (double s : sub) {
                        if (Double.isFinite(s)) {
                            double e = 1 / (s * s);
                            w += e;
                            sum += e * s;
                        }
                    }
                    r = w > 0 ? sum / w : Double.POSITIVE_INFINITY;
                } else if (u < 0.9) {
                    r = lo;
                } else {
                    dropped = true;
                }
            }
            if (Double.isFinite(r)) {
                double sigma = (SIGMA_AT_ZERO_M + SIGMA_PER_M * r) * (1 + INCIDENCE_GAIN * (1 - cosIncidence));
                if (random.nextInt(TAIL_ONE_IN) == 0) {
                    sigma *= TAIL_FACTOR;
                }
                r += sigma * random.nextGaussian();
                if (random.nextDouble() < SHORT_SPURIOUS_RATE) {
                    r = between(0.05, r);
                }
            }
            if (random.nextDouble() < DROPOUT_RATE || cosIncidence < 0.1 && random.nextBoolean()) {
                dropped = true;
            }
            long v = dropped || !Double.isFinite(r) ? MAX_MM : Math.round(r * 1000);
            if (v <= 0 || v >= MAX_MM) {
                mm[i] = MAX_MM;
                states[i] = RangeState.NO_ECHO;
            } else {
                mm[i] = (int) v;
                states[i] = RangeState.VALID;
            }
        }
        return LaserRangeScanData.builder().rangesMm(mm).states(states).startAngleRad(START).angleStepRad(STEP)
                .maxRangeMm(MAX_MM).scanCounter(index).acquisitionNanos(index * 26_666_667L).build();
    }

    private static List<DetectionScore.Truth> truth(List<Surface> all, int firstTarget, List<Disc> targets,
                                                    List<SurfaceKind> surfaceOut) {
        int[] first = new int[BEAMS];
        Hit hit = new Hit();
        double[] t = new double[1];
        for (int i = 0; i < BEAMS; i++) {
            double angle = START + i * STEP;
            first[i] = nearest(all, angle, t, hit);
            if (t[0] * 1000 >= MAX_MM) {
                first[i] = -1;
            }
            surfaceOut.add(first[i] < 0 ? null : all.get(first[i]).kind());
        }
        List<DetectionScore.Truth> out = new ArrayList<>();
        for (int k = 0; k < targets.size(); k++) {
            Disc d = targets.get(k);
            int id = firstTarget + k;
            double bearing = Math.atan2(d.cy(), d.cx());
            double half = Math.asin(Math.min(1, d.r() / Math.hypot(d.cx(), d.cy())));
            int hits = 0;
            int silhouette = 0;
            for (int i = 0; i < BEAMS; i++) {
                if (Math.abs(START + i * STEP - bearing) <= half) {
                    silhouette++;
                    hits += first[i] == id ? 1 : 0;
                }
            }
            // beams the silhouette would get beyond the field of view
            double outside = Math.max(0, START - (bearing - half)) + Math.max(0, bearing + half - (START + (BEAMS - 1) * STEP));
            silhouette += (int) Math.round(outside / STEP);
            out.add(new DetectionScore.Truth(d.cx(), d.cy(), d.r(), hits, silhouette));
        }
        return out;
    }
}
