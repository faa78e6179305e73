#include "model/mech_model.h"

#include "model/operating_point.h"
#include "model/shared_declarations.h"
#include "model/units.h"
#include "symbolic/dependence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "symbolic/functions.h"
#include "symbolic/matrix_ops.h"
#include "symbolic/mechanical_functions.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::matrix;

bool is_mechanical(const ModelAst &ast)
{
    for (const Decl &d : ast.decls)
        if (d.keyword == "coordinate" || d.keyword == "orientation") return true;
    return false;
}

const Orientation *orientation_of(const MechModel &m, size_t j)
{
    for (const auto &o : m.orientations)
        if (j >= o.first && j < o.first + o.count) return &o;
    return nullptr;
}

namespace {

void expect_count(const Decl &d, size_t lo, size_t hi, const std::string &form)
{
    if (d.values.size() < lo || d.values.size() > hi)
        throw SourceError(d.pos, "'" + d.keyword + "' is written '" + form + "'");
}

matrix need_vector(const ex &e, const Expr &where, const std::string &what)
{
    if (!is_vector3(e)) throw SourceError(where.pos, what + " must be a 3-vector [x, y, z], not a " + shape_name(e));
    return ex_to<matrix>(e);
}

matrix need_transform(const ex &e, const Expr &where, const std::string &what)
{
    if (!is_transform(e)) throw SourceError(where.pos, what + " must be a frame (a product of rotx, roty, rotz, rot, trans, dh), not a " + shape_name(e));
    return ex_to<matrix>(e);
}

// A point is a 3-vector, or a frame standing for its origin.
matrix need_point(const ex &e, const Expr &where, const std::string &what)
{
    if (is_transform(e)) return origin_of(e);
    return need_vector(e, where, what);
}

// The leftmost position of an expression (a binary expression is positioned at its operator).
SourcePos start_of(const Expr &e)
{
    return e.kind == Expr::Kind::Binary ? start_of(*e.args[0]) : e.pos;
}

// A value that must be a vector of coordinates or components, written as a position the language
// can recognise (a frame, frame * vector, a named point, origin()): the error says what to write.
void not_a_position(const Expr &e, const ChainBuilder &chains, const Scope &scope, const std::string &what,
                    const std::string &instead)
{
    bool frame_product = e.kind == Expr::Kind::Binary && e.text == "*" && chains.is_frame_expr(*e.args[0]);
    const ScopeEntry *named = e.kind == Expr::Kind::Name ? scope.find(e.text) : nullptr;
    bool point = named && (named->kind == "point" || named->kind == "particle");
    bool origin = e.kind == Expr::Kind::Call && e.text == "origin";
    if (frame_product || point || origin)
        throw SourceError(start_of(e), what + " " + instead + "; " +
                                           (frame_product ? "frame * [x, y, z]" : point ? "'" + e.text + "'" : "origin()") +
                                           " is an inertial position");
}

// The inertia as written: a symmetric 3x3 matrix (a non-symmetric entry of a written matrix is
// the error's position).
matrix need_inertia(const ex &I, const Expr &where, const std::string &body)
{
    if (!is_matrix(I, 3, 3))
        throw SourceError(where.pos, "the inertia of body " + body + " must be a 3x3 matrix, e.g. inertia(Ixx, Iyy, Izz), not a " + shape_name(I));
    const matrix &M = ex_to<matrix>(I);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < i; ++j) {
            ex diff = (M(i, j) - M(j, i)).expand();
            if (!diff.is_zero() && !GiNaC::normal(diff).is_zero()) {
                bool written = where.kind == Expr::Kind::List && where.args.size() == 3 && where.args[i]->kind == Expr::Kind::List;
                SourcePos at = written ? start_of(*where.args[i]->args[j]) : where.pos;
                std::string ij = std::to_string(i + 1) + "," + std::to_string(j + 1), ji = std::to_string(j + 1) + "," + std::to_string(i + 1);
                throw SourceError(at, "the inertia of body " + body + " must be symmetric: entry [" + ij + "] differs from entry [" + ji + "]");
            }
        }
    return M;
}

// The first call of velocity() or angular_velocity() in e, directly or through a let that holds
// one (motion_lets); null if there is none.
const Expr *motion_use(const Expr &root, const std::map<std::string, bool> &motion_lets)
{
    std::vector<const Expr *> pending{&root};
    while (!pending.empty()) {
        const Expr *e = pending.back();
        pending.pop_back();
        if (e->kind == Expr::Kind::Call && is_mechanical_function(e->text)) return e;
        if (e->kind == Expr::Kind::Name && motion_lets.count(e->text)) return e;
        for (auto it = e->args.rbegin(); it != e->args.rend(); ++it) pending.push_back(it->get());
    }
    return nullptr;
}

// A particle's or body's line, for the Kane model's check of constant masses.
struct MassDecl {
    SourcePos pos;
    std::string what;
    ex mass;
    matrix inertia;  // zero for a particle
};

// `cyclic q = C`: q a coordinate named once, without an initial speed, C free of the states, the
// inputs and t.
void declare_cyclic(MechModel &m, const Decl &d, const std::map<std::string, size_t> &coord_index, const Scope &scope,
                    const std::vector<SourcePos> &coordinate_speed_pos)
{
    expect_count(d, 1, 1, "cyclic q = its constant momentum dT/d(q_dot)");
    auto q = coord_index.find(d.name);
    if (q == coord_index.end()) throw SourceError(d.name_pos, "cyclic: '" + d.name + "' is not a coordinate");
    for (const auto &c : m.cyclic)
        if (c.coord == q->second)
            throw SourceError(d.name_pos, "cyclic " + d.name + " is given twice (first on line " + std::to_string(c.line.line) + ")");
    if (coordinate_speed_pos[q->second].line)
        throw SourceError(coordinate_speed_pos[q->second], "the rate of cyclic " + d.name + " follows from its momentum (line " +
                                                               std::to_string(d.pos.line) + "): it takes no initial speed");
    ex C = scalar_value(scope.build(*d.value), d.value->pos, "the momentum of cyclic " + d.name);
    std::vector<ex> varying{m.time};
    for (const auto *list : {&m.coords, &m.speeds, &m.inputs})
        for (const auto &v : *list) varying.push_back(v.sym);
    auto varies = [&](const ex &x) { return depends_on_any(x, varying); };
    if (varies(C))
        throw SourceError(start_of(first_use(*d.value, scope, varies)),
                          "the momentum of cyclic " + d.name + " is a constant: an expression in parameters, constants and "
                          "literals, not in the coordinates, speeds, inputs or t");
    m.cyclic.push_back({d.pos, start_of(*d.value), q->second, C, m.coords[q->second].sym});
}

// The reduced model of a cyclic line has neither the coordinate nor its rate as a state (the rate
// follows from the momentum): an operating_point line that names either is refused at the name.
void no_cyclic_in_operating_point(const MechModel &m, const ModelAst &ast)
{
    for (const Decl &d : ast.decls) {
        if (d.keyword != "operating_point") continue;
        for (size_t i = 0; i < d.names.size(); ++i)
            for (const CyclicLine &c : m.cyclic) {
                const size_t j = c.coord;
                const bool coordinate = d.names[i] == m.coords[j].name;
                if (!coordinate && d.names[i] != m.speeds[j].name) continue;
                throw SourceError(d.name_positions[i], "operating_point: '" + d.names[i] + "' is " +
                                                           (coordinate ? "cyclic" : "the rate of cyclic " + m.coords[j].name) +
                                                           " (line " + std::to_string(c.line.line) + "), not a state of the reduced "
                                                           "model: the equations do not depend on " + m.coords[j].name +
                                                           ", and its rate follows from the momentum");
            }
    }
}

void check_kane_model(MechModel &m, const std::vector<SourcePos> &coordinate_speed_pos, const std::vector<MassDecl> &masses,
                      const std::vector<std::pair<SourcePos, const Expr *>> &outputs, const Scope &scope);
void no_changing_mass_on_accelerating_base(const MechModel &m, const std::vector<MassDecl> &masses);
void no_massless_coordinate(const MechModel &m);

// The rotation of a unit quaternion q = (q0, q1, q2, q3), scalar first, child axes to parent
// axes (x_parent = q (x) (0, x_child) (x) q*, Hamilton product), written homogeneous: for any q
// it is |q|^2 times the rotation of q/|q|.
matrix quaternion_rotation(const ex &a, const ex &b, const ex &c, const ex &d)
{
    matrix R(3, 3);
    R(0, 0) = a * a + b * b - c * c - d * d, R(0, 1) = 2 * (b * c - a * d), R(0, 2) = 2 * (b * d + a * c);
    R(1, 0) = 2 * (b * c + a * d), R(1, 1) = a * a - b * b + c * c - d * d, R(1, 2) = 2 * (c * d - a * b);
    R(2, 0) = 2 * (b * d - a * c), R(2, 1) = 2 * (c * d + a * b), R(2, 2) = a * a - b * b - c * c + d * d;
    return R;
}

// Whether the initial value of an orientation is a rotation, to this tolerance on each entry of
// C^T C - I (or on |q|^2 - 1): the literals are exact decimals, so a rotation written to 16
// digits is off by about 1e-16.
const double kOrientationTolerance = 1e-12;

std::string short_number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

// `orientation NAME = dcm(n11, ..., n33)[, M0]` or `= quaternion(q0, q1, q2, q3)[, Q0]`: its states
// are coordinates (declared in the scope as such), NAME a frame of one factor.
void declare_orientation(MechModel &m, const Decl &d, Scope &scope, ChainBuilder &chains)
{
    expect_count(d, 1, 2, "orientation NAME = dcm(n11, n12, ..., n33)[, [[3x3 initial value]]] or "
                          "quaternion(q0, q1, q2, q3)[, [q0, q1, q2, q3]]");
    const Expr &form = *d.values[0];
    const bool quat = form.kind == Expr::Kind::Call && form.text == "quaternion";
    const size_t count = quat ? 4 : 9;
    if (form.kind != Expr::Kind::Call || (form.text != "dcm" && !quat) || form.args.size() != count)
        throw SourceError(form.pos, "orientation " + d.name + " is dcm(n11, n12, n13, n21, ..., n33) with the names of its nine "
                                    "states, or quaternion(q0, q1, q2, q3) with the names of its four");
    for (const auto &a : form.args)
        if (a->kind != Expr::Kind::Name) throw SourceError(a->pos, "orientation " + d.name + ": the states are named by plain names");
    // the initial value: a 3x3 list of lists, or a list of 4; the identity by default
    std::vector<GiNaC::numeric> init(count, 0);
    if (quat) init[0] = 1;
    else init[0] = init[4] = init[8] = 1;
    if (d.values.size() > 1) {
        const Expr &v = *d.values[1];
        const std::string shape = quat ? "a list of 4 numbers [q0, q1, q2, q3]" : "a 3x3 matrix of numbers [[n11, n12, n13], [...], [...]]";
        std::vector<const Expr *> items;
        if (v.kind == Expr::Kind::List && !quat && v.args.size() == 3) {
            for (const auto &row : v.args) {
                if (row->kind != Expr::Kind::List || row->args.size() != 3) { items.clear(); break; }
                for (const auto &x : row->args) items.push_back(x.get());
            }
        } else if (v.kind == Expr::Kind::List && quat && v.args.size() == 4) {
            for (const auto &x : v.args) items.push_back(x.get());
        }
        if (items.size() != count) throw SourceError(v.pos, "the initial value of orientation " + d.name + " is " + shape);
        for (size_t i = 0; i < count; ++i) init[i] = literal_value(*items[i], "the initial value of " + form.args[i]->text);
        double off = 0;
        if (quat) {
            double n2 = 0;
            for (size_t i = 0; i < 4; ++i) n2 += init[i].to_double() * init[i].to_double();
            off = std::fabs(n2 - 1);
            if (!(off <= kOrientationTolerance))
                throw SourceError(v.pos, "the initial value of orientation " + d.name + " is not a unit quaternion: |q|^2 - 1 = " +
                                             short_number(n2 - 1) + " (at most 1e-12 in magnitude)");
        } else {
            double C[9], det;
            for (size_t i = 0; i < 9; ++i) C[i] = init[i].to_double();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    double e = -(i == j);
                    for (int k = 0; k < 3; ++k) e += C[3 * k + i] * C[3 * k + j];
                    off = std::max(off, std::fabs(e));
                }
            det = C[0] * (C[4] * C[8] - C[5] * C[7]) - C[1] * (C[3] * C[8] - C[5] * C[6]) + C[2] * (C[3] * C[7] - C[4] * C[6]);
            if (!(off <= kOrientationTolerance) || !(det > 0))
                throw SourceError(v.pos, "the initial value of orientation " + d.name + " is not a rotation: " +
                                             (off <= kOrientationTolerance ? std::string("its determinant is -1 (a reflection)")
                                                                           : "C^T C differs from the identity by " + short_number(off) +
                                                                                 " (at most 1e-12)"));
        }
    }
    Orientation o;
    o.name = d.name;
    o.pos = d.name_pos;
    o.quaternion = quat;
    o.first = m.coords.size();
    o.count = count;
    std::vector<ex> states;
    for (size_t i = 0; i < count; ++i) {
        const Expr &a = *form.args[i];
        // direction cosines and quaternion components are pure numbers
        Variable q{a.text, GiNaC::symbol(a.text), init[i], a.pos, "1"};
        Variable qd{a.text + "_dot", GiNaC::symbol(a.text + "_dot"), 0, a.pos, rate_unit("1")};
        scope.declare(a.text, a.pos, "coordinate", q.sym);
        m.coords.push_back(q);
        m.speeds.push_back(qd);
        SharedDeclarations::check_state_count(m.coords.size() + m.speeds.size(), a.pos);
        m.coordinate_rates.push_back(qd.sym);
        m.accelerations.push_back(GiNaC::symbol(a.text + "_ddot"));
        states.push_back(q.sym);
    }
    if (quat) o.R = quaternion_rotation(states[0], states[1], states[2], states[3]);
    else
        for (unsigned i = 0; i < 9; ++i) o.R(i / 3, i % 3) = states[i];
    for (int k = 0; k < 3; ++k) {
        o.w[k] = GiNaC::symbol(d.name + "_w" + std::to_string(k + 1));
        scope.declare(o.w[k].get_name(), d.name_pos, "relative angular velocity", o.w[k]);
    }
    matrix T(4, 4);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) T(i, j) = o.R(i, j);
    T(3, 3) = 1;
    scope.declare(d.name, d.name_pos, "frame", T);
    chains.name_frame(d.name, {chains.orientation(o.R, static_cast<int>(m.orientations.size()))});
    m.orientation_states += count;
    m.orientations.push_back(o);
}

}  // namespace

MechModel build_mech_model(const ModelAst &ast)
{
    MechModel m;
    init_interface(m, ast);
    Scope &scope = m.scope;
    scope.declare("t", {}, "time", m.time);
    ChainBuilder chains(scope);
    std::map<std::string, size_t> coord_index;
    SharedDeclarations shared(m, scope);
    std::vector<std::pair<size_t, const Decl *>> genforce_decls;
    SourcePos gravity_pos, method_pos, kinematic_solve_pos;
    // for the checks of a Kane model once every line is read
    std::vector<SourcePos> coordinate_speed_pos;                  // a coordinate's initial speed, per coordinate
    std::vector<MassDecl> mass_decls;
    std::vector<std::pair<SourcePos, const Expr *>> output_decls;
    std::map<std::string, bool> motion_lets;                      // lets holding velocity() or angular_velocity()
    std::map<std::string, bool> relative_lets;                    // orientations' w, and lets holding them
    std::map<std::string, size_t> speed_index;                    // into m.speed_definitions
    std::vector<Variable> speed_vars;                             // the speed lines' speeds, for no_speeds

    // velocity(X) and angular_velocity(F): placeholders numbered by their target
    scope.set_mechanical_functions([&](const Expr &call) -> ex {
        if (call.args.size() != 1)
            throw SourceError(call.pos, call.text + "() takes one name (of a point, particle, body or frame)");
        const Expr &arg = *call.args[0];
        MotionTarget target{call.text == "angular_velocity", PointRef{}, call.text == "body_velocity"};
        const RigidBody *body = nullptr;
        for (const auto &b : m.bodies)
            if (arg.kind == Expr::Kind::Name && b.name == arg.text) body = &b;
        if (target.angular || target.in_axes) {
            if (!chains.is_frame_expr(arg)) throw SourceError(arg.pos, call.text + "() takes a frame or body");
            target.point = body ? body->com : PointRef{chains.frame(arg), matrix(3, 1)};
        } else {
            target.point = body ? body->com : chains.point(arg);
        }
        m.motion_targets.push_back(target);
        return motion_placeholders(static_cast<int>(m.motion_targets.size() - 1), target.angular);
    });

    for (const Decl &d : ast.decls) {
        const std::string &k = d.keyword;
        if (k != "speed" && k != "constraint" && k != "let") {
            std::vector<ExprPtr> checked = k == "expect" ? std::vector<ExprPtr>{d.rhs} : d.values;
            for (const auto &v : checked)
                if (const Expr *use = v ? motion_use(*v, motion_lets) : nullptr)
                    throw SourceError(use->pos, use->kind == Expr::Kind::Name
                                                    ? "'" + use->text + "' holds velocity() or angular_velocity(), which are only allowed in speed and constraint lines"
                                                    : use->text + "() is only allowed in speed and constraint lines");
        }
        if (k != "speed" && k != "constraint" && k != "let" && k != "expect")
            for (const auto &v : d.values)
                if (const Expr *use = v ? motion_use(*v, relative_lets) : nullptr)
                    throw SourceError(use->pos, "'" + use->text + "' is or holds an orientation's relative angular velocity, "
                                                "which is only allowed in speed, constraint and expect lines");
        if ((k == "speed" || k == "constraint" || k == "kinematic") && m.method != Method::kane) {
            for (const Decl &later : ast.decls)
                if (later.keyword == "method" && later.pos.line > d.pos.line)
                    throw SourceError(later.pos, "the method must be given before the first " + k + " line (line " +
                                                     std::to_string(d.pos.line) + ")");
            throw SourceError(d.pos, "'" + k + "' lines belong to Kane's method: write 'method kane' before them");
        }
        auto build = [&](size_t i) { return scope.build(*d.values[i]); };
        // Positions, frames, masses, inertias, gravity and potentials are functions of q and t:
        // the derivation differentiates them along the motion and takes M free of the speeds.
        auto no_speeds = [&](const ex &v, const Expr &where, const std::string &what) {
            std::vector<ex> speeds;
            for (const auto *list : {&m.speeds, &speed_vars})
                for (const auto &qd : *list) speeds.push_back(qd.sym);
            auto has_speed = [&](const ex &x) { return depends_on_any(x, speeds); };
            if (!has_speed(v)) return;
            const Expr &culprit = first_use(where, scope, has_speed);
            std::string speed;
            for (const auto *list : {&m.speeds, &speed_vars})
                for (const auto &qd : *list)
                    if (speed.empty() && scope.build(culprit).has(qd.sym)) speed = qd.name;
            throw SourceError(start_of(culprit), what + " depends on the speed " + speed +
                                                     ": positions, frames, masses, inertias, gravity and potentials may depend on "
                                                     "the coordinates and t, not on the speeds (forces, torques, genforces, "
                                                     "dissipation and outputs may)");
        };
        auto transform_value = [&](size_t i, const std::string &what) {
            matrix T = need_transform(build(i), *d.values[i], what);
            no_speeds(T, *d.values[i], what);
            return T;
        };
        auto point_value = [&](size_t i, const std::string &what) {
            matrix r = need_point(build(i), *d.values[i], what);
            no_speeds(r, *d.values[i], what);
            return r;
        };
        auto no_speed_scalar = [&](size_t i, const std::string &what) {
            ex v = scalar_value(build(i), d.values[i]->pos, what);
            no_speeds(v, *d.values[i], what);
            return v;
        };
        // values[1] given in the axes of the frame values[2] (inertial axes without one): the
        // vector as written, for the body-axes dynamics, and in inertial axes in *inertial.
        auto vector_in_axes = [&](const Decl &decl, const std::string &what, matrix *inertial) {
            not_a_position(*decl.values[1], chains, scope, "the vector of " + what,
                           "is given by its components: write [x, y, z], followed by the frame A of its axes ('" + decl.keyword +
                               " " + decl.name + " = ..., [x, y, z], A') if they are not inertial");
            FrameVector local{Chain{}, need_vector(build(1), *decl.values[1], what)};
            *inertial = local.v;
            if (decl.values.size() == 3) {
                *inertial = product(rotation_of(transform_value(2, "the frame of " + what)), local.v);
                local.axes = chains.frame(*decl.values[2]);
            }
            return local;
        };
        if (k == "coordinate") {
            expect_count(d, 1, 2, "coordinate q = initial value[, initial speed]");
            Variable q{d.name, GiNaC::symbol(d.name), literal_value(*d.values[0], "the initial value of '" + d.name + "'"), d.name_pos, d.unit};
            GiNaC::numeric v0 = d.values.size() > 1 ? literal_value(*d.values[1], "the initial speed of '" + d.name + "'") : 0;
            Variable qd{d.name + "_dot", GiNaC::symbol(d.name + "_dot"), v0, d.name_pos, rate_unit(d.unit)};
            scope.declare(d.name, d.name_pos, "coordinate", q.sym);
            scope.declare(qd.name, d.name_pos, "speed", qd.sym);
            GiNaC::symbol acc(d.name + "_ddot");
            scope.declare_derivatives(d.name, qd.sym, acc);
            coord_index[d.name] = m.coords.size();
            coordinate_speed_pos.push_back(d.values.size() > 1 ? start_of(*d.values[1]) : SourcePos{});
            m.coords.push_back(q);
            m.speeds.push_back(qd);
            SharedDeclarations::check_state_count(m.coords.size() + m.speeds.size(), d.name_pos);
            m.coordinate_rates.push_back(qd.sym);
            m.accelerations.push_back(acc);
        } else if (SharedDeclarations::is_shared(k)) {
            static const std::map<std::string, std::string> form = {{"parameter", "parameter name = value"},
                                                                    {"input", "input name = value"},
                                                                    {"constant", "constant name = value"},
                                                                    {"let", "let name = expression"},
                                                                    {"output", "output name = expression"}};
            expect_count(d, 1, 1, form.at(k));
            shared.declare(d);
            if (k == "let" && motion_use(*d.value, motion_lets)) motion_lets[d.name] = true;
            if (k == "let" && motion_use(*d.value, relative_lets)) relative_lets[d.name] = true;
            if (k == "output") output_decls.push_back({d.pos, d.value.get()});
        } else if (k == "orientation") {
            declare_orientation(m, d, scope, chains);
            for (const auto &w : m.orientations.back().w) relative_lets[w.get_name()] = true;
        } else if (k == "frame") {
            expect_count(d, 1, 1, "frame F = transform");
            matrix T = transform_value(0, "frame " + d.name);
            Chain c = chains.frame(*d.value);
            scope.declare(d.name, d.name_pos, k, T);
            chains.name_frame(d.name, c);
            m.frames.push_back({d.name, rotation_of(T), origin_of(T), c});
        } else if (k == "point") {
            expect_count(d, 1, 1, "point P = position (a 3-vector, F * [x, y, z], or a frame for its origin)");
            matrix r = point_value(0, "point " + d.name);
            PointRef at = chains.point(*d.value);
            chains.name_point(d.name, at);
            scope.declare(d.name, d.name_pos, k, r);
            m.points.push_back({d.name, r, at});
        } else if (k == "particle") {
            expect_count(d, 2, 2, "particle name = point, mass");
            matrix r = point_value(0, "the position of particle " + d.name);
            ex mass = no_speed_scalar(1, "the mass of particle " + d.name);
            PointRef at = chains.point(*d.values[0]);
            scope.declare(d.name, d.name_pos, k, r);
            chains.name_point(d.name, at);
            m.particles.push_back({d.name, mass, r, at});
            mass_decls.push_back({d.pos, "particle " + d.name, mass, matrix(3, 3)});
            m.points.push_back({d.name, r, at});
        } else if (k == "body") {
            expect_count(d, 4, 6, "body name = frame, mass, centre of mass in the frame [x, y, z], inertia[, frame of its axes[, point it is about]]");
            matrix T = transform_value(0, "the frame of body " + d.name);
            ex mass = no_speed_scalar(1, "the mass of body " + d.name);
            not_a_position(*d.values[2], chains, scope, "the centre of mass of body " + d.name,
                           "is given by its coordinates in the body's frame: write the vector [x, y, z] alone");
            matrix c = need_vector(build(2), *d.values[2], "the centre of mass of body " + d.name);
            no_speeds(c, *d.values[2], "the centre of mass of body " + d.name);
            matrix I = need_inertia(build(3), *d.values[3], d.name);
            no_speeds(I, *d.values[3], "the inertia of body " + d.name);
            PointRef com{chains.frame(*d.values[0]), c};
            if (d.values.size() >= 5) {
                // I is given in the axes of frame A (and about point P): the parallel-axis
                // theorem moves it to the centre of mass, then A's axes turn into the body's
                transform_value(4, "the frame of the axes of the inertia of body " + d.name);
                Chain axes = chains.frame(*d.values[4]);
                if (d.values.size() == 6) {
                    point_value(5, "the point the inertia of body " + d.name + " is about");
                    matrix r = difference(position_in(axes, com), position_in(axes, chains.point(*d.values[5])));
                    ex rr = dot3(r, r);
                    for (unsigned i = 0; i < 3; ++i)
                        for (unsigned j = 0; j < 3; ++j) I(i, j) -= mass * ((i == j ? rr : ex(0)) - r(i, 0) * r(j, 0));
                }
                matrix to_body(3, 3);  // A's axes to the body's: column k is A's k-th unit vector
                for (unsigned k = 0; k < 3; ++k) {
                    matrix e(3, 1);
                    e(k, 0) = 1;
                    matrix col = in_axes_of(com.chain, FrameVector{axes, e});
                    for (unsigned i = 0; i < 3; ++i) to_body(i, k) = col(i, 0);
                }
                I = product(product(to_body, I), to_body.transpose());
            }
            matrix R = rotation_of(T);
            matrix r_com = sum(product(R, c), origin_of(T));
            scope.declare(d.name, d.name_pos, k, T);
            chains.name_frame(d.name, com.chain);
            m.bodies.push_back({d.name, mass, R, r_com, I, com});
            mass_decls.push_back({d.pos, "body " + d.name, mass, I});
            m.points.push_back({d.name, r_com, com});
        } else if (k == "force") {
            expect_count(d, 2, 3, "force name = point, vector[, frame whose axes the vector is given in]");
            matrix at = point_value(0, "the point of force " + d.name);
            matrix F;
            FrameVector local = vector_in_axes(d, "force " + d.name, &F);
            scope.declare(d.name, d.name_pos, k, F);
            m.forces.push_back({d.name, at, F, chains.point(*d.values[0]), local});
        } else if (k == "torque") {
            expect_count(d, 2, 3, "torque name = frame of the body, vector[, frame whose axes the vector is given in]");
            matrix T = transform_value(0, "the body frame of torque " + d.name);
            matrix tau;
            FrameVector local = vector_in_axes(d, "torque " + d.name, &tau);
            scope.declare(d.name, d.name_pos, k, tau);
            m.torques.push_back({d.name, rotation_of(T), tau, chains.frame(*d.values[0]), local});
        } else if (k == "potential") {
            expect_count(d, 1, 1, "potential name = expression");
            m.potentials.push_back(no_speed_scalar(0, "potential " + d.name));
            scope.declare(d.name, d.name_pos, k, m.potentials.back());
        } else if (k == "dissipation") {
            expect_count(d, 1, 1, "dissipation name = Rayleigh function of der(q)");
            m.dissipations.push_back(scalar_value(build(0), d.value->pos, "dissipation " + d.name));
            scope.declare(d.name, d.name_pos, k, m.dissipations.back());
        } else if (k == "genforce") {
            expect_count(d, 2, 2, "genforce name = coordinate, expression");
            const Expr &q = *d.values[0];
            if (q.kind != Expr::Kind::Name || !coord_index.count(q.text))
                throw SourceError(q.pos, "genforce " + d.name + ": the first value must be a coordinate");
            genforce_decls.push_back({coord_index[q.text], &d});
            ex Q = scalar_value(build(1), d.values[1]->pos, "genforce " + d.name);
            scope.declare(d.name, d.name_pos, k, Q);
        } else if (k == "gravity") {
            if (gravity_pos.line) throw SourceError(d.pos, "gravity is given twice (first on line " + std::to_string(gravity_pos.line) + ")");
            gravity_pos = d.pos;
            m.gravity = need_vector(build(0), *d.value, "gravity");
            // U = -m g.r is gravity's potential only for a field uniform in space
            for (const auto &q : m.coords)
                if (m.gravity.has(q.sym))
                    throw SourceError(start_of(first_use(*d.value, scope, [&](const ex &x) { return x.has(q.sym); })),
                                      "gravity must not depend on the coordinates (it is uniform in space; write a field "
                                      "that varies with position as a potential or a force)");
            no_speeds(m.gravity, *d.value, "gravity");
        } else if (k == "base_angular_velocity" || k == "base_acceleration") {
            const bool angular = k == "base_angular_velocity";
            SourcePos &pos = angular ? m.base_w_pos : m.base_a_pos;
            if (pos.line) throw SourceError(d.pos, k + " is given twice (first on line " + std::to_string(pos.line) + ")");
            pos = d.pos;
            matrix v = need_vector(build(0), *d.value, k);
            // the base's motion is given, not solved for: a function of t, parameters and inputs
            for (const auto *list : {&m.coords, &m.speeds, &speed_vars})
                for (const auto &q : *list)
                    if (v.has(q.sym))
                        throw SourceError(start_of(first_use(*d.value, scope, [&](const ex &x) { return x.has(q.sym); })),
                                          k + " depends on the " + (list == &m.coords ? "coordinate " : "speed ") + q.name +
                                              ": the base's motion is given (in t, parameters, inputs and constants), not a degree of freedom");
            (angular ? m.base_w : m.base_a) = v;
        } else if (k == "expect") {
            scope.allow_accelerations(true);  // eom(q) expects are written with der(der(q))
            m.expects.push_back({d.pos, d.value, scope.build(*d.rhs), ""});
            scope.allow_accelerations(false);
        } else if (k == "method") {
            if (method_pos.line)
                throw SourceError(d.pos, "method is given twice (first on line " + std::to_string(method_pos.line) + ")");
            if (d.name != "kane" && d.name != "lagrange")
                throw SourceError(d.name_pos, "unknown method '" + d.name + "' (known: lagrange, kane)");
            method_pos = d.pos;
            m.method = d.name == "kane" ? Method::kane : Method::lagrange;
        } else if (k == "speed") {
            const size_t n = d.names.size();
            const std::string form = n == 1 ? "speed u = expression[, initial value]"
                                            : "speed [u1, ...] = vector of " + std::to_string(n) + "[, [initial values]]";
            expect_count(d, 1, 2, form);
            ex v = build(0);
            if (n == 1) scalar_value(v, d.value->pos, "speed " + d.name);
            else if (!is_matrix(v, static_cast<unsigned>(n), 1))
                throw SourceError(start_of(*d.value), "speed [" + d.name + ", ...] names " + std::to_string(n) +
                                                          " speeds: its value must be a vector of " + std::to_string(n) +
                                                          ", not a " + shape_name(v));
            auto has_speed = [&](const ex &x) {
                for (const auto &u : speed_vars)
                    if (x.has(u.sym)) return true;
                return false;
            };
            if (has_speed(v))
                throw SourceError(start_of(first_use(*d.value, scope, has_speed)),
                                  "a speed is defined in the coordinate rates (der(q) or q_dot), not in other speeds");
            const Expr *initial = d.values.size() > 1 ? d.values[1].get() : nullptr;
            if (initial && n > 1 && (initial->kind != Expr::Kind::List || initial->args.size() != n))
                throw SourceError(initial->pos, "the initial values of " + std::to_string(n) + " speeds are a list of " +
                                                    std::to_string(n) + " numbers [a, b, ...]");
            // exactly angular_velocity(F) or body_velocity(F): the speeds are F's motion (kane.h)
            if (n == 3 && d.value->kind == Expr::Kind::Call && (d.value->text == "angular_velocity" || d.value->text == "body_velocity"))
                m.motion_speeds.push_back({m.motion_targets.size() - 1, m.speed_definitions.size()});
            for (size_t i = 0; i < n; ++i) {
                SpeedDefinition def;
                const Expr *init = initial ? (n > 1 ? initial->args[i].get() : initial) : nullptr;
                def.var = {d.names[i], GiNaC::symbol(d.names[i]),
                           init ? literal_value(*init, "the initial value of speed '" + d.names[i] + "'") : GiNaC::numeric(0),
                           d.name_positions[i], d.unit};
                def.value = n == 1 ? v : ex_to<matrix>(v)(static_cast<unsigned>(i), 0);
                def.line = d.pos;
                bool listed = n > 1 && d.value->kind == Expr::Kind::List && d.value->args.size() == n;
                def.value_pos = start_of(listed ? *d.value->args[i] : *d.value);
                if (init) def.initial_pos = init->pos;
                scope.declare(d.names[i], d.name_positions[i], "speed", def.var.sym);
                scope.declare_speed_derivative(d.names[i], GiNaC::symbol(d.names[i] + "_dot"));
                speed_index[d.names[i]] = m.speed_definitions.size();
                speed_vars.push_back(def.var);
                m.speed_definitions.push_back(def);
            }
        } else if (k == "constraint") {
            expect_count(d, 2, 2, "constraint name = expression (= 0), dependent speed");
            ex v = scalar_value(build(0), d.value->pos, "constraint " + d.name);
            const Expr &dep = *d.values[1];
            if (dep.kind != Expr::Kind::Name || !speed_index.count(dep.text))
                throw SourceError(dep.pos, "constraint " + d.name + ": the second value must be a speed of a speed line (the dependent speed)");
            size_t u = speed_index[dep.text];
            for (const auto &c : m.constraints)
                if (c.dependent == u)
                    throw SourceError(dep.pos, "speed '" + dep.text + "' is already the dependent speed of constraint " + c.name +
                                                   " (line " + std::to_string(c.line.line) + ")");
            SpeedDefinition &def = m.speed_definitions[u];
            if (def.initial_pos.line)
                throw SourceError(def.initial_pos, "speed '" + dep.text + "' is the dependent speed of constraint " + d.name +
                                                       ": it follows from the other speeds and takes no initial value");
            def.dependent = true;
            scope.declare(d.name, d.name_pos, k, v);
            m.constraints.push_back({d.name, d.pos, start_of(*d.value), v, u});
        } else if (k == "kinematic") {
            expect_count(d, 1, 1, "kinematic q = der(q) in the coordinates, speeds and t");
            if (!coord_index.count(d.name)) throw SourceError(d.name_pos, "kinematic: '" + d.name + "' is not a coordinate");
            size_t q = coord_index[d.name];
            for (const auto &line : m.kinematic_lines)
                if (line.coord == q)
                    throw SourceError(d.name_pos, "kinematic " + d.name + " is given twice (first on line " +
                                                      std::to_string(line.line.line) + ")");
            ex v = scalar_value(build(0), d.value->pos, "kinematic " + d.name);
            for (size_t j = 0; j < m.coordinate_rates.size(); ++j)
                if (v.has(m.coordinate_rates[j]) && !m.speed_definitions.empty())
                    throw SourceError(start_of(first_use(*d.value, scope, [&](const ex &x) { return x.has(m.coordinate_rates[j]); })),
                                      "a kinematic line gives der(" + d.name + ") in the coordinates, the speeds and t, not in the coordinate rates");
            m.kinematic_lines.push_back({d.pos, start_of(*d.value), q, v});
        } else if (k == "cyclic") {
            declare_cyclic(m, d, coord_index, scope, coordinate_speed_pos);
        } else if (k == "kinematic_solve") {
            if (kinematic_solve_pos.line)
                throw SourceError(d.pos, "kinematic_solve is given twice (first on line " + std::to_string(kinematic_solve_pos.line) + ")");
            if (d.name != "auto" && d.name != "numeric")
                throw SourceError(d.name_pos, "unknown kinematic_solve '" + d.name + "' (known: auto, numeric)");
            if (m.method != Method::kane)
                throw SourceError(d.pos, "kinematic_solve belongs to Kane's method: write 'method kane' before it");
            kinematic_solve_pos = d.pos;
            m.kinematic_solve = d.name == "numeric" ? KinematicSolve::numeric : KinematicSolve::automatic;
        } else if (k == "option") {
            if (d.name != "explicit") throw SourceError(d.name_pos, "unknown option '" + d.name + "' (known: explicit)");
            m.explicit_form = true;
        } else if (k == "operating_point") {  // resolve_operating_point, once the states are known
        } else if (k == "state" || k == "der") {
            throw SourceError(d.pos, "'" + k + "' is not allowed in a mechanical model: its states are the coordinates and their speeds");
        } else {
            throw SourceError(d.pos, "'" + k + "' is not allowed in a mechanical model");
        }
    }
    if (m.base_a_pos.line) no_changing_mass_on_accelerating_base(m, mass_decls);
    m.genforces.assign(m.coords.size(), ex(0));
    for (const auto &g : genforce_decls) m.genforces[g.first] += scope.build(*g.second->values[1]);
    if (m.explicit_form && m.coords.size() > 3)
        throw SourceError(m.pos, "option explicit inverts the mass matrix symbolically: allowed up to 3 coordinates, this model has " + std::to_string(m.coords.size()));
    if (m.particles.empty() && m.bodies.empty())
        throw SourceError(m.pos, "mechanical model '" + m.name + "' has no particle or body: it has no mass");
    no_massless_coordinate(m);
    scope.set_mechanical_functions(nullptr);  // the hook refers to this function's locals
    if (!m.orientations.empty() && m.method != Method::kane)
        throw SourceError(m.orientations[0].pos, "orientation " + m.orientations[0].name +
                                                     ": orientation states need Kane's method (write 'method kane' and speed lines)");
    if (!m.orientations.empty() && m.speed_definitions.empty())
        throw SourceError(m.orientations[0].pos, "orientation " + m.orientations[0].name +
                                                     ": a model with orientation states declares its generalized speeds with speed lines");
    if (m.method == Method::kane && !m.cyclic.empty())
        throw SourceError(m.cyclic[0].line, "cyclic coordinates are eliminated from Lagrange's equations (Routh's method): "
                                            "not available with method kane");
    if (m.method == Method::kane) check_kane_model(m, coordinate_speed_pos, mass_decls, output_decls, scope);
    m.states = m.coords;
    m.states.insert(m.states.end(), m.speeds.begin(), m.speeds.end());
    m.nq = static_cast<int>(m.coords.size());
    no_cyclic_in_operating_point(m, ast);
    m.operating_point = resolve_operating_point(ast, m, scope);
    return m;
}

namespace {

// The first particle or body whose mass or inertia changes with the coordinates or t, or null.
const MassDecl *first_changing_mass(const MechModel &m, const std::vector<MassDecl> &masses)
{
    std::vector<ex> coordinates_and_time{m.time};
    for (const auto &q : m.coords) coordinates_and_time.push_back(q.sym);
    Dependence changing_with(coordinates_and_time);
    auto changes = [&](const ex &e) { return changing_with.in(e); };
    for (const MassDecl &md : masses) {
        bool changing = changes(md.mass);
        for (unsigned k = 0; k < 9; ++k) changing = changing || changes(md.inertia(k / 3, k % 3));
        if (changing) return &md;
    }
    return nullptr;
}

// In Lagrange's method without cyclic coordinates M = sum of J^T m J over the particles and
// bodies, J the Jacobian of a position or orientation in q: a coordinate that no particle or body
// of nonzero mass or inertia depends on has a zero column of M at every state, and the emitted
// rhs could only return EOM_ERR_SINGULAR_MASS. A mass or inertia given as a parameter may be
// nonzero at run time and counts as mass. (With Kane's speeds, u may map to fewer q rates, and
// the Routh reduction regroups the coordinates: not checked there.)
void no_massless_coordinate(const MechModel &m)
{
    if (m.method != Method::lagrange || !m.cyclic.empty()) return;
    for (const Variable &q : m.coords) {
        Dependence on_q({q.sym});
        bool moved = false;
        for (const Particle &p : m.particles) moved = moved || (!p.mass.is_zero() && on_q.in(p.r));
        for (const RigidBody &b : m.bodies)
            moved = moved || ((!b.mass.is_zero() || !b.inertia.is_zero_matrix()) && (on_q.in(b.R) || on_q.in(b.r_com)));
        if (!moved)
            throw SourceError(q.pos, "coordinate " + q.name + " moves no mass: no particle or body of nonzero mass or inertia depends on it, "
                                     "so its column of the mass matrix is zero and the mass matrix is singular at every state");
    }
}

// Lagrange's terms of a changing mass (changing_mass_forcing, kinematics.h) are those of
// d/dt(m v) with v the velocity relative to the base origin; relative to inertial space they
// would hold the origin's velocity, which base_acceleration does not give.
void no_changing_mass_on_accelerating_base(const MechModel &m, const std::vector<MassDecl> &masses)
{
    bool accelerating = false;
    for (unsigned k = 0; k < 3; ++k) accelerating = accelerating || !m.base_a(k, 0).is_zero();
    if (!accelerating) return;
    if (const MassDecl *md = first_changing_mass(m, masses))
        throw SourceError(m.base_a_pos, "base_acceleration with a changing mass: the mass or inertia of " + md->what + " (line " +
                                            std::to_string(md->pos.line) + ") changes with the coordinates or t, and "
                                            "d(m v)/dt then depends on the base origin's velocity, which base_acceleration does not give");
}

// What a Kane model needs beyond a Lagrange one, checked once every line is read (the method
// may come after the coordinates and bodies); with speed lines, its speeds become the states.
void check_kane_model(MechModel &m, const std::vector<SourcePos> &coordinate_speed_pos, const std::vector<MassDecl> &masses,
                      const std::vector<std::pair<SourcePos, const Expr *>> &outputs, const Scope &scope)
{
    if (const MassDecl *md = first_changing_mass(m, masses))
        throw SourceError(md->pos, "method kane needs constant masses and inertias; the mass or inertia of " +
                                       md->what + " changes with the coordinates or t (Kane's "
                                                 "inertia force -m a is not Lagrange's d(m v)/dt for it: use method lagrange)");
    if (m.speed_definitions.empty()) return;
    for (size_t i = 0; i < coordinate_speed_pos.size(); ++i)
        if (coordinate_speed_pos[i].line)
            throw SourceError(coordinate_speed_pos[i], "in a Kane model with speed lines, initial speeds go on the speed lines");
    const size_t dof = m.coords.size() - m.orientation_states + 3 * m.orientations.size();
    if (m.speed_definitions.size() != dof)
        throw SourceError(m.speed_definitions[0].line, std::string("a Kane model with speed lines declares one speed per coordinate") +
                                                           (m.orientations.empty() ? "" : " and three per orientation") + " (" +
                                                           std::to_string(dof) + "), this one " +
                                                           std::to_string(m.speed_definitions.size()));
    auto has_rate = [&](const ex &x) {
        for (const auto &qd : m.coordinate_rates)
            if (x.has(qd)) return true;
        return false;
    };
    auto has_dependent = [&](const ex &x) {
        for (const auto &def : m.speed_definitions)
            if (def.dependent && x.has(def.var.sym)) return true;
        return false;
    };
    for (size_t i = 0; i < outputs.size(); ++i) {
        if (has_rate(m.outputs[i].value))
            throw SourceError(start_of(first_use(*outputs[i].second, scope, has_rate)),
                              "in a Kane model with speed lines, outputs are written in the speeds, not in the coordinate rates");
        if (has_dependent(m.outputs[i].value))
            throw SourceError(start_of(first_use(*outputs[i].second, scope, has_dependent)),
                              "outputs are written in the independent speeds: this is a dependent speed (write its constraint's value)");
    }
    m.speeds.clear();
    m.accelerations.clear();
    for (const auto &def : m.speed_definitions) {
        if (def.dependent) continue;
        m.speeds.push_back(def.var);
        m.accelerations.push_back(GiNaC::ex_to<GiNaC::symbol>(scope.speed_derivative(def.var.name)));
    }
}

}  // namespace

}  // namespace eomgen
