/* kane_vec.h - 3-vector and 3x3 matrix arithmetic for the hand-written Kane references in
 * tests/kane/ (row-major matrices, M[3*i + j] = row i, column j). Static inline, libm only. */
#ifndef KANE_VEC_H
#define KANE_VEC_H

#include <math.h>

static inline double kv_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void kv_cross(const double a[3], const double b[3], double c[3])
{
    const double c0 = a[1] * b[2] - a[2] * b[1];
    const double c1 = a[2] * b[0] - a[0] * b[2];
    const double c2 = a[0] * b[1] - a[1] * b[0];
    c[0] = c0;
    c[1] = c1;
    c[2] = c2;
}

/* c = a + s b */
static inline void kv_axpy(const double a[3], double s, const double b[3], double c[3])
{
    c[0] = a[0] + s * b[0];
    c[1] = a[1] + s * b[1];
    c[2] = a[2] + s * b[2];
}

static inline double kv_norm(const double a[3])
{
    return sqrt(kv_dot(a, a));
}

/* y = M x */
static inline void km_mul_vec(const double M[9], const double x[3], double y[3])
{
    const double y0 = M[0] * x[0] + M[1] * x[1] + M[2] * x[2];
    const double y1 = M[3] * x[0] + M[4] * x[1] + M[5] * x[2];
    const double y2 = M[6] * x[0] + M[7] * x[1] + M[8] * x[2];
    y[0] = y0;
    y[1] = y1;
    y[2] = y2;
}

/* T = M^T (T may not alias M) */
static inline void km_transpose(const double M[9], double T[9])
{
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            T[3 * i + j] = M[3 * j + i];
}

/* y = M^T x */
static inline void km_mul_tvec(const double M[9], const double x[3], double y[3])
{
    double T[9];
    km_transpose(M, T);
    km_mul_vec(T, x, y);
}

/* C = A B (C may not alias A or B) */
static inline void km_mul(const double A[9], const double B[9], double C[9])
{
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

/* The axial vector w of the skew-symmetric part of S: S = [w]x when S is skew, [w]x a = w x a. */
static inline void km_skew_vee(const double S[9], double w[3])
{
    w[0] = 0.5 * (S[7] - S[5]);
    w[1] = 0.5 * (S[2] - S[6]);
    w[2] = 0.5 * (S[3] - S[1]);
}

/* Right-handed rotations about the x, y, z axes by a (the columns are the turned axes). */
static inline void km_rotx(double a, double R[9])
{
    const double c = cos(a), s = sin(a);
    R[0] = 1.0; R[1] = 0.0; R[2] = 0.0;
    R[3] = 0.0; R[4] = c;   R[5] = -s;
    R[6] = 0.0; R[7] = s;   R[8] = c;
}

static inline void km_roty(double a, double R[9])
{
    const double c = cos(a), s = sin(a);
    R[0] = c;   R[1] = 0.0; R[2] = s;
    R[3] = 0.0; R[4] = 1.0; R[5] = 0.0;
    R[6] = -s;  R[7] = 0.0; R[8] = c;
}

static inline void km_rotz(double a, double R[9])
{
    const double c = cos(a), s = sin(a);
    R[0] = c;   R[1] = -s;  R[2] = 0.0;
    R[3] = s;   R[4] = c;   R[5] = 0.0;
    R[6] = 0.0; R[7] = 0.0; R[8] = 1.0;
}

/* Solves the 3x3 system A z = b by Cramer's rule into z. Returns 0, or 1 (z untouched) when
 * |det A| <= tol * (product of the row norms of A), i.e. A is numerically singular. */
static inline int km_solve(const double A[9], const double b[3], double tol, double z[3])
{
    double c0[3], c1[3], c2[3], det, scale;
    kv_cross(&A[3], &A[6], c0); /* cofactor rows: A^-1 = [c0 c1 c2] / det */
    kv_cross(&A[6], &A[0], c1);
    kv_cross(&A[0], &A[3], c2);
    det = kv_dot(&A[0], c0);
    scale = kv_norm(&A[0]) * kv_norm(&A[3]) * kv_norm(&A[6]);
    if (!(fabs(det) > tol * scale))
        return 1;
    z[0] = (c0[0] * b[0] + c1[0] * b[1] + c2[0] * b[2]) / det;
    z[1] = (c0[1] * b[0] + c1[1] * b[1] + c2[1] * b[2]) / det;
    z[2] = (c0[2] * b[0] + c1[2] * b[1] + c2[2] * b[2]) / det;
    return 0;
}

#endif
