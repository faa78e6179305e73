// test_textbook.cpp - every mechanical model of a model file, as emitted and compiled, against the
// textbook derivation of its equations (textbook_lagrange.h).
//
//   mech_textbook FILE.def
//
// The program is linked with the C that eomgen emitted from FILE.def and with that run's registry
// (eom_all_models). For each mechanical model of the file it takes the parsed model (the model
// stage's output, gen/mech_model.h), derives M and f by differentiating T, and at random states,
// inputs, parameters and times compares with the compiled code:
//   rhs     the emitted rhs's accelerations qdd put into the textbook equations: the residual
//           M qdd - f in long double (expression_tape.h), row by row, against the size of the
//           row's terms;
//   M, f    the emitted mass_forcing against the textbook M = d2T/dqdot2 and f;
//   T, U    the emitted energy against the textbook T and U;
// and the emitted first half of xdot against the speeds (exactly).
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

// The emitted interface lists the model's names in the model's order.
std::string interface_mismatch(const MechModel &m, const eom_model &d)
{
    if (d.nq != m.nq || d.nx != 2 * m.nq) return "nq " + std::to_string(d.nq) + ", nx " + std::to_string(d.nx);
    for (const Names &n : {Names{"state", d.state_names, d.nx, m.states}, Names{"input", d.input_names, d.nu, m.inputs},
                           Names{"parameter", d.param_names, d.np, m.params}}) {
        if (n.count != static_cast<int>(n.model.size())) return std::string(n.kind) + " count " + std::to_string(n.count);
        for (int i = 0; i < n.count; ++i)
            if (n.model[static_cast<size_t>(i)].name != n.emitted[i]) return std::string(n.kind) + " " + n.emitted[i];
    }
    if (!d.rhs || !d.mass_forcing || !d.energy) return "rhs, mass_forcing or energy missing";
    return "";
}

// One model: returns whether every check held, and prints one line (more on failure).
bool check_model(const MechModel &m, const eom_model &d, Random &rnd)
{
    const size_t n = m.coords.size();
    const std::string mismatch = interface_mismatch(m, d);
    if (!mismatch.empty()) {
        std::printf("FAIL %s: the emitted interface differs from the model (%s)\n", m.name.c_str(), mismatch.c_str());
        return false;
    }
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
    std::vector<double> x(2 * n), u(m.inputs.size() + 1), xdot(2 * n), M(n * n), f(n);
    int points = 0, refused = 0;
    for (int draw = 0; draw < kMaxDraws && points < kPoints; ++draw) {
        const ModelPoint pt = draw_point(m, rnd);
        std::copy(pt.q.begin(), pt.q.end(), x.begin());
        std::copy(pt.qd.begin(), pt.qd.end(), x.begin() + static_cast<long>(n));
        std::copy(pt.u.begin(), pt.u.end(), u.begin());
        d.default_params(params.data());
        for (size_t i = 0; i < m.params.size(); ++i)
            std::memcpy(reinterpret_cast<char *>(params.data()) + d.param_offsets[i], &pt.p[i], sizeof(double));
        const double t = pt.t;
        if (d.rhs(t, x.data(), u.data(), params.data(), xdot.data()) != EOM_OK) {
            ++refused;
            continue;
        }
        ++points;
        const std::vector<double> qdd(xdot.begin() + static_cast<long>(n), xdot.end());
        const std::string where = describe(m, pt);
        for (size_t i = 0; i < n; ++i) speeds.see(xdot[i] - x[n + i], std::fabs(x[n + i]), where);
        tape.evaluate(point_values(m, pt, qdd));
        if (d.mass_forcing(t, x.data(), u.data(), params.data(), M.data(), f.data()) != EOM_OK)
            mass.see(INFINITY, 1, where + " (mass_forcing refused)");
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
                mass.see(M[i * n + j] - Mij, root, where);
            }
            rhs.see(r, s, row);
            forcing.see(f[i] - fi, f_size, row);
        }
        double T = 0, U = 0;
        if (d.energy(t, x.data(), u.data(), params.data(), &T, &U) != EOM_OK) T = U = NAN;
        kinetic.see(T - tape[T_slot], std::fabs(tape[T_slot]), where);
        long double U_size = 0;
        const long double Ut = sum(U_slots, &U_size);
        potential.see(U - Ut, U_size, where);
    }
    bool ok = points == kPoints;
    std::printf("%s: %zu coordinates, %d points (%d refused by the rhs), worst error/scale:", m.name.c_str(), n, points, refused);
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
            if (!check_model(build_mech_model(ast), *d, rnd)) ++failed;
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
