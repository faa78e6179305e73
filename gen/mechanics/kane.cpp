#include "mechanics/kane.h"

#include "mechanics/lagrange.h"

#include "mechanics/linear_blocks.h"

#include <functional>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <map>
#include <unordered_map>

#include "symbolic/derivative.h"
#include "symbolic/functions.h"
#include "symbolic/inverse_blocks.h"
#include "symbolic/matrix_ops.h"
#include "symbolic/mechanical_functions.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::matrix;
using GiNaC::symbol;

namespace {

// The nodes of e that are not numbers. GiNaC's term order, which depends on the order its symbols
// were made in (another model generated first changes it), moves a factor -1 in or out of a
// sum ((b - a)/c or -(a - b)/c); without the numbers both have the same size, so the choice in
// compact() and with it the emitted code do not depend on what else the run generated. Each
// shared subexpression is counted once (a walk of the tree is exponential in the depth of the
// chain kinematics' sharing), and the visited nodes are kept alive: op(i) of a sum or product
// may build a new node, whose address would otherwise be reused.
size_t tree_size(const ex &e)
{
    std::unordered_map<const GiNaC::basic *, ex> seen;
    std::function<size_t(const ex &)> count = [&](const ex &x) -> size_t {
        if (GiNaC::is_exactly_a<GiNaC::numeric>(x)) return 0;
        if (x.nops() == 0) return 1;
        if (!seen.emplace(&GiNaC::ex_to<GiNaC::basic>(x), x).second) return 0;
        size_t n = 1;
        for (size_t i = 0; i < x.nops(); ++i) n += count(x.op(i));
        return n;
    };
    return count(e);
}

// e reduced where that is smaller: the chain kinematics in speeds that are not the rates
// multiply W into rotations, which leaves sin^2 + cos^2 factors and cancelling terms. Not where
// e holds entries of a numerically inverted block (linear_blocks.h) or an orientation's states
// (`kept`): no identity of the angles' sines and cosines relates them, and the sizes of the two
// forms there depend on GiNaC's term order (through the signs of its sums), so the choice would
// depend on what else the run generated.
ex compact(const ex &e, const std::vector<symbol> &kept)
{
    if (!inverse_blocks_in({e}).empty()) return e;
    for (const symbol &c : kept)
        if (e.has(c)) return e;
    ex r = reduced_if_small(e);
    return tree_size(r) < tree_size(e) ? r : e;
}

// The placeholders of velocity(), body_velocity() and angular_velocity() and their values in k's
// speeds: the motion relative to the base (relative kinematics, kinematics.h).
exmap motion_values(const MechModel &m, ModelKinematics &k)
{
    exmap out;
    ChainKinematics relative(m, k.d, true);
    ChainKinematics &kin = m.base_w.is_zero_matrix() ? k.kin : relative;  // the same when the base does not turn
    for (size_t id = 0; id < m.motion_targets.size(); ++id) {
        const MotionTarget &t = m.motion_targets[id];
        matrix v = t.angular   ? kin.at(t.point.chain).w
                   : t.in_axes ? kin.velocity(t.point)  // in the axes of the point's frame
                               : in_axes_of(Chain{}, FrameVector{t.point.chain, kin.velocity(t.point)});
        matrix p = motion_placeholders(static_cast<int>(id), t.angular);
        for (unsigned c = 0; c < 3; ++c) out[p(c, 0)] = v(c, 0);
    }
    return out;
}

std::vector<symbol> symbols_of(const std::vector<Variable> &vars)
{
    std::vector<symbol> out;
    for (const auto &v : vars) out.push_back(v.sym);
    return out;
}

// q_dot and the dependent speeds in the independent speeds.
exmap independent_speed_map(const MechModel &m, const EquationsOfMotion &s)
{
    exmap to;
    if (s.speeds_are_rates) return to;
    for (size_t j = 0; j < m.coords.size(); ++j) to[m.coordinate_rates[j]] = s.kinematic[j];
    for (size_t i = 0; i < m.orientations.size(); ++i)
        for (size_t k = 0; k < 3; ++k) to[m.orientations[i].w[k]] = s.relative[3 * i + k];
    for (const auto &d : s.dependent)
        for (const auto &def : m.speed_definitions)
            if (def.var.name == d.name) to[def.var.sym] = d.value;
    return to;
}

// The coordinate-space forces per independent speed, sum_j Q_j dqdot_j/du_r: of the genforces
// (genforce) and of the potentials and dissipation (conservative_dissipative, Q_j = -dU/dq_j -
// dD/dqdot_j). rates_k: the kinematics in the coordinate rates; k: in the independent speeds.
struct CoordinateForces {
    std::vector<ex> genforce, conservative_dissipative;
};
CoordinateForces coordinate_forces(const MechModel &m, const EquationsOfMotion &s, ModelKinematics &rates_k, ModelKinematics &k,
                                   const std::function<ex(const ex &)> &in_speeds)
{
    const size_t n = s.n;
    CoordinateForces out{std::vector<ex>(n, ex(0)), std::vector<ex>(n, ex(0))};
    for (size_t j = 0; j < m.coords.size(); ++j) {
        ex Q = in_speeds(m.genforces[j]), QUD = 0;
        for (const auto &U : m.potentials) QUD -= rates_k.d.dq(j, U);
        for (const auto &D : m.dissipations) QUD -= in_speeds(rates_k.d.dqd(j, D));
        if (Q.is_zero() && QUD.is_zero()) continue;
        for (size_t r = 0; r < n; ++r) {
            ex W = s.speeds_are_rates ? ex(r == j ? 1 : 0) : k.d.dqd(r, s.kinematic[j]);
            if (W.is_zero()) continue;
            out.genforce[r] += Q * W;
            out.conservative_dissipative[r] += QUD * W;
        }
    }
    return out;
}

}  // namespace

SpeedKinematics speed_kinematics(const MechModel &m, ModelKinematics &k)
{
    SpeedKinematics sk;
    exmap motion = motion_values(m, k);
    std::vector<ex> rows;
    for (const auto &def : m.speed_definitions) {
        sk.definitions.push_back(def.value.subs(motion));
        rows.push_back(sk.definitions.back() - def.var.sym);
    }
    // the unknowns: the coordinates' rates, then each orientation's w
    std::vector<symbol> unknowns;
    std::vector<size_t> rate_of;  // unknown index of coordinate j's rate (orientations' states: none)
    for (size_t j = 0; j < m.coords.size(); ++j) {
        rate_of.push_back(unknowns.size());
        if (!orientation_of(m, j)) unknowns.push_back(m.coordinate_rates[j]);
    }
    for (const auto &o : m.orientations) unknowns.insert(unknowns.end(), o.w, o.w + 3);
    LinearSolution sol = solve_linear(rows, unknowns, unknowns, initial_state(m), m.kinematic_solve);
    if (sol.nonlinear >= 0) {
        const SpeedDefinition &def = m.speed_definitions[static_cast<size_t>(sol.nonlinear)];
        throw SourceError(def.value_pos, "speed '" + def.var.name + "' is not linear in the coordinate rates" +
                                             (m.orientations.empty() ? "" : " and the orientations' relative angular velocities"));
    }
    if (sol.singular)
        throw SourceError(m.speed_definitions[0].line,
                          "the speeds do not determine the coordinate rates at the initial state: the coefficients Y of "
                          "u = Y qdot + z are singular there");
    const size_t first_w = unknowns.size() - 3 * m.orientations.size();
    sk.relative.assign(sol.x.begin() + static_cast<long>(first_w), sol.x.end());
    sk.derived.assign(m.coords.size(), ex(0));
    for (size_t j = 0; j < m.coords.size(); ++j)
        if (!orientation_of(m, j)) sk.derived[j] = sol.x[rate_of[j]];
    for (size_t i = 0; i < m.orientations.size(); ++i) {
        const Orientation &o = m.orientations[i];
        std::vector<ex> r = orientation_rates(m, o, &sk.relative[3 * i]);
        for (size_t k = 0; k < o.count; ++k) sk.derived[o.first + k] = r[k];
    }
    return sk;
}

SpeedMap speed_map_of(const MechModel &m, const EquationsOfMotion &s)
{
    SpeedMap map{symbols_of(m.speeds), s.kinematic, s.relative, {}};
    // speeds that are a link's motion: the link takes them as they are (exact: the kinematic
    // equations are solved from these very lines), unless one of them is a dependent speed
    for (const MotionSpeeds &ms : m.motion_speeds) {
        const MotionTarget &t = m.motion_targets[ms.target];
        bool independent = true, at_origin = true;
        for (size_t k = 0; k < 3; ++k) independent = independent && !m.speed_definitions[ms.first + k].dependent;
        for (unsigned k = 0; k < 3; ++k) at_origin = at_origin && t.point.offset(k, 0).is_zero();
        if (!independent || t.point.chain.empty() || !(t.angular || at_origin)) continue;
        LinkMotion l{{}, t.angular, matrix(3, 1)};
        for (const Factor &f : t.point.chain) l.key.push_back(f.id);
        for (unsigned k = 0; k < 3; ++k) l.value(k, 0) = m.speed_definitions[ms.first + k].var.sym;
        map.links.push_back(l);
    }
    return map;
}

ex in_independent_speeds(const MechModel &m, const EquationsOfMotion &s, const ex &e)
{
    exmap to = independent_speed_map(m, s);
    return to.empty() ? e : e.subs(to);
}

EquationsOfMotion derive_kane(const MechModel &m, ModelKinematics &k, bool defer_mass_forcing)
{
    EquationsOfMotion s;
    s.model = &m;
    s.n = m.speeds.size();
    s.speeds_are_rates = m.speed_definitions.empty();
    const size_t n = s.n, nq = m.coords.size();
    std::vector<symbol> orientation_states;
    for (size_t j = 0; j < nq; ++j)
        if (orientation_of(m, j)) orientation_states.push_back(m.coords[j].sym);
    if (s.speeds_are_rates) {
        for (const auto &u : m.speeds) s.kinematic.push_back(u.sym);
    } else {
        SpeedKinematics sk = speed_kinematics(m, k);
        std::vector<ex> rates = sk.derived;
        for (const auto &line : m.kinematic_lines) rates[line.coord] = line.value;
        // the constraints, in all the speeds, solved for the dependent ones
        exmap to_rates, motion = motion_values(m, k);
        for (size_t j = 0; j < nq; ++j) to_rates[m.coordinate_rates[j]] = rates[j];
        for (size_t i = 0; i < m.orientations.size(); ++i)
            for (size_t c = 0; c < 3; ++c) to_rates[m.orientations[i].w[c]] = sk.relative[3 * i + c];
        std::vector<ex> rows;
        std::vector<symbol> dependent, all;
        for (const auto &c : m.constraints) {
            rows.push_back(c.value.subs(motion).subs(to_rates));
            dependent.push_back(m.speed_definitions[c.dependent].var.sym);
        }
        for (const auto &def : m.speed_definitions) all.push_back(def.var.sym);
        exmap to_independent;
        if (!rows.empty()) {
            LinearSolution sol = solve_linear(rows, dependent, all, initial_state(m), m.kinematic_solve);
            if (sol.nonlinear >= 0) {
                const MotionConstraint &c = m.constraints[static_cast<size_t>(sol.nonlinear)];
                throw SourceError(c.value_pos, "constraint " + c.name + " is not linear in the speeds");
            }
            if (sol.singular)
                throw SourceError(m.constraints[0].line,
                                  "the constraints do not determine the dependent speeds at the initial state: their "
                                  "coefficients are singular there (choose other dependent speeds)");
            for (size_t r = 0; r < rows.size(); ++r) {
                to_independent[dependent[r]] = compact(sol.x[r], orientation_states);
                s.dependent.push_back({m.speed_definitions[m.constraints[r].dependent].var.name, to_independent[dependent[r]]});
            }
        }
        auto independent = [&](const ex &e) { return compact(to_independent.empty() ? e : e.subs(to_independent), orientation_states); };
        for (size_t j = 0; j < nq; ++j) s.kinematic.push_back(independent(rates[j]));
        for (const ex &w : sk.relative) s.relative.push_back(independent(w));
    }

    // the dynamics in the independent speeds
    std::unique_ptr<ModelKinematics> own;
    if (!s.speeds_are_rates) own = std::make_unique<ModelKinematics>(m, speed_map_of(m, s));
    ModelKinematics &ku = own ? *own : k;
    exmap to_speeds = independent_speed_map(m, s);
    auto in_speeds = [&](const ex &e) { return to_speeds.empty() ? e : e.subs(to_speeds); };
    // deferred only in the rates, whose kinematics defer_mass_sums rebuilds from the model alone
    const bool defer = defer_mass_forcing && s.speeds_are_rates;
    MassSums masses = mass_sums(m, ku, n, !defer);
    s.kinetic = masses.kinetic;
    s.potential = masses.potential;
    for (const auto &U : m.potentials) s.potential += U;
    s.applied = applied_forces(m, ku, n, in_speeds);
    CoordinateForces Q = coordinate_forces(m, s, k, ku, in_speeds);
    std::vector<ex> rest(n);  // f less the mass sums'
    for (size_t r = 0; r < n; ++r) {
        s.applied[r] += Q.genforce[r];
        rest[r] = s.applied[r] + Q.conservative_dissipative[r];
    }
    if (defer) {
        defer_mass_sums(s, rest);
        return s;
    }
    for (size_t r = 0; r < n; ++r) masses.f[r] += rest[r];
    s.M = masses.M;
    s.f = masses.f;
    if (!s.speeds_are_rates)
        for (auto *list : {&s.M.values(), &s.f.values(), &s.applied})
            for (ex &e : *list) e = compact(e, orientation_states);
    return s;
}

std::vector<ex> active_forces(const MechModel &m, const EquationsOfMotion &s)
{
    ModelKinematics rates_k(m), k(m, speed_map_of(m, s));
    std::vector<ex> F = applied_forces(m, k, s.n, [&](const ex &e) { return in_independent_speeds(m, s, e); });
    CoordinateForces Q = coordinate_forces(m, s, rates_k, k, [&](const ex &e) { return in_independent_speeds(m, s, e); });
    auto gravity = [&](const ex &mass, const PointRef &at) {
        std::vector<matrix> V = partials(k.d, s.n, k.kin.velocity(at));
        matrix g = in_axes_of(at.chain, FrameVector{Chain{}, m.gravity});  // base_a's inertial force is in F*
        for (size_t r = 0; r < s.n; ++r) F[r] += mass * dot3(V[r], g);
    };
    for (const auto &p : m.particles) gravity(p.mass, p.at);
    for (const auto &b : m.bodies) gravity(b.mass, b.com);
    for (size_t r = 0; r < s.n; ++r) F[r] += Q.genforce[r] + Q.conservative_dissipative[r];
    return F;
}

}  // namespace eomgen
