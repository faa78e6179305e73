// deferred_mass_test.cpp - M and f deferred to their first read (DeferredExprs,
// gen/mechanics/equations_of_motion.h) against two independent derivations.
//
// For every mechanical model of the files given (tests/gen/deferred_cases.def and a 13-link chain
// of scripts/nlink.sh: above kNestedMaxCoordinates, where eomgen defers them), the model is
// derived with its mass sums deferred, on kinematics destroyed before anything reads M or f. At
// random points of every symbol:
//   M_ij = d2 T / d u_i d u_j        the kinetic energy (computed at once, from v.v) by polarization
//   M_ij = -d R_i / d a_j, f_i = R_i at a = 0   R: the recursive Newton-Euler residual f - M a
// and the deferred M and f equal those of the derivation that computes them at once.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "ir/dag.h"
#include "lang/parser.h"
#include "linearize/dag_values.h"
#include "mechanics/kane.h"
#include "mechanics/lagrange.h"
#include "mechanics/newton_euler.h"
#include "mech_model_files.h"
#include "symbolic/derivative.h"
#include "symbolic/functions.h"

using namespace eomgen;
using GiNaC::ex;

namespace {

int failures = 0;

EquationsOfMotion derived(const MechModel &m, ModelKinematics &k, bool defer)
{
    return m.method == Method::kane ? derive_kane(m, k, defer) : derive_lagrange(m, k, defer);
}

void compare(const std::string &what, double got, double want, double scale)
{
    if (std::fabs(got - want) <= 1e-11 * std::max(1.0, scale)) return;
    std::printf("FAIL %s: deferred %.17g, reference %.17g\n", what.c_str(), got, want);
    ++failures;
}

// Everything on one DAG (ir/dag.h): GiNaC's subs and evalf walk the chain's shared
// subexpressions as trees, exponential in the chain's length.
void check_model(const MechModel &m, std::mt19937 &rng)
{
    EquationsOfMotion s;
    {
        ModelKinematics k(m);
        s = derived(m, k, true);
    }  // the derivation's kinematics are gone before the first read
    if (!s.M.deferred() || !s.f.deferred()) {
        std::printf("FAIL %s: M and f were computed before any read\n", m.name.c_str());
        ++failures;
    }
    const EquationsOfMotion copy = s;  // shares the deferred computation
    ModelKinematics k(m);
    EquationsOfMotion now = derived(m, k, false);
    add_newton_euler_residual(m, k, now);
    const size_t n = s.n;
    if (s.M.size() != n * n || copy.f.size() != n || now.residual.size() != n) throw std::runtime_error(m.name + ": sizes");
    if (s.M.deferred() || !copy.M.deferred()) {  // the copy's M is read below
        std::printf("FAIL %s: M deferred after its read, or its copy's computed before\n", m.name.c_str());
        ++failures;
    }
    Dag dag;
    std::vector<std::pair<const GiNaC::symbol *, int>> symbols;  // and their Var nodes
    auto bind = [&](const GiNaC::symbol &x) {
        dag.bind(x, "v" + std::to_string(symbols.size()));
        symbols.push_back({&x, dag.variable(x)});
    };
    for (const auto *list : {&m.coords, &m.speeds, &m.inputs, &m.params})
        for (const auto &v : *list) bind(v.sym);
    for (const auto &a : m.accelerations) bind(a);
    bind(m.time);
    auto node = [&](const ex &e) { return dag.from_ginac(e); };
    // per entry of M: deferred, its copy's, computed at once, T polarized, -dR/da; then per entry
    // of f: deferred, its copy's, computed at once, R at a = 0
    std::vector<Scaled> roots;
    std::vector<int> a;
    for (const auto &x : m.accelerations) a.push_back(dag.variable(x));
    const Scaled T = node(s.kinetic);
    std::vector<Scaled> R;
    for (const ex &r : now.residual) R.push_back(node(r));
    std::unordered_map<int, Scaled> memo;
    for (size_t i = 0; i < n; ++i) {
        const Scaled dT = dag.derivative(T, dag.variable(m.speeds[i].sym));
        for (size_t j = 0; j < n; ++j) {
            const Scaled dR = dag.derivative(R[i], a[j]);
            for (const Scaled &x : {node(s.M[i * n + j]), node(copy.M[i * n + j]), node(now.M[i * n + j]),
                                    dag.derivative(dT, dag.variable(m.speeds[j].sym)), Scaled{-dR.c, dR.node}})
                roots.push_back(x);
        }
    }
    for (size_t i = 0; i < n; ++i)
        for (const Scaled &x : {node(s.f[i]), node(copy.f[i]), node(now.f[i]), dag.with_zero(R[i], a, memo)}) roots.push_back(x);
    // the deferred M and f are the expressions computed at once: the same canonical nodes
    for (size_t r = 0; r < 5 * n * n; r += 5)
        if (roots[r].node != roots[r + 2].node || roots[r].c != roots[r + 2].c || roots[r + 1].node != roots[r + 2].node) {
            std::printf("FAIL %s: deferred M[%zu] differs from the one computed at once\n", m.name.c_str(), r / 5);
            ++failures;
        }
    for (size_t r = 5 * n * n; r < roots.size(); r += 4)
        if (roots[r].node != roots[r + 2].node || roots[r].c != roots[r + 2].c || roots[r + 1].node != roots[r + 2].node) {
            std::printf("FAIL %s: deferred f[%zu] differs from the one computed at once\n", m.name.c_str(), (r - 5 * n * n) / 4);
            ++failures;
        }
    std::uniform_real_distribution<double> around(-1, 1), positive(0.5, 1.5);
    for (int trial = 0; trial < 3; ++trial) {
        std::vector<std::pair<int, double>> at;
        size_t next = 0;
        for (const auto *list : {&m.coords, &m.speeds, &m.inputs})
            for (size_t i = 0; i < list->size(); ++i) at.push_back({symbols[next++].second, around(rng)});
        for (const auto &v : m.params) at.push_back({symbols[next++].second, positive(rng) * v.value.to_double()});
        while (next < symbols.size()) at.push_back({symbols[next++].second, around(rng)});
        const std::vector<double> v = dag_values(dag, roots, at);
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j) {
                const size_t r = 5 * (i * n + j);
                const std::string entry = " M[" + std::to_string(i) + "," + std::to_string(j) + "]";
                compare(m.name + entry + " against T by polarization", v[r], v[r + 3], std::fabs(v[r + 3]));
                compare(m.name + entry + " against -dR/da", v[r], v[r + 4], std::fabs(v[r + 3]));
            }
        for (size_t i = 0; i < n; ++i) {
            const size_t r = 5 * n * n + 4 * i;
            compare(m.name + " f[" + std::to_string(i) + "] against the Newton-Euler residual at a = 0", v[r], v[r + 3],
                    std::fabs(v[r + 3]));
        }
    }
    std::printf("%s: %zu coordinates, deferred M and f against T and the Newton-Euler residual\n", m.name.c_str(), n);
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: deferred_mass_test MODELS.def...\n");
        return 2;
    }
    std::mt19937 rng(18);
    const int models = for_each_mech_model(argc, argv, 1, [&](const MechModel &m) { check_model(m, rng); });
    if (models <= 0) return 1;
    if (failures) std::printf("%d comparisons failed\n", failures);
    return failures ? 1 : 0;
}
