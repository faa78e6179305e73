// linearization.h - a model linearized about an operating point: A = df/dx and B = df/du in
// double from the DAG Jacobians the emitted jac_x and jac_u are printed from (ir/dag_jacobians.h),
// and the same derivatives in GiNaC, with the parameters as symbols, for the symbolic matrices.
//
// Mechanical models, x = [q; u], M(q) udot = f(q, u, t, inputs), r = f - M a (the residual jac_x
// differentiates, with the accelerations a as variables set to a0 = M^-1 f at the point):
//   A = [dqdot/dq, dqdot/du; M^-1 dr/dq, M^-1 dr/du],  B = [dqdot/dinput; M^-1 dr/dinput].
// When the speeds are the rates (x = [q; qdot]) this is M dqdd + C dqd + K dq = Bu du with
//   K = -dr/dq, C = -dr/dqdot, Bu = dr/dinput.
// Otherwise (and for explicit ODE models, E = I) the descriptor form E dx' = F dx + G du with
// E = diag(I, M), F = [dqdot/dq, dqdot/du; dr/dq, dr/du], G = [dqdot/dinput; dr/dinput].
#ifndef EOMGEN_LINEARIZATION_H
#define EOMGEN_LINEARIZATION_H

#include <ginac/ginac.h>

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "ir/dag.h"
#include "lang/ast.h"
#include "mechanics/equations_of_motion.h"
#include "model/mech_model.h"
#include "model/ode_model.h"

namespace eomgen {

// A model through the stages the emission runs before printing: model, derivation, the
// Newton-Euler residual, the expect lines. Throws SourceError as generation would.
struct DerivedModel {
    std::shared_ptr<OdeSystem> ode;   // explicit ODE models
    std::shared_ptr<MechModel> mech;  // mechanical models
    EquationsOfMotion eom{};          // mechanical models
    const SystemInterface &sys() const;
    bool second_order() const { return mech && eom.speeds_are_rates; }
};
DerivedModel derive_for_analysis(const ModelAst &ast);

// Exact values in the model's order of states, inputs and parameters; the time is 0.
struct OperatingPoint {
    std::vector<GiNaC::numeric> x, u, p;
    // The model's operating_point as written (in the parameters, pi exact), which the symbolic
    // matrices use where it is given; empty otherwise.
    std::vector<GiNaC::ex> exact_x, exact_u;
};
OperatingPoint initial_point(const SystemInterface &m);  // initial state, nominal inputs, defaults
// The model's operating_point (m has one) at the parameters pt.p, into pt.x and pt.u: exact where
// the value is a rational number there, else its double.
void model_operating_point(const SystemInterface &m, OperatingPoint &pt);

// The DAG of the emitted Jacobians, built once and evaluated at any point.
class NumericJacobians {
public:
    explicit NumericJacobians(const DerivedModel &d);
    ~NumericJacobians();
    NumericJacobians(const NumericJacobians &) = delete;
    NumericJacobians &operator=(const NumericJacobians &) = delete;
    // xdot, A and B at (x, u, p), t = 0. Throws std::runtime_error if M is singular there.
    void evaluate(const std::vector<double> &x, const std::vector<double> &u, const std::vector<double> &p, Eigen::VectorXd &xdot,
                  Eigen::MatrixXd &A, Eigen::MatrixXd &B) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

std::vector<double> doubles(const std::vector<GiNaC::numeric> &v);

// Newton on f(x) = 0 from the point: mechanical models solve udot = 0 for the coordinates with the
// speeds zero, explicit ODE models xdot = 0 for all states; the Newton matrix is the block of A.
struct NewtonResult {
    bool converged = false;
    int iterations = 0;
    double residual = 0;  // max |f| at the last iterate
    std::string failure;  // why it did not converge
    // The iterate before the last step (empty when the start was the equilibrium), and the last
    // step's size over the one before (0 after fewer than two steps): how far the equilibrium
    // returned may be from the true one (linearize_command.cpp, equilibrium_uncertainty).
    std::vector<double> previous;
    double contraction = 0;
};
NewtonResult find_equilibrium(const DerivedModel &d, const NumericJacobians &jac, OperatingPoint &pt);

// The symbolic matrices at the point (coordinates, speeds, inputs at their values; parameters as
// symbols), and the characteristic polynomial in `s`.
struct SymbolicLinearization {
    // Why there are no symbolic matrices (a model with numerically solved kinematic blocks, whose
    // W = B^-1 is a number at each point); empty when they are computed.
    std::string unavailable;
    bool second_order = false;
    GiNaC::matrix M, C, K, Bu;  // second order: n x n, n x inputs
    GiNaC::matrix E, F, G;      // descriptor form otherwise: nx x nx, nx x inputs
    GiNaC::symbol s{"s"};
    // second order: det(M s^2 + C s + K); otherwise det(s E - F) (= det(M) det(sI - A)). In the
    // parameters when the expansion is small enough (characteristic_is_symbolic), else at their
    // values; 0 (none) beyond kMaxNumericDeterminant rows.
    GiNaC::ex characteristic;
    bool characteristic_is_symbolic = false;
    double characteristic_terms_bound = 0;  // product over the rows of their terms: the budget's measure
    // coordinates no equation depends on (their columns vanish identically, proved as expect lines
    // are); cyclic_at_point keeps those whose column of A at the point vanishes too
    std::vector<size_t> cyclic;
    // Away from an equilibrium (f != 0 at the point) the accelerations a0 = M^-1 f stay symbols
    // (q_ddot) in the entries; here each with its value at the parameters (exact where M and f
    // are exact numbers there, else floats). Empty at an equilibrium, where a0 = 0.
    std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> accelerations;
    GiNaC::exmap values;  // the parameters and those accelerations at their values
};
SymbolicLinearization symbolic_linearization(const DerivedModel &d, const OperatingPoint &pt);

// The coordinates of `cyclic` whose column of A is zero at the point relative to A: every entry at
// most kMergeTolerance ||A||_F (spectrum.h), the rounding of the entries. Only for those is
// leaving their rows and columns out of A exact for the other eigenvalues (det(sI - A) = s det of
// the rest when the column is 0), whatever the proof over the sample box said.
std::vector<size_t> cyclic_at_point(const std::vector<size_t> &cyclic, const Eigen::MatrixXd &A);

// GiNaC expands a determinant by minors: the symbolic one up to this many terms (a planar 3-link
// pendulum away from equilibrium takes well under a second, 4 links minutes), the one of numbers
// up to this many rows.
constexpr double kMaxDeterminantTerms = 1e6;
constexpr unsigned kMaxNumericDeterminant = 12;

// (a + a^T)/2 for sign 1, (a - a^T)/2 for sign -1, each entry normal()
GiNaC::matrix symmetric_part(const GiNaC::matrix &a, int sign);

// An entry of L with the parameters and accelerations at their values: an exact number where that
// is one, else a float.
GiNaC::ex at_parameters(const SymbolicLinearization &L, const GiNaC::ex &e);

}  // namespace eomgen

#endif
