package edu.robotics.localise;

/**
 * The few 3x3 operations the localiser needs (information and covariance of x, y, heading), on
 * row-major {@code double[9]}: a closed-form inverse and products. Written out by hand: a general
 * linear-algebra library would add a dependency for a dozen lines, and these run once per scan.
 */
final class Matrix3 {
    private Matrix3() {
    }

    static double[] zero() {
        return new double[9];
    }

    static double[] diagonal(double a, double b, double c) {
        return new double[] {a, 0, 0, 0, b, 0, 0, 0, c};
    }

    static double[] add(double[] a, double[] b) {
        double[] r = new double[9];
        for (int i = 0; i < 9; i++) {
            r[i] = a[i] + b[i];
        }
        return r;
    }

    static double[] scale(double[] a, double k) {
        double[] r = new double[9];
        for (int i = 0; i < 9; i++) {
            r[i] = a[i] * k;
        }
        return r;
    }

    static double[] multiply(double[] a, double[] b) {
        double[] r = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
            }
        }
        return r;
    }

    static double[] transpose(double[] a) {
        return new double[] {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
    }

    /** {@code a * v} for a 3-vector. */
    static double[] apply(double[] a, double[] v) {
        return new double[] {a[0] * v[0] + a[1] * v[1] + a[2] * v[2], a[3] * v[0] + a[4] * v[1] + a[5] * v[2],
                a[6] * v[0] + a[7] * v[1] + a[8] * v[2]};
    }

    /** The inverse, or null when the determinant is not safely above zero (relative to the diagonal). */
    static double[] inverse(double[] m) {
        double c00 = m[4] * m[8] - m[5] * m[7];
        double c01 = m[5] * m[6] - m[3] * m[8];
        double c02 = m[3] * m[7] - m[4] * m[6];
        double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
        double scale = Math.abs(m[0] * m[4] * m[8]);
        if (!(Math.abs(det) > 1e-12 * scale) || !Double.isFinite(det)) {
            return null;
        }
        double k = 1 / det;
        return new double[] {
            c00 * k, (m[2] * m[7] - m[1] * m[8]) * k, (m[1] * m[5] - m[2] * m[4]) * k,
            c01 * k, (m[0] * m[8] - m[2] * m[6]) * k, (m[2] * m[3] - m[0] * m[5]) * k,
            c02 * k, (m[1] * m[6] - m[0] * m[7]) * k, (m[0] * m[4] - m[1] * m[3]) * k};
    }

    /** Makes a nearly symmetric matrix exactly symmetric (rounding in products). */
    static double[] symmetric(double[] m) {
        double xy = (m[1] + m[3]) / 2;
        double xh = (m[2] + m[6]) / 2;
        double yh = (m[5] + m[7]) / 2;
        return new double[] {m[0], xy, xh, xy, m[4], yh, xh, yh, m[8]};
    }

    /**
     * The weakest direction of the position part of an information matrix, with the heading eliminated
     * (the Schur complement): the smallest eigenvalue of the 2x2 position information, and its unit
     * eigenvector, as {@code {lambda, ux, uy}}.
     */
    static double[] weakestPositionInformation(double[] info) {
        double hh = info[8];
        double xx = info[0];
        double xy = info[1];
        double yy = info[4];
        if (hh > 0) {
            xx -= info[2] * info[6] / hh;
            xy -= info[2] * info[7] / hh;
            yy -= info[5] * info[7] / hh;
        }
        double mean = (xx + yy) / 2;
        double d = Math.sqrt((xx - yy) * (xx - yy) / 4 + xy * xy);
        double lambda = mean - d;
        // eigenvector of the smaller eigenvalue
        double ux;
        double uy;
        if (Math.abs(xy) > 1e-300) {
            ux = lambda - yy;
            uy = xy;
        } else if (xx <= yy) {
            ux = 1;
            uy = 0;
        } else {
            ux = 0;
            uy = 1;
        }
        double len = Math.hypot(ux, uy);
        return new double[] {Math.max(0, lambda), ux / len, uy / len};
    }
}
