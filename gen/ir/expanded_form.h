// expanded_form.h - an alternative spelling of small models' equations, built on the DAG: every
// entry expanded into a sum of monomials over the DAG's atoms (variables and calls), sin(x)^2
// rewritten as 1 - cos(x)^2 so that sin^2 + cos^2 cancels, then refactored by a greedy
// multivariate Horner scheme.
//
// The link-by-link derivation (lagrange.cpp) keeps expressions nested, which is what makes large
// models small; on models of a few coordinates the same nesting hides cancellations that full
// expansion finds (the Coriolis terms of a double pendulum, the l1^2 (sin^2 + cos^2) of its mass
// matrix). Expansion loses the factored structure that CSE cannot recover (CSE shares equal
// subexpressions, not common factors of different monomials); Horner gets most of it back:
// a x y + b x + c y -> x (a y + b) + c y, the atom in most terms first.
#ifndef EOMGEN_EXPANDED_FORM_H
#define EOMGEN_EXPANDED_FORM_H

#include <optional>
#include <vector>

#include "ir/dag.h"

namespace eomgen {

// The expanded, reduced and refactored entries, or nothing when any entry (or intermediate
// product) would have more than max_terms monomials: expansion grows exponentially with the
// depth of a chain.
std::optional<std::vector<Scaled>> expanded_spelling(Dag &dag, const std::vector<Scaled> &entries, size_t max_terms);

// False when every entry is already a single monomial with no sin(x)^k, k >= 2, as the expander
// sees it (calls and 1/(a sum) are atoms): its expanded spelling is then the entry itself.
bool expansion_may_change(const Dag &dag, const std::vector<Scaled> &entries);

}  // namespace eomgen

#endif
