/* The printed characteristic polynomials (15) = (19), (17) = (20), (32), (34) of "Dynamic
 * analysis of a two-gyro Anschuetz compass" (ascending powers of lambda = -s, each with the unit
 * of its last printed digit), shared by test_gyro_paper.c (the reference) and
 * test_gyro_linearize.c (eomgen linearize). bad: why a printed value is more than one unit from
 * the exact one (docs/gyrocompass.md). */
#ifndef GYRO_PAPER_VALUES_H
#define GYRO_PAPER_VALUES_H

typedef struct { double value, unit; const char *bad; } printed;

static const printed gyro_p15[9] = { { 6.7e10, 1e9, 0 }, { 0, 0, 0 }, { 2.68e16, 1e14, 0 }, { 0, 0, 0 },
    { 6.31e20, 1e18, 0 }, { 0, 0, 0 }, { 2.19e14, 1e12, 0 }, { 0, 0, 0 }, { 1.9e7, 1e6, 0 } };
static const printed gyro_p17[9] = { { 6.7e10, 1e9, 0 }, { -7.17e14, 1e12, 0 }, { 4.95e17, 1e15, 0 },
    { -4.75e19, 1e17, 0 }, { 1.23e21, 1e19, 0 }, { -9.6e17, 1e16, 0 }, { 4.93e14, 1e12, 0 },
    { -1.19e11, 1e9, 0 }, { 1.9e7, 1e6, 0 } };
static const printed gyro_p32[9] = { { 1.27e18, 1e16, 0 }, { 0, 0, 0 }, { 5.11e23, 1e21, 0 },
    { 0, 0, 0 }, { 1.2e28, 1e27, 0 }, { 0, 0, 0 }, { 4.18e21, 1e19, 0 }, { 0, 0, 0 },
    { 3.62e14, 1e12, 0 } };
static const printed gyro_p34[9] = { { 1.27e18, 1e16, 0 }, { -1.36e22, 1e20, 0 },
    { 9.43e24, 1e22, "exact 9.416e24 (1.4 units): the paper's l P was about 6680" },
    { -9.05e26, 1e24, 0 }, { 2.34e28, 1e26, 0 }, { -1.82e25, 1e23, 0 }, { 9.4e21, 1e20, 0 },
    { -2.27e18, 1e16, 0 }, { 3.62e14, 1e12, 0 } };

/* Each coefficient of exact (ascending powers of lambda) against the printed one: within one unit
 * of its last printed digit, or beyond it where the printed value is known bad; an absent (zero)
 * printed term against 1e-12 of the largest coefficient (odd powers of the undamped system,
 * zero but for rounding). Prints a line per coefficient; returns the number of failures. */
int gyro_printed_coefficients(const char *eq, const double exact[9], const printed pr[9]);

#endif
