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
    private static final double CONVERGED_M2 = 1e-14;
    private static final int MAX_HALVINGS = 4;

    private double centreX;
    private double centreY;
    private double radius;
    private double rms;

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
            if (xi < minX) {
                minX = xi;
            } else if (xi > maxX) {
                maxX = xi;
            }
            if (yi < minY) {
                minY = yi;
            } else if (yi > maxY) {
                maxY = yi;
            }
        }
        double cx = 0.5 * (minX + maxX);
        double cy = 0.5 * (minY + maxY);
        double s = 0.5 * Math.max(maxX - minX, maxY - minY);
        if (!(s > 0)) {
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
        rms = Math.sqrt(cost(x, y, from, to, centreX, centreY, radius) / count);
        return true;
    }

    /**
     * Refines the current circle (from {@link #fitAlgebraic}) by Gauss-Newton on the geometric
     * error, at most {@code maxIterations} steps.
     *
     * @return false if the normal equations became singular before any improvement; the fields
     *         then still hold a valid, no worse circle
     */
    public boolean refine(double[] x, double[] y, int from, int to, int maxIterations) {
        int count = to - from + 1;
        double a = centreX;
        double b = centreY;
        double r = radius;
        double cost = cost(x, y, from, to, a, b, r);
        for (int iter = 0; iter < maxIterations; iter++) {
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
                    return false;
                }
                double ux = dx / d;
                double uy = dy / d;
                double e = d - r;
                // J_i = [-ux, -uy, -1]
                j00 += ux * ux;
                j01 += ux * uy;
                j02 += ux;
                j11 += uy * uy;
                j12 += uy;
                g0 -= ux * e;
                g1 -= uy * e;
                g2 -= e;
            }
            double j22 = count;
            // solve (J^T J) delta = -J^T e, with -J^T e = (sum ux e, sum uy e, sum e) = -(g0, g1, g2)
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
            double r0 = -g0;
            double r1 = -g1;
            double r2 = -g2;
            double da = (c00 * r0 + c01 * r1 + c02 * r2) / det;
            double db = (c01 * r0 + c11 * r1 + c12 * r2) / det;
            double dr = (c02 * r0 + c12 * r1 + c22 * r2) / det;
            boolean improved = false;
            for (int h = 0; h <= MAX_HALVINGS; h++) {
                double na = a + da;
                double nb = b + db;
                double nr = r + dr;
                if (nr > 0) {
                    double nc = cost(x, y, from, to, na, nb, nr);
                    if (nc <= cost) {
                        a = na;
                        b = nb;
                        r = nr;
                        cost = nc;
                        improved = true;
                        break;
                    }
                }
                da *= 0.5;
                db *= 0.5;
                dr *= 0.5;
            }
            if (!improved || da * da + db * db + dr * dr < CONVERGED_M2) {
                break;
            }
        }
        centreX = a;
        centreY = b;
        radius = r;
        rms = Math.sqrt(cost / count);
        return true;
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
        double cost = cost(x, y, from, to, a, b, knownRadius);
        for (int iter = 0; iter < maxIterations; iter++) {
            double j00 = 0;
            double j01 = 0;
            double j11 = 0;
            double g0 = 0;
            double g1 = 0;
            for (int i = from; i <= to; i++) {
                double dx = x[i] - a;
                double dy = y[i] - b;
                double d = Math.sqrt(dx * dx + dy * dy);
                if (d == 0) {
                    return false;
                }
                double ux = dx / d;
                double uy = dy / d;
                double e = d - knownRadius;
                j00 += ux * ux;
                j01 += ux * uy;
                j11 += uy * uy;
                g0 += ux * e;
                g1 += uy * e;
            }
            double det = j00 * j11 - j01 * j01;
            if (!(Math.abs(det) > 1e-15 * count * count)) {
                break;
            }
            // J_i = [-ux, -uy]: delta = (J^T J)^-1 (sum ux e, sum uy e)
            double da = (j11 * g0 - j01 * g1) / det;
            double db = (j00 * g1 - j01 * g0) / det;
            boolean improved = false;
            for (int h = 0; h <= MAX_HALVINGS; h++) {
                double nc = cost(x, y, from, to, a + da, b + db, knownRadius);
                if (nc <= cost) {
                    a += da;
                    b += db;
                    cost = nc;
                    improved = true;
                    break;
                }
                da *= 0.5;
                db *= 0.5;
            }
            if (!improved || da * da + db * db < CONVERGED_M2) {
                break;
            }
        }
        centreX = a;
        centreY = b;
        radius = knownRadius;
        rms = Math.sqrt(cost / count);
        return true;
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
