#include "check/expects.h"

#include <cmath>

#include "check/expect_check.h"
#include "check/identity_proof.h"
#include "check/routh.h"
#include "mechanics/kane.h"
#include "mechanics/lagrange.h"
#include "symbolic/derivative.h"
#include "symbolic/functions.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::matrix;
using GiNaC::symbol;

namespace {

const char *const kQueries =
    "position(P), rotation(F), jacobian(P), velocity(P), angular_velocity(F), kinetic(), kinetic(X), potential(), "
    "genforce(q), mass(q1, q2), forcing(q), eom(q), partial_velocity(P, u), partial_angular_velocity(F, u), "
    "active_force(u), inertia_force(u), kinematic(q), constraint(name), speed(u), relative_angular_velocity(O), "
    "inertial_angular_velocity(F), routhian(), linear_mass(q1, q2), linear_velocity(q1, q2), "
    "linear_stiffness(q1, q2), linear_forcing(q)";


// The index of an independent speed; when the speeds are the coordinate rates, a coordinate
// names its rate.
size_t speed_index(const MechModel &m, const Expr &arg, const std::string &query)
{
    const bool rates = m.speed_definitions.empty();
    if (arg.kind == Expr::Kind::Name)
        for (size_t i = 0; i < m.speeds.size(); ++i)
            if (m.speeds[i].name == arg.text || (rates && m.coords[i].name == arg.text)) return i;
    throw SourceError(arg.pos, query + (rates ? "() takes a coordinate name" : "() takes the name of an independent speed"));
}

size_t coordinate_index(const MechModel &m, const Expr &arg, const std::string &query)
{
    if (arg.kind == Expr::Kind::Name)
        for (size_t i = 0; i < m.coords.size(); ++i)
            if (m.coords[i].name == arg.text) return i;
    throw SourceError(arg.pos, query + "() takes a coordinate name");
}

const ScopeEntry &named(const MechModel &m, const Expr &arg, const std::string &query, const std::string &kinds)
{
    const ScopeEntry *e = arg.kind == Expr::Kind::Name ? m.scope.find(arg.text) : nullptr;
    if (!e || kinds.find(e->kind) == std::string::npos)
        throw SourceError(arg.pos, query + "() takes the name of a " + kinds);
    return *e;
}

matrix position_of(const MechModel &m, const Expr &arg, const std::string &query)
{
    const ScopeEntry &e = named(m, arg, query, "point, particle, body or frame");
    if (e.kind == "body")
        for (const auto &b : m.bodies)
            if (b.name == arg.text) return b.r_com;
    if (is_transform(e.value)) return origin_of(e.value);
    return ex_to<matrix>(e.value);
}

matrix rotation_named(const MechModel &m, const Expr &arg, const std::string &query)
{
    return rotation_of(named(m, arg, query, "frame or body").value);
}

// Relative to a non-rotating frame at the base origin, in base axes: the velocity relative to the
// base plus base_w x r.
matrix nonrotating_velocity(const MechModel &m, const matrix &r) { return sum(point_velocity(m, r), cross3(m.base_w, r)); }

// In the axes of the frame of rotation R: its angular velocity relative to the base plus base_w.
matrix inertial_angular_velocity(const MechModel &m, const matrix &R)
{
    return sum(body_angular_velocity(m, R), product(R.transpose(), m.base_w));
}

ex kinetic_of(const MechModel &m, const EquationsOfMotion &s, const Expr *arg)
{
    if (!arg) return s.kinetic;
    for (const auto &p : m.particles)
        if (p.name == arg->text) {
            matrix v = nonrotating_velocity(m, p.r);
            return p.mass * (v.transpose().mul(v))(0, 0) / 2;
        }
    for (const auto &b : m.bodies)
        if (b.name == arg->text) {
            matrix v = nonrotating_velocity(m, b.r_com), w = inertial_angular_velocity(m, b.R);
            return b.mass * (v.transpose().mul(v))(0, 0) / 2 + (w.transpose().mul(b.inertia).mul(w))(0, 0) / 2;
        }
    throw SourceError(arg->pos, "kinetic() takes the name of a particle or body, or nothing for the total");
}

// The linear_* queries: M dqdd + C dqd + K dq = Q about the operating point with the accelerations
// zero there: M, C = -df/dqdot, K = -d(f - M qdd)/dq at qdd = 0 (= -df/dq), Q = f, at the point.
ex linear_query(const MechModel &m, const EquationsOfMotion &s, const Expr &q)
{
    const std::string &f = q.text;
    if (!m.operating_point) throw SourceError(q.pos, f + "() is taken at the operating point: the model has no operating_point line");
    if (!s.speeds_are_rates)
        throw SourceError(q.pos, f + "() needs a second-order model (the speeds the coordinate rates, no speed lines)");
    const bool pair = f != "linear_forcing";
    if (q.args.size() != (pair ? 2u : 1u)) throw SourceError(q.pos, f + "() takes " + (pair ? "2 arguments" : "1 argument"));
    GiNaC::exmap at;
    for (size_t k = 0; k < m.states.size(); ++k) at[m.states[k].sym] = m.operating_point->x[k];
    for (size_t k = 0; k < m.inputs.size(); ++k) at[m.inputs[k].sym] = m.operating_point->u[k];
    const size_t n = s.n, i = speed_index(m, *q.args[0], f);
    if (!pair) return s.f[i].subs(at);
    const size_t j = speed_index(m, *q.args[1], f);
    if (f == "linear_mass") return s.M[i * n + j].subs(at);
    if (f == "linear_velocity") return (-derivative(s.f[i], m.speeds[j].sym)).subs(at);
    return (-derivative(s.f[i], m.coords[j].sym)).subs(at);
}

ex resolve(const MechModel &m, const EquationsOfMotion &s, const Expr &q)
{
    if (q.kind != Expr::Kind::Call) throw SourceError(q.pos, std::string("the left side of an expect is a query: ") + kQueries);
    const std::string &f = q.text;
    auto args = [&](size_t k) {
        if (q.args.size() != k)
            throw SourceError(q.pos, f + "() takes " + std::to_string(k) + " argument" + (k == 1 ? "" : "s"));
    };
    const size_t n = s.n;
    auto in_speeds = [&](const ex &e) { return in_independent_speeds(m, s, e); };
    auto velocity = [&]() { return in_speeds(point_velocity(m, position_of(m, *q.args[0], f))); };
    auto angular_velocity = [&]() { return in_speeds(body_angular_velocity(m, rotation_named(m, *q.args[0], f))); };
    // M a - f = -(F_r + F*_r) in row i
    auto eom = [&](size_t i) {
        ex r = -s.f[i];
        for (size_t j = 0; j < n; ++j) r += s.M[i * n + j] * m.accelerations[j];
        return r;
    };
    if (f == "position") return args(1), position_of(m, *q.args[0], f);
    if (f == "rotation") return args(1), rotation_named(m, *q.args[0], f);
    if (f == "jacobian") return args(1), point_jacobian(m, position_of(m, *q.args[0], f));
    if (f == "velocity") return args(1), velocity();
    if (f == "angular_velocity") return args(1), angular_velocity();
    if (f == "inertial_angular_velocity")
        return args(1), in_speeds(inertial_angular_velocity(m, rotation_named(m, *q.args[0], f)));
    if (f == "partial_velocity" || f == "partial_angular_velocity") {
        args(2);
        const symbol &u = m.speeds[speed_index(m, *q.args[1], f)].sym;
        matrix v = ex_to<matrix>(f == "partial_velocity" ? velocity() : angular_velocity());
        for (unsigned i = 0; i < 3; ++i) v(i, 0) = derivative(v(i, 0), u);
        return v;
    }
    if (f == "kinetic") {
        if (q.args.size() > 1) throw SourceError(q.pos, "kinetic() takes at most one name");
        return q.args.empty() ? s.kinetic : in_speeds(kinetic_of(m, s, q.args[0].get()));
    }
    if (f == "potential") return args(0), s.potential;
    if (f == "genforce") return args(1), s.applied[speed_index(m, *q.args[0], f)];
    if (f == "forcing") return args(1), s.f[speed_index(m, *q.args[0], f)];
    if (f == "mass") {
        args(2);
        return s.M[speed_index(m, *q.args[0], f) * n + speed_index(m, *q.args[1], f)];
    }
    if (f == "eom") return args(1), eom(speed_index(m, *q.args[0], f));
    if (f == "linear_mass" || f == "linear_velocity" || f == "linear_stiffness" || f == "linear_forcing") return linear_query(m, s, q);
    if (f == "active_force") return args(1), active_forces(m, s)[speed_index(m, *q.args[0], f)];
    if (f == "inertia_force") {
        args(1);
        size_t i = speed_index(m, *q.args[0], f);
        return -eom(i) - active_forces(m, s)[i];
    }
    if (f == "kinematic") return args(1), s.kinematic[coordinate_index(m, *q.args[0], f)];
    if (f == "speed") {  // the speed line's value in the coordinate rates and the orientations' w
        args(1);
        for (size_t i = 0; i < m.speed_definitions.size(); ++i)
            if (q.args[0]->kind == Expr::Kind::Name && m.speed_definitions[i].var.name == q.args[0]->text) {
                ModelKinematics k(m);
                return speed_kinematics(m, k).definitions[i];
            }
        throw SourceError(q.args[0]->pos, "speed() takes the name of a speed of a speed line");
    }
    if (f == "relative_angular_velocity") {  // an orientation's w in the independent speeds
        args(1);
        for (size_t i = 0; i < m.orientations.size(); ++i)
            if (q.args[0]->kind == Expr::Kind::Name && m.orientations[i].name == q.args[0]->text) {
                matrix w(3, 1);
                for (unsigned k = 0; k < 3; ++k) w(k, 0) = s.relative[3 * i + k];
                return w;
            }
        throw SourceError(q.args[0]->pos, "relative_angular_velocity() takes the name of an orientation");
    }
    if (f == "constraint") {
        args(1);
        for (const auto &c : m.constraints)
            if (q.args[0]->kind == Expr::Kind::Name && c.name == q.args[0]->text)
                for (const auto &d : s.dependent)
                    if (d.name == m.speed_definitions[c.dependent].var.name) return d.value;
        throw SourceError(q.args[0]->pos, "constraint() takes the name of a constraint");
    }
    throw SourceError(q.pos, "unknown expect query '" + f + "' (known: " + kQueries + ")");
}

}  // namespace

// Sampling ranges: angles over a full turn, rates moderate, inputs and parameters around their
// defaults with their sign kept (masses and lengths stay positive).
std::vector<ExpectVariable> sample_ranges(const MechModel &m)
{
    std::vector<ExpectVariable> v;
    for (const auto &q : m.coords) v.push_back({q.sym, -3.0, 3.0});
    for (const auto &qd : m.speeds) v.push_back({qd.sym, -2.0, 2.0});
    for (const auto &a : m.accelerations) v.push_back({a, -2.0, 2.0});
    for (const auto &u : m.inputs) {
        double c = u.value.to_double();
        v.push_back({u.sym, c - 1 - std::fabs(c), c + 1 + std::fabs(c)});
    }
    for (const auto &p : m.params) {
        double c = p.value.to_double();
        if (c > 0) v.push_back({p.sym, 0.5 * c, 1.5 * c});
        else if (c < 0) v.push_back({p.sym, 1.5 * c, 0.5 * c});
        else v.push_back({p.sym, -1.0, 1.0});
    }
    v.push_back({m.time, 0.0, 10.0});
    if (!m.speed_definitions.empty()) {  // speed(u) is written in the rates and the orientations' w
        for (size_t j = 0; j < m.coords.size(); ++j) v.push_back({m.coordinate_rates[j], -2.0, 2.0});
        for (const auto &o : m.orientations)
            for (const auto &w : o.w) v.push_back({w, -2.0, 2.0});
    }
    return v;
}

namespace {

// The orientations' states as functions of three angles each (added to vars), so that every
// expect line is checked at rotations: C = rotz(a) roty(b) rotx(c), q = (cos a cos b,
// sin a cos b cos c, sin a cos b sin c, sin b). The derivation holds the states as independent
// numbers; the lines state what holds along the motion, where C is a rotation and q a unit.
GiNaC::exmap on_rotations(const MechModel &m, std::vector<ExpectVariable> &vars)
{
    GiNaC::exmap at;
    for (const auto &o : m.orientations) {
        symbol a(o.name + "_a"), b(o.name + "_b"), c(o.name + "_c");
        for (const symbol &x : {a, b, c}) vars.push_back({x, -3.0, 3.0});
        std::vector<ex> value;
        if (o.quaternion) {
            value = {cos(a) * cos(b), sin(a) * cos(b) * cos(c), sin(a) * cos(b) * sin(c), sin(b)};
        } else {
            ex ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b), cc = cos(c), sc = sin(c);
            value = {ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc,
                     sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc,
                     -sb,     cb * sc,                cb * cc};
        }
        for (size_t i = 0; i < o.count; ++i) at[m.coords[o.first + i].sym] = value[i];
    }
    return at;
}

std::string query_text(const Expr &q)
{
    std::string s = q.text + "(";
    for (size_t i = 0; i < q.args.size(); ++i) s += (i ? ", " : "") + q.args[i]->text;
    return s + ")";
}

[[noreturn]] void not_equal(SourcePos pos, const std::string &what, const ExpectResult &r)
{
    throw SourceError(pos, what + r.component + " does not hold (" + r.method + ")\n" +
                               "  derived:  " + r.derived_text + "\n" +
                               "  expected: " + r.expected_text + "\n" +
                               "  residual: " + r.residual_text);
}

// `what` (a kinematic or expect line at pos) proved derived == expected everywhere
// (identity_proof.h), else a SourceError that says why not.
IdentityProof require_identity(SourcePos pos, const std::string &what, const ex &derived, const ex &expected,
                               const std::vector<ExpectVariable> &vars, const ParameterSigns *parameters = nullptr)
{
    IdentityProof p = prove_identity(without_groups(derived), without_groups(expected), vars, parameters);
    if (!p.r.shape_error.empty()) throw SourceError(pos, what + ": " + p.r.shape_error);
    if (!p.r.equal) not_equal(pos, what, p.r);
    if (p.restricted.why) throw SourceError(pos, what + " is not proved: " + p.unproved("it is true", "it"));
    return p;
}

// A Kane model's kinematic lines, proved equal to the rates derived from the speed lines (on the
// constraints: both in the independent speeds; a numeric block's W evaluated at each point).
// The emitted rhs takes a line in place of the derived rate, so it must hold everywhere.
void check_kinematic_lines(const MechModel &m, const EquationsOfMotion &s, const std::vector<ExpectVariable> &vars,
                           const GiNaC::exmap &rotations)
{
    if (m.kinematic_lines.empty() || m.speed_definitions.empty()) {
        // without speed lines, the rate of q is its speed
        for (const auto &line : m.kinematic_lines)
            require_identity(line.value_pos, "kinematic " + m.coords[line.coord].name, m.speeds[line.coord].sym, line.value, vars);
        return;
    }
    ModelKinematics k(m);
    SpeedKinematics sk = speed_kinematics(m, k);
    for (const auto &line : m.kinematic_lines)
        require_identity(line.value_pos, "kinematic " + m.coords[line.coord].name,
                         in_independent_speeds(m, s, sk.derived[line.coord]).subs(rotations),
                         in_independent_speeds(m, s, line.value).subs(rotations), vars);
}

// routhian(), and with a Routh reduction the queries of the reduced equations, else resolve().
ex resolve_routh(const MechModel &m, const EquationsOfMotion &s, const RouthReduction *routh, const Expr &q)
{
    const bool call = q.kind == Expr::Kind::Call;
    if (call && q.text == "routhian") {
        if (!routh) throw SourceError(q.pos, "routhian() is the Routhian of a model with cyclic lines; this one has none");
        if (!q.args.empty()) throw SourceError(q.pos, "routhian() takes no argument");
        return routh->routhian;
    }
    const bool reduced_query = q.text == "mass" || q.text == "forcing" || q.text == "eom" || q.text == "linear_mass" ||
                               q.text == "linear_velocity" || q.text == "linear_stiffness" || q.text == "linear_forcing";
    if (routh && call && reduced_query) return resolve(*routh->model, routh->eom, q);
    return resolve(m, s, q);
}

}  // namespace

ExpectSummary check_expects(const MechModel &m, const EquationsOfMotion &s, const RouthReduction *routh)
{
    ExpectSummary sum;
    std::vector<ExpectVariable> vars = sample_ranges(m);
    const GiNaC::exmap rotations = on_rotations(m, vars);
    check_kinematic_lines(m, s, vars, rotations);
    // an expect line states what holds at every value of each parameter of its default's sign,
    // and every value of the other variables
    ParameterSigns parameters;
    for (const auto &p : m.params) parameters[p.sym] = p.value.is_zero() ? 0 : p.value.is_positive() ? 1 : -1;
    for (const auto &line : m.expects) {
        const bool speed = line.query->kind == Expr::Kind::Call && line.query->text == "speed";
        ex derived = resolve_routh(m, s, routh, *line.query).subs(rotations);
        ex expected = (speed ? line.expected : in_independent_speeds(m, s, line.expected)).subs(rotations);
        if (routh) derived = derived.subs(routh->rates), expected = expected.subs(routh->rates);
        const IdentityProof p = require_identity(line.pos, "expect " + query_text(*line.query), derived, expected, vars,
                                                   &parameters);
        ++sum.lines;
        (p.r.points == 0 ? sum.by_simplification : sum.by_sampling)++;
    }
    return sum;
}

}  // namespace eomgen
