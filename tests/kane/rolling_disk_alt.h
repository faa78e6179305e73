/* rolling_disk_alt.h - a second, independent derivation of the rolling disk's udot (same
 * conventions, parameters and state as rolling_disk_ref.h): Kane's equations for the three
 * independent speeds, evaluated numerically in inertial axes from rotation matrices built of
 * rotz, rotx, roty, with the kinematic differential equations solved numerically. It shares no
 * formula with rolling_disk_ref.c beyond the model's definition; the tests compare the two.
 * C99, libm only, no allocation, no globals, reentrant. */
#ifndef ROLLING_DISK_ALT_H
#define ROLLING_DISK_ALT_H

/* Kane's equations F_r + F*_r = 0, r = 1..3, as M udot = f (M row-major). Returns 2 (M, f
 * untouched) when the speed definitions are numerically singular (cos q2 = 0). */
int rolling_disk_alt_mass_forcing(const double p[3], const double x[8], double M[9], double f[3]);

/* udot = [u1', u2', u3'] = M^-1 f. Returns 2 (udot untouched) when the speed definitions or M are
 * numerically singular (cos q2 = 0, m r = 0). */
int rolling_disk_alt_udot(const double p[3], const double x[8], double udot[3]);

#endif
