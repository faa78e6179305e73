#include "ir/expanded_form.h"

#include "ir/stable_sort_small.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace eomgen {

namespace {

using Monomial = std::vector<std::pair<int, int>>;  // (atom node, exponent != 0), sorted by node
// Sorted by monomial, each monomial once, no zero coefficients (see normalize).
using Poly = std::vector<std::pair<Monomial, double>>;

// Sorts, adds the coefficients of equal monomials in the order given (a running sum, as a map
// would) and drops zeros.
void normalize(Poly &p)
{
    stable_sort_small(p.begin(), p.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    size_t out = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        if (out > 0 && p[out - 1].first == p[i].first)
            p[out - 1].second += p[i].second;
        else if (out != i)
            p[out++] = std::move(p[i]);
        else
            ++out;
    }
    p.resize(out);
    p.erase(std::remove_if(p.begin(), p.end(), [](const auto &t) { return t.second == 0; }), p.end());
}

// The expander's two rules, shared with expansion_may_change: a power of a sum with a positive
// exponent is multiplied out (anything else in a product is an atom: a variable, a call,
// 1/(a sum), a sum the user grouped), and sin(x)^k with k >= 2 is reduced.
bool multiplies_out(const Node &base, int exponent) { return exponent > 0 && base.op == NodeOp::Add && !base.group; }
bool is_sin_call(const Node &n) { return n.op == NodeOp::Call && n.fn == Builtin::sin; }

struct TooLarge {};

class Expander {
public:
    Expander(Dag &dag, size_t max_terms) : dag_(dag), max_terms_(max_terms) {}

    // The operands build() reads are expanded first, in post-order (DAGs can be thousands of
    // nodes deep); the references stay valid as memo_ grows (unordered_map keeps its elements).
    const Poly &expand(int id)
    {
        auto done = [&](int k) { return memo_.count(k) > 0; };
        auto descend = [&](int parent, size_t i) {
            const Node &n = dag_.at(parent);
            if (n.op == NodeOp::Add) return !n.group;
            return n.op == NodeOp::Mul && multiplies_out(dag_.at(n.kids[i]), n.exps[i]);
        };
        post_order(dag_, id, done, descend, [&](int k) { memo_.emplace(k, build(k)); });
        return memo_.at(id);
    }

    Poly expand(const Scaled &s)
    {
        Poly p = s.node == Dag::kOne ? Poly{{Monomial{}, 1.0}} : expand(s.node);
        for (auto &t : p) t.second *= s.c;
        normalize(p);
        return p;
    }

    // sin(x)^k with k >= 2 -> sin(x)^(k-2) (1 - cos(x)^2), until no such power is left.
    Poly reduce_trig(Poly p)
    {
        for (bool changed = true; changed;) {
            changed = false;
            Poly out;
            for (const auto &t : p) {
                auto s = std::find_if(t.first.begin(), t.first.end(), [&](const auto &a) { return a.second >= 2 && is_sin(a.first); });
                if (s == t.first.end()) {
                    out.push_back(t);
                    continue;
                }
                changed = true;
                Monomial rest = t.first;
                auto &e = rest[static_cast<size_t>(s - t.first.begin())];
                const int cos_node = cos_of(e.first);
                e.second -= 2;
                if (e.second == 0) rest.erase(rest.begin() + (s - t.first.begin()));
                Monomial with_cos = multiply(rest, {{cos_node, 2}});
                out.push_back({std::move(rest), t.second});
                out.push_back({std::move(with_cos), -t.second});
            }
            normalize(out);
            p = std::move(out);
            check(p);
        }
        return p;
    }

    Scaled horner(Poly p) { return horner_terms(p); }

private:
    // the atom (with a positive power) in most terms; ties go to the smaller hash
    Scaled horner_terms(Poly &terms)
    {
        std::vector<std::pair<int, size_t>> count;  // atom, terms containing it
        for (const auto &t : terms)
            for (const auto &a : t.first) {
                if (a.second <= 0) continue;
                auto c = std::find_if(count.begin(), count.end(), [&](const auto &x) { return x.first == a.first; });
                if (c == count.end())
                    count.push_back({a.first, 1});
                else
                    ++c->second;
            }
        int best = -1;
        size_t best_count = 1;
        for (const auto &c : count)
            if (c.second > best_count || (c.second == best_count && best >= 0 && dag_.at(c.first).hash < dag_.at(best).hash))
                best = c.first, best_count = c.second;
        if (best < 0) {
            std::vector<Scaled> sum;
            for (const auto &t : terms) sum.push_back(dag_.monomial(t.second, t.first));
            return dag_.sum(sum);
        }
        Poly with, without;
        for (auto &t : terms) {
            auto a = std::find_if(t.first.begin(), t.first.end(), [&](const auto &x) { return x.first == best && x.second > 0; });
            if (a == t.first.end()) {
                without.push_back(std::move(t));
                continue;
            }
            if (--a->second == 0) t.first.erase(a);
            with.push_back(std::move(t));
        }
        Scaled factored = dag_.product({1, best}, horner_terms(with));
        return without.empty() ? factored : dag_.sum({factored, horner_terms(without)});
    }

    Poly build(int id)
    {
        const Node &n = dag_.at(id);  // expansion only reads the DAG: the reference stays valid
        switch (n.op) {
        case NodeOp::Num: return Poly{{Monomial{}, n.num}};
        case NodeOp::Var:
        case NodeOp::Call: return Poly{{Monomial{{id, 1}}, 1.0}};
        case NodeOp::Add: {
            if (n.group) return Poly{{Monomial{{id, 1}}, 1.0}};
            Poly sum;
            if (n.num != 0) sum.push_back({Monomial{}, n.num});
            for (size_t i = 0; i < n.kids.size(); ++i)
                for (const auto &t : expand(n.kids[i])) sum.push_back({t.first, n.coefs[i] * t.second});
            normalize(sum);
            check(sum);
            return sum;
        }
        case NodeOp::Mul: {
            Poly product{{Monomial{}, n.num}};
            for (size_t i = 0; i < n.kids.size(); ++i) {
                const Node &kid = dag_.at(n.kids[i]);
                if (!multiplies_out(kid, n.exps[i])) {  // an atom
                    product = times(product, Poly{{Monomial{{n.kids[i], n.exps[i]}}, 1.0}});
                    continue;
                }
                const Poly &base = expand(n.kids[i]);  // memo_ entries stay put while times() runs
                for (int k = 0; k < n.exps[i]; ++k) product = times(product, base);
            }
            return product;
        }
        }
        return Poly{{Monomial{{id, 1}}, 1.0}};
    }

    Poly times(const Poly &a, const Poly &b)
    {
        if (a.size() * b.size() > max_terms_ * max_terms_) throw TooLarge{};
        Poly out;
        out.reserve(a.size() * b.size());
        for (const auto &x : a)
            for (const auto &y : b) out.push_back({multiply(x.first, y.first), x.second * y.second});
        normalize(out);
        check(out);
        return out;
    }

    static Monomial multiply(const Monomial &a, const Monomial &b)
    {
        Monomial out;
        out.reserve(a.size() + b.size());
        size_t i = 0, j = 0;
        while (i < a.size() || j < b.size()) {
            if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
                out.push_back(a[i++]);
            } else if (i == a.size() || b[j].first < a[i].first) {
                out.push_back(b[j++]);
            } else {
                int e = a[i].second + b[j].second;
                if (e != 0) out.push_back({a[i].first, e});
                ++i, ++j;
            }
        }
        return out;
    }

    void check(const Poly &p) const
    {
        if (p.size() > max_terms_) throw TooLarge{};
    }

    bool is_sin(int id) const { return is_sin_call(dag_.at(id)); }
    int cos_of(int sin_node) { return dag_.apply(Builtin::cos, {dag_.at(sin_node).kids[0]}).node; }

    Dag &dag_;
    size_t max_terms_;
    std::unordered_map<int, Poly> memo_;
};

}  // namespace

bool expansion_may_change(const Dag &dag, const std::vector<Scaled> &entries)
{
    for (const Scaled &e : entries) {
        const Node &n = dag.at(e.node);
        if (n.op == NodeOp::Add) return true;
        if (n.op != NodeOp::Mul) continue;
        if (n.num != 1) return true;  // the expander folds a product's own coefficient into the term's
        for (size_t i = 0; i < n.kids.size(); ++i) {
            const Node &kid = dag.at(n.kids[i]);
            if (multiplies_out(kid, n.exps[i]) || (n.exps[i] >= 2 && is_sin_call(kid))) return true;
        }
    }
    return false;
}

std::optional<std::vector<Scaled>> expanded_spelling(Dag &dag, const std::vector<Scaled> &entries, size_t max_terms)
{
    Expander x(dag, max_terms);
    std::vector<Scaled> out;
    try {
        for (const Scaled &e : entries) out.push_back(x.horner(x.reduce_trig(x.expand(e))));
    } catch (const TooLarge &) {
        return std::nullopt;
    }
    return out;
}

}  // namespace eomgen
