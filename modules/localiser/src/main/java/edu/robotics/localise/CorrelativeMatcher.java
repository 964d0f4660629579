package edu.robotics.localise;

/**
 * Matches one scan's points against the {@link DistanceMap}: a correlative search (Olson 2009,
 * "Real-time correlative scan matching") over a window around the predicted pose, first on the coarse
 * score grid (whole coarse cells, 1 degree steps), then on the fine grid around the best coarse
 * candidate (whole fine cells, a quarter degree), then a Gauss-Newton refinement on the bilinearly
 * interpolated distance field with the odometry prediction as a prior (so the result is the most likely
 * pose given both). The search finds the basin however far inside the window the pose lies; the
 * refinement gives sub-cell accuracy and the information matrix, from which the caller tells a match
 * that pins the pose down from one that leaves a direction (a corridor's length) to the odometry.
 *
 * <p>Poses in metres and radians, points in the robot frame. Preallocated scratch: not thread-safe.
 */
final class CorrelativeMatcher {
    /** Angular step of the coarse search, rad. */
    static final double COARSE_STEP = Math.toRadians(1.0);
    /** Angular step of the fine search, rad. */
    static final double FINE_STEP = Math.toRadians(0.25);
    private static final int REFINE_ITERATIONS = 10;

    private int[] cellX = new int[0];
    private int[] cellY = new int[0];
    private final double[] sample = new double[3];

    /**
     * What a match found.
     *
     * @param x, y, heading the pose, m and rad
     * @param dataInformation the information of the scan alone about the pose (J^T J / sigma^2), row-major 3x3
     * @param posteriorInformation data plus prior information, row-major 3x3
     * @param score    mean fine score of the points at the result, 0-1
     * @param inliers  fraction of the points within {@code inlierDistance} of a return on the map
     */
    record Result(double x, double y, double heading, double[] dataInformation, double[] posteriorInformation,
                  double score, double inliers) {
    }

    /**
     * @param px, py           points in the robot frame, m
     * @param n                number of points
     * @param prior            predicted pose {x, y, heading}
     * @param priorInformation inverse of the prediction's covariance, 3x3
     * @param windowM          half-width of the translational search, m
     * @param windowRad        half-width of the angular search, rad
     * @param pointSigma       noise of one point's distance to the map, m (weighs the data against the prior)
     * @param inlierDistance   a point this close to a return counts as matched, m
     */
    Result match(DistanceMap map, double[] px, double[] py, int n, double[] prior, double[] priorInformation,
                 double windowM, double windowRad, double pointSigma, double inlierDistance) {
        if (cellX.length < n) {
            cellX = new int[n];
            cellY = new int[n];
        }
        // 1. coarse: whole coarse cells and 1 degree steps over the window
        double coarseRes = map.coarseResolution();
        int nc = (int) Math.ceil(windowM / coarseRes);
        int na = (int) Math.ceil(windowRad / COARSE_STEP);
        float[] coarse = map.coarseScores();
        int cs = map.coarseSize();
        double bestScore = -1;
        double bestHeading = prior[2];
        int bestOx = 0;
        int bestOy = 0;
        for (int a = -na; a <= na; a++) {
            double h = prior[2] + a * COARSE_STEP;
            project(map, px, py, n, prior[0], prior[1], h, true);
            for (int oy = -nc; oy <= nc; oy++) {
                for (int ox = -nc; ox <= nc; ox++) {
                    double s = sum(coarse, cs, n, ox, oy);
                    // ties (a featureless direction) go to the candidate nearest the prediction
                    double penalty = 1e-6 * (Math.abs(ox) + Math.abs(oy) + Math.abs(a));
                    if (s - penalty > bestScore) {
                        bestScore = s - penalty;
                        bestHeading = h;
                        bestOx = ox;
                        bestOy = oy;
                    }
                }
            }
        }
        double cx = prior[0] + bestOx * coarseRes;
        double cy = prior[1] + bestOy * coarseRes;
        // 2. fine: whole fine cells within one coarse cell, quarter degrees within one coarse step
        float[] fine = map.fineScores();
        int fs = map.size();
        int nf = DistanceMap.COARSE;
        int nfa = (int) Math.round(COARSE_STEP / FINE_STEP);
        double res = map.resolution();
        bestScore = -1;
        double fx = cx;
        double fy = cy;
        double fh = bestHeading;
        for (int a = -nfa; a <= nfa; a++) {
            double h = bestHeading + a * FINE_STEP;
            project(map, px, py, n, cx, cy, h, false);
            for (int oy = -nf; oy <= nf; oy++) {
                for (int ox = -nf; ox <= nf; ox++) {
                    double s = sum(fine, fs, n, ox, oy) - 1e-6 * (Math.abs(ox) + Math.abs(oy) + Math.abs(a));
                    if (s > bestScore) {
                        bestScore = s;
                        fx = cx + ox * res;
                        fy = cy + oy * res;
                        fh = h;
                    }
                }
            }
        }
        // 3. Gauss-Newton on the distance field, with the prediction as a prior
        double[] pose = {fx, fy, fh};
        double[] dataInfo = new double[9];
        double w2 = 1 / (pointSigma * pointSigma);
        double huber = 2 * pointSigma;
        for (int it = 0; it < REFINE_ITERATIONS; it++) {
            double[] h = new double[9];
            double[] g = new double[3];
            accumulate(map, px, py, n, pose, huber, h, g);
            double[] info = new double[9];
            double[] rhs = new double[3];
            double[] d = {pose[0] - prior[0], pose[1] - prior[1], normalize(pose[2] - prior[2])};
            double[] pd = Matrix3.apply(priorInformation, d);
            for (int i = 0; i < 9; i++) {
                info[i] = h[i] * w2 + priorInformation[i];
            }
            for (int i = 0; i < 3; i++) {
                rhs[i] = -(g[i] * w2 + pd[i]);
            }
            double[] inv = Matrix3.inverse(info);
            if (inv == null) {
                break;
            }
            double[] step = Matrix3.apply(inv, rhs);
            // a step of more than a fine cell or a degree is clipped: the search already found the basin
            double len = Math.hypot(step[0], step[1]);
            double k = Math.min(1, Math.min(res / Math.max(len, 1e-12), Math.toRadians(1) / Math.max(Math.abs(step[2]),
                    1e-12)));
            pose[0] += k * step[0];
            pose[1] += k * step[1];
            pose[2] += k * step[2];
            dataInfo = h;
            if (len < 1e-5 && Math.abs(step[2]) < 1e-6) {
                break;
            }
        }
        double[] h = new double[9];
        double[] g = new double[3];
        accumulate(map, px, py, n, pose, huber, h, g);
        dataInfo = Matrix3.scale(h, w2);
        double[] posterior = Matrix3.add(dataInfo, priorInformation);
        // quality at the result
        double c = Math.cos(pose[2]);
        double s = Math.sin(pose[2]);
        double scoreSum = 0;
        int in = 0;
        for (int k = 0; k < n; k++) {
            double qx = pose[0] + c * px[k] - s * py[k];
            double qy = pose[1] + s * px[k] + c * py[k];
            double dist = map.distanceAt(qx, qy);
            scoreSum += DistanceMap.score(dist, inlierDistance / 2);
            if (dist <= inlierDistance) {
                in++;
            }
        }
        return new Result(pose[0], pose[1], normalize(pose[2]), dataInfo, posterior, n == 0 ? 0 : scoreSum / n,
                n == 0 ? 0 : (double) in / n);
    }

    /** The cells the points fall in at a pose (coarse or fine window indices). */
    private void project(DistanceMap map, double[] px, double[] py, int n, double x, double y, double h,
                         boolean coarse) {
        double c = Math.cos(h);
        double s = Math.sin(h);
        for (int k = 0; k < n; k++) {
            double qx = x + c * px[k] - s * py[k];
            double qy = y + s * px[k] + c * py[k];
            cellX[k] = coarse ? map.coarseColumn(qx) : map.column(qx);
            cellY[k] = coarse ? map.coarseRow(qy) : map.row(qy);
        }
    }

    private double sum(float[] grid, int side, int n, int ox, int oy) {
        double s = 0;
        for (int k = 0; k < n; k++) {
            int i = cellX[k] + ox;
            int j = cellY[k] + oy;
            if (i >= 0 && j >= 0 && i < side && j < side) {
                s += grid[j * side + i];
            }
        }
        return s;
    }

    /** J^T J and J^T r of the distance residuals at a pose (Huber weights); points off the map count nothing. */
    private void accumulate(DistanceMap map, double[] px, double[] py, int n, double[] pose, double huber,
                            double[] h, double[] g) {
        double c = Math.cos(pose[2]);
        double s = Math.sin(pose[2]);
        // a point farther from the map than this is taken for something the map does not hold yet (a wall
        // beyond the mapped end, a new object): it neither pulls nor counts
        double cut = Math.min(map.truncation() * 0.95, 3 * huber);
        for (int k = 0; k < n; k++) {
            double rx = c * px[k] - s * py[k];
            double ry = s * px[k] + c * py[k];
            map.sample(pose[0] + rx, pose[1] + ry, sample);
            double r = sample[0];
            double a = Math.abs(r);
            if (a >= cut) {
                continue;
            }
            double w = a <= huber ? 1 : huber / a;
            double jx = sample[1];
            double jy = sample[2];
            double jh = -ry * jx + rx * jy;
            h[0] += w * jx * jx;
            h[1] += w * jx * jy;
            h[2] += w * jx * jh;
            h[4] += w * jy * jy;
            h[5] += w * jy * jh;
            h[8] += w * jh * jh;
            g[0] += w * jx * r;
            g[1] += w * jy * r;
            g[2] += w * jh * r;
        }
        h[3] = h[1];
        h[6] = h[2];
        h[7] = h[5];
    }

    static double normalize(double a) {
        return Math.IEEEremainder(a, 2 * Math.PI);
    }
}
