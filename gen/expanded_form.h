// expanded_form.h - an alternative spelling of small models' equations: every entry expanded
// into a sum of monomials, with sin(x)^2 rewritten as 1 - cos(x)^2 so that sin^2 + cos^2 cancels.
//
// The link-by-link derivation (lagrange.cpp) keeps expressions nested, which is what makes large
// models small; on models of a few coordinates the same nesting hides cancellations that full
// expansion finds (the Coriolis terms of a double pendulum, the l1^2 (sin^2 + cos^2) of its mass
// matrix). Emission prints both spellings and keeps the one with fewer operations.
#ifndef EOMGEN_EXPANDED_FORM_H
#define EOMGEN_EXPANDED_FORM_H

#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace eomgen {

// The expanded and trigonometrically reduced entries, or nothing when any entry would have more
// than max_terms monomials (expansion grows exponentially with the depth of a chain).
std::optional<std::vector<GiNaC::ex>> expanded_form(const std::vector<GiNaC::ex> &entries, size_t max_terms);

// A deterministic order of atoms (symbols, function calls): GiNaC's own depends on addresses.
using AtomKey = std::function<uint64_t(const GiNaC::ex &)>;

// Greedy multivariate Horner form of an expanded sum: the atom that occurs in most terms is
// factored out of them, recursively (a x y + b x + c y -> x (a y + b) + c y). Expansion loses the
// factored structure that CSE cannot recover (CSE shares equal subexpressions, not common
// factors of different monomials); this gets most of it back.
GiNaC::ex horner_form(const GiNaC::ex &e, const AtomKey &key);

}  // namespace eomgen

#endif
