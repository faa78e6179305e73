#include "expanded_form.h"

#include <algorithm>

namespace eomgen {

using namespace GiNaC;

namespace {

size_t terms_of(const ex &e) { return is_a<add>(e) ? e.nops() : 1; }

// Expansion that gives up early: products are expanded factor by factor, so a blow-up is seen
// before it is built.
std::optional<ex> bounded_expand(const ex &e, size_t max_terms)
{
    if (is_a<add>(e)) {
        ex sum = 0;
        size_t terms = 0;
        for (size_t i = 0; i < e.nops(); ++i) {
            auto t = bounded_expand(e.op(i), max_terms);
            if (!t) return std::nullopt;
            terms += terms_of(*t);
            if (terms > max_terms) return std::nullopt;
            sum += *t;
        }
        return sum;
    }
    if (is_a<mul>(e)) {
        ex product = 1;
        for (size_t i = 0; i < e.nops(); ++i) {
            auto f = bounded_expand(e.op(i), max_terms);
            if (!f || terms_of(product) * terms_of(*f) > max_terms) return std::nullopt;
            product = expand(product * *f);
        }
        return product;
    }
    if (is_a<power>(e) && e.op(1).info(info_flags::posint)) {
        auto base = bounded_expand(e.op(0), max_terms);
        if (!base) return std::nullopt;
        ex result = 1;
        for (int k = ex_to<numeric>(e.op(1)).to_int(); k > 0; --k) {
            if (terms_of(result) * terms_of(*base) > max_terms) return std::nullopt;
            result = expand(result * *base);
        }
        return result;
    }
    return e;  // symbols, numbers, functions (their arguments stay as they are)
}

// A monomial: numeric coefficient times atoms to positive integer powers.
struct Monomial {
    ex coefficient = 1;
    std::vector<std::pair<ex, int>> atoms;  // atom, exponent >= 1
};

void add_factor(Monomial &m, const ex &f)
{
    if (is_a<numeric>(f)) {
        m.coefficient *= f;
    } else if (is_a<power>(f) && f.op(1).info(info_flags::posint)) {
        m.atoms.push_back({f.op(0), ex_to<numeric>(f.op(1)).to_int()});
    } else {
        m.atoms.push_back({f, 1});
    }
}

Monomial monomial_of(const ex &term)
{
    Monomial m;
    if (is_a<mul>(term))
        for (size_t i = 0; i < term.nops(); ++i) add_factor(m, term.op(i));
    else
        add_factor(m, term);
    return m;
}

ex product_of(const Monomial &m)
{
    ex p = m.coefficient;
    for (const auto &a : m.atoms) p *= pow(a.first, a.second);
    return p;
}

ex horner(std::vector<Monomial> terms, const AtomKey &key)
{
    // the atom in most terms; ties go to the smaller key (deterministic)
    std::vector<std::pair<ex, uint64_t>> seen;  // distinct atoms and their keys
    std::vector<size_t> count;
    for (const Monomial &m : terms)
        for (const auto &a : m.atoms) {
            size_t k = 0;
            while (k < seen.size() && !seen[k].first.is_equal(a.first)) ++k;
            if (k == seen.size()) {
                seen.push_back({a.first, key(a.first)});
                count.push_back(0);
            }
            ++count[k];
        }
    size_t best = seen.size();
    for (size_t k = 0; k < seen.size(); ++k)
        if (count[k] >= 2 && (best == seen.size() || count[k] > count[best] ||
                              (count[k] == count[best] && seen[k].second < seen[best].second)))
            best = k;
    if (best == seen.size()) {
        ex sum = 0;
        for (const Monomial &m : terms) sum += product_of(m);
        return sum;
    }
    const ex atom = seen[best].first;
    std::vector<Monomial> with, without;
    for (Monomial &m : terms) {
        auto it = std::find_if(m.atoms.begin(), m.atoms.end(), [&](const auto &a) { return a.first.is_equal(atom); });
        if (it == m.atoms.end()) {
            without.push_back(m);
            continue;
        }
        if (--it->second == 0) m.atoms.erase(it);
        with.push_back(m);
    }
    ex factored = atom * horner(with, key);
    return without.empty() ? factored : factored + horner(without, key);
}

}  // namespace

ex horner_form(const ex &e, const AtomKey &key)
{
    if (!is_a<add>(e)) return e;
    std::vector<Monomial> terms;
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(monomial_of(e.op(i)));
    return horner(terms, key);
}

std::optional<std::vector<ex>> expanded_form(const std::vector<ex> &entries, size_t max_terms)
{
    const ex sin_squared = pow(sin(wild(0)), 2) == 1 - pow(cos(wild(0)), 2);
    std::vector<ex> out;
    out.reserve(entries.size());
    for (const ex &e : entries) {
        auto expanded = bounded_expand(e, max_terms);
        if (!expanded) return std::nullopt;
        // algebraic: also sin(x)^3 = sin(x) (1 - cos(x)^2) and sin(x)^2 inside products
        auto reduced = bounded_expand(expanded->subs(sin_squared, subs_options::algebraic), max_terms);
        if (!reduced) return std::nullopt;
        out.push_back(*reduced);
    }
    return out;
}

}  // namespace eomgen
