// expect_check.h - proves a user's `expect` expression equal to the derived one, or says precisely
// where and by how much they differ.
//
// Per component (scalars; vectors and matrices entry by entry, row-major):
//   1. symbolic proof, bounded: (a - b).expand() is zero, else after reducing every sin^n (sinh^n),
//      n >= 2, with sin^2 = 1 - cos^2 (sinh^2 = cosh^2 - 1) and expanding again, else (small
//      expressions only) after tan -> sin/cos, normal() and the same reduction of the numerator.
//      Skipped for large components (tree size or estimated expanded size over the limits) so it
//      never hangs.
//   2. otherwise K random points (deterministic PRNG, values on a decimal grid of about 10^12
//      steps inside each variable's range, so fine that no periodic term of a plausible
//      frequency vanishes at every point) evaluated at D digits with CLN floats, memoized over
//      the expression DAG;
//      a point passes when |a - b| <= tol * (|a|_t + |b|_t), |x|_t the magnitude of x: x evaluated
//      alongside with every term at its absolute value (sums of the terms' magnitudes, products of
//      the factors'; a number, a variable, a function's value, a power other than a positive
//      integer one, each one term), so the test is relative in any units and to the cancellation
//      among the terms. Points where any unproved component
//      is not real and finite (sqrt of a negative, division by zero, log(0), ...) are redrawn, a
//      bounded number of times. All points are shared by the components of one check. The entries
//      W of an inverse block (symbolic/inverse_blocks.h) in either side take their values at each
//      point from the block's B there, by Gauss-Jordan elimination at D digits; a point where B
//      is singular (a pivot at most 1e-10 of its largest row sum) is redrawn.
// Deterministic: the same inputs give the same result and the same texts in every process (the two
// sides are printed by a name-ordered printer, not GiNaC's hash-ordered one).
#ifndef EOMGEN_EXPECT_CHECK_H
#define EOMGEN_EXPECT_CHECK_H

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace eomgen {

struct ExpectVariable {
    GiNaC::symbol sym;
    double lo, hi;  // sampling range for random points (lo == hi: that value only)
};

enum class ExpectError {
    none,
    shape,           // derived and expected have different shapes
    unknown_symbol,  // a symbol that is not in `vars`
    bad_range,       // a variable's range is empty or not finite
    no_valid_points, // too few points where both sides of every unproved component are real and finite
    not_numeric,     // a component does not evaluate to a number (unsupported function or object)
    internal,        // GiNaC or CLN threw where nothing should (the message says what)
};

struct ExpectResult {
    bool equal = false;
    std::string method;     // "simplification" or "N random points at D digits" (also set on a mismatch)
    std::string component;  // on failure: "[i]" for column vectors (1-based), "[i,j]" for matrices, "" for scalars
    std::string derived_text, expected_text;  // on failure: both sides of the failing component
    std::string residual_text;  // on failure: derived - expected at the worst sample point, "1.2e-1 at lambda=0.3, p=-1.1"
    // Non-empty when no comparison could be made: shapes differ, unknown symbol, bad range, no valid
    // sample point, or a non-numeric component. The message names the shapes / symbols / component.
    std::string shape_error;
    ExpectError error = ExpectError::none;

    // Extras for a richer report.
    std::vector<std::string> failing_components;  // every failing component, row-major ("[2]", "[2,3]")
    std::string point_text;           // the worst point alone: "lambda=0.3, p=-1.1" ("" if no variable occurs)
    double derived_value = 0, expected_value = 0;  // both sides at that point (rounded to double)
    size_t components = 0;            // number of components compared
    size_t proved_symbolically = 0;   // how many of them the symbolic stage proved
    size_t points = 0;                // random points used (0 if all were proved symbolically)
    size_t evaluated_nodes = 0;       // distinct nodes evaluated per point (the cost of one point)
};

struct ExpectOptions {
    unsigned points = 12;             // K
    long digits = 50;                 // D (GiNaC::Digits during the check; restored afterwards)
    int tolerance_exponent = -30;     // tol = 10^tolerance_exponent
    unsigned max_attempts_per_point = 20;  // redraws allowed: points * this in all
    unsigned min_points = 3;          // fewer valid points than this is an error (no_valid_points)
    size_t symbolic_max_nodes = 4000; // tree nodes of derived + expected per component
    double symbolic_max_terms = 20000;  // estimated terms after expansion
    size_t normal_max_nodes = 400;    // the normal() attempt only below this
    size_t max_text = 4000;           // longer printed sides are cut (with a note)
    unsigned long long seed = 0x5eed0e0a1b2c3d4fULL;
};

// `derived` and `expected` are scalars or GiNaC matrices (3x1 vectors are matrix(3,1); unevaluated
// matrix products are evaluated; a 1x1 matrix counts as a scalar). Both may contain any symbols in
// `vars`; any other symbol in either side is an error (shape_error names it).
ExpectResult check_expect(const GiNaC::ex &derived, const GiNaC::ex &expected, const std::vector<ExpectVariable> &vars);
ExpectResult check_expect(const GiNaC::ex &derived, const GiNaC::ex &expected, const std::vector<ExpectVariable> &vars,
                          const ExpectOptions &options);

// Whether e is zero at the point `at` (a number for every symbol of e; the W of inverse blocks in e
// from their B there) by the random points' test: |e| <= 10^tolerance_exponent |e|_t at `digits`
// digits, |e|_t e's magnitude, so in any units. False where e cannot be computed there (a symbol
// without a value, a pole, a singular B).
bool zero_at_point(const GiNaC::ex &e, const GiNaC::exmap &at, const ExpectOptions &options = ExpectOptions());

// The deterministic printer used for derived_text / expected_text: sums and products with their
// operands ordered by their printed text, so the output does not depend on GiNaC's hash order.
// Returns false (and a note in *out) if the text would exceed max_chars.
bool print_expression_sorted(const GiNaC::ex &e, size_t max_chars, std::string *out);

}  // namespace eomgen

#endif
