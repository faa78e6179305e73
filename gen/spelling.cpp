#include "spelling.h"

#include "expanded_form.h"

namespace eomgen {

namespace {

// Models up to this many coordinates also try the expanded spelling, with at most this many
// monomials per entry.
const size_t kExpandedFormMaxCoordinates = 4;
const size_t kExpandedFormMaxTerms = 400;

}  // namespace

Spellings::Spellings(const MechModel &m, const MassMatrixSystem &s) : m_(m), s_(s)
{
    if (s.n > kExpandedFormMaxCoordinates) return;
    auto M = expanded_form(s.M, kExpandedFormMaxTerms);
    auto f = M ? expanded_form(s.f, kExpandedFormMaxTerms) : std::nullopt;
    if (!M || !f) return;
    EmissionDag keys(m, &m);
    AtomKey key = [&keys](const GiNaC::ex &a) { return keys.dag.at(keys.dag.node_of(keys.dag.from_ginac(a))).hash; };
    for (auto &e : *M) e = horner_form(e, key);
    for (auto &e : *f) e = horner_form(e, key);
    expanded_M_ = M;
    expanded_f_ = f;
}

SpelledSystem Spellings::on(EmissionDag &e, Spelling which) const
{
    const size_t n = s_.n;
    SpelledSystem sp;
    if (which == Spelling::newton_euler) {
        std::vector<Scaled> R = e.convert(s_.residual);
        sp.M.assign(n * n, Scaled{0, Dag::kOne});
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j <= i; ++j) {
                Scaled d = e.dag.derivative(R[i], e.a[j]);
                sp.M[i * n + j] = {-d.c, d.node};
            }
        sp.f = e.convert(s_.forcing_ne);
    } else if (which == Spelling::expanded) {
        sp.M = e.convert(*expanded_M_);
        sp.f = e.convert(*expanded_f_);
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

Spelling Spellings::cheapest(Body &body, std::set<std::string> &helpers) const
{
    std::vector<Spelling> candidates{Spelling::nested, Spelling::newton_euler};
    if (expanded_M_) candidates.push_back(Spelling::expanded);
    Spelling best = Spelling::nested;
    std::set<std::string> best_helpers;
    bool have = false;
    for (Spelling c : candidates) {
        EmissionDag e(m_, &m_);
        std::set<std::string> h;
        Body b = print_sections(e.dag, {mass_forcing_assignments(on(e, c), s_.n)}, h);
        if (!have || b.ops < body.ops) body = b, best = c, best_helpers = h, have = true;
    }
    helpers.insert(best_helpers.begin(), best_helpers.end());
    return best;
}

}  // namespace eomgen
