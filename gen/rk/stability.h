// stability.h - `eomgen stability [--method NAME | --all] [--tableaus FILE]`: the exact stability
// function R(z) = 1 + z b^T (I - z A)^-1 1 of the runtime's Runge-Kutta tableaus (read from
// runtime/tableaus.txt, the one definition of the coefficients), its numerator and denominator,
// and the verdicts: A-stability (no poles in Re z <= 0 by the Routh-Hurwitz test and
// |Q(iy)|^2 - |P(iy)|^2 >= 0 for all real y by Sturm sequences), L-stability (A-stable and
// deg P < deg Q) and the imaginary-axis stability interval (exact when it is the square root of a
// rational number, e.g. sqrt(3) for Heun's RK3 and 2*sqrt(2) for RK4).
#ifndef EOMGEN_STABILITY_H
#define EOMGEN_STABILITY_H

// argv[0] is the subcommand's name. Returns 0 on success, 2 on bad usage, 1 when the file
// cannot be read or parsed (message on stderr as file:line: message).
int eomgen_stability_command(int argc, char **argv);

#endif
