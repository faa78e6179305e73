/* eom_ellipsoid.c - see eom_ellipsoid.h. */
#include "eom_ellipsoid.h"

#include <math.h>

#include "eom_model.h"

/* Cyclic Jacobi: A (symmetric, row-major) is diagonalized in place, V accumulates the rotations
 * (A_in = V diag V^T). Each sweep zeroes every off-diagonal entry once; 3x3 converges to rounding
 * in a few sweeps. */
static void jacobi3(double *A, double *V)
{
    int sweep, p, q, k;
    for (k = 0; k < 9; ++k)
        V[k] = k % 4 == 0 ? 1.0 : 0.0;
    for (sweep = 0; sweep < 50; ++sweep) {
        double off = fabs(A[1]) + fabs(A[2]) + fabs(A[5]);
        double scale = fabs(A[0]) + fabs(A[4]) + fabs(A[8]);
        if (off <= 1e-300 || off <= 1e-17 * scale)
            return;
        for (p = 0; p < 2; ++p)
            for (q = p + 1; q < 3; ++q) {
                double apq = A[3 * p + q], theta, t, c, s;
                if (apq == 0.0)
                    continue;
                theta = (A[3 * q + q] - A[3 * p + p]) / (2.0 * apq);
                t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                c = 1.0 / sqrt(t * t + 1.0);
                s = t * c;
                for (k = 0; k < 3; ++k) { /* A := A J (columns p, q) */
                    double akp = A[3 * k + p], akq = A[3 * k + q];
                    A[3 * k + p] = c * akp - s * akq;
                    A[3 * k + q] = s * akp + c * akq;
                }
                for (k = 0; k < 3; ++k) { /* A := J^T A (rows p, q) */
                    double apk = A[3 * p + k], aqk = A[3 * q + k];
                    A[3 * p + k] = c * apk - s * aqk;
                    A[3 * q + k] = s * apk + c * aqk;
                }
                for (k = 0; k < 3; ++k) {
                    double vkp = V[3 * k + p], vkq = V[3 * k + q];
                    V[3 * k + p] = c * vkp - s * vkq;
                    V[3 * k + q] = s * vkp + c * vkq;
                }
            }
    }
}

int eom_ellipsoid_axes(double m, const double *I, double *axes, double *E)
{
    double A[9], J[3], sq[3], largest = 0.0, det;
    int k;
    A[0] = I[0], A[4] = I[1], A[8] = I[2];
    A[1] = A[3] = I[3], A[2] = A[6] = I[4], A[5] = A[7] = I[5];
    for (k = 0; k < 9; ++k)
        if (!isfinite(A[k]))
            return EOM_ERR_BAD_ARGUMENT;
    if (!(m > 0.0) || !isfinite(m))
        return EOM_ERR_BAD_ARGUMENT;
    jacobi3(A, E);
    for (k = 0; k < 3; ++k)
        J[k] = A[4 * k];
    for (k = 0; k < 3; ++k) {
        sq[k] = 5.0 * (J[(k + 1) % 3] + J[(k + 2) % 3] - J[k]) / (2.0 * m);
        if (sq[k] > largest)
            largest = sq[k];
    }
    if (!(largest > 0.0))
        return EOM_ERR_BAD_ARGUMENT;
    for (k = 0; k < 3; ++k)
        axes[k] = sq[k] > 0.0 ? fmax(sqrt(sq[k]), EOM_ELLIPSOID_MIN_AXIS * sqrt(largest))
                              : EOM_ELLIPSOID_MIN_AXIS * sqrt(largest);
    det = E[0] * (E[4] * E[8] - E[5] * E[7]) - E[1] * (E[3] * E[8] - E[5] * E[6]) +
          E[2] * (E[3] * E[7] - E[4] * E[6]);
    if (det < 0.0) /* a reflection: turn the third axis around */
        for (k = 0; k < 3; ++k)
            E[3 * k + 2] = -E[3 * k + 2];
    return EOM_OK;
}
