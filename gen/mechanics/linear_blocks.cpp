#include "mechanics/linear_blocks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "check/expect_check.h"
#include "symbolic/derivative.h"
#include "symbolic/functions.h"
#include "symbolic/inverse_blocks.h"
#include "symbolic/matrix_ops.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::symbol;

namespace {

// Expanded, with every sin^n (n >= 2) reduced by sin^2 = 1 - cos^2 until none is left: a
// canonical form of polynomials in the sine and cosine of each angle.
ex trig_reduced(const ex &e)
{
    const ex x = GiNaC::wild(0);
    ex cur = without_groups(e).expand();
    for (int pass = 0; pass < 8; ++pass) {
        ex next = cur.subs(GiNaC::pow(GiNaC::sin(x), 2) == 1 - GiNaC::pow(GiNaC::cos(x), 2), GiNaC::subs_options::algebraic).expand();
        if (next.is_equal(cur)) break;
        cur = next;
    }
    return cur;
}

// The number of terms of e expanded, estimated from above (sums add, products multiply, integer
// powers of sums raise), memoized over the DAG and saturated just above `limit`.
double expanded_terms(const ex &e, double limit, std::map<ex, double, GiNaC::ex_is_less> &memo)
{
    auto it = memo.find(e);
    if (it != memo.end()) return it->second;
    double n = 1;
    if (GiNaC::is_exactly_a<GiNaC::add>(e)) {
        n = 0;
        for (size_t i = 0; i < e.nops(); ++i) n += expanded_terms(e.op(i), limit, memo);
    } else if (GiNaC::is_exactly_a<GiNaC::mul>(e)) {
        for (size_t i = 0; i < e.nops(); ++i) n *= expanded_terms(e.op(i), limit, memo);
    } else if (GiNaC::is_exactly_a<GiNaC::power>(e) && GiNaC::is_exactly_a<GiNaC::numeric>(e.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer()) {
        n = std::pow(expanded_terms(e.op(0), limit, memo), GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
    } else if (GiNaC::is_exactly_a<GiNaC::function>(e)) {
        for (size_t i = 0; i < e.nops(); ++i) n = std::max(n, expanded_terms(e.op(i), limit, memo));
    }
    n = std::min(n, limit + 1);
    memo.emplace(e, n);
    return n;
}

// The values of e at `at`, the W of inverse blocks included (each from its B at `at`); false where
// a value is not a real number or a block is singular there.
bool value_at(const ex &e, const exmap &at, GiNaC::numeric &out)
{
    exmap with_w = at;
    for (const InverseBlock *b : inverse_blocks_in({e})) {
        std::vector<GiNaC::numeric> B, W;
        for (const ex &entry : b->B) {
            ex v = entry.subs(with_w).evalf();
            if (!GiNaC::is_a<GiNaC::numeric>(v)) return false;
            B.push_back(GiNaC::ex_to<GiNaC::numeric>(v));
        }
        if (!invert_numeric(b->k, B, W)) return false;
        for (size_t i = 0; i < W.size(); ++i) with_w[b->W[i]] = W[i];
    }
    ex v = e.subs(with_w).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return false;
    out = GiNaC::ex_to<GiNaC::numeric>(v);
    return true;
}

// Zero relative to the magnitude of e's terms at `at` (the expect checks' test: in any units, a
// mass matrix of 1e-46 kg m^2 as one of 1); where e cannot be computed there, nothing is refused.
bool zero_at(const ex &e, const exmap &at) { return zero_at_point(e, at); }

// B (k x k) singular at `at` by the numeric solve's threshold.
bool singular_at(size_t k, const std::vector<ex> &B, const exmap &at)
{
    std::vector<GiNaC::numeric> b, w;
    for (const ex &e : B) {
        GiNaC::numeric v;
        if (!value_at(e, at, v)) return false;
        b.push_back(v);
    }
    return !invert_numeric(k, b, w);
}

// A perfect matching of rows to unknowns in the pattern nz[r][j] (augmenting paths, rows and
// unknowns in index order so the result does not depend on anything else); empty if none.
std::vector<size_t> perfect_matching(const std::vector<std::vector<bool>> &nz)
{
    const size_t n = nz.size();
    std::vector<long> row_of(n, -1);  // per unknown
    std::function<bool(size_t, std::vector<bool> &)> augment = [&](size_t r, std::vector<bool> &seen) {
        for (size_t j = 0; j < n; ++j) {
            if (!nz[r][j] || seen[j]) continue;
            seen[j] = true;
            if (row_of[j] < 0 || augment(static_cast<size_t>(row_of[j]), seen)) {
                row_of[j] = static_cast<long>(r);
                return true;
            }
        }
        return false;
    };
    for (size_t r = 0; r < n; ++r) {
        std::vector<bool> seen(n, false);
        if (!augment(r, seen)) return {};
    }
    std::vector<size_t> unknown_of(n);
    for (size_t j = 0; j < n; ++j) unknown_of[static_cast<size_t>(row_of[j])] = j;
    return unknown_of;
}

// The strongly connected components of "unknown j needs unknown l" (l occurs in the row matched
// to j), each listed after every component it needs (Tarjan's order).
std::vector<std::vector<size_t>> solve_order(const std::vector<std::vector<bool>> &nz, const std::vector<size_t> &row_of)
{
    const size_t n = nz.size();
    std::vector<long> index(n, -1), low(n, 0);
    std::vector<bool> on_stack(n, false);
    std::vector<size_t> stack;
    std::vector<std::vector<size_t>> out;
    long counter = 0;
    std::function<void(size_t)> visit = [&](size_t j) {
        index[j] = low[j] = counter++;
        stack.push_back(j);
        on_stack[j] = true;
        for (size_t l = 0; l < n; ++l) {
            if (l == j || !nz[row_of[j]][l]) continue;
            if (index[l] < 0) {
                visit(l);
                low[j] = std::min(low[j], low[l]);
            } else if (on_stack[l]) {
                low[j] = std::min(low[j], index[l]);
            }
        }
        if (low[j] != index[j]) return;
        std::vector<size_t> component;
        size_t l;
        do {
            l = stack.back();
            stack.pop_back();
            on_stack[l] = false;
            component.push_back(l);
        } while (l != j);
        std::sort(component.begin(), component.end());
        out.push_back(component);
    };
    for (size_t j = 0; j < n; ++j)
        if (index[j] < 0) visit(j);
    return out;
}

}  // namespace

ex reduced_if_small(const ex &e)
{
    const double limit = 20000;
    std::map<ex, double, GiNaC::ex_is_less> memo;
    return expanded_terms(e, limit, memo) > limit ? e : trig_reduced(e);
}

exmap initial_state(const MechModel &m)
{
    exmap at;
    for (const auto &q : m.coords) at[q.sym] = q.value;
    for (const auto *list : {&m.params, &m.inputs})
        for (const auto &v : *list) at[v.sym] = v.value;
    at[m.time] = 0;
    return at;
}

LinearSolution solve_linear(const std::vector<ex> &rows, const std::vector<symbol> &x, const std::vector<symbol> &linear_in,
                            const exmap &initial, KinematicSolve mode)
{
    const size_t n = x.size();
    LinearSolution out;
    out.x.assign(n, ex(0));
    auto has_any = [&](const ex &e) {
        for (const auto &s : linear_in)
            if (e.has(s)) return true;
        return false;
    };
    std::vector<std::vector<ex>> Y(rows.size(), std::vector<ex>(n));
    std::vector<ex> z(rows.size());
    exmap zero;
    for (const auto &s : x) zero[s] = 0;
    for (size_t r = 0; r < rows.size(); ++r) {
        for (const auto &s : linear_in) {
            ex c = derivative(rows[r], s);
            if (has_any(c) && has_any(reduced_if_small(c))) {
                out.nonlinear = static_cast<int>(r);
                return out;
            }
        }
        for (size_t j = 0; j < n; ++j) Y[r][j] = reduced_if_small(derivative(rows[r], x[j]));
        z[r] = reduced_if_small(rows[r].subs(zero));
    }
    if (rows.size() != n) {
        out.singular = true;
        return out;
    }
    std::vector<std::vector<bool>> nz(n, std::vector<bool>(n));
    for (size_t r = 0; r < n; ++r)
        for (size_t j = 0; j < n; ++j) nz[r][j] = !Y[r][j].is_zero();
    const std::vector<size_t> unknown_of = perfect_matching(nz);
    if (unknown_of.empty()) {
        out.singular = true;
        return out;
    }
    std::vector<size_t> row_of(n);
    for (size_t r = 0; r < n; ++r) row_of[unknown_of[r]] = r;
    std::vector<bool> solved(n, false);
    for (const std::vector<size_t> &X : solve_order(nz, row_of)) {
        const size_t k = X.size();
        std::vector<size_t> R;
        for (size_t j : X) R.push_back(row_of[j]);
        // r_i: row R[i] without the block's own unknowns, the earlier blocks' solutions put in
        std::vector<ex> rhs;
        for (size_t r : R) {
            ex v = z[r];
            for (size_t j = 0; j < n; ++j)
                if (solved[j] && !Y[r][j].is_zero()) v += Y[r][j] * out.x[j];
            rhs.push_back(v);
        }
        auto B = [&](size_t i, size_t j) { return Y[R[i]][X[j]]; };
        if (k == 1) {
            if (zero_at(B(0, 0), initial)) {
                out.singular = true;
                return out;
            }
            out.x[X[0]] = -rhs[0] / B(0, 0);
        } else if (k <= 3 && mode == KinematicSolve::automatic) {
            const Adjugate a = small_adjugate(k, B);
            const ex det = reduced_if_small(a.det);
            if (zero_at(det, initial)) {
                out.singular = true;
                return out;
            }
            for (size_t i = 0; i < k; ++i) {
                ex num = 0;
                for (size_t j = 0; j < k; ++j) num -= a.adj[i * k + j] * rhs[j];
                out.x[X[i]] = reduced_if_small(num) / det;
            }
        } else {
            std::vector<ex> entries;
            for (size_t i = 0; i < k; ++i)
                for (size_t j = 0; j < k; ++j) entries.push_back(B(i, j));
            if (singular_at(k, entries, initial)) {
                out.singular = true;
                return out;
            }
            const InverseBlock &w = register_inverse_block(k, entries);
            for (size_t i = 0; i < k; ++i) {
                ex v = 0;
                for (size_t j = 0; j < k; ++j) v -= w.W[i * k + j] * rhs[j];
                out.x[X[i]] = v;
            }
        }
        for (size_t j : X) solved[j] = true;
    }
    return out;
}

}  // namespace eomgen
