#include "check/expect_check.h"

#include "symbolic/inverse_blocks.h"

#include "symbolic/builtin_functions.h"

#include <cln/complex.h>
#include <cln/integer_ring.h>
#include <cln/rational_ring.h>
#include <cln/real_ring.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace eomgen {

using namespace GiNaC;

namespace {

// ---------------------------------------------------------------------------------------------
// Small utilities

struct DigitsGuard {
    long old;
    explicit DigitsGuard(long d) : old(GiNaC::Digits) { GiNaC::Digits = d; }
    ~DigitsGuard() { GiNaC::Digits = old; }
    DigitsGuard(const DigitsGuard &) = delete;
    DigitsGuard &operator=(const DigitsGuard &) = delete;
};

const basic *key_of(const ex &e) { return &ex_to<basic>(e); }

// splitmix64: a tiny PRNG whose stream is the same on every platform and in every process.
struct SplitMix64 {
    uint64_t s;
    explicit SplitMix64(uint64_t seed) : s(seed) {}
    uint64_t next()
    {
        uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
};

std::string plural(size_t n, const std::string &one, const std::string &many) { return n == 1 ? one : many; }

// ---------------------------------------------------------------------------------------------
// Shapes

struct Shape {
    bool is_matrix = false;
    unsigned rows = 1, cols = 1;
};

Shape shape_of(const ex &e)
{
    Shape s;
    if (is_a<matrix>(e)) {
        const matrix &m = ex_to<matrix>(e);
        if (!(m.rows() == 1 && m.cols() == 1)) {
            s.is_matrix = true;
            s.rows = m.rows();
            s.cols = m.cols();
        }
    }
    return s;
}

std::string shape_text(const Shape &s)
{
    if (!s.is_matrix) return "a scalar";
    if (s.cols == 1) return "a " + std::to_string(s.rows) + "-vector";
    return "a " + std::to_string(s.rows) + "x" + std::to_string(s.cols) + " matrix";
}

// ---------------------------------------------------------------------------------------------
// One walk over the expression DAG (each distinct node once): its symbols, and whether a matrix
// sits inside a non-matrix expression (an unevaluated matrix product).

class Scanner {
public:
    void scan(const ex &e, bool top = true)
    {
        // A node only we hold (refcount 1: an operand op() just built) cannot be met again;
        // anything else is remembered, and kept alive so that its address stays unique.
        const basic *k = key_of(e);
        if (k->get_refcount() > 1) {
            if (seen_.count(k)) return;
            seen_.emplace(k, e);
        }
        if (is_a<symbol>(e)) {
            symbols.insert(e);
            return;
        }
        if (is_a<matrix>(e)) {
            if (!top) nested_matrix = true;
            for (size_t i = 0; i < e.nops(); ++i) scan(e.op(i), false);
            return;
        }
        for (size_t i = 0; i < e.nops(); ++i) scan(e.op(i), false);
    }
    exset symbols;
    bool nested_matrix = false;

private:
    std::unordered_map<const basic *, ex> seen_;
};

// ---------------------------------------------------------------------------------------------
// Deterministic printing: sums and products ordered by their operands' printed text.

struct TooLong {};

class SortedPrinter {
public:
    explicit SortedPrinter(size_t budget) : budget_(budget) {}

    std::string text(const ex &e)
    {
        Signed s = signed_text(e);
        return charge(s.neg ? "-" + wrap_neg(s) : s.text);
    }

private:
    struct Signed {
        bool neg;
        std::string text;  // the magnitude
        int prec;          // precedence of `text`: 40 sum, 50 product/quotient, 60 power, 100 atom
    };

    size_t budget_;

    // Every text only grows towards the root: one over the budget means the whole is.
    std::string charge(std::string s)
    {
        if (s.size() > budget_) throw TooLong();
        return s;
    }

    static std::string wrap_neg(const Signed &s) { return s.prec < 50 ? "(" + s.text + ")" : s.text; }

    // Text at precedence >= p: parenthesized when its own precedence is lower.
    std::string at_least(const ex &e, int p)
    {
        Signed s = signed_text(e);
        std::string t = s.neg ? "-" + wrap_neg(s) : s.text;
        int prec = s.neg ? 45 : s.prec;
        return charge(prec < p ? "(" + t + ")" : t);
    }

    static std::string numeric_text(const numeric &n)
    {
        std::ostringstream os;
        os << n;
        return os.str();
    }

    Signed signed_text(const ex &e)
    {
        if (is_a<numeric>(e)) {
            const numeric &n = ex_to<numeric>(e);
            if (n.is_real() && n.is_negative()) {
                std::string t = numeric_text(-n);
                return {true, t, n.is_integer() || !n.is_rational() ? 100 : 50};
            }
            if (!n.is_real()) return {false, numeric_text(n), 40};
            return {false, numeric_text(n), n.is_integer() || !n.is_rational() ? 100 : 50};
        }
        if (is_a<symbol>(e)) return {false, ex_to<symbol>(e).get_name(), 100};
        if (is_a<add>(e)) return {false, sum_text(e), 40};
        if (is_a<mul>(e)) return product_text(e);
        if (is_a<power>(e)) return power_text(e);
        if (is_a<function>(e)) {
            std::string t = ex_to<function>(e).get_name() + "(";
            for (size_t i = 0; i < e.nops(); ++i) t += (i ? ", " : "") + text(e.op(i));
            return {false, charge(t + ")"), 100};
        }
        std::ostringstream os;  // constants (Pi, ...) and anything else
        os << e;
        return {false, charge(os.str()), is_a<constant>(e) ? 100 : 40};
    }

    std::string sum_text(const ex &e)
    {
        std::vector<Signed> terms;
        for (size_t i = 0; i < e.nops(); ++i) {
            Signed s = signed_text(e.op(i));
            if (s.prec < 45) s.text = "(" + s.text + ")";  // complex numbers
            terms.push_back(s);
        }
        std::sort(terms.begin(), terms.end(), [](const Signed &a, const Signed &b) {
            if (a.text != b.text) return a.text < b.text;
            return a.neg < b.neg;
        });
        std::string t;
        for (size_t i = 0; i < terms.size(); ++i) {
            if (i == 0)
                t += terms[i].neg ? "-" + terms[i].text : terms[i].text;
            else
                t += (terms[i].neg ? " - " : " + ") + terms[i].text;
            if (t.size() > budget_) throw TooLong();
        }
        return charge(t);
    }

    // Factors by text, parenthesized ones (sums) last: La*Lh*(a + b).
    std::string join_sorted(std::vector<std::string> v)
    {
        std::sort(v.begin(), v.end(), [](const std::string &a, const std::string &b) {
            bool pa = !a.empty() && a[0] == '(', pb = !b.empty() && b[0] == '(';
            if (pa != pb) return pb;
            return a < b;
        });
        std::string t;
        for (size_t i = 0; i < v.size(); ++i) {
            t += (i ? "*" : "") + v[i];
            if (t.size() > budget_) throw TooLong();
        }
        return t;
    }

    Signed product_text(const ex &e)
    {
        numeric coeff = 1;
        std::vector<std::string> num, den;
        for (size_t i = 0; i < e.nops(); ++i) {
            const ex f = e.op(i);
            if (is_a<numeric>(f)) {
                coeff *= ex_to<numeric>(f);
            } else if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_real() &&
                       ex_to<numeric>(f.op(1)).is_negative()) {
                den.push_back(factor_text(pow(f.op(0), -f.op(1))));
            } else {
                num.push_back(factor_text(f));
            }
        }
        bool neg = false;
        if (coeff.is_real() && coeff.is_negative()) {
            neg = true;
            coeff = -coeff;
        }
        std::string c_num, c_den;
        if (coeff.is_rational()) {
            if (coeff.numer() != 1) c_num = numeric_text(coeff.numer());
            if (coeff.denom() != 1) c_den = numeric_text(coeff.denom());
        } else if (coeff != 1) {
            c_num = coeff.is_real() ? numeric_text(coeff) : "(" + numeric_text(coeff) + ")";
        }
        std::string t = join_sorted(num);
        if (!c_num.empty()) t = t.empty() ? c_num : c_num + "*" + t;
        if (t.empty()) t = "1";
        if (!c_den.empty()) den.insert(den.begin(), c_den);
        if (!den.empty()) {
            std::string d;
            if (den.size() == 1) {
                d = den[0];  // one factor: an atom, a power or already parenthesized
            } else {
                std::string first = c_den;
                std::vector<std::string> rest(den.begin() + (c_den.empty() ? 0 : 1), den.end());
                d = join_sorted(rest);
                if (!first.empty()) d = first + "*" + d;
                d = "(" + d + ")";
            }
            t += "/" + d;
        }
        return {neg, charge(t), 50};
    }

    // A factor of a product: sums (and negative / fractional numbers) in parentheses.
    std::string factor_text(const ex &f) { return at_least(f, 50); }

    Signed power_text(const ex &e)
    {
        const ex b = e.op(0), x = e.op(1);
        if (x.is_equal(numeric(1, 2))) return {false, charge("sqrt(" + text(b) + ")"), 100};
        if (is_a<numeric>(x) && ex_to<numeric>(x).is_real() && ex_to<numeric>(x).is_negative()) {
            std::string d = at_least(pow(b, -x), 60);
            return {false, charge("1/" + d), 50};
        }
        std::string bt = at_least(b, 61);
        bool simple_exp = (is_a<numeric>(x) && ex_to<numeric>(x).is_nonneg_integer()) || is_a<symbol>(x);
        std::string xt = simple_exp ? text(x) : "(" + text(x) + ")";
        return {false, charge(bt + "^" + xt), 60};
    }
};

std::string print_bounded(const ex &e, size_t max_chars)
{
    std::string s;
    print_expression_sorted(e, max_chars, &s);
    return s;
}

// ---------------------------------------------------------------------------------------------
// Symbolic stage

void count_nodes(const ex &e, size_t &n, size_t budget)
{
    if (++n > budget) return;
    for (size_t i = 0; i < e.nops() && n <= budget; ++i) count_nodes(e.op(i), n, budget);
}

size_t tree_size(const ex &e, size_t budget)
{
    size_t n = 0;
    count_nodes(e, n, budget);
    return n;
}

// Upper estimate of the number of terms expand() produces for e; `inner` collects the largest
// expansion inside function arguments and non-integer powers, which expand() also performs.
double expanded_terms(const ex &e, double &inner)
{
    const double cap = 1e15;
    if (is_a<add>(e)) {
        double s = 0;
        for (size_t i = 0; i < e.nops(); ++i) s += expanded_terms(e.op(i), inner);
        return std::min(s, cap);
    }
    if (is_a<mul>(e)) {
        double p = 1;
        for (size_t i = 0; i < e.nops(); ++i) p = std::min(p * expanded_terms(e.op(i), inner), cap);
        return p;
    }
    if (is_a<power>(e)) {
        double b = expanded_terms(e.op(0), inner);
        const ex x = e.op(1);
        if (is_a<numeric>(x) && ex_to<numeric>(x).is_pos_integer()) {
            const numeric &n = ex_to<numeric>(x);
            if (n > 10000) return cap;
            int k = n.to_int();
            double c = 1;  // C(b + k - 1, k) monomials of degree k in b terms
            for (int i = 1; i <= k && c < cap; ++i) c = c * (b + i - 1) / i;
            return std::min(c, cap);
        }
        inner = std::max(inner, b);
        inner = std::max(inner, expanded_terms(x, inner));
        return 1;
    }
    for (size_t i = 0; i < e.nops(); ++i) inner = std::max(inner, expanded_terms(e.op(i), inner));
    return 1;
}

bool within_terms(const ex &e, double limit)
{
    double inner = 0;
    double t = expanded_terms(e, inner);
    return std::max(t, inner) <= limit;
}

// sin(u)^n -> sin(u)^(n mod 2) (1 - cos(u)^2)^(n div 2), and likewise sinh^2 = cosh^2 - 1, for
// n >= 2: after expansion, polynomials in sin and cos of the same argument then have a unique form.
ex reduce_squares(const ex &e)
{
    if (is_a<power>(e)) {
        const ex b = e.op(0), x = e.op(1);
        if (is_a<numeric>(x) && ex_to<numeric>(x).is_pos_integer() && ex_to<numeric>(x) >= 2 &&
            ex_to<numeric>(x) <= 1000) {
            int n = ex_to<numeric>(x).to_int();
            if (is_ex_the_function(b, sin)) {
                ex u = reduce_squares(b.op(0));
                return pow(sin(u), n % 2) * pow(1 - pow(cos(u), 2), n / 2);
            }
            if (is_ex_the_function(b, sinh)) {
                ex u = reduce_squares(b.op(0));
                return pow(sinh(u), n % 2) * pow(pow(cosh(u), 2) - 1, n / 2);
            }
        }
    }
    if (e.nops() == 0) return e;
    return e.map(reduce_squares);
}

ex tan_to_sin_cos(const ex &e)
{
    if (e.nops() == 0) return e;
    ex m = e.map(tan_to_sin_cos);
    if (is_ex_the_function(m, tan)) return sin(m.op(0)) / cos(m.op(0));
    if (is_ex_the_function(m, tanh)) return sinh(m.op(0)) / cosh(m.op(0));
    return m;
}

bool has_function(const ex &e)
{
    if (is_a<function>(e)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_function(e.op(i))) return true;
    return false;
}

bool zero_after_reduction(const ex &expanded, const ExpectOptions &o)
{
    if (expanded.is_zero()) return true;
    if (!has_function(expanded)) return false;
    ex r = reduce_squares(expanded);
    if (!within_terms(r, o.symbolic_max_terms)) return false;
    return r.expand().is_zero();
}

bool symbolic_equal(const ex &a, const ex &b, const ExpectOptions &o)
{
    try {
        if (a.is_equal(b)) return true;  // cheap: hashes first, and GiNaC shares equal subtrees
        size_t n = tree_size(a, o.symbolic_max_nodes) + tree_size(b, o.symbolic_max_nodes);
        if (n > o.symbolic_max_nodes) return false;
        ex d = a - b;
        if (d.is_zero()) return true;
        if (!within_terms(d, o.symbolic_max_terms)) return false;
        if (zero_after_reduction(d.expand(), o)) return true;
        if (n > o.normal_max_nodes) return false;
        // Rational functions (and tan): bring to one fraction; its numerator must vanish.
        ex t = tan_to_sin_cos(d);
        if (!within_terms(t, o.symbolic_max_terms / 10)) return false;
        ex nd = t.normal();
        ex num = nd.numer();
        if (!within_terms(num, o.symbolic_max_terms)) return false;
        return zero_after_reduction(num.expand(), o);
    } catch (const std::exception &) {
        return false;  // e.g. a pole met while simplifying: leave it to the numeric stage
    }
}

// ---------------------------------------------------------------------------------------------
// Numeric stage
//
// All open components (both sides) are compiled once into a tape: the distinct nodes of their DAG
// in post-order, children before parents. Each sample point is then one pass over the tape with
// CLN numbers: no hashing, no GiNaC temporaries per point.

struct NotNumeric {
    std::string what;
};

// |re| + |im|: the size of a number, as the sums below order their operands by
cln::cl_R size_of(const cln::cl_N &z) { return cln::abs(cln::realpart(z)) + cln::abs(cln::imagpart(z)); }

// Exact value of a literal: floats at their exact binary value, so they do not lower the precision.
cln::cl_N exact_of(const numeric &n)
{
    if (n.is_rational()) return n.to_cl_N();
    cln::cl_N z = n.to_cl_N();
    return cln::complex(cln::rational(cln::realpart(z)), cln::rational(cln::imagpart(z)));
}

std::string short_text(const ex &e)
{
    std::ostringstream os;
    os << e;
    std::string t = os.str();
    return t.size() > 80 ? t.substr(0, 77) + "..." : t;
}

class Tape {
public:
    explicit Tape(const std::map<ex, size_t, ex_is_less> &var_index) : var_index_(var_index) {}

    uint32_t node(const ex &e)
    {
        // Shared nodes once (remembered by address, kept alive so the address stays unique); a
        // node only we hold (refcount 1: an operand op() just built) cannot be met again.
        const basic *k = key_of(e);
        const bool shared = k->get_refcount() > 1;
        if (shared) {
            auto it = index_.find(k);
            if (it != index_.end()) return it->second;
        }
        Node n;
        if (is_a<numeric>(e)) {
            n.op = Op::Num;
            n.num = exact_of(ex_to<numeric>(e));
        } else if (is_a<symbol>(e)) {
            auto v = var_index_.find(e);
            if (v == var_index_.end()) throw NotNumeric{"symbol '" + ex_to<symbol>(e).get_name() + "' has no value"};
            n.op = Op::Var;
            n.var = v->second;
        } else if (is_a<constant>(e)) {
            ex f = e.evalf();
            if (!is_a<numeric>(f)) throw NotNumeric{"'" + short_text(e) + "' does not evaluate to a number"};
            n.op = Op::Num;
            n.num = ex_to<numeric>(f).to_cl_N();
        } else if (is_a<add>(e) || is_a<mul>(e) || is_a<power>(e) || is_a<function>(e)) {
            n.op = is_a<add>(e) ? Op::Add : is_a<mul>(e) ? Op::Mul : is_a<power>(e) ? Op::Pow : Op::Fn;
            if (n.op == Op::Fn) {
                n.serial = ex_to<function>(e).get_serial();
                n.builtin = builtin_of(e);
                n.source = e;  // for the message if it does not evaluate
            }
            for (size_t i = 0; i < e.nops(); ++i) n.kids.push_back(node(e.op(i)));
        } else {
            throw NotNumeric{std::string("cannot evaluate an object of type ") + ex_to<basic>(e).class_name()};
        }
        nodes_.push_back(std::move(n));
        uint32_t id = static_cast<uint32_t>(nodes_.size() - 1);
        if (shared) {
            index_.emplace(k, id);
            keep_.push_back(e);
        }
        return id;
    }

    // Values of all nodes at one point, and their magnitudes (magnitude()). A node that cannot be
    // computed there (division by zero, log(0), a pole, overflow) is marked bad, and so is
    // everything above it. Throws NotNumeric.
    void evaluate(const std::vector<cln::cl_N> &vars, std::vector<cln::cl_N> &v, std::vector<cln::cl_R> &mag,
                  std::vector<char> &bad) const
    {
        v.assign(nodes_.size(), cln::cl_N(0));
        mag.assign(nodes_.size(), cln::cl_R(0));
        bad.assign(nodes_.size(), 0);
        for (size_t i = 0; i < nodes_.size(); ++i) {
            const Node &n = nodes_[i];
            bool skip = false;
            for (uint32_t k : n.kids) skip = skip || bad[k];
            if (skip) {
                bad[i] = 1;
                continue;
            }
            try {
                v[i] = compute(n, vars, v);
                mag[i] = magnitude(n, v, mag, i);
            } catch (const NotNumeric &) {
                throw;
            } catch (const std::exception &) {
                bad[i] = 1;
            }
        }
    }

    size_t size() const { return nodes_.size(); }

private:
    enum class Op { Num, Var, Add, Mul, Pow, Fn };
    struct Node {
        Op op = Op::Num;
        cln::cl_N num;
        size_t var = 0;
        unsigned serial = 0;
        const BuiltinFunction *builtin = nullptr;  // Fn: its entry in the function table, if any
        std::vector<uint32_t> kids;
        ex source;
    };

    // The node evaluated with every term at its absolute value: a sum the sum of its operands'
    // magnitudes, a product their product, a positive integer power the power of its base's; a
    // number, a variable, a function's value and any other power count as one term, their own
    // absolute value (a grouped sum is its sum). Never below |value|, so a zero magnitude means
    // the value is 0. The scale of the comparison: what rounding and a wrong term are relative to,
    // in whatever units the terms are.
    static cln::cl_R magnitude(const Node &n, const std::vector<cln::cl_N> &v, const std::vector<cln::cl_R> &mag, size_t i)
    {
        switch (n.op) {
        case Op::Add:
        case Op::Mul: {
            cln::cl_R r = mag[n.kids[0]];
            for (size_t i = 1; i < n.kids.size(); ++i) r = n.op == Op::Add ? r + mag[n.kids[i]] : r * mag[n.kids[i]];
            return r;
        }
        case Op::Pow: {
            const cln::cl_N &x = v[n.kids[1]];
            if (cln::instanceof(x, cln::cl_I_ring) && cln::plusp(cln::the<cln::cl_I>(x)))
                return cln::expt(mag[n.kids[0]], cln::the<cln::cl_I>(x));
            break;
        }
        case Op::Fn:
            if (n.builtin != nullptr && n.builtin->id == Builtin::group) return mag[n.kids[0]];
            break;
        default:
            break;
        }
        return size_of(v[i]);
    }

    static cln::cl_N compute(const Node &n, const std::vector<cln::cl_N> &vars, const std::vector<cln::cl_N> &v)
    {
        switch (n.op) {
        case Op::Num:
            return n.num;
        case Op::Var:
            return vars[n.var];
        case Op::Add:
        case Op::Mul: {
            if (n.kids.size() < 3) {  // a + b and a * b round alike in either order
                const cln::cl_N &x = v[n.kids[0]], &y = v[n.kids[1]];
                return n.op == Op::Add ? x + y : x * y;
            }
            // GiNaC's operand order follows its hashes, which change from process to process;
            // combining the operands in an order fixed by their values makes every rounding, and
            // so every result, the same in every process. By magnitude first, so that a sum and
            // its negation (GiNaC may keep either) round symmetrically.
            std::vector<std::pair<cln::cl_R, const cln::cl_N *>> ops;
            ops.reserve(n.kids.size());
            for (uint32_t k : n.kids) {
                const cln::cl_N &z = v[k];
                ops.emplace_back(size_of(z), &z);
            }
            std::sort(ops.begin(), ops.end(), [](const auto &a, const auto &b) {
                if (a.first != b.first) return a.first < b.first;
                cln::cl_R ra = cln::realpart(*a.second), rb = cln::realpart(*b.second);
                if (ra != rb) return ra < rb;
                return cln::imagpart(*a.second) < cln::imagpart(*b.second);
            });
            cln::cl_N r = *ops[0].second;
            for (size_t i = 1; i < ops.size(); ++i) r = n.op == Op::Add ? r + *ops[i].second : r * *ops[i].second;
            return r;
        }
        case Op::Pow: {
            const cln::cl_N &b = v[n.kids[0]], &x = v[n.kids[1]];
            if (cln::instanceof(x, cln::cl_I_ring)) return cln::expt(b, cln::the<cln::cl_I>(x));  // exact powers
            if (cln::zerop(b) && cln::instanceof(x, cln::cl_R_ring) && cln::plusp(cln::the<cln::cl_R>(x))) return 0;
            if (x == cln::cl_RA(1) / 2) return builtin(Builtin::sqrt).precise(&b);
            // -cl_RA(1): CLN makes a fixnum by shifting its value, undefined for a negative int
            if (x == -cln::cl_RA(1) / 2) return 1 / builtin(Builtin::sqrt).precise(&b);
            const cln::cl_N base_exponent[2] = {b, x};
            return builtin(Builtin::pow).precise(base_exponent);
        }
        case Op::Fn: {
            try {
                if (n.builtin != nullptr) {
                    cln::cl_N args[2];  // the table's functions take one or two
                    for (size_t i = 0; i < n.kids.size(); ++i) args[i] = v[n.kids[i]];
                    return precise_value(*n.builtin, args);
                }
                exvector numbers;  // a function outside the table (conjugate)
                for (uint32_t k : n.kids) numbers.push_back(numeric(v[k]));
                return numeric_value(function(n.serial, numbers));
            } catch (const NoValue &) {
                throw NotNumeric{"'" + short_text(n.source) + "' does not evaluate to a number"};
            }
        }
        }
        return 0;
    }

    const std::map<ex, size_t, ex_is_less> &var_index_;
    std::deque<Node> nodes_;  // a deque: growing never copies the nodes
    std::unordered_map<const basic *, uint32_t> index_;
    std::vector<ex> keep_;
};

// The tape at var_values, each inverse block's W (at var_index of its W[0] on) first, from its B
// there (which may hold the W of the blocks before it); false where a B is singular or cannot be
// computed. Throws NotNumeric.
bool evaluate_with_blocks(const Tape &tape, const std::vector<const InverseBlock *> &blocks,
                          const std::vector<std::vector<uint32_t>> &block_roots, const std::map<ex, size_t, ex_is_less> &var_index,
                          std::vector<cln::cl_N> &var_values, std::vector<cln::cl_N> &values, std::vector<cln::cl_R> &magnitudes,
                          std::vector<char> &bad_node)
{
    bool regular = true;
    for (size_t k = 0; k < blocks.size() && regular; ++k) {
        tape.evaluate(var_values, values, magnitudes, bad_node);
        std::vector<numeric> B, W;
        for (uint32_t id : block_roots[k]) {
            regular = regular && !bad_node[id];
            B.push_back(regular ? numeric(values[id]) : numeric(0));
        }
        regular = regular && invert_numeric(blocks[k]->k, B, W);
        size_t at = var_index.at(blocks[k]->W[0]);
        for (size_t i = 0; regular && i < W.size(); ++i) var_values[at + i] = W[i].to_cl_N();
    }
    if (regular) tape.evaluate(var_values, values, magnitudes, bad_node);
    return regular;
}

// A variable's sampling grid: values m * 10^k with m in [m_lo, m_hi].
struct Grid {
    long long m_lo = 0, m_hi = 0;
    int k = 0;
};

double pow10i(int k)
{
    double r = 1;
    for (int i = 0; i < (k < 0 ? -k : k); ++i) r *= 10;
    return k < 0 ? 1 / r : r;
}

// Roughly 10^12 to 10^13 grid values across the range, never more than 15 significant digits.
// A coarse grid would hide a periodic term: sin(2 pi 50 t) vanishes at every t on a grid of
// 0.01, so an expect line that drops a 50 Hz drive would hold at every point; on this grid a
// term of a frequency below about 10^10 per unit of the range vanishes at no point but by
// chance.
bool make_grid(double lo, double hi, Grid *g)
{
    double width = hi - lo;
    double mag = std::max(std::fabs(lo), std::fabs(hi));
    int k_mag = mag > 0 ? static_cast<int>(std::floor(std::log10(mag))) - 15 : -300;
    int k;
    if (width > 0)
        k = std::max(static_cast<int>(std::floor(std::log10(width))) - 12, k_mag);
    else
        k = std::max(mag > 0 ? static_cast<int>(std::floor(std::log10(mag))) - 12 : 0, k_mag);
    if (k < -300 || k > 300) return false;
    double scale = pow10i(-k);  // exact for k in [-22, 0]
    auto to_m = [&](double v) { return k <= 0 ? v * scale : v / pow10i(k); };
    if (width > 0) {
        g->m_lo = static_cast<long long>(std::ceil(to_m(lo)));
        g->m_hi = static_cast<long long>(std::floor(to_m(hi)));
        if (g->m_lo > g->m_hi) g->m_lo = g->m_hi = static_cast<long long>(std::llround(to_m(lo)));
    } else {
        g->m_lo = g->m_hi = static_cast<long long>(std::llround(to_m(lo)));
    }
    g->k = k;
    return true;
}

numeric grid_value(long long m, int k)
{
    numeric v(static_cast<long>(m));
    return k >= 0 ? v * numeric(10).power(k) : v / numeric(10).power(-k);
}

std::string grid_text(long long m, int k)
{
    bool neg = m < 0;
    std::string digits = std::to_string(neg ? -m : m);
    std::string t;
    if (k >= 0) {
        t = digits == "0" ? "0" : digits + std::string(static_cast<size_t>(k), '0');
    } else {
        size_t frac = static_cast<size_t>(-k);
        if (digits.size() <= frac) digits = std::string(frac + 1 - digits.size(), '0') + digits;
        t = digits.substr(0, digits.size() - frac) + "." + digits.substr(digits.size() - frac);
        while (!t.empty() && t.back() == '0') t.pop_back();
        if (!t.empty() && t.back() == '.') t.pop_back();
    }
    return (neg && t != "0" ? "-" : "") + t;
}

// 2 significant digits, exponent without padding: 1.2e-1, -3.0e2, 0.
std::string residual_number(const numeric &r)
{
    if (r.is_zero()) return "0";
    if (abs(r) > numeric("1e300")) return r.is_negative() ? "-inf" : "inf";  // beyond double: only say so
    if (abs(r) < numeric("1e-300")) return r.is_negative() ? "-1e-300" : "1e-300";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1e", r.to_double());
    std::string s(buf);
    size_t e = s.find('e');
    if (e == std::string::npos) return s;
    std::string mant = s.substr(0, e), ex = s.substr(e + 1);
    bool eneg = !ex.empty() && ex[0] == '-';
    if (!ex.empty() && (ex[0] == '-' || ex[0] == '+')) ex = ex.substr(1);
    while (ex.size() > 1 && ex[0] == '0') ex = ex.substr(1);
    return mant + "e" + (eneg ? "-" : "") + ex;
}

double clamp_double(const numeric &n)
{
    numeric r = n.real();
    if (r > numeric("1e300")) return HUGE_VAL;
    if (r < numeric("-1e300")) return -HUGE_VAL;
    return r.to_double();
}

struct Component {
    std::string label;
    ex a, b;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

bool print_expression_sorted(const ex &e, size_t max_chars, std::string *out)
{
    SortedPrinter p(max_chars * 4 + 64);
    try {
        std::string s = p.text(e);
        if (s.size() > max_chars) {
            *out = s.substr(0, max_chars) + " ... (cut; " + std::to_string(s.size()) + " characters)";
            return false;
        }
        *out = s;
        return true;
    } catch (const TooLong &) {
        *out = "<too large to print: over " + std::to_string(max_chars * 4) + " characters>";
        return false;
    }
}

ExpectResult check_expect(const ex &derived, const ex &expected, const std::vector<ExpectVariable> &vars)
{
    return check_expect(derived, expected, vars, ExpectOptions());
}

namespace {

ExpectResult check_expect_impl(const ex &derived_in, const ex &expected_in, const std::vector<ExpectVariable> &vars,
                               const ExpectOptions &o)
{
    ExpectResult res;

    // Symbols, and unevaluated matrix products.
    Scanner sd, se;
    sd.scan(derived_in);
    se.scan(expected_in);
    ex derived = derived_in, expected = expected_in;
    for (int side = 0; side < 2; ++side) {
        ex &e = side == 0 ? derived : expected;
        if (!(side == 0 ? sd : se).nested_matrix || is_a<matrix>(e)) continue;
        try {
            e = e.evalm();
        } catch (const std::exception &x) {
            res.error = ExpectError::shape;
            res.shape_error = std::string("the ") + (side == 0 ? "derived" : "expected") +
                              " value is not a valid matrix expression: " + x.what();
            return res;
        }
    }

    // Shapes.
    Shape shd = shape_of(derived), she = shape_of(expected);
    if (shd.is_matrix != she.is_matrix || shd.rows != she.rows || shd.cols != she.cols) {
        res.error = ExpectError::shape;
        res.shape_error = "shape mismatch: the derived value is " + shape_text(shd) + ", the expected value is " +
                          shape_text(she);
        return res;
    }

    // The inverse blocks whose W either side holds: their values come from their B at each point.
    const std::vector<const InverseBlock *> blocks = inverse_blocks_in({derived, expected});

    // Unknown symbols.
    exset known;
    for (const auto &v : vars) known.insert(v.sym);
    for (const InverseBlock *b : blocks) known.insert(b->W.begin(), b->W.end());
    std::set<std::string> known_names;
    for (const auto &v : vars) known_names.insert(v.sym.get_name());
    auto unknown_names = [&](const exset &syms) {
        std::vector<std::string> names;
        for (const ex &s : syms) {
            if (known.count(s)) continue;
            std::string name = ex_to<symbol>(s).get_name();
            std::string shown = "'" + name + "'";
            if (known_names.count(name)) shown += " (another symbol of the same name as a variable)";
            names.push_back(shown);
        }
        std::sort(names.begin(), names.end());
        names.erase(std::unique(names.begin(), names.end()), names.end());
        return names;
    };
    std::vector<std::string> ud = unknown_names(sd.symbols), ue = unknown_names(se.symbols);
    if (!ud.empty() || !ue.empty()) {
        auto list = [](const std::vector<std::string> &v) {
            std::string t;
            for (size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + v[i];
            return t;
        };
        std::string msg;
        if (!ud.empty()) msg += "the derived value uses unknown " + plural(ud.size(), "symbol ", "symbols ") + list(ud);
        if (!ue.empty())
            msg += (msg.empty() ? "the expected value uses unknown " : "; the expected value uses unknown ") +
                   plural(ue.size(), "symbol ", "symbols ") + list(ue);
        res.error = ExpectError::unknown_symbol;
        res.shape_error = msg;
        return res;
    }

    // Sampling ranges.
    std::vector<Grid> grids(vars.size());
    for (size_t i = 0; i < vars.size(); ++i) {
        const ExpectVariable &v = vars[i];
        if (!std::isfinite(v.lo) || !std::isfinite(v.hi) || v.lo > v.hi || !make_grid(v.lo, v.hi, &grids[i])) {
            res.error = ExpectError::bad_range;
            res.shape_error = "the sampling range of '" + v.sym.get_name() + "' is empty or not finite";
            return res;
        }
    }

    // Components, row-major.
    std::vector<Component> comps;
    if (shd.is_matrix) {
        const matrix &md = ex_to<matrix>(derived), &me = ex_to<matrix>(expected);
        for (unsigned i = 0; i < shd.rows; ++i)
            for (unsigned j = 0; j < shd.cols; ++j) {
                std::string label = shd.cols == 1 ? "[" + std::to_string(i + 1) + "]"
                                                  : "[" + std::to_string(i + 1) + "," + std::to_string(j + 1) + "]";
                comps.push_back({label, md(i, j), me(i, j)});
            }
    } else {
        ex a = is_a<matrix>(derived) ? ex_to<matrix>(derived)(0, 0) : derived;
        ex b = is_a<matrix>(expected) ? ex_to<matrix>(expected)(0, 0) : expected;
        comps.push_back({"", a, b});
    }
    res.components = comps.size();

    // Stage 1: symbolic.
    std::vector<size_t> open;
    for (size_t c = 0; c < comps.size(); ++c) {
        if (symbolic_equal(comps[c].a, comps[c].b, o))
            ++res.proved_symbolically;
        else
            open.push_back(c);
    }
    if (open.empty()) {
        res.equal = true;
        res.method = "simplification";
        return res;
    }

    // Stage 2: random points shared by the open components.
    const numeric tol = numeric(10).power(o.tolerance_exponent);
    const size_t want = std::max<size_t>(1, o.points);
    const size_t max_attempts = want * std::max<size_t>(1, o.max_attempts_per_point);
    SplitMix64 rng(o.seed);

    struct Sample {
        std::vector<std::string> var_text;
        std::vector<numeric> a, b;  // per open component
        std::vector<numeric> scale;  // per open component: the magnitudes of both sides added
    };
    std::map<ex, size_t, ex_is_less> var_index;
    for (size_t i = 0; i < vars.size(); ++i) var_index.emplace(vars[i].sym, i);  // the first of duplicates
    size_t nvalues = vars.size();
    for (const InverseBlock *b : blocks)
        for (const symbol &w : b->W) var_index.emplace(w, nvalues++);
    Tape tape(var_index);
    std::vector<std::pair<uint32_t, uint32_t>> roots;
    std::vector<std::vector<uint32_t>> block_roots(blocks.size());
    try {
        for (size_t c : open) roots.push_back({tape.node(comps[c].a), tape.node(comps[c].b)});
        for (size_t k = 0; k < blocks.size(); ++k)
            for (const ex &e : blocks[k]->B) block_roots[k].push_back(tape.node(e));
    } catch (const NotNumeric &n) {
        res.error = ExpectError::not_numeric;
        res.shape_error = "cannot evaluate numerically: " + n.what;
        return res;
    }

    res.evaluated_nodes = tape.size();
    std::vector<Sample> samples;
    std::vector<size_t> bad(open.size(), 0);
    std::vector<cln::cl_N> var_values(nvalues), values;
    std::vector<cln::cl_R> magnitudes;
    std::vector<char> bad_node;
    size_t attempts = 0;
    while (samples.size() < want && attempts < max_attempts) {
        ++attempts;
        Sample s;
        for (size_t i = 0; i < vars.size(); ++i) {
            const Grid &g = grids[i];
            uint64_t span = static_cast<uint64_t>(g.m_hi - g.m_lo) + 1;
            long long m = g.m_lo + static_cast<long long>(rng.next() % span);
            var_values[i] = as_float(grid_value(m, g.k).to_cl_N());
            s.var_text.push_back(vars[i].sym.get_name() + "=" + grid_text(m, g.k));
        }
        try {
            if (!evaluate_with_blocks(tape, blocks, block_roots, var_index, var_values, values, magnitudes, bad_node)) {
                for (size_t &b : bad) ++b;  // a B singular or not computable here: another point
                continue;
            }
        } catch (const NotNumeric &n) {
            res.error = ExpectError::not_numeric;
            res.shape_error = "cannot evaluate numerically: " + n.what;
            return res;
        }
        bool ok = true;
        for (size_t c = 0; c < open.size(); ++c) {
            if (bad_node[roots[c].first] || bad_node[roots[c].second]) {
                ++bad[c];
                ok = false;
                continue;
            }
            numeric a(values[roots[c].first]), b(values[roots[c].second]);
            numeric scale(magnitudes[roots[c].first] + magnitudes[roots[c].second]);
            if (abs(a.imag()) > tol * scale || abs(b.imag()) > tol * scale) {
                ++bad[c];
                ok = false;
                continue;
            }
            s.a.push_back(a);
            s.b.push_back(b);
            s.scale.push_back(scale);
        }
        if (ok) samples.push_back(std::move(s));
    }
    const size_t need = std::min<size_t>(want, std::max<unsigned>(1, o.min_points));
    if (samples.size() < need) {
        size_t worst = static_cast<size_t>(std::max_element(bad.begin(), bad.end()) - bad.begin());
        const std::string &label = comps[open[worst]].label;
        res.error = ExpectError::no_valid_points;
        res.shape_error = "only " + std::to_string(samples.size()) + " of " + std::to_string(attempts) +
                          " sample points give real, finite values on both sides of " +
                          (label.empty() ? "the expression" : "component " + label) +
                          " (need " + std::to_string(need) + "); narrow the variables' sampling ranges";
        return res;
    }
    res.points = samples.size();
    res.method = std::to_string(samples.size()) + plural(samples.size(), " random point", " random points") + " at " +
                 std::to_string(o.digits) + " digits";

    size_t first_fail = SIZE_MAX, first_worst = 0;
    for (size_t c = 0; c < open.size(); ++c) {
        bool pass = true;
        size_t worst = 0;
        double worst_rel = -1;  // as a double: rounding noise cannot pick another point
        for (size_t p = 0; p < samples.size(); ++p) {
            const numeric &a = samples[p].a[c], &b = samples[p].b[c], &scale = samples[p].scale[c];
            numeric d = abs(a - b);
            if (d > tol * scale) pass = false;
            double rel = d.is_zero() ? 0 : (d / scale).to_double();  // in [0, 1]; scale is 0 only where a = b = 0
            if (rel > worst_rel) {
                worst_rel = rel;
                worst = p;
            }
        }
        if (!pass) {
            res.failing_components.push_back(comps[open[c]].label);
            if (first_fail == SIZE_MAX) {
                first_fail = c;
                first_worst = worst;
            }
        }
    }
    if (first_fail == SIZE_MAX) {
        res.equal = true;
        return res;
    }

    // Report the first failing component at its worst point.
    const Component &comp = comps[open[first_fail]];
    const Sample &s = samples[first_worst];
    const numeric &a = s.a[first_fail], &b = s.b[first_fail];
    res.component = comp.label;
    res.derived_text = print_bounded(comp.a, o.max_text);
    res.expected_text = print_bounded(comp.b, o.max_text);
    res.derived_value = clamp_double(a);
    res.expected_value = clamp_double(b);
    Scanner sc;
    sc.scan(comp.a);
    sc.scan(comp.b);
    std::string point;
    for (size_t i = 0; i < vars.size(); ++i) {
        if (!sc.symbols.count(vars[i].sym)) continue;
        bool dup = false;  // the same symbol listed twice in vars
        for (size_t j = 0; j < i; ++j) dup = dup || vars[j].sym.is_equal(vars[i].sym);
        if (dup) continue;
        point += (point.empty() ? "" : ", ") + s.var_text[i];
    }
    res.point_text = point;
    res.residual_text = residual_number((a - b).real()) + (point.empty() ? " (at every point)" : " at " + point);
    return res;
}

}  // namespace

ExpectResult check_expect(const ex &derived, const ex &expected, const std::vector<ExpectVariable> &vars,
                          const ExpectOptions &o)
{
    DigitsGuard digits(o.digits);
    try {
        return check_expect_impl(derived, expected, vars, o);
    } catch (const std::exception &x) {  // nothing expected here; never let GiNaC or CLN abort the caller
        ExpectResult res;
        res.error = ExpectError::internal;
        res.shape_error = std::string("the comparison failed: ") + x.what();
        return res;
    }
}

bool zero_at_point(const ex &e, const exmap &at, const ExpectOptions &o)
{
    DigitsGuard digits(o.digits);
    try {
        std::map<ex, size_t, ex_is_less> var_index;
        std::vector<cln::cl_N> var_values;
        for (const auto &kv : at) {
            if (!is_a<symbol>(kv.first) || !is_a<numeric>(kv.second)) continue;
            var_index.emplace(kv.first, var_values.size());
            var_values.push_back(as_float(exact_of(ex_to<numeric>(kv.second))));
        }
        const std::vector<const InverseBlock *> blocks = inverse_blocks_in({e});
        for (const InverseBlock *b : blocks)
            for (const symbol &w : b->W) {
                var_index.emplace(w, var_values.size());
                var_values.push_back(0);
            }
        Tape tape(var_index);
        const uint32_t root = tape.node(e);
        std::vector<std::vector<uint32_t>> block_roots(blocks.size());
        for (size_t k = 0; k < blocks.size(); ++k)
            for (const ex &b : blocks[k]->B) block_roots[k].push_back(tape.node(b));
        std::vector<cln::cl_N> values;
        std::vector<cln::cl_R> magnitudes;
        std::vector<char> bad_node;
        if (!evaluate_with_blocks(tape, blocks, block_roots, var_index, var_values, values, magnitudes, bad_node) || bad_node[root])
            return false;
        const numeric v(values[root]), tol_scale = numeric(10).power(o.tolerance_exponent) * numeric(magnitudes[root]);
        return abs(v.real()) <= tol_scale && abs(v.imag()) <= tol_scale;
    } catch (const NotNumeric &) {
        return false;
    } catch (const std::exception &) {
        return false;
    }
}

}  // namespace eomgen
