// exact_verdict.h - the stability verdict decided in exact rational arithmetic, from the
// characteristic polynomial and the state matrix A where both are rational numbers at the point:
// where the roots of the polynomial lie (Sturm sequences and the Hurwitz determinants), and
// whether the eigenvalues on the imaginary axis are semisimple (the rank of a(A), a the
// polynomial whose roots are exactly those eigenvalues). No rounding enters, so close but
// distinct eigenvalues on the axis are never mistaken for a Jordan block, nor a tiny real part
// for zero.
#ifndef EOMGEN_EXACT_VERDICT_H
#define EOMGEN_EXACT_VERDICT_H

#include <ginac/ginac.h>

#include <string>

#include "linearize/spectrum.h"

namespace eomgen {

struct ExactVerdict {
    Stability verdict = Stability::unstable;
    std::string reason;
};

// p: det(sI - A) times a nonzero number, in s, with rational coefficients; A: the exact state
// matrix (rational entries), of p's degree.
ExactVerdict exact_verdict(const GiNaC::ex &p, const GiNaC::symbol &s, const GiNaC::matrix &A);

}  // namespace eomgen

#endif
