// test_textbook.cpp - every mechanical model of a model file, as emitted and compiled, against the
// textbook derivation of its equations (textbook_lagrange.h).
//
//   mech_textbook FILE.def
//
// The program is linked with the C that eomgen emitted from FILE.def and with that run's registry
// (eom_all_models). For each mechanical model of the file it takes the parsed model (the model
// stage's output, gen/model/mech_model.h), derives M and f by differentiating T, and at random states,
// inputs, parameters and times compares with the compiled code:
//   rhs     the emitted rhs's accelerations qdd put into the textbook equations: the residual
//           M qdd - f in long double (expression_tape.h), row by row, against the size of the
//           row's terms;
//   M, f    the emitted mass_forcing against the textbook M = d2T/dqdot2 and f;
//   T, U    the emitted energy against the textbook T and U;
// and the emitted first half of xdot against the speeds (exactly).
//
// Kane models whose speeds are not the coordinate rates (speed lines) are checked through their
// kinematic differential equations: the textbook derivation runs on the model with the rates as
// its speeds (a speed written in a force, torque, genforce or dissipation is replaced by its
// definition in the rates), the point is x = [q; u] with qdot from the emitted kinematic(), and the
// accelerations are qdd = Kq qdot + Ku udot + Kt (Kq, Ku the emitted jac_x's rows of qdot, Kt a
// sixth-order central difference in t, some 1e-13 of qdd). Without motion constraints every row
// of the textbook residual M qdd - f must vanish; with them (the speeds then leave some
// directions out), its projection on the admissible directions, Ku^T (M qdd - f), which is
// d'Alembert's principle, weighed against Ku^T's magnitudes times the rows' scales. M and f are
// not compared there (Kane's M is in the speeds); T, U and the first half of xdot (against
// kinematic()) are.
//
// The norm. A correct rhs computes M and f in double and solves M qdd = f by Cholesky; its result
// satisfies the textbook equations up to rounding: with M = R^T R, Cholesky's backward error is
// |dM_ij| <= c n eps (|R|^T |R|)_ij <= c n eps sqrt(M_ii M_jj) (Cauchy-Schwarz), and f's own
// rounding is a few eps times the sum of the magnitudes of its terms. So row i of the residual is
// weighed against
//   S_i = sum_j sqrt(M_ii M_jj) |qdd_j| + sum over the terms of f_i of |term|
// and must be at most 1e-11 S_i (some 45000 eps: room for the operation counts of the emitted
// functions, none for a wrong term). An `option explicit` rhs, qdd from a symbolic inverse, is
// held to the same bound. A row's own scale, not the largest row's, so a light link's
// error does not hide under a heavy one's terms. The residual does not grow with M's condition
// number, as an error in qdd would. M_ij is weighed against sqrt(M_ii M_jj), f_i against the sum
// of its terms' magnitudes, T against T, U against the sum of its terms' magnitudes. The
// textbook side's own rounding, in long double, is some 1e-19 of the same scales (more where its
// expressions cancel, but not by the eight orders that would reach the tolerance).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "expression_tape.h"
#include "mechanics/kane.h"
#include "model/mech_model.h"
#include "lang/parser.h"
#include "textbook_lagrange.h"
#include "textbook_point.h"

extern "C" {
#include "eom_model.h"
}

using namespace eomgen;
using GiNaC::ex;

namespace {

const double kTolerance = 1e-11;
const int kPoints = 16;
const int kMaxDraws = 200;  // draws per model, for states where the emitted rhs refuses (singular M)

const eom_model *find_descriptor(const std::string &name)
{
    for (int i = 0; i < eom_all_models_count; ++i)
        if (name == eom_all_models[i]->name) return eom_all_models[i];
    return nullptr;
}

// The worst ratio |error| / scale seen by one check, and where.
struct Worst {
    explicit Worst(const char *w) : what(w) {}
    const char *what;
    double ratio = 0;
    std::string where;
    void see(long double error, long double scale, const std::string &at)
    {
        double r = static_cast<double>(scale > 0 ? std::fabs(error) / scale : (error == 0 ? 0 : INFINITY));
        if (!(r <= ratio)) ratio = r, where = at;  // NaN is worst
    }
    bool ok() const { return ratio <= kTolerance; }
};

struct Names {
    const char *kind;
    const char *const *emitted;
    int count;
    const std::vector<Variable> &model;
};

bool speeds_are_rates(const MechModel &m) { return m.speed_definitions.empty(); }

// The emitted interface lists the model's names in the model's order.
std::string interface_mismatch(const MechModel &m, const eom_model &d)
{
    const int nq = static_cast<int>(m.coords.size()), ns = static_cast<int>(m.speeds.size());
    if (d.ncoords != nq || d.nspeeds != ns || d.nx != nq + ns || d.nq != (speeds_are_rates(m) ? nq : 0))
        return "nq " + std::to_string(d.nq) + ", ncoords " + std::to_string(d.ncoords) + ", nx " + std::to_string(d.nx);
    for (const Names &n : {Names{"state", d.state_names, d.nx, m.states}, Names{"input", d.input_names, d.nu, m.inputs},
                           Names{"parameter", d.param_names, d.np, m.params}}) {
        if (n.count != static_cast<int>(n.model.size())) return std::string(n.kind) + " count " + std::to_string(n.count);
        for (int i = 0; i < n.count; ++i)
            if (n.model[static_cast<size_t>(i)].name != n.emitted[i]) return std::string(n.kind) + " " + n.emitted[i];
    }
    if (!d.rhs || !d.mass_forcing || !d.energy || !d.kinematic || !d.jac_x) return "rhs, jac_x, mass_forcing, energy or kinematic missing";
    return "";
}

// The model as Lagrange's method sees it: its speeds the coordinate rates, one acceleration per
// coordinate, and every speed that a force, torque, genforce or dissipation names replaced by its
// definition in the rates.
MechModel with_rates_as_speeds(const MechModel &m)
{
    if (speeds_are_rates(m)) return m;
    MechModel v = m;
    ModelKinematics k(m);
    const SpeedKinematics sk = speed_kinematics(m, k);
    GiNaC::exmap to_rates;
    for (size_t r = 0; r < m.speed_definitions.size(); ++r) to_rates[m.speed_definitions[r].var.sym] = sk.definitions[r];
    v.speeds.clear();
    v.accelerations.clear();
    for (size_t i = 0; i < m.coords.size(); ++i) {
        v.speeds.push_back({m.coords[i].name + "_dot", GiNaC::ex_to<GiNaC::symbol>(m.coordinate_rates[i]), 0, m.coords[i].pos, ""});
        v.accelerations.push_back(GiNaC::symbol(m.coords[i].name + "_ddot"));
    }
    v.speed_definitions.clear();
    v.constraints.clear();
    v.kinematic_lines.clear();
    v.method = Method::lagrange;
    auto in_rates = [&](GiNaC::matrix &A) { A = GiNaC::ex_to<GiNaC::matrix>(A.subs(to_rates)); };
    for (auto &F : v.forces) in_rates(F.F), in_rates(F.local.v);
    for (auto &T : v.torques) in_rates(T.tau), in_rates(T.local.v);
    for (auto &Q : v.genforces) Q = Q.subs(to_rates);
    for (auto &D : v.dissipations) D = D.subs(to_rates);
    return v;
}

// qdot and qdd of a Kane model with speed lines at x = [q; u]: qdot = kinematic(x), qdd = Kq qdot +
// Ku udot + Kt; Ku (ncoords x nspeeds, row-major) for the projection. False if refused.
bool mapped_motion(const eom_model &d, double t, const double *x, const double *u, const double *p, const double *udot,
                   std::vector<double> &qdot, std::vector<double> &qdd, std::vector<double> &Ku)
{
    const int nq = d.ncoords, nx = d.nx, ns = d.nspeeds;
    static const double weight[6] = {-1, 9, -45, 45, -9, 1}, offset[6] = {-3, -2, -1, 1, 2, 3};
    const double h = 1e-3;
    std::vector<double> J(static_cast<size_t>(nx * nx)), v(static_cast<size_t>(nq));
    qdot.assign(static_cast<size_t>(nq), 0);
    qdd.assign(static_cast<size_t>(nq), 0);
    Ku.assign(static_cast<size_t>(nq * ns), 0);
    if (d.kinematic(t, x, u, p, qdot.data()) != EOM_OK || d.jac_x(t, x, u, p, J.data()) != EOM_OK) return false;
    for (int k = 0; k < 6; ++k) {
        if (d.kinematic(t + offset[k] * h, x, u, p, v.data()) != EOM_OK) return false;
        for (int i = 0; i < nq; ++i) qdd[static_cast<size_t>(i)] += weight[k] * v[static_cast<size_t>(i)] / (60 * h);
    }
    for (int i = 0; i < nq; ++i) {
        for (int j = 0; j < nq; ++j) qdd[static_cast<size_t>(i)] += J[static_cast<size_t>(i * nx + j)] * qdot[static_cast<size_t>(j)];
        for (int j = 0; j < ns; ++j) {
            const double kij = J[static_cast<size_t>(i * nx + nq + j)];
            Ku[static_cast<size_t>(i * ns + j)] = kij;
            qdd[static_cast<size_t>(i)] += kij * udot[j];
        }
    }
    return true;
}

// One model: returns whether every check held, and prints one line (more on failure).
bool check_model(const MechModel &model, const eom_model &d, Random &rnd)
{
    const size_t n = model.coords.size(), ns = model.speeds.size(), nx = n + ns;
    const std::string mismatch = interface_mismatch(model, d);
    if (!mismatch.empty()) {
        std::printf("FAIL %s: the emitted interface differs from the model (%s)\n", model.name.c_str(), mismatch.c_str());
        return false;
    }
    const bool rates = speeds_are_rates(model), constrained = !model.constraints.empty();
    const MechModel m = with_rates_as_speeds(model);
    const TextbookEquations eq = textbook_lagrange(m);
    ExpressionTape tape(point_symbols(m));
    std::vector<size_t> M_slot, U_slots;
    std::vector<std::vector<size_t>> f_slots(n);
    for (const ex &e : eq.M) M_slot.push_back(tape.add(e));
    for (size_t i = 0; i < n; ++i)
        for (const ex &term : eq.forcing[i]) f_slots[i].push_back(tape.add(term));
    const size_t T_slot = tape.add(eq.kinetic);
    for (const ex &term : eq.potential) U_slots.push_back(tape.add(term));
    // the sum of a list of slots' values, and the sum of their magnitudes
    auto sum = [&](const std::vector<size_t> &slots, long double *size) {
        long double v = 0;
        *size = 0;
        for (size_t k : slots) v += tape[k], *size += std::fabs(tape[k]);
        return v;
    };

    Worst rhs("rhs"), mass("M"), forcing("f"), kinetic("T"), potential("U"), speeds("xdot = qdot");
    std::vector<double> params(d.params_size / sizeof(double) + 1);
    std::vector<double> x(nx), u(m.inputs.size() + 1), xdot(nx), M(ns * ns), f(ns), qdot, qdd, Ku;
    int points = 0, refused = 0;
    for (int draw = 0; draw < kMaxDraws && points < kPoints; ++draw) {
        ModelPoint pt = draw_point(m, rnd);
        std::copy(pt.q.begin(), pt.q.end(), x.begin());
        if (rates) {
            std::copy(pt.qd.begin(), pt.qd.end(), x.begin() + static_cast<long>(n));
        } else {  // the Kane model's own speeds; its qdot becomes the point's
            for (size_t i = 0; i < ns; ++i) x[n + i] = rnd.uniform(-2, 2);
        }
        std::copy(pt.u.begin(), pt.u.end(), u.begin());
        d.default_params(params.data());
        for (size_t i = 0; i < m.params.size(); ++i)
            std::memcpy(reinterpret_cast<char *>(params.data()) + d.param_offsets[i], &pt.p[i], sizeof(double));
        const double t = pt.t;
        if (d.rhs(t, x.data(), u.data(), params.data(), xdot.data()) != EOM_OK) {
            ++refused;
            continue;
        }
        if (rates) {
            qdot.assign(x.begin() + static_cast<long>(n), x.end());
            qdd.assign(xdot.begin() + static_cast<long>(n), xdot.end());
        } else {
            if (!mapped_motion(d, t, x.data(), u.data(), params.data(), xdot.data() + n, qdot, qdd, Ku)) {
                ++refused;
                continue;
            }
            pt.qd = qdot;
        }
        ++points;
        const std::string where = describe(m, pt) + (rates ? "" : " (qdot from the speeds)");
        for (size_t i = 0; i < n; ++i) speeds.see(xdot[i] - qdot[i], std::fabs(qdot[i]), where);
        tape.evaluate(point_values(m, pt, qdd));
        if (rates && d.mass_forcing(t, x.data(), u.data(), params.data(), M.data(), f.data()) != EOM_OK)
            mass.see(INFINITY, 1, where + " (mass_forcing refused)");
        std::vector<long double> residual(n), scale(n);
        for (size_t i = 0; i < n; ++i) {
            const std::string row = where + " row " + m.coords[i].name;
            long double f_size = 0;
            const long double fi = sum(f_slots[i], &f_size);
            long double r = -fi, s = f_size;
            for (size_t j = 0; j < n; ++j) {
                const long double Mij = tape[M_slot[i * n + j]];
                const long double root = std::sqrt(std::fabs(tape[M_slot[i * n + i]] * tape[M_slot[j * n + j]]));
                r += Mij * qdd[j];
                s += root * std::fabs(qdd[j]);
                if (rates) mass.see(M[i * n + j] - Mij, root, where);
            }
            residual[i] = r, scale[i] = s;
            if (!constrained) rhs.see(r, s, row);
            if (rates) forcing.see(f[i] - fi, f_size, row);
        }
        for (size_t k = 0; constrained && k < ns; ++k) {  // d'Alembert: Ku^T (M qdd - f) = 0
            long double r = 0, s = 0;
            for (size_t i = 0; i < n; ++i) {
                r += Ku[i * ns + k] * residual[i];
                s += std::fabs(Ku[i * ns + k]) * scale[i];
            }
            rhs.see(r, s, where + " direction " + model.speeds[k].name);
        }
        double T = 0, U = 0;
        if (d.energy(t, x.data(), u.data(), params.data(), &T, &U) != EOM_OK) T = U = NAN;
        kinetic.see(T - tape[T_slot], std::fabs(tape[T_slot]), where);
        long double U_size = 0;
        const long double Ut = sum(U_slots, &U_size);
        potential.see(U - Ut, U_size, where);
    }
    bool ok = points == kPoints;
    std::printf("%s: %zu coordinates, %zu speeds%s, %d points (%d refused by the rhs), worst error/scale:", m.name.c_str(), n, ns,
                rates ? "" : (constrained ? " (Kane, constrained: projected residual)" : " (Kane: through the kinematic equations)"),
                points, refused);
    for (const Worst *w : {&rhs, &mass, &forcing, &kinetic, &potential, &speeds}) {
        std::printf(" %s %.1e", w->what, w->ratio);
        ok = ok && w->ok();
    }
    std::printf("\n");
    for (const Worst *w : {&rhs, &mass, &forcing, &kinetic, &potential, &speeds})
        if (!w->ok()) std::printf("  %s exceeds %.0e relative: %.3e at%s\n", w->what, kTolerance, w->ratio, w->where.c_str());
    if (points < kPoints) std::printf("  only %d of %d points: the rhs refused %d states\n", points, kPoints, refused);
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", m.name.c_str());
    return ok;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s FILE.def (linked with the C eomgen emitted from it)\n", argv[0]);
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "%s: cannot read the model file\n", argv[1]);
        return 2;
    }
    std::stringstream text;
    text << in.rdbuf();
    int failed = 0, checked = 0;
    try {
        FileAst file = parse_models(argv[1], text.str());
        Random rnd;
        for (const ModelAst &ast : file.models) {
            if (!is_mechanical(ast)) continue;
            ++checked;
            const eom_model *d = find_descriptor(ast.name);
            if (!d) {
                std::printf("FAIL %s: no emitted model of this name is linked in\n", ast.name.c_str());
                ++failed;
                continue;
            }
            MechModel m = build_mech_model(ast);
            if (!m.orientations.empty()) {
                // orientation states are no coordinates of a Lagrangian (and random values of them
                // are no rotations); tests/kane/test_orientation.c checks these models instead
                std::printf("skip %s: orientation states\n", ast.name.c_str());
                --checked;
                continue;
            }
            if (m.base_w_pos.line || m.base_a_pos.line || !m.cyclic.empty()) {
                // the textbook derivation has an inertial base and all coordinates as states;
                // tests/moving and tests/routh check moving bases and Routh reductions
                std::printf("skip %s: moving base or cyclic coordinates\n", ast.name.c_str());
                --checked;
                continue;
            }
            if (!check_model(m, *d, rnd)) ++failed;
        }
    } catch (const SourceError &e) {
        std::printf("FAIL %s\n", format_error(argv[1], e).c_str());
        return 1;
    } catch (const std::exception &e) {
        std::printf("FAIL %s: %s\n", argv[1], e.what());
        return 1;
    }
    std::printf("%d of %d mechanical models of %s agree with the textbook derivation\n", checked - failed, checked, argv[1]);
    return failed == 0 && checked > 0 ? 0 : 1;
}
