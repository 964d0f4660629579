package edu.robotics.localise;

import edu.robotics.framework.data.OccupancyGrid;
import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;

/**
 * The localiser's local map: the cells laser returns have fallen in (sparse, in integer cell
 * coordinates of the map frame, so the window can move without re-indexing them), and, over a square
 * window around the robot, what the matcher reads: at the fine resolution the distance from every cell
 * to the nearest return (truncated) and a score {@code 1 / (1 + (d / sigma)^2)}; at a coarse
 * resolution (four fine cells) a score with a wider kernel, which the first, wide search stage reads.
 *
 * <p>A cell counts as occupied from its first return (the scan matcher inserts a scan only after it
 * matched); free space is not carved, so the map only grows: a thing that moves leaves its trace
 * (docs/localiser.md, limits). Distances and scores are stamped around a cell when it becomes occupied,
 * so an insertion costs only the new cells; moving the window re-stamps every occupied cell (rare).
 * Not thread-safe.
 */
final class DistanceMap {
    /** Coarse cells per fine cell, along each axis. */
    static final int COARSE = 4;

    private final double resolution;
    private final int size;
    private final int coarseSize;
    private final double truncation;
    private final double fineSigma;
    private final double coarseSigma;
    private final float[] distance;
    private final float[] fineScore;
    private final float[] coarseScore;
    /**
     * Occupied cells: key = packed integer cell coordinates, value = where the first return fell and the
     * direction of the surface there ({x, y, tx, ty}, m; tangent (0, 0) when the return stood alone).
     */
    private final Map<Long, double[]> occupied = new HashMap<>();
    /** Integer cell coordinates of the window's (0, 0) cell; multiples of {@link #COARSE}. */
    private long baseX;
    private long baseY;
    private boolean placed;

    /**
     * @param resolution fine cell side, m
     * @param sideM      side of the square window, m
     * @param truncation the distance field is capped here, m (also the fine stamping radius)
     * @param fineSigma  width of the fine score kernel, m
     */
    DistanceMap(double resolution, double sideM, double truncation, double fineSigma) {
        this.resolution = resolution;
        int cells = (int) Math.ceil(sideM / resolution);
        this.size = (cells + COARSE - 1) / COARSE * COARSE;
        this.coarseSize = size / COARSE;
        this.truncation = truncation;
        this.fineSigma = fineSigma;
        this.coarseSigma = 1.5 * COARSE * resolution;
        this.distance = new float[size * size];
        this.fineScore = new float[size * size];
        this.coarseScore = new float[coarseSize * coarseSize];
        clearFields();
    }

    double resolution() {
        return resolution;
    }

    double coarseResolution() {
        return resolution * COARSE;
    }

    /** Number of occupied cells. */
    int occupiedCells() {
        return occupied.size();
    }

    boolean isEmpty() {
        return occupied.isEmpty();
    }

    /** Centres the window on a point if it is not placed yet or the point is within a quarter side of its edge. */
    void follow(double x, double y) {
        double side = size * resolution;
        double x0 = baseX * resolution;
        double y0 = baseY * resolution;
        double margin = side / 4;
        if (placed && x - x0 > margin && x0 + side - x > margin && y - y0 > margin && y0 + side - y > margin) {
            return;
        }
        long cx = Math.floorDiv((long) Math.floor(x / resolution) - size / 2, COARSE) * COARSE;
        long cy = Math.floorDiv((long) Math.floor(y / resolution) - size / 2, COARSE) * COARSE;
        if (placed && cx == baseX && cy == baseY) {
            return;
        }
        baseX = cx;
        baseY = cy;
        placed = true;
        clearFields();
        for (double[] p : occupied.values()) {
            stamp(p);
        }
    }

    /**
     * Adds returns (map frame, m) with the direction of the surface at each (a unit tangent, or (0, 0) for
     * a return that stood alone), seen from {@code (viewX, viewY)}; returns how many cells became occupied.
     */
    int insert(double[] xs, double[] ys, double[] txs, double[] tys, int n, double viewX, double viewY) {
        int added = 0;
        for (int i = 0; i < n; i++) {
            long gx = (long) Math.floor(xs[i] / resolution);
            long gy = (long) Math.floor(ys[i] / resolution);
            long key = (gx << 32) ^ (gy & 0xFFFFFFFFL);
            // the normal points to the side the surface was seen from
            double nx = -tys[i];
            double ny = txs[i];
            if (nx * (viewX - xs[i]) + ny * (viewY - ys[i]) < 0) {
                nx = -nx;
                ny = -ny;
            }
            double[] cell = {xs[i], ys[i], nx, ny};
            if (occupied.putIfAbsent(key, cell) == null) {
                stamp(cell);
                added++;
            }
        }
        return added;
    }

    private void clearFields() {
        Arrays.fill(distance, (float) truncation);
        Arrays.fill(fineScore, 0f);
        Arrays.fill(coarseScore, 0f);
    }

    /**
     * Sets the distance field around one occupied cell to the signed distance from a short piece of surface
     * through its return (two cells each way along the surface, positive on the side it was seen from)
     * where that is nearer than what the field holds. Along a wall the pieces overlap, so the field is the
     * signed distance to the wall itself: linear across it (bilinear interpolation is then exact and the
     * gradient is the wall's normal) and zero on it. Beyond the end of a piece it says nothing: a point past
     * the mapped end of a wall is not pulled back onto it. A return without a surface direction gets the
     * plain (unsigned) distance around it.
     */
    private void stamp(double[] cell) {
        double px = cell[0];
        double py = cell[1];
        double nx = cell[2];
        double ny = cell[3];
        boolean surface = nx != 0 || ny != 0;
        double half = 2 * resolution;
        int r = (int) Math.ceil(truncation / resolution);
        int ci = (int) (Math.floor(px / resolution) - baseX);
        int cj = (int) (Math.floor(py / resolution) - baseY);
        for (int j = Math.max(0, cj - r); j <= Math.min(size - 1, cj + r); j++) {
            double cy = (baseY + j + 0.5) * resolution - py;
            for (int i = Math.max(0, ci - r); i <= Math.min(size - 1, ci + r); i++) {
                double cx = (baseX + i + 0.5) * resolution - px;
                double d;
                if (surface) {
                    double along = cx * ny - cy * nx;
                    if (Math.abs(along) > half) {
                        continue;
                    }
                    d = cx * nx + cy * ny;
                } else {
                    d = Math.sqrt(cx * cx + cy * cy);
                }
                int k = j * size + i;
                if (Math.abs(d) < Math.abs(distance[k])) {
                    distance[k] = (float) d;
                    fineScore[k] = (float) score(d, fineSigma);
                }
            }
        }
        double coarseRes = resolution * COARSE;
        int rc = (int) Math.ceil(3 * coarseSigma / coarseRes);
        int cci = (int) Math.floor((px / resolution - baseX) / COARSE);
        int ccj = (int) Math.floor((py / resolution - baseY) / COARSE);
        for (int j = Math.max(0, ccj - rc); j <= Math.min(coarseSize - 1, ccj + rc); j++) {
            double cy = (baseY * resolution + (j + 0.5) * coarseRes) - py;
            for (int i = Math.max(0, cci - rc); i <= Math.min(coarseSize - 1, cci + rc); i++) {
                double cx = (baseX * resolution + (i + 0.5) * coarseRes) - px;
                // the nearest point of the coarse cell, so the coarse score bounds every fine position in it
                double dx = Math.max(0, Math.abs(cx) - coarseRes / 2);
                double dy = Math.max(0, Math.abs(cy) - coarseRes / 2);
                float s = (float) score(Math.sqrt(dx * dx + dy * dy), coarseSigma);
                int k = j * coarseSize + i;
                if (s > coarseScore[k]) {
                    coarseScore[k] = s;
                }
            }
        }
    }

    static double score(double d, double sigma) {
        double q = d / sigma;
        return 1 / (1 + q * q);
    }

    // ---- what the matcher reads: cell indices relative to the window, and the fields

    /** Fine cells per side of the window. */
    int size() {
        return size;
    }

    int coarseSize() {
        return coarseSize;
    }

    /** Fine column (window index, may lie outside 0..size-1) of a map x, m. */
    int column(double x) {
        return (int) (Math.floor(x / resolution) - baseX);
    }

    int row(double y) {
        return (int) (Math.floor(y / resolution) - baseY);
    }

    int coarseColumn(double x) {
        return Math.floorDiv(column(x), COARSE);
    }

    int coarseRow(double y) {
        return Math.floorDiv(row(y), COARSE);
    }

    float[] fineScores() {
        return fineScore;
    }

    float[] coarseScores() {
        return coarseScore;
    }

    /** The truncated (unsigned) distance to the nearest surface at a map point (nearest cell), m. */
    double distanceAt(double x, double y) {
        int i = column(x);
        int j = row(y);
        if (i < 0 || j < 0 || i >= size || j >= size) {
            return truncation;
        }
        return Math.abs(distance[j * size + i]);
    }

    double truncation() {
        return truncation;
    }

    /**
     * The signed distance field at a map point, bilinearly interpolated between cell centres, and its
     * gradient: {@code out = {d, dd/dx, dd/dy}}. Outside the window, or where a corner of the interpolation
     * holds no distance (the truncation), the truncation and gradient 0.
     */
    void sample(double x, double y, double[] out) {
        double u = x / resolution - baseX - 0.5;
        double v = y / resolution - baseY - 0.5;
        int i = (int) Math.floor(u);
        int j = (int) Math.floor(v);
        if (i < 0 || j < 0 || i + 1 >= size || j + 1 >= size) {
            out[0] = truncation;
            out[1] = 0;
            out[2] = 0;
            return;
        }
        double fu = u - i;
        double fv = v - j;
        int k = j * size + i;
        double d00 = distance[k];
        double d10 = distance[k + 1];
        double d01 = distance[k + size];
        double d11 = distance[k + size + 1];
        float t = (float) truncation;
        if (d00 == t || d10 == t || d01 == t || d11 == t) {
            out[0] = truncation;
            out[1] = 0;
            out[2] = 0;
            return;
        }
        double a = d00 + (d10 - d00) * fu;
        double b = d01 + (d11 - d01) * fu;
        out[0] = a + (b - a) * fv;
        out[1] = ((d10 - d00) * (1 - fv) + (d11 - d01) * fv) / resolution;
        out[2] = (b - a) / resolution;
    }

    /**
     * A snapshot for viewers: the occupied cells at a coarser resolution (100), everything else unknown,
     * over the bounding box of what was seen. Empty (0 x 0) before the first insertion.
     */
    OccupancyGrid snapshot(String frame, long timeNanos, double cellM) {
        if (occupied.isEmpty()) {
            return new OccupancyGrid(frame, timeNanos, 0, 0, cellM * 1000, 0, 0, new byte[0]);
        }
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (double[] p : occupied.values()) {
            minX = Math.min(minX, p[0]);
            minY = Math.min(minY, p[1]);
            maxX = Math.max(maxX, p[0]);
            maxY = Math.max(maxY, p[1]);
        }
        double x0 = Math.floor(minX / cellM) * cellM;
        double y0 = Math.floor(minY / cellM) * cellM;
        int cols = (int) Math.floor((maxX - x0) / cellM) + 1;
        int rows = (int) Math.floor((maxY - y0) / cellM) + 1;
        byte[] cells = new byte[cols * rows];
        Arrays.fill(cells, OccupancyGrid.UNKNOWN);
        for (double[] p : occupied.values()) {
            int c = Math.min(cols - 1, (int) Math.floor((p[0] - x0) / cellM));
            int r = Math.min(rows - 1, (int) Math.floor((p[1] - y0) / cellM));
            cells[r * cols + c] = 100;
        }
        return new OccupancyGrid(frame, timeNanos, x0 * 1000, y0 * 1000, cellM * 1000, cols, rows, cells);
    }
}
