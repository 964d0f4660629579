package edu.robotics.detect;

/**
 * Fits circles to a run of points {@code x[from..to], y[from..to]} (inclusive) without allocating:
 * results are left in the fitter's fields. Three fits:
 * <ul>
 *   <li>{@link #fitAlgebraic}: the Kasa fit after centring the points on their bounding box and
 *       scaling it to half-side 1, so the 3x3 normal equations stay well conditioned; closed form.</li>
 *   <li>{@link #refine}: Gauss-Newton on the geometric error sum (|p - c| - r)^2 from the current
 *       circle, which removes most of the algebraic fit's small-radius bias on short arcs.</li>
 *   <li>{@link #fitFixedRadius}: Gauss-Newton on the centre only, for cylinders of known radius.</li>
 * </ul>
 * A step that would increase the geometric error is halved (at most a few times), so refinement
 * never makes the fit worse. Not thread-safe.
 */
public final class CircleFitter {
    /** Steps below 0.1 mm (squared, m^2) end the iteration: far below any laser's noise. */
    private static final double CONVERGED_M2 = 1e-8;
    private static final int MAX_HALVINGS = 4;

    private double centreX;
    private double centreY;
    private double radius;
    private double rms;
    private double lineResidual;

    /** Centre x of the last successful fit, m. */
    public double centreX() {
        return centreX;
    }

    /** Centre y of the last successful fit, m. */
    public double centreY() {
        return centreY;
    }

    /** Radius of the last successful fit, m. */
    public double radius() {
        return radius;
    }

    /**
     * RMS perpendicular distance of the points of the last algebraic fit from their total-least-squares
     * line, m: a by-product of the fit's sums (the smaller eigenvalue of their scatter matrix), set
     * even when the fit itself fails.
     */
    public double lineResidual() {
        return lineResidual;
    }

    /** RMS geometric residual of the last successful fit, m. */
    public double rms() {
        return rms;
    }

    /**
     * Algebraic (Kasa) fit of at least three points, centred and scaled.
     *
     * @return false when the points are (numerically) collinear or coincident, or the squared
     *         radius is not positive; the fields then keep their previous values
     */
    public boolean fitAlgebraic(double[] x, double[] y, int from, int to) {
        if (!fitAlgebraicCircle(x, y, from, to)) {
            return false;
        }
        rms = Math.sqrt(cost(x, y, from, to, centreX, centreY, radius) / (to - from + 1));
        return true;
    }

    /** The algebraic fit without the residual (which {@link #refine} computes anyway); rms is NaN. */
    boolean fitAlgebraicCircle(double[] x, double[] y, int from, int to) {
        int count = to - from + 1;
        if (count < 3) {
            return false;
        }
        double minX = x[from];
        double maxX = minX;
        double minY = y[from];
        double maxY = minY;
        for (int i = from + 1; i <= to; i++) {
            double xi = x[i];
            double yi = y[i];
            minX = Math.min(minX, xi);
            maxX = Math.max(maxX, xi);
            minY = Math.min(minY, yi);
            maxY = Math.max(maxY, yi);
        }
        double cx = 0.5 * (minX + maxX);
        double cy = 0.5 * (minY + maxY);
        double s = 0.5 * Math.max(maxX - minX, maxY - minY);
        if (!(s > 0)) {
            lineResidual = 0;
            return false;
        }
        double inv = 1.0 / s;
        double su = 0;
        double sv = 0;
        double suu = 0;
        double suv = 0;
        double svv = 0;
        double suz = 0;
        double svz = 0;
        double sz = 0;
        for (int i = from; i <= to; i++) {
            double u = (x[i] - cx) * inv;
            double v = (y[i] - cy) * inv;
            double z = u * u + v * v;
            su += u;
            sv += v;
            suu += u * u;
            suv += u * v;
            svv += v * v;
            suz += u * z;
            svz += v * z;
            sz += z;
        }
        double mu = su / count;
        double mv = sv / count;
        double cuu = suu / count - mu * mu;
        double cvv = svv / count - mv * mv;
        double cuv = suv / count - mu * mv;
        double half = 0.5 * (cuu - cvv);
        double smallest = 0.5 * (cuu + cvv) - Math.sqrt(half * half + cuv * cuv);
        lineResidual = s * Math.sqrt(Math.max(0, smallest));
        // Least squares for u^2 + v^2 = 2a u + 2b v + c: rows [2u, 2v, 1], right-hand side z.
        double m00 = 4 * suu;
        double m01 = 4 * suv;
        double m02 = 2 * su;
        double m11 = 4 * svv;
        double m12 = 2 * sv;
        double m22 = count;
        double q0 = 2 * suz;
        double q1 = 2 * svz;
        double q2 = sz;
        double c00 = m11 * m22 - m12 * m12;
        double c01 = m02 * m12 - m01 * m22;
        double c02 = m01 * m12 - m02 * m11;
        double det = m00 * c00 + m01 * c01 + m02 * c02;
        // scaled coordinates are O(1), so the determinant is O(count^3) for a well-spread arc
        if (!(Math.abs(det) > 1e-12 * count * count * count)) {
            return false;
        }
        double c11 = m00 * m22 - m02 * m02;
        double c12 = m01 * m02 - m00 * m12;
        double c22 = m00 * m11 - m01 * m01;
        double a = (c00 * q0 + c01 * q1 + c02 * q2) / det;
        double b = (c01 * q0 + c11 * q1 + c12 * q2) / det;
        double c = (c02 * q0 + c12 * q1 + c22 * q2) / det;
        double r2 = c + a * a + b * b;
        if (!(r2 > 0)) {
            return false;
        }
        centreX = cx + s * a;
        centreY = cy + s * b;
        radius = s * Math.sqrt(r2);
        rms = Double.NaN;
        return true;
    }

    /**
     * Refines the current circle (from {@link #fitAlgebraic}) by Gauss-Newton on the geometric
     * error, at most {@code maxIterations} steps. Each pass over the points evaluates the error of
     * the current circle and its Jacobian together (one square root per point); a step that made
     * the error larger is taken back halfway, a few times at most.
     *
     * @return false if a point coincides with the centre; the fields then still hold a valid, no
     *         worse circle
     */
    public boolean refine(double[] x, double[] y, int from, int to, int maxIterations) {
        return refine(x, y, from, to, maxIterations, Double.POSITIVE_INFINITY);
    }

    /**
     * As {@link #refine(double[], double[], int, int, int)}, but stops after the first pass when the
     * starting circle's RMS residual exceeds {@code giveUpRms} (the fields then hold the starting
     * circle with that residual): a detector that will reject the segment anyway saves the iterations.
     */
    public boolean refine(double[] x, double[] y, int from, int to, int maxIterations, double giveUpRms) {
        int count = to - from + 1;
        double giveUpCost = giveUpRms * giveUpRms * count;
        double a = centreX;
        double b = centreY;
        double r = radius;
        double bestA = a;
        double bestB = b;
        double bestR = r;
        double bestCost = Double.POSITIVE_INFINITY;
        double da = 0;
        double db = 0;
        double dr = 0;
        int halvings = 0;
        boolean ok = true;
        for (int pass = 0; pass <= maxIterations + MAX_HALVINGS; pass++) {
            double cost = 0;
            double j00 = 0;
            double j01 = 0;
            double j02 = 0;
            double j11 = 0;
            double j12 = 0;
            double g0 = 0;
            double g1 = 0;
            double g2 = 0;
            for (int i = from; i <= to; i++) {
                double dx = x[i] - a;
                double dy = y[i] - b;
                double d = Math.sqrt(dx * dx + dy * dy);
                if (d == 0) {
                    ok = false;
                    break;
                }
                double inv = 1 / d;
                double ux = dx * inv;
                double uy = dy * inv;
                double e = d - r;
                cost += e * e;
                // J_i = [-ux, -uy, -1]; accumulate J^T J and -J^T e
                j00 += ux * ux;
                j01 += ux * uy;
                j02 += ux;
                j11 += uy * uy;
                j12 += uy;
                g0 += ux * e;
                g1 += uy * e;
                g2 += e;
            }
            if (!ok) {
                break;
            }
            if (cost > bestCost) {
                // the last step overshot: go back halfway towards the best circle
                if (++halvings > MAX_HALVINGS) {
                    break;
                }
                da *= 0.5;
                db *= 0.5;
                dr *= 0.5;
                a = bestA + da;
                b = bestB + db;
                r = bestR + dr;
                continue;
            }
            bestA = a;
            bestB = b;
            bestR = r;
            bestCost = cost;
            halvings = 0;
            if (pass >= maxIterations || pass == 0 && cost > giveUpCost) {
                break;
            }
            double j22 = count;
            double c00 = j11 * j22 - j12 * j12;
            double c01 = j02 * j12 - j01 * j22;
            double c02 = j01 * j12 - j02 * j11;
            double det = j00 * c00 + j01 * c01 + j02 * c02;
            if (!(Math.abs(det) > 1e-15 * count * count * count)) {
                break;
            }
            double c11 = j00 * j22 - j02 * j02;
            double c12 = j01 * j02 - j00 * j12;
            double c22 = j00 * j11 - j01 * j01;
            double invDet = 1 / det;
            da = (c00 * g0 + c01 * g1 + c02 * g2) * invDet;
            db = (c01 * g0 + c11 * g1 + c12 * g2) * invDet;
            dr = (c02 * g0 + c12 * g1 + c22 * g2) * invDet;
            if (da * da + db * db + dr * dr < CONVERGED_M2) {
                // the step is far below the noise: the error at the best circle is final
                break;
            }
            a = bestA + da;
            b = bestB + db;
            r = bestR + dr;
            if (!(r > 0)) {
                break;
            }
        }
        if (bestCost == Double.POSITIVE_INFINITY) {
            return false;
        }
        centreX = bestA;
        centreY = bestB;
        radius = bestR;
        rms = Math.sqrt(bestCost / count);
        return ok;
    }

    /**
     * Fits the centre of a circle of known radius by Gauss-Newton, started behind the points: the
     * centroid pushed back by 0.8 radius along the bearing from the sensor (the mean of equal-angle
     * samples of a cylinder lies about 0.8 R in front of its axis, docs section 10). Starting behind
     * keeps the iteration away from the mirror solution in front of the arc.
     *
     * @return false for fewer than two points or a degenerate configuration
     */
    public boolean fitFixedRadius(double[] x, double[] y, int from, int to, double knownRadius, int maxIterations) {
        int count = to - from + 1;
        if (count < 2) {
            return false;
        }
        double mx = 0;
        double my = 0;
        for (int i = from; i <= to; i++) {
            mx += x[i];
            my += y[i];
        }
        mx /= count;
        my /= count;
        double m = Math.sqrt(mx * mx + my * my);
        if (m == 0) {
            return false;
        }
        double a = mx + 0.8 * knownRadius * mx / m;
        double b = my + 0.8 * knownRadius * my / m;
        double bestA = a;
        double bestB = b;
        double bestCost = Double.POSITIVE_INFINITY;
        double da = 0;
        double db = 0;
        int halvings = 0;
        for (int pass = 0; pass <= maxIterations + MAX_HALVINGS; pass++) {
            double cost = 0;
            double j00 = 0;
            double j01 = 0;
            double j11 = 0;
            double g0 = 0;
            double g1 = 0;
            boolean ok = true;
            for (int i = from; i <= to; i++) {
                double dx = x[i] - a;
                double dy = y[i] - b;
                double d = Math.sqrt(dx * dx + dy * dy);
                if (d == 0) {
                    ok = false;
                    break;
                }
                double ux = dx / d;
                double uy = dy / d;
                double e = d - knownRadius;
                cost += e * e;
                j00 += ux * ux;
                j01 += ux * uy;
                j11 += uy * uy;
                g0 += ux * e;
                g1 += uy * e;
            }
            if (!ok) {
                break;
            }
            if (cost > bestCost) {
                if (++halvings > MAX_HALVINGS) {
                    break;
                }
                da *= 0.5;
                db *= 0.5;
                a = bestA + da;
                b = bestB + db;
                continue;
            }
            bestA = a;
            bestB = b;
            bestCost = cost;
            halvings = 0;
            if (pass >= maxIterations) {
                break;
            }
            double det = j00 * j11 - j01 * j01;
            if (!(Math.abs(det) > 1e-15 * count * count)) {
                break;
            }
            // J_i = [-ux, -uy]: delta = (J^T J)^-1 (sum ux e, sum uy e)
            da = (j11 * g0 - j01 * g1) / det;
            db = (j00 * g1 - j01 * g0) / det;
            if (da * da + db * db < CONVERGED_M2) {
                break;
            }
            a = bestA + da;
            b = bestB + db;
        }
        if (bestCost == Double.POSITIVE_INFINITY) {
            return false;
        }
        centreX = bestA;
        centreY = bestB;
        radius = knownRadius;
        rms = Math.sqrt(bestCost / count);
        return true;
    }

    /** Restores a circle the fitter held before (centre, radius, RMS residual). */
    void set(double centreX, double centreY, double radius, double rms) {
        this.centreX = centreX;
        this.centreY = centreY;
        this.radius = radius;
        this.rms = rms;
    }

    /** Sum of squared geometric errors of the points against a circle. */
    static double cost(double[] x, double[] y, int from, int to, double a, double b, double r) {
        double sum = 0;
        for (int i = from; i <= to; i++) {
            double dx = x[i] - a;
            double dy = y[i] - b;
            double e = Math.sqrt(dx * dx + dy * dy) - r;
            sum += e * e;
        }
        return sum;
    }

    /**
     * RMS perpendicular distance of the points from their total-least-squares line (the smaller
     * eigenvalue of the 2x2 scatter matrix); 0 for fewer than two points.
     */
    public static double lineResidual(double[] x, double[] y, int from, int to) {
        int count = to - from + 1;
        if (count < 2) {
            return 0;
        }
        double mx = 0;
        double my = 0;
        for (int i = from; i <= to; i++) {
            mx += x[i];
            my += y[i];
        }
        mx /= count;
        my /= count;
        double sxx = 0;
        double syy = 0;
        double sxy = 0;
        for (int i = from; i <= to; i++) {
            double dx = x[i] - mx;
            double dy = y[i] - my;
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
        double half = 0.5 * (sxx - syy);
        double smallest = 0.5 * (sxx + syy) - Math.sqrt(half * half + sxy * sxy);
        return Math.sqrt(Math.max(0, smallest) / count);
    }
}
