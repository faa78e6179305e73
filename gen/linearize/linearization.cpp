#include "linearize/linearization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "check/expects.h"
#include "check/identity_proof.h"
#include "check/routh.h"
#include "emit/emission_dag.h"
#include "emit/emit.h"
#include "ir/dag_jacobians.h"
#include "linearize/dag_values.h"
#include "linearize/spectrum.h"
#include "mechanics/kane.h"
#include "mechanics/lagrange.h"
#include "mechanics/newton_euler.h"
#include "symbolic/derivative.h"

namespace eomgen {

using namespace GiNaC;

const SystemInterface &DerivedModel::sys() const
{
    if (mech) return *mech;
    return *ode;
}

// The sequence of app/pipeline.cpp up to the emission.
DerivedModel derive_for_analysis(const ModelAst &ast)
{
    DerivedModel d;
    if (!is_mechanical(ast)) {
        d.ode = std::make_shared<OdeSystem>(build_ode_model(ast));
        return d;
    }
    d.mech = std::make_shared<MechModel>(build_mech_model(ast));
    const std::shared_ptr<const MechModel> full = d.mech;  // outlives kinematics when d.mech becomes the reduced model
    const MechModel &m = *full;
    ModelKinematics kinematics(m);
    const bool kane = m.method == Method::kane;
    d.eom = kane ? derive_kane(m, kinematics) : derive_lagrange(m, kinematics);
    const auto routh = reduce_cyclic(m, d.eom);
    if (!m.explicit_form && (!kane || d.eom.speeds_are_rates) && !routh) add_newton_euler_residual(m, kinematics, d.eom);
    check_expects(m, d.eom, routh.get());
    if (routh) d.mech = routh->model, d.eom = routh->eom;  // the reduced model is the one emitted
    return d;
}

OperatingPoint initial_point(const SystemInterface &m)
{
    OperatingPoint pt;
    for (const auto &v : m.states) pt.x.push_back(v.value);
    for (const auto &v : m.inputs) pt.u.push_back(v.value);
    for (const auto &v : m.params) pt.p.push_back(v.value);
    return pt;
}

void model_operating_point(const SystemInterface &m, OperatingPoint &pt)
{
    exmap params;
    for (size_t i = 0; i < m.params.size(); ++i) params[m.params[i].sym] = pt.p[i];
    auto value = [&](const ex &e) {
        const ex v = e.subs(params).evalf();
        const ex exact = e.subs(params).normal();
        return is_a<numeric>(exact) && ex_to<numeric>(exact).is_rational() ? ex_to<numeric>(exact) : ex_to<numeric>(v);
    };
    for (size_t i = 0; i < m.states.size(); ++i) pt.x[i] = value(m.operating_point->x[i]);
    for (size_t i = 0; i < m.inputs.size(); ++i) pt.u[i] = value(m.operating_point->u[i]);
    pt.exact_x = m.operating_point->x;
    pt.exact_u = m.operating_point->u;
}

std::vector<double> doubles(const std::vector<numeric> &v)
{
    std::vector<double> out;
    for (const auto &n : v) out.push_back(n.to_double());
    return out;
}

namespace {

std::vector<Scaled> values_of(const std::vector<Assignment> &as)
{
    std::vector<Scaled> out;
    for (const auto &a : as) out.push_back(a.value);
    return out;
}

Eigen::MatrixXd as_matrix(const std::vector<double> &v, size_t rows, size_t cols)
{
    Eigen::MatrixXd out(rows, cols);
    for (size_t i = 0; i < rows; ++i)
        for (size_t j = 0; j < cols; ++j) out(static_cast<long>(i), static_cast<long>(j)) = v[i * cols + j];
    return out;
}

}  // namespace

// The roots are the emitted functions' own: rhs and the Jacobians of the explicit form, or M, f,
// the kinematic rows and the bracket G = d(f - M a)/dx of the mass-matrix form (emit/emit.cpp).
struct NumericJacobians::Impl {
    const DerivedModel &d;
    std::vector<const InverseBlock *> blocks;  // numerically solved kinematic blocks, inverted per point
    EmissionDag e;
    std::vector<std::vector<Scaled>> block_B;  // per block: B on the DAG
    std::vector<std::vector<int>> block_W;     // per block: the Var nodes of W
    std::vector<int> params;
    int time = 0;
    bool explicit_form = false;
    std::vector<Scaled> rhs, jx, ju;          // explicit form
    std::vector<Scaled> M, f, kin, G, fu, ku;  // mass-matrix form
    size_t nx, nu, nq, n;

    explicit Impl(const DerivedModel &dm)
        : d(dm), blocks(dm.mech ? emitted_inverse_blocks(*dm.mech, dm.eom) : std::vector<const InverseBlock *>{}),
          e(dm.sys(), dm.mech.get(), blocks)
    {
        const SystemInterface &m = d.sys();
        for (const InverseBlock *b : blocks) {
            block_B.push_back(e.convert(b->B));
            block_W.emplace_back();
            for (const auto &w : b->W) block_W.back().push_back(e.dag.variable(w));
        }
        nx = m.states.size(), nu = m.inputs.size();
        for (const auto &p : m.params) params.push_back(e.dag.variable(p.sym));
        time = e.dag.variable(m.time);
        explicit_form = !d.mech || d.mech->explicit_form;
        if (explicit_form) {
            std::vector<ex> r;
            if (d.ode) {
                r = d.ode->rhs;
            } else {
                r = d.eom.kinematic;
                std::vector<ex> qdd = explicit_accelerations(d.eom);
                r.insert(r.end(), qdd.begin(), qdd.end());
            }
            rhs = e.convert(r);
            jx = values_of(dag_jacobian(e.dag, rhs, e.x, "J"));
            ju = values_of(dag_jacobian(e.dag, rhs, e.u, "B"));
            return;
        }
        const EquationsOfMotion &s = d.eom;
        nq = d.mech->coords.size(), n = s.n;
        M = e.convert(s.M), f = e.convert(s.f), kin = e.convert(s.kinematic);
        std::vector<Scaled> residual = s.residual.empty() ? residual_of(e.dag, M, f, e.a) : e.convert(s.residual);
        std::vector<int> q(e.x.begin(), e.x.begin() + static_cast<long>(nq)), sp(e.x.begin() + static_cast<long>(nq), e.x.end());
        G = values_of(state_bracket(e.dag, residual, q, sp, "G"));
        fu = values_of(dag_jacobian(e.dag, residual, e.u, "G"));  // with d(M a)/du where M depends on an input
        if (!s.speeds_are_rates) {
            std::vector<Scaled> kx = values_of(dag_jacobian(e.dag, kin, e.x, "J"));
            ku = values_of(dag_jacobian(e.dag, kin, e.u, "B"));
            kin.insert(kin.end(), kx.begin(), kx.end());  // kin: qdot, then d qdot/dx
        }
    }
};

NumericJacobians::NumericJacobians(const DerivedModel &d) : impl_(new Impl(d)) {}
NumericJacobians::~NumericJacobians() = default;

void NumericJacobians::evaluate(const std::vector<double> &x, const std::vector<double> &u, const std::vector<double> &p,
                                Eigen::VectorXd &xdot, Eigen::MatrixXd &A, Eigen::MatrixXd &B) const
{
    const Impl &im = *impl_;
    const long nx = static_cast<long>(im.nx), nu = static_cast<long>(im.nu);
    std::vector<std::pair<int, double>> vars;
    for (size_t i = 0; i < x.size(); ++i) vars.push_back({im.e.x[i], x[i]});
    for (size_t i = 0; i < u.size(); ++i) vars.push_back({im.e.u[i], u[i]});
    for (size_t i = 0; i < p.size(); ++i) vars.push_back({im.params[i], p[i]});
    vars.push_back({im.time, 0.0});
    // each block's W = B^-1 at the point, by the emitted solve's elimination (a later block's B
    // may read an earlier block's W)
    for (size_t k = 0; k < im.blocks.size(); ++k) {
        const std::vector<double> b = dag_values(im.e.dag, im.block_B[k], vars);
        std::vector<numeric> bn, w;
        for (double v : b) bn.push_back(numeric(v));
        if (!invert_numeric(im.blocks[k]->k, bn, w)) throw std::runtime_error("a numerically solved kinematic block is singular at this point");
        for (size_t i = 0; i < w.size(); ++i) vars.push_back({im.block_W[k][i], w[i].to_double()});
    }
    xdot.resize(nx);
    A.setZero(nx, nx);
    B.setZero(nx, nu);
    if (im.explicit_form) {
        std::vector<double> r = dag_values(im.e.dag, im.rhs, vars);
        for (long i = 0; i < nx; ++i) xdot(i) = r[static_cast<size_t>(i)];
        A = as_matrix(dag_values(im.e.dag, im.jx, vars), im.nx, im.nx);
        B = as_matrix(dag_values(im.e.dag, im.ju, vars), im.nx, im.nu);
        return;
    }
    const long nq = static_cast<long>(im.nq), n = static_cast<long>(im.n);
    Eigen::MatrixXd M = as_matrix(dag_values(im.e.dag, im.M, vars), im.n, im.n);
    std::vector<double> fv = dag_values(im.e.dag, im.f, vars);
    Eigen::VectorXd f = Eigen::Map<Eigen::VectorXd>(fv.data(), n);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
    if (lu.rank() < n) throw std::runtime_error("the mass matrix is singular at this point");
    Eigen::VectorXd a = lu.solve(f);
    for (long i = 0; i < n; ++i) vars.push_back({im.e.a[static_cast<size_t>(i)], a(i)});
    Eigen::MatrixXd G = as_matrix(dag_values(im.e.dag, im.G, vars), im.n, im.nx);
    Eigen::MatrixXd Gu = as_matrix(dag_values(im.e.dag, im.fu, vars), im.n, im.nu);
    std::vector<double> k = dag_values(im.e.dag, im.kin, vars);
    for (long i = 0; i < nq; ++i) xdot(i) = k[static_cast<size_t>(i)];
    xdot.tail(n) = a;
    if (im.d.eom.speeds_are_rates) {
        A.block(0, nq, nq, n).setIdentity();
    } else {
        A.topRows(nq) = as_matrix(std::vector<double>(k.begin() + nq, k.end()), im.nq, im.nx);
        if (nu) B.topRows(nq) = as_matrix(dag_values(im.e.dag, im.ku, vars), im.nq, im.nu);
    }
    A.bottomRows(n) = lu.solve(G);
    if (nu) B.bottomRows(n) = lu.solve(Gu);  // Eigen's solve with no columns binds a null reference
}

NewtonResult find_equilibrium(const DerivedModel &d, const NumericJacobians &jac, OperatingPoint &pt)
{
    const SystemInterface &m = d.sys();
    const long nx = static_cast<long>(m.states.size());
    const long unknowns = d.mech ? static_cast<long>(d.mech->coords.size()) : nx;
    const long first_row = d.mech ? unknowns : 0;  // the speed rows: udot = 0
    std::vector<double> x = doubles(pt.x), u = doubles(pt.u), p = doubles(pt.p);
    for (long i = unknowns; i < nx; ++i) x[static_cast<size_t>(i)] = 0;  // the speeds
    const int kMaxIterations = 50;
    NewtonResult r;
    double last_size = 0;
    Eigen::VectorXd xdot;
    Eigen::MatrixXd A, B;
    for (r.iterations = 0;; ++r.iterations) {
        try {
            jac.evaluate(x, u, p, xdot, A, B);
        } catch (const std::runtime_error &e) {
            r.failure = e.what();
            return r;
        }
        Eigen::VectorXd res = xdot.tail(nx - first_row);
        r.residual = res.size() ? res.cwiseAbs().maxCoeff() : 0;
        if (!std::isfinite(r.residual)) {
            r.failure = "the right-hand side is not finite";
            return r;
        }
        if (r.residual == 0) break;
        if (r.iterations == kMaxIterations) {
            r.failure = "no convergence in " + std::to_string(kMaxIterations) + " iterations";
            return r;
        }
        Eigen::MatrixXd J = A.block(first_row, 0, nx - first_row, unknowns);
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
        if (cod.rank() < std::min(J.rows(), J.cols())) {
            r.failure = "the Jacobian of the equations is singular";
            return r;
        }
        Eigen::VectorXd step = cod.solve(res);
        r.previous = x;
        double size = 0, scale = 1;
        for (long i = 0; i < unknowns; ++i) {
            x[static_cast<size_t>(i)] -= step(i);
            size = std::max(size, std::fabs(step(i)));
            scale = std::max(scale, std::fabs(x[static_cast<size_t>(i)]));
        }
        r.contraction = last_size > 0 ? size / last_size : 0;
        last_size = size;
        // a step at the level of rounding: one more evaluation reports the residual there
        if (size <= 1e-13 * scale) {
            jac.evaluate(x, u, p, xdot, A, B);
            r.residual = xdot.tail(nx - first_row).cwiseAbs().maxCoeff();
            ++r.iterations;
            break;
        }
    }
    r.converged = true;
    for (long i = 0; i < nx; ++i) pt.x[static_cast<size_t>(i)] = numeric(x[static_cast<size_t>(i)]);
    for (long i = unknowns; i < nx; ++i) pt.x[static_cast<size_t>(i)] = 0;
    return r;
}

namespace {

exmap point_map(const SystemInterface &m, const OperatingPoint &pt)
{
    exmap at;
    for (size_t i = 0; i < m.states.size(); ++i) at[m.states[i].sym] = pt.exact_x.empty() ? ex(pt.x[i]) : pt.exact_x[i];
    for (size_t i = 0; i < m.inputs.size(); ++i) at[m.inputs[i].sym] = pt.exact_u.empty() ? ex(pt.u[i]) : pt.exact_u[i];
    at[m.time] = 0;
    return at;
}

// rows[i] differentiated by each of vars, at the point: rows.size() x vars.size()
matrix jacobian_at(const std::vector<ex> &rows, const std::vector<symbol> &vars, const exmap &at)
{
    matrix J(static_cast<unsigned>(rows.size()), static_cast<unsigned>(vars.size()));
    for (size_t j = 0; j < vars.size(); ++j) {
        Differentiator dv(vars[j]);
        for (size_t i = 0; i < rows.size(); ++i)
            J(static_cast<unsigned>(i), static_cast<unsigned>(j)) = dv(rows[i]).subs(at).normal();
    }
    return J;
}

std::vector<symbol> symbols_of(const std::vector<Variable> &v)
{
    std::vector<symbol> out;
    for (const auto &x : v) out.push_back(x.sym);
    return out;
}

matrix negated(const matrix &a)
{
    matrix out(a.rows(), a.cols());
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = (-a(i, j)).normal();
    return out;
}

// det(a), the product of the determinants of the diagonal blocks a simultaneous permutation of
// its rows and columns brings it to (the connected parts of the pattern of nonzero entries, so the
// permutation's sign cancels), each by GiNaC's choice of method. On the whole of a matrix with
// decoupled coordinates GiNaC sees a sparse matrix and takes fraction-free elimination, which
// multiplies every later row by the earlier pivots: the intermediate entries grow with the
// product of the decoupled rows and exhaust memory (13 coordinates, gigabytes).
ex determinant_of(const matrix &a)
{
    const unsigned n = a.rows();
    std::vector<char> seen(n, 0);
    ex det = 1;
    for (unsigned start = 0; start < n; ++start) {
        if (seen[start]) continue;
        std::vector<unsigned> block{start};
        seen[start] = 1;
        for (size_t k = 0; k < block.size(); ++k)
            for (unsigned j = 0; j < n; ++j)
                if (!seen[j] && (!a(block[k], j).is_zero() || !a(j, block[k]).is_zero())) seen[j] = 1, block.push_back(j);
        std::sort(block.begin(), block.end());
        const unsigned size = static_cast<unsigned>(block.size());
        matrix b(size, size);
        for (unsigned i = 0; i < size; ++i)
            for (unsigned j = 0; j < size; ++j) b(i, j) = a(block[i], block[j]);
        det *= b.determinant();
    }
    return det.expand();
}

size_t terms_of(const ex &e)
{
    const ex x = e.expand();
    return is_exactly_a<add>(x) ? x.nops() : 1;
}

// The characteristic polynomial det(pencil): symbolic when its expansion stays within
// kMaxDeterminantTerms, else with the parameters (and accelerations) at their values, as numbers,
// up to kMaxNumericDeterminant rows, else none.
void characteristic_of(SymbolicLinearization &L, const matrix &pencil)
{
    double bound = 1;  // one term of every row in each product: at most the product of the rows' terms
    for (unsigned i = 0; i < pencil.rows(); ++i) {
        size_t row = 0;
        for (unsigned j = 0; j < pencil.cols(); ++j) row += pencil(i, j).is_zero() ? 0 : terms_of(pencil(i, j));
        bound *= static_cast<double>(std::max<size_t>(row, 1));
    }
    L.characteristic_terms_bound = bound;
    if (bound <= kMaxDeterminantTerms) {
        L.characteristic = determinant_of(pencil);
        L.characteristic_is_symbolic = true;
        return;
    }
    if (pencil.rows() > kMaxNumericDeterminant) return;
    matrix at(pencil.rows(), pencil.cols());
    for (unsigned i = 0; i < pencil.rows(); ++i)
        for (unsigned j = 0; j < pencil.cols(); ++j) {
            ex v = pencil(i, j).subs(L.values).expand();
            at(i, j) = v.info(info_flags::rational_polynomial) ? v : v.evalf();
        }
    L.characteristic = determinant_of(at);
}

// Coordinates whose columns of every equation (r = f - M a with a free, and the kinematic rows)
// vanish identically, proved as expect lines are (identity_proof.h: by simplification where a
// column holds a piecewise function, max(0, q - 5) being zero at every sampled q in [-3, 3]).
std::vector<size_t> cyclic_coordinates(const MechModel &m, const std::vector<ex> &r, const std::vector<ex> &kinematic)
{
    std::vector<size_t> out;
    const std::vector<ExpectVariable> vars = sample_ranges(m);
    for (size_t j = 0; j < m.coords.size(); ++j) {
        std::vector<ex> rows = r;
        rows.insert(rows.end(), kinematic.begin(), kinematic.end());
        matrix col(static_cast<unsigned>(rows.size()), 1), zero(static_cast<unsigned>(rows.size()), 1);
        Differentiator dq(m.coords[j].sym);
        for (size_t i = 0; i < rows.size(); ++i) col(static_cast<unsigned>(i), 0) = dq(rows[i]);
        if (prove_identity(col, zero, vars).holds()) out.push_back(j);
    }
    return out;
}

}  // namespace

SymbolicLinearization symbolic_linearization(const DerivedModel &d, const OperatingPoint &pt)
{
    const SystemInterface &m = d.sys();
    SymbolicLinearization L;
    exmap at = point_map(m, pt);
    const std::vector<symbol> x = symbols_of(m.states), u = symbols_of(m.inputs);
    const size_t nx = x.size();
    if (d.ode) {
        for (size_t i = 0; i < m.params.size(); ++i) L.values[m.params[i].sym] = pt.p[i];
        L.E = ex_to<matrix>(unit_matrix(static_cast<unsigned>(nx)));
        L.F = jacobian_at(d.ode->rhs, x, at);
        L.G = jacobian_at(d.ode->rhs, u, at);
        characteristic_of(L, L.E.mul_scalar(L.s).sub(L.F));
        return L;
    }
    const MechModel &mm = *d.mech;
    const EquationsOfMotion &s = d.eom;
    const size_t n = s.n, nq = mm.coords.size();
    const unsigned un = static_cast<unsigned>(n);
    matrix M(un, un);
    for (size_t i = 0; i < n * n; ++i) M(static_cast<unsigned>(i / n), static_cast<unsigned>(i % n)) = s.M[i].subs(at).normal();
    // the residual jac_x differentiates: Newton-Euler's, else f - M a
    std::vector<ex> r = s.residual;
    if (r.empty())
        for (size_t i = 0; i < n; ++i) {
            ex ri = s.f[i];
            for (size_t k = 0; k < n; ++k) ri -= s.M[i * n + k] * mm.accelerations[k];
            r.push_back(ri);
        }
    // The accelerations a0 = M^-1 f at the point: 0 where f vanishes there; otherwise they stay
    // symbols in the entries (M^-1 f in the parameters is a rational function that grows with the
    // size of the model) and take their values with the parameters'.
    exmap param_values;
    for (size_t i = 0; i < m.params.size(); ++i) param_values[m.params[i].sym] = pt.p[i];
    matrix f0(un, 1), M0(un, un), a(un, 1);
    bool at_rest = true;
    for (size_t i = 0; i < n; ++i) {
        f0(static_cast<unsigned>(i), 0) = s.f[i].subs(at).normal();
        at_rest = at_rest && f0(static_cast<unsigned>(i), 0).is_zero();
        a(static_cast<unsigned>(i), 0) = mm.accelerations[i];
    }
    L.values = param_values;
    if (at_rest) {
        for (size_t i = 0; i < n; ++i) at[mm.accelerations[i]] = 0;
    } else {
        bool exact = true;
        for (unsigned i = 0; i < un; ++i) {
            f0(i, 0) = f0(i, 0).subs(param_values).normal();
            exact = exact && is_a<numeric>(f0(i, 0));
            for (unsigned j = 0; j < un; ++j) {
                M0(i, j) = M(i, j).subs(param_values).normal();
                exact = exact && is_a<numeric>(M0(i, j));
            }
        }
        if (!exact) M0 = ex_to<matrix>(M0.evalf()), f0 = ex_to<matrix>(f0.evalf());
        const matrix a0 = M0.solve(a, f0);
        for (unsigned i = 0; i < un; ++i) {
            L.accelerations.push_back({mm.accelerations[i], a0(i, 0)});
            L.values[mm.accelerations[i]] = a0(i, 0);
        }
    }
    const std::vector<symbol> q(x.begin(), x.begin() + static_cast<long>(nq)), sp(x.begin() + static_cast<long>(nq), x.end());
    matrix Gq = jacobian_at(r, q, at), Gs = jacobian_at(r, sp, at), Gu = jacobian_at(r, u, at);
    L.cyclic = cyclic_coordinates(mm, r, s.kinematic);
    if (s.speeds_are_rates) {
        L.second_order = true;
        L.M = M;
        L.K = negated(Gq);
        L.C = negated(Gs);
        L.Bu = Gu;
        characteristic_of(L, M.mul_scalar(pow(L.s, 2)).add(L.C.mul_scalar(L.s)).add(L.K));
        return L;
    }
    matrix kx = jacobian_at(s.kinematic, x, at), ku = jacobian_at(s.kinematic, u, at);
    const unsigned unx = static_cast<unsigned>(nx), unq = static_cast<unsigned>(nq), nin = static_cast<unsigned>(u.size());
    L.E = matrix(unx, unx);
    L.F = matrix(unx, unx);
    L.G = matrix(unx, nin);
    for (unsigned i = 0; i < unq; ++i) {
        L.E(i, i) = 1;
        for (unsigned j = 0; j < unx; ++j) L.F(i, j) = kx(i, j);
        for (unsigned j = 0; j < nin; ++j) L.G(i, j) = ku(i, j);
    }
    for (unsigned i = 0; i < un; ++i) {
        for (unsigned j = 0; j < un; ++j) L.E(unq + i, unq + j) = M(i, j);
        for (unsigned j = 0; j < unq; ++j) L.F(unq + i, j) = Gq(i, j);
        for (unsigned j = 0; j < un; ++j) L.F(unq + i, unq + j) = Gs(i, j);
        for (unsigned j = 0; j < nin; ++j) L.G(unq + i, j) = Gu(i, j);
    }
    characteristic_of(L, L.E.mul_scalar(L.s).sub(L.F));
    return L;
}

std::vector<size_t> cyclic_at_point(const std::vector<size_t> &cyclic, const Eigen::MatrixXd &A)
{
    const double limit = kMergeTolerance * A.norm();
    std::vector<size_t> out;
    for (size_t c : cyclic)
        if (A.col(static_cast<long>(c)).cwiseAbs().maxCoeff() <= limit) out.push_back(c);
    return out;
}

matrix symmetric_part(const matrix &a, int sign)
{
    matrix out(a.rows(), a.cols());
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = ((a(i, j) + sign * a(j, i)) / 2).normal();
    return out;
}

ex at_parameters(const SymbolicLinearization &L, const ex &e)
{
    ex v = e.subs(L.values).normal();
    return is_a<numeric>(v) ? v : v.evalf();
}

}  // namespace eomgen
