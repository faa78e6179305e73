#include "check/routh.h"

#include "check/expect_check.h"
#include "check/expects.h"
#include "check/identity_proof.h"
#include "mechanics/linear_blocks.h"
#include "symbolic/builtin_functions.h"
#include "symbolic/derivative.h"
#include "symbolic/functions.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::symbol;

namespace {

// Whether e is identically zero, proved as an expect line is (identity_proof.h: an expression
// holding a piecewise function only by simplification); else `unproved` says why it is not proved.
struct ZeroProof {
    ExpectResult r;
    std::string unproved;
    bool zero() const { return r.equal && unproved.empty(); }
};

ZeroProof zero_check(const ex &e, const std::vector<ExpectVariable> &vars)
{
    const IdentityProof p = prove_identity(without_groups(e), ex(0), vars);
    return {p.r, p.restricted.why ? p.unproved("it vanishes", "it zero") : ""};
}

// Whether d e/d q is identically zero. A piecewise function of q (step(q - 10)) has the
// derivative 0 where it is constant while e still depends on q: refused.
ZeroProof derivative_zero(const ex &e, const symbol &q, const std::string &name, const std::vector<ExpectVariable> &vars)
{
    const GiNaC::exset of{q};
    if (const RestrictedPart f = e.has(q) ? restricted_function_in(e, kRestrictPiecewise, arguments_holding(of)) : RestrictedPart{}; f.why) {
        ZeroProof p;
        p.unproved = "it holds " + name + " in " + f.what + ", which " + f.why + ": its derivative by " + name +
                     " does not prove it free of " + name;
        return p;
    }
    ZeroProof p = zero_check(derivative(e, q), vars);
    if (!p.unproved.empty()) p.unproved = "its derivative by " + name + p.unproved.substr(2);  // "it vanishes ..."
    return p;
}

// `what` names the expression of p in the message of an unproved one, `why` of a nonzero one
void require_zero(const ZeroProof &p, const CyclicLine &c, const std::string &what, const std::string &why, const MechModel &m)
{
    if (p.zero()) return;
    const std::string &q = m.coords[c.coord].name;
    if (!p.unproved.empty()) throw SourceError(c.line, q + " is not proved cyclic: " + what + ": " + p.unproved);
    const ExpectResult &r = p.r;
    throw SourceError(c.line, q + " is not cyclic: " + why +
                                  (r.shape_error.empty() ? "\n  derived: " + r.derived_text + "\n  residual: " + r.residual_text
                                                         : " (" + r.shape_error + ")"));
}

// T, U and the generalized active force on each cyclic coordinate.
void prove_cyclic(const MechModel &m, const EquationsOfMotion &s, const std::vector<ExpectVariable> &vars)
{
    for (const CyclicLine &c : m.cyclic) {
        const symbol &q = m.coords[c.coord].sym;
        const std::string &name = m.coords[c.coord].name;
        require_zero(derivative_zero(s.kinetic, q, name, vars), c, "the kinetic energy T",
                     "the kinetic energy T depends on it (dT/d" + name + " is not zero)", m);
        require_zero(derivative_zero(s.potential, q, name, vars), c, "the potential energy U",
                     "the potential energy U depends on it (dU/d" + name + " is not zero)", m);
        ex Q = s.applied[c.coord];
        for (const auto &D : m.dissipations) Q -= derivative(D, m.coordinate_rates[c.coord]);
        if (!Q.is_zero())
            require_zero(zero_check(Q, vars), c, "its generalized active force",
                         "a force acts on it (its generalized active force from the forces, torques, genforces and "
                         "dissipation is not zero)", m);
    }
}

bool independent_of_cyclic(const ex &e, const MechModel &m, const std::vector<ExpectVariable> &vars)
{
    for (const CyclicLine &c : m.cyclic) {
        const symbol &q = m.coords[c.coord].sym;
        if (e.has(q) && !derivative_zero(e, q, m.coords[c.coord].name, vars).zero()) return false;
    }
    return true;
}

// e with the cyclic coordinates set to 0, where it is proved independent of them; else the
// error names what depends on which.
ex without_cyclic(const ex &e, const MechModel &m, const exmap &at_zero, const std::vector<ExpectVariable> &vars,
                  const std::string &what)
{
    for (const CyclicLine &c : m.cyclic) {
        const symbol &q = m.coords[c.coord].sym;
        if (!e.has(q)) continue;
        const std::string &name = m.coords[c.coord].name;
        const ZeroProof p = derivative_zero(e, q, name, vars);
        if (!p.unproved.empty())
            throw SourceError(c.line, "cyclic " + name + ": " + what + " is not proved independent of " + name + ": " + p.unproved);
        if (!p.zero())
            throw SourceError(c.line, "cyclic " + name + ": " + what + " depends on " + name +
                                          ", which the reduced model does not have (with a cyclic line, positions, "
                                          "outputs and the forces on the other coordinates must not depend on it)");
    }
    return e.subs(at_zero);
}

}  // namespace

std::shared_ptr<const RouthReduction> reduce_cyclic(const MechModel &m, const EquationsOfMotion &s)
{
    if (m.cyclic.empty()) return nullptr;
    const std::vector<ExpectVariable> vars = sample_ranges(m);
    prove_cyclic(m, s, vars);
    const size_t n = s.n, k = m.cyclic.size();
    std::vector<size_t> cyc, kept;
    exmap at_zero, no_rates;
    for (const CyclicLine &c : m.cyclic) {
        cyc.push_back(c.coord);
        at_zero[m.coords[c.coord].sym] = 0;
    }
    for (size_t j = 0; j < n; ++j) {
        no_rates[m.coordinate_rates[j]] = 0;
        bool is_cyclic = false;
        for (size_t c : cyc) is_cyclic = is_cyclic || c == j;
        if (!is_cyclic) kept.push_back(j);
    }
    // M and T are free of the cyclic coordinates once T is: set them to 0
    auto M = [&](size_t i, size_t j) { return s.M[i * n + j].subs(at_zero); };

    // M_cc y = b, solved once: M_cc^-1 = dy/db, one linear block over every cyclic line
    std::vector<symbol> y, b;
    std::vector<ex> rows;
    for (size_t a = 0; a < k; ++a) {
        y.push_back(symbol("routh_y" + std::to_string(a)));
        b.push_back(symbol("routh_b" + std::to_string(a)));
    }
    for (size_t a = 0; a < k; ++a) {
        ex row = -b[a];
        for (size_t l = 0; l < k; ++l) row += M(cyc[a], cyc[l]) * y[l];
        rows.push_back(row);
    }
    const LinearSolution sol = solve_linear(rows, y, y, initial_state(m), m.kinematic_solve);
    if (sol.singular)
        throw SourceError(m.cyclic[0].line, std::string("the momentum") + (k > 1 ? "s of the cyclic coordinates do" : " of cyclic " +
                                            m.coords[cyc[0]].name + " does") + " not determine the cyclic rate" + (k > 1 ? "s" : "") +
                                            " at the initial state: the block of the mass matrix M_cc = d p/d qdot_c is singular there");
    std::vector<std::vector<ex>> Minv(k, std::vector<ex>(k));
    for (size_t l = 0; l < k; ++l)
        for (size_t a = 0; a < k; ++a) Minv[l][a] = derivative(sol.x[l], b[a]);

    // p_c = M_cc qdot_c + M_cr qdot_r + g_c = C: qdot_c = M_cc^-1 (C - M_cr qdot_r - g_c)
    auto red = std::make_shared<RouthReduction>();
    std::vector<ex> rhs(k);
    for (size_t a = 0; a < k; ++a) {
        rhs[a] = m.cyclic[a].momentum - derivative(s.kinetic, m.coordinate_rates[cyc[a]]).subs(no_rates).subs(at_zero);
        for (size_t r : kept) rhs[a] -= M(cyc[a], r) * m.coordinate_rates[r];
    }
    for (size_t l = 0; l < k; ++l) {
        ex rate = 0;
        for (size_t a = 0; a < k; ++a) rate += Minv[l][a] * rhs[a];
        red->rates[m.coordinate_rates[cyc[l]]] = rate;
    }
    auto reduced = [&](const ex &e, const std::string &what) { return without_cyclic(e.subs(red->rates), m, at_zero, vars, what); };

    // (M_rr - K M_cr) qdd_r = f_r - K f_c with K = M_rc M_cc^-1
    const size_t nr = kept.size();
    std::vector<std::vector<ex>> K(nr, std::vector<ex>(k, 0));
    for (size_t i = 0; i < nr; ++i)
        for (size_t l = 0; l < k; ++l)
            for (size_t a = 0; a < k; ++a) K[i][l] += M(kept[i], cyc[a]) * Minv[a][l];
    EquationsOfMotion &e = red->eom;
    e.n = nr;
    e.M.assign(nr * nr, 0);
    for (size_t i = 0; i < nr; ++i)
        for (size_t j = 0; j <= i; ++j) {
            ex Mij = M(kept[i], kept[j]);
            for (size_t l = 0; l < k; ++l) Mij -= K[i][l] * M(cyc[l], kept[j]);
            e.M[i * nr + j] = e.M[j * nr + i] = Mij.subs(red->rates);
        }
    for (size_t i = 0; i < nr; ++i) {
        ex fi = s.f[kept[i]];
        for (size_t l = 0; l < k; ++l) fi -= K[i][l] * s.f[cyc[l]];
        e.f.push_back(reduced(fi, "the forcing of " + m.coords[kept[i]].name));
        e.applied.push_back(reduced(s.applied[kept[i]], "the generalized force on " + m.coords[kept[i]].name));
    }
    e.kinetic = s.kinetic.subs(at_zero).subs(red->rates);
    e.potential = s.potential.subs(at_zero).subs(red->rates);
    red->routhian = e.kinetic - e.potential;
    for (size_t a = 0; a < k; ++a) red->routhian -= m.cyclic[a].momentum * red->rates[m.coordinate_rates[cyc[a]]];

    // the reduced model: the remaining coordinates and their rates are the states
    red->model = std::make_shared<MechModel>(m);
    MechModel &r = *red->model;
    r.coords.clear(), r.speeds.clear(), r.coordinate_rates.clear(), r.accelerations.clear(), r.genforces.clear();
    for (size_t j : kept) {
        r.coords.push_back(m.coords[j]);
        r.speeds.push_back(m.speeds[j]);
        r.coordinate_rates.push_back(m.coordinate_rates[j]);
        r.accelerations.push_back(m.accelerations[j]);
        r.genforces.push_back(m.genforces[j]);
    }
    r.states = r.coords;
    r.states.insert(r.states.end(), r.speeds.begin(), r.speeds.end());
    // the operating point's values follow the states they belong to (the cyclic ones dropped)
    if (m.operating_point) {
        r.operating_point->x.clear();
        for (const auto &v : r.states)
            for (size_t i = 0; i < m.states.size(); ++i)
                if (m.states[i].name == v.name) r.operating_point->x.push_back(m.operating_point->x[i]);
    }
    r.nq = static_cast<int>(r.coords.size());
    for (auto &o : r.outputs) o.value = reduced(o.value, "output " + o.name);
    // a body's or particle's centre that turns with a cyclic coordinate (the top's centre of mass
    // with its precession) is left out of the positions; a point line's must not
    r.points.clear();
    for (NamedPoint p : m.points) {
        bool centre = false;
        for (const auto &b : m.bodies) centre = centre || b.name == p.name;
        for (const auto &q : m.particles) centre = centre || q.name == p.name;
        bool kept_point = true;
        for (unsigned c = 0; c < 3 && kept_point; ++c) {
            if (centre && !independent_of_cyclic(p.r(c, 0), m, vars)) kept_point = false;
            else p.r(c, 0) = reduced(p.r(c, 0), "the position of point " + p.name);
        }
        if (kept_point) r.points.push_back(p);
    }
    e.model = &r;
    for (const auto &v : r.speeds) e.kinematic.push_back(v.sym);
    return red;
}

}  // namespace eomgen
