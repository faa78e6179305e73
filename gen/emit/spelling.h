// spelling.h - the equivalent ways a mass-matrix model's M and f can be written into the emitted C,
// and the choice among them.
//
//   nested        as derived link by link (lagrange.cpp)
//   expanded      expanded, sin^2 = 1 - cos^2, greedy Horner (expanded_form.h); up to 4 coordinates
//   newton_euler  f = the Newton-Euler residual at a = 0, M_ij = -d residual_i / d a_j on the DAG:
//                 O(n) terms for f on an n-link chain where the nested f has O(n^2)
//   composite     M by the composite-rigid-body algorithm, f by the recursive Newton-Euler
//                 algorithm at udot = 0, on the links of the articulated-body recursion
//                 (articulated_mass.h): O(n^2) operations for M where the others have O(n^3)
//                 on a chain; a candidate for the models articulated.h admits, whatever
//                 --spelling says
//
// Every emitted function that computes M and f (rhs, mass_forcing, jac_x, jac_u) uses the spelling
// whose M (lower triangle) and f need the fewest operations, as estimated on the DAG
// (Dag::operation_count; it ranks the candidates as their printed counts do, up to ties; a tie
// keeps the earlier in the order above). A model of more than kNestedMaxCoordinates coordinates
// with a Newton-Euler residual does not build the nested spelling.
//
//   articulated   udot by the articulated-body recursion (articulated.h), no M, f or
//                 factorization: O(n) operations on a chain or tree of n links
//
// The articulated spelling replaces M, f and the LDL^T solve in rhs, jac_x and jac_u, never in
// mass_forcing, energy, positions or the linearization. It is a candidate only for the models
// articulated.h admits. By default (SpellingChoice::automatic) rhs uses it when the operation count
// of its udot and pivots (Dag::operation_count) is below 4/5 of the printed M and f of the cheapest
// spelling above other than composite plus the factorization and one solve (ldlt.h): the margin
// was set against those spellings, and against the composite one the 3-D chains' recursion runs
// faster than the LDL^T route of fewer operations (bench/compile.md, 2026-12-22: 3-D 6 links,
// 2664 against 2156 operations plus the LDL^T, ran in 0.63 of its time); jac_x and jac_u then use the
// derivatives of the recursion on the DAG, or the recursive Newton-Euler algorithm's closed-form
// derivatives solved by the recursion's factors (articulated_jacobian.h), where those count below 4/5 of the
// mass-matrix Jacobians with their factorization and solves (emit.cpp; the derivatives of the
// recursion only in one function of at most kMaxOperationsPerFunction: gcc's compile time).
// `eomgen --spelling articulated` takes it wherever it is a candidate (jac_x solved by the
// recursion's factors, in pieces), `--spelling mass_matrix` never.
#ifndef EOMGEN_SPELLING_H
#define EOMGEN_SPELLING_H

#include <set>
#include <vector>

#include "emit/emission_dag.h"
#include "mechanics/lagrange.h"

namespace eomgen {

enum class Spelling { nested, expanded, newton_euler, composite };

// How rhs, jac_x and jac_u are spelled (eomgen --spelling).
enum class SpellingChoice { automatic, articulated, mass_matrix };

// Whether a function takes the articulated spelling at these operation counts (see above).
// The recursion must count a fifth fewer operations: on the planar pendulums its chain of
// dependencies from link to link costs more than its count (bench/aba.md, 2026-12-21, one
// division per joint: planar 7 links 794 against 951 operations ran 1.11x slower, planar 5 529
// against 485 1.18x), though on the 3-D ones less (3-D 5: 2142 against 2458 ran in 0.70 of the
// time), so no margin of the count alone is right for both.
inline bool articulated_chosen(SpellingChoice choice, long articulated_ops, long mass_matrix_ops)
{
    return choice == SpellingChoice::articulated || (choice == SpellingChoice::automatic && 5 * articulated_ops < 4 * mass_matrix_ops);
}

// Models of up to this many coordinates count as small: they try the expanded spelling (and jac_x
// also tries f - M a spelled with M and f); longer ones the Newton-Euler spelling.
constexpr size_t kSmallModelCoordinates = 4;

// Models of more coordinates that have the Newton-Euler residual take the Newton-Euler spelling
// without building the nested one: the nested M of an n-link chain is O(n^3) nodes (sums over the
// links below each pair), whose conversion to the DAG alone took 8.1 of the 32 CPU seconds of a
// 100-link chain's generation, and it counted 1.3 (10 links) to 2.1 (100 links) times the
// Newton-Euler spelling's operations on the chains and trees of bench/aba.md.
constexpr size_t kNestedMaxCoordinates = 12;

// M (n x n row-major, both triangles) and f on one DAG.
struct SpelledSystem {
    std::vector<Scaled> M, f;
};

// The cheapest spelling other than composite: its M and f on the DAG and its printed operations.
struct DerivedSpelling {
    SpelledSystem system;
    long ops = 0;
};

class Spellings {
public:
    Spellings(const MechModel &m, const EquationsOfMotion &s);
    SpelledSystem on(EmissionDag &e, Spelling which) const;
    // The spelling of fewest estimated operations on e (winner: its M and f there) and its printed
    // <model>_mass_forcing_lower body. The other functions can then print on the same DAG.
    // derived: the cheapest spelling other than composite, against whose printed operations rhs
    // weighs the articulated spelling (see above), and which jac_x prints where it is shorter.
    Spelling cheapest(EmissionDag &e, SpelledSystem &winner, Body &body, std::set<std::string> &helpers,
                      const PrintContext &ctx, DerivedSpelling &derived) const;

private:
    const MechModel &m_;
    const EquationsOfMotion &s_;
};

// The assignments M[i*n+j] (j <= i) and f[i] of a spelled system.
std::vector<Assignment> mass_forcing_assignments(const SpelledSystem &sp, size_t n);

}  // namespace eomgen

#endif
