/* The linear equations M Xdd + C Xd + K X = Q, X = [theta, gamma, alpha, phi], as printed in
 * "Dynamic analysis of a two-gyro Anschuetz compass": eq (2) (moving vehicle) and eq (22)
 * (v = 0), transcribed symbol for symbol, typos included (docs/gyrocompass.md lists them). */
#ifndef GYRO_PRINTED_H
#define GYRO_PRINTED_H

/* The paper's symbols. a = w1 + v sinK/R, b = w2 + v sinK tan(xi)/R, c = v cosK/R are the
 * base rates; H = C1 = C2; omega, vX0, vY0, m are those of V3 (m without l, as printed). */
typedef struct {
    double J, Jy1, H, e0, lp, H44;
    double w1, w2;           /* earth rate components (eq 22; and the omega_1 of K23) */
    double a, b, c;          /* eq 2 */
    double omega, vX0, vY0, m, v, R;
} gyro_printed_in;

void gyro_printed_eq2(const gyro_printed_in *in, double M[16], double C[16], double K[16], double Q[4]);
void gyro_printed_eq22(const gyro_printed_in *in, double M[16], double C[16], double K[16], double Q[4]);

#endif

/* The same entries as derived (docs/gyrocompass.md): eq (2) with C24's missing sin(e0), Q1's
 * cos(e0) and the signs of Q1, Q3, Q4 corrected, and the inertial-force terms from V3 with the
 * base acceleration ab (base axes) and m l = ml in place of the printed m v^2/R, m omega vX0,
 * m omega vY0 terms. Eq (22) is this with c = 0, ab = 0. */
void gyro_corrected_eq2(const gyro_printed_in *in, const double ab[3], double ml, double M[16], double C[16],
                        double K[16], double Q[4]);
