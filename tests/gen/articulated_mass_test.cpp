// articulated_mass_test.cpp - M by the composite-rigid-body algorithm and f by the recursive
// Newton-Euler algorithm on the articulated recursion's links (gen/emit/articulated_mass.h)
// against the derivation's own M and f (the nested spelling: Lagrange's or Kane's sums over the
// bodies, gen/mechanics), at random states, parameters and times.
//
// Every model of the files given that is not explicit must be one the recursion admits. Per
// model and state: each entry of M and f within 1e-11 of the derived one, relative to the largest
// entry of M (of f); and M positive definite (its Cholesky factorization has positive pivots).
// With --expect-failure the comparisons must fail for some model (a build of the spelling with a
// deliberate mistake, EOMGEN_CRBA_MUTANT): then exit 0 only if one did.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "emit/articulated_mass.h"
#include "emit/emit.h"
#include "linearize/dag_values.h"
#include "mechanics/kane.h"
#include "mechanics/lagrange.h"
#include "mechanics/newton_euler.h"
#include "mech_model_files.h"

using namespace eomgen;

namespace {

int failures = 0;

bool close(const std::string &what, double got, double want, double scale)
{
    if (std::fabs(got - want) <= 1e-11 * std::max(std::fabs(want), scale)) return true;
    std::printf("FAIL %s: composite %.17g, derived %.17g\n", what.c_str(), got, want);
    ++failures;
    return false;
}

// whether the symmetric n x n matrix (row-major) has a Cholesky factorization with positive pivots
bool positive_definite(std::vector<double> A, size_t n)
{
    for (size_t k = 0; k < n; ++k) {
        for (size_t j = 0; j < k; ++j) A[k * n + k] -= A[k * n + j] * A[k * n + j];
        if (!(A[k * n + k] > 0)) return false;
        const double d = std::sqrt(A[k * n + k]);
        A[k * n + k] = d;
        for (size_t i = k + 1; i < n; ++i) {
            for (size_t j = 0; j < k; ++j) A[i * n + k] -= A[i * n + j] * A[k * n + j];
            A[i * n + k] /= d;
        }
    }
    return true;
}

void check_model(const MechModel &m, std::mt19937 &rng)
{
    ModelKinematics k(m);
    EquationsOfMotion s = m.method == Method::kane ? derive_kane(m, k, false) : derive_lagrange(m, k, false);
    if (m.method != Method::kane || s.speeds_are_rates) add_newton_euler_residual(m, k, s);
    const size_t n = s.n;
    EmissionDag e(m, &m, emitted_inverse_blocks(m, s));
    const std::optional<ArticulatedDynamics> d = articulated_dynamics(e, m, s);
    if (!d) {
        std::printf("FAIL %s: the articulated recursion does not admit it\n", m.name.c_str());
        ++failures;
        return;
    }
    const SpelledSystem composite = composite_mass_forcing(e.dag, *d, n);
    std::vector<Scaled> roots = composite.M;
    roots.insert(roots.end(), composite.f.begin(), composite.f.end());
    for (const GiNaC::ex &x : s.M) roots.push_back(e.dag.from_ginac(x));
    for (const GiNaC::ex &x : s.f) roots.push_back(e.dag.from_ginac(x));
    std::uniform_real_distribution<double> around(-1, 1), positive(0.5, 1.5);
    const int before = failures;
    for (int trial = 0; trial < 4; ++trial) {
        std::vector<std::pair<int, double>> at;
        for (int x : e.x) at.push_back({x, 2 * around(rng)});
        for (int u : e.u) at.push_back({u, around(rng)});
        for (const auto &p : m.params) at.push_back({e.dag.variable(p.sym), positive(rng) * p.value.to_double()});
        at.push_back({e.dag.variable(m.time), around(rng)});
        const std::vector<double> v = dag_values(e.dag, roots, at);
        const size_t nn = n * n, ref = nn + n;
        double Mmax = 0, fmax = 0;
        for (size_t i = 0; i < nn; ++i) Mmax = std::max(Mmax, std::fabs(v[ref + i]));
        for (size_t i = 0; i < n; ++i) fmax = std::max(fmax, std::fabs(v[ref + nn + i]));
        bool same = true;
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n && same; ++j)
                same = close(m.name + " M[" + std::to_string(i) + "," + std::to_string(j) + "]", v[i * n + j], v[ref + i * n + j], Mmax);
        for (size_t i = 0; i < n && same; ++i) same = close(m.name + " f[" + std::to_string(i) + "]", v[nn + i], v[ref + nn + i], fmax);
        if (!positive_definite(std::vector<double>(v.begin(), v.begin() + static_cast<long>(nn)), n)) {
            std::printf("FAIL %s: the composite M is not positive definite\n", m.name.c_str());
            ++failures;
        }
    }
    std::printf("%s: %zu coordinates, %zu links: composite M and f against the derived ones%s\n", m.name.c_str(), n, d->links.size(),
                failures > before ? " FAILED" : "");
}

}  // namespace

int main(int argc, char **argv)
{
    int first = 1;
    const bool expect_failure = argc > 1 && std::strcmp(argv[1], "--expect-failure") == 0;
    if (expect_failure) ++first;
    if (argc <= first) {
        std::fprintf(stderr, "usage: articulated_mass_test [--expect-failure] MODELS.def...\n");
        return 2;
    }
    std::mt19937 rng(18);
    // an explicit model has no M to compare
    const int models = for_each_mech_model(argc, argv, first, [&](const MechModel &m) {
        if (!m.explicit_form) check_model(m, rng);
    });
    if (models <= 0) return 1;
    if (expect_failure) {
        std::printf(failures ? "the mutant fails, as it must (%d failures)\n" : "FAIL: the mutant passed\n", failures);
        return failures ? 0 : 1;
    }
    if (failures) std::printf("%d comparisons failed\n", failures);
    return failures ? 1 : 0;
}
