/* Hyper-dual numbers a + b e1 + c e2 + d e1 e2 (e1^2 = e2^2 = 0, e1 e2 != 0): evaluating f at
 * x + u e1 + w e2 gives f(x), grad f . u, grad f . w and u^T (Hessian f) w exactly, with no
 * step size. The gyrocompass reference differentiates its hand-written Lagrangian with them,
 * so that nothing in it comes from the generator's symbolic derivatives. */
#ifndef GYRO_HD_H
#define GYRO_HD_H

#include <math.h>

typedef struct { double a, b, c, d; } gyro_hd;

static inline gyro_hd hd_const(double x) { gyro_hd r = { x, 0.0, 0.0, 0.0 }; return r; }
static inline gyro_hd hd_var(double x, double u, double w) { gyro_hd r = { x, u, w, 0.0 }; return r; }
static inline gyro_hd hd_add(gyro_hd x, gyro_hd y)
{ gyro_hd r = { x.a + y.a, x.b + y.b, x.c + y.c, x.d + y.d }; return r; }
static inline gyro_hd hd_sub(gyro_hd x, gyro_hd y)
{ gyro_hd r = { x.a - y.a, x.b - y.b, x.c - y.c, x.d - y.d }; return r; }
static inline gyro_hd hd_scale(double s, gyro_hd x)
{ gyro_hd r = { s * x.a, s * x.b, s * x.c, s * x.d }; return r; }
static inline gyro_hd hd_addc(gyro_hd x, double s) { x.a += s; return x; }
static inline gyro_hd hd_mul(gyro_hd x, gyro_hd y)
{
    gyro_hd r = { x.a * y.a, x.a * y.b + x.b * y.a, x.a * y.c + x.c * y.a,
                  x.a * y.d + x.b * y.c + x.c * y.b + x.d * y.a };
    return r;
}
static inline gyro_hd hd_sq(gyro_hd x) { return hd_mul(x, x); }
/* f(x) for a scalar function with value f0, first derivative f1, second f2 at x.a */
static inline gyro_hd hd_chain(gyro_hd x, double f0, double f1, double f2)
{ gyro_hd r = { f0, f1 * x.b, f1 * x.c, f1 * x.d + f2 * x.b * x.c }; return r; }
static inline gyro_hd hd_sin(gyro_hd x) { return hd_chain(x, sin(x.a), cos(x.a), -sin(x.a)); }
static inline gyro_hd hd_cos(gyro_hd x) { return hd_chain(x, cos(x.a), -sin(x.a), -cos(x.a)); }
static inline gyro_hd hd_sqrt(gyro_hd x)
{
    double s = sqrt(x.a);
    return hd_chain(x, s, 0.5 / s, -0.25 / (s * x.a));
}

#endif
