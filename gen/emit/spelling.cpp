#include "emit/spelling.h"

#include "emit/articulated_mass.h"
#include "ir/expanded_form.h"

#include <optional>
#include <stdexcept>

namespace eomgen {

namespace {

// The expanded spelling gives up above this many monomials per entry.
const size_t kExpandedFormMaxTerms = 400;

}  // namespace

Spellings::Spellings(const MechModel &m, const EquationsOfMotion &s) : m_(m), s_(s) {}

SpelledSystem Spellings::on(EmissionDag &e, Spelling which) const
{
    const size_t n = s_.n;
    SpelledSystem sp;
    if (which == Spelling::composite) {
        const std::optional<ArticulatedDynamics> d = articulated_dynamics(e, m_, s_);
        if (!d) throw std::runtime_error("internal error: the composite spelling is not available");
        sp = composite_mass_forcing(e.dag, *d, n);
    } else if (which == Spelling::newton_euler) {
        std::vector<Scaled> R = e.convert(s_.residual);
        sp.M.assign(n * n, Scaled{0, Dag::kOne});
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j <= i; ++j) {
                Scaled d = e.dag.derivative(R[i], e.a[j]);
                sp.M[i * n + j] = sp.M[j * n + i] = {-d.c, d.node};  // full, like the other spellings
            }
        std::unordered_map<int, Scaled> memo;
        for (const Scaled &r : R) sp.f.push_back(e.dag.with_zero(r, e.a, memo));
    } else if (which == Spelling::expanded) {
        auto M = expanded_spelling(e.dag, e.convert(s_.M), kExpandedFormMaxTerms);
        auto f = expanded_spelling(e.dag, e.convert(s_.f), kExpandedFormMaxTerms);
        if (!M || !f) throw std::runtime_error("internal error: the expanded spelling is not available");
        sp.M = *M;
        sp.f = *f;
    } else {
        sp.M = e.convert(s_.M);
        sp.f = e.convert(s_.f);
    }
    return sp;
}

std::vector<Assignment> mass_forcing_assignments(const SpelledSystem &sp, size_t n)
{
    std::vector<Assignment> out;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j <= i; ++j) out.push_back({"M[" + std::to_string(i * n + j) + "]", sp.M[i * n + j]});
    std::vector<Assignment> f = assign("f", sp.f);
    out.insert(out.end(), f.begin(), f.end());
    return out;
}

Spelling Spellings::cheapest(EmissionDag &e, SpelledSystem &winner, Body &body, std::set<std::string> &helpers,
                             const PrintContext &ctx, DerivedSpelling &derived) const
{
    // all candidates on one DAG, converted once; CSE sees only what the printed assignments reach
    // small models: nested or expanded (where the Newton-Euler spelling rarely wins, by a few
    // operations), unless every entry is a monomial (nothing to cancel or factor); longer ones:
    // nested or Newton-Euler; beyond kNestedMaxCoordinates, Newton-Euler alone where it exists;
    // and the composite-rigid-body one wherever the articulated recursion admits the model
    std::vector<std::pair<Spelling, SpelledSystem>> candidates;
    if (s_.n <= kNestedMaxCoordinates || s_.residual.empty()) candidates.push_back({Spelling::nested, on(e, Spelling::nested)});
    if (s_.n > kSmallModelCoordinates) {
        if (!s_.residual.empty()) candidates.push_back({Spelling::newton_euler, on(e, Spelling::newton_euler)});
    } else if (expansion_may_change(e.dag, candidates[0].second.M) || expansion_may_change(e.dag, candidates[0].second.f)) {
        auto M = expanded_spelling(e.dag, candidates[0].second.M, kExpandedFormMaxTerms);
        auto f = M ? expanded_spelling(e.dag, candidates[0].second.f, kExpandedFormMaxTerms) : std::nullopt;
        if (M && f) candidates.push_back({Spelling::expanded, SpelledSystem{*M, *f}});
    }
    if (const std::optional<ArticulatedDynamics> d = articulated_dynamics(e, m_, s_))
        candidates.push_back({Spelling::composite, composite_mass_forcing(e.dag, *d, s_.n)});
    // chosen by the DAG's operation count (a lone candidate is not counted), then only the
    // winner is printed
    size_t best = 0, best_derived = 0;
    long best_ops = 0;
    if (candidates.size() > 1)
        for (size_t c = 0; c < candidates.size(); ++c) {
            std::vector<Scaled> roots = candidates[c].second.f;
            for (size_t i = 0; i < s_.n; ++i)
                for (size_t j = 0; j <= i; ++j) roots.push_back(candidates[c].second.M[i * s_.n + j]);
            long ops = e.dag.operation_count(roots);
            if (c == 0 || ops < best_ops) best = c, best_ops = ops;
            if (candidates[c].first != Spelling::composite && best == c) best_derived = c;
        }
    std::set<std::string> best_helpers;
    winner = candidates[best].second;
    body = print_sections(e.dag, {mass_forcing_assignments(winner, s_.n)}, best_helpers, ctx);
    helpers.insert(best_helpers.begin(), best_helpers.end());
    // the derived spelling's count as printed (Dag::operation_count ranks, but does not equal it)
    std::set<std::string> derived_helpers;
    derived.system = candidates[best_derived].second;
    derived.ops = best == best_derived ? body.ops
                                       : print_sections(e.dag, {mass_forcing_assignments(candidates[best_derived].second, s_.n)}, derived_helpers, ctx).ops;
    return candidates[best].first;
}

}  // namespace eomgen
