#include "symbolic/scope.h"

#include "lang/budget.h"
#include "symbolic/functions.h"
#include "symbolic/matrix_ops.h"
#include "symbolic/mechanical_functions.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <set>

namespace eomgen {

using GiNaC::ex;

Scope::Scope()
{
    entries_["pi"] = {"constant", GiNaC::Pi, {}};
}

void Scope::declare(const std::string &name, SourcePos pos, const std::string &kind, const ex &value)
{
    if (const char *why = reserved_c_name(name))
        throw SourceError(pos, "'" + name + "' is reserved in the emitted C (" + why + "); choose another name");
    size_t lo = 0, hi = 0;
    if (is_language_function(name, &lo, &hi) || name == "der" || is_mechanical_function(name))
        throw SourceError(pos, "'" + name + "' is a built-in function and cannot be declared");
    auto it = entries_.find(name);
    if (it != entries_.end()) {
        if (it->second.pos.line == 0) throw SourceError(pos, "'" + name + "' is a built-in name and cannot be redeclared");
        throw SourceError(pos, "redefinition of '" + name + "' (already declared as " + it->second.kind + " on line " +
                                   std::to_string(it->second.pos.line) + ")");
    }
    // a let's value is one group wherever it is used, as if written in parentheses
    entries_[name] = {kind, kind == "let" ? grouped(value) : value, pos};
}

const ScopeEntry *Scope::find(const std::string &name) const
{
    auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
}

GiNaC::numeric parse_number(const std::string &s)
{
    // mantissa digits / 10^(fraction digits) * 10^exponent, all exact
    std::string digits;
    long scale = 0;
    size_t i = 0;
    for (; i < s.size() && s[i] != 'e' && s[i] != 'E'; ++i) {
        if (s[i] == '.') continue;
        digits += s[i];
    }
    size_t dot = s.find('.');
    if (dot != std::string::npos) scale = -static_cast<long>((i - dot - 1));
    if (i < s.size()) scale += std::stol(s.substr(i + 1));
    // The digits in chunks of 18 through machine integers: GiNaC's numeric(const char *) reads
    // any number syntax through CLN's reader, code a small model would run for nothing else.
    GiNaC::numeric value = 0;
    for (size_t k = 0; k < digits.size(); k += 18) {
        const size_t len = std::min<size_t>(18, digits.size() - k);
        long chunk = 0, base = 1;
        for (size_t j = k; j < k + len; ++j) chunk = chunk * 10 + (digits[j] - '0'), base *= 10;
        value = value * GiNaC::numeric(base) + GiNaC::numeric(chunk);
    }
    return value * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(scale));
}

GiNaC::numeric literal_value(const Expr &e, const std::string &what)
{
    if (e.kind == Expr::Kind::Number) return parse_number(e.text);
    if (e.kind == Expr::Kind::Negate && e.args[0]->kind == Expr::Kind::Number) return -parse_number(e.args[0]->text);
    throw SourceError(e.pos, what + " must be a number (a numeric literal such as 9.81 or -2e-3)");
}

void Scope::declare_constant(const std::string &name, SourcePos pos, const ex &value, const ex &approx)
{
    declare(name, pos, "constant", value);
    entries_[name].approx = approx;
    entries_[name].has_approx = true;
}

void Scope::declare_derivatives(const std::string &coordinate, const ex &speed, const ex &acceleration)
{
    derivatives_[coordinate] = {speed, acceleration};
}

void Scope::declare_speed_derivative(const std::string &speed, const ex &acceleration)
{
    speed_derivatives_[speed] = acceleration;
}

bool Scope::is_mechanical_call(const Expr &e) const
{
    return mechanical_ && e.kind == Expr::Kind::Call && is_mechanical_function(e.text);
}

namespace {

using GiNaC::matrix;

[[noreturn]] void shape_error(const Expr &e, const std::string &msg) { throw SourceError(e.pos, msg); }

ex multiply(const Expr &e, const ex &a, const ex &b)
{
    if (is_scalar(a) && is_scalar(b)) return a * b;
    if (is_scalar(a)) return scaled(GiNaC::ex_to<matrix>(b), a);
    if (is_scalar(b)) return scaled(GiNaC::ex_to<matrix>(a), b);
    const matrix &A = GiNaC::ex_to<matrix>(a), &B = GiNaC::ex_to<matrix>(b);
    if (is_transform(a) && is_vector3(b)) {  // a point given in frame a, to the frame a is relative to
        return sum(product(rotation_of(a), B), origin_of(a));
    }
    if (A.cols() != B.rows())
        shape_error(e, "cannot multiply a " + shape_name(a) + " by a " + shape_name(b));
    return product(A, B);
}

ex add_or_subtract(const Expr &e, const ex &a, const ex &b, bool subtract)
{
    if (is_scalar(a) && is_scalar(b)) return subtract ? a - b : a + b;
    if (is_scalar(a) || is_scalar(b) || GiNaC::ex_to<matrix>(a).rows() != GiNaC::ex_to<matrix>(b).rows() ||
        GiNaC::ex_to<matrix>(a).cols() != GiNaC::ex_to<matrix>(b).cols())
        shape_error(e, std::string("cannot ") + (subtract ? "subtract" : "add") + " a " + shape_name(b) +
                           (subtract ? " from" : " to") + " a " + shape_name(a));
    const matrix &A = GiNaC::ex_to<matrix>(a), &B = GiNaC::ex_to<matrix>(b);
    return subtract ? difference(A, B) : sum(A, B);
}

}  // namespace

ex Scope::build_der(const Expr &e) const
{
    if (e.args.size() != 1) throw SourceError(e.pos, "der() takes one coordinate");
    const Expr &a = *e.args[0];
    if (a.kind == Expr::Kind::Name && speed_derivatives_.count(a.text)) {
        if (!accelerations_allowed_)
            throw SourceError(e.pos, "der(" + a.text + ") (the rate of a speed) is only allowed in expect lines");
        return speed_derivatives_.at(a.text);
    }
    if (a.kind == Expr::Kind::Name) {
        auto it = derivatives_.find(a.text);
        if (it == derivatives_.end())
            throw SourceError(a.pos, "der(" + a.text + "): '" + a.text + "' is not a coordinate of a mechanical model");
        return it->second.first;
    }
    if (a.kind == Expr::Kind::Call && a.text == "der" && a.args.size() == 1 && a.args[0]->kind == Expr::Kind::Name) {
        auto it = derivatives_.find(a.args[0]->text);
        if (it == derivatives_.end())
            throw SourceError(a.args[0]->pos, "der(der(" + a.args[0]->text + ")): '" + a.args[0]->text +
                                                  "' is not a coordinate of a mechanical model");
        if (!accelerations_allowed_)
            throw SourceError(e.pos, "der(der(" + a.args[0]->text + ")) (an acceleration) is only allowed in expect lines");
        return it->second.second;
    }
    throw SourceError(a.pos, "der() takes the name of a coordinate (or der(der(q)) for its acceleration)");
}

// One operand chain: an unparenthesized run of + and - (or of * and /) is built as one n-ary
// GiNaC sum (product), not pairwise: building a + b + c ... pairwise copies the growing sum once
// per term. ops[i] is the Binary node that applies operands[i + 1].
struct Scope::Operands {
    std::vector<const Expr *> operands, ops;
};

namespace {

bool is_additive(const Expr &e) { return e.kind == Expr::Kind::Binary && (e.text == "+" || e.text == "-"); }
bool is_multiplicative(const Expr &e) { return e.kind == Expr::Kind::Binary && (e.text == "*" || e.text == "/"); }

Scope::Operands chain_of(const Expr &top, bool (*member)(const Expr &))
{
    Scope::Operands c;
    const Expr *cur = &top;
    while (member(*cur) && (cur == &top || !cur->parenthesized)) {
        c.ops.push_back(cur);
        c.operands.push_back(cur->args[1].get());
        cur = cur->args[0].get();
    }
    c.operands.push_back(cur);
    std::reverse(c.operands.begin(), c.operands.end());
    std::reverse(c.ops.begin(), c.ops.end());
    return c;
}

ex divide(const Expr &op, const ex &a, const ex &b)
{
    if (!is_scalar(b)) shape_error(op, "cannot divide by a " + shape_name(b));
    if (b.is_zero()) throw SourceError(op.pos, "division by zero");
    return is_scalar(a) ? a / b : ex(GiNaC::ex_to<matrix>(a).mul_scalar(1 / b));
}

ex sum_chain(const Scope::Operands &c, const std::vector<ex> &v)
{
    if (std::all_of(v.begin(), v.end(), [](const ex &x) { return is_scalar(x); })) {
        GiNaC::exvector terms{v[0]};
        for (size_t i = 0; i < c.ops.size(); ++i) terms.push_back(c.ops[i]->text == "-" ? -v[i + 1] : v[i + 1]);
        return GiNaC::add(terms);
    }
    ex acc = v[0];
    for (size_t i = 0; i < c.ops.size(); ++i) acc = add_or_subtract(*c.ops[i], acc, v[i + 1], c.ops[i]->text == "-");
    return acc;
}

ex product_chain(const Scope::Operands &c, const std::vector<ex> &v)
{
    if (std::all_of(v.begin(), v.end(), [](const ex &x) { return is_scalar(x); })) {
        GiNaC::exvector factors{v[0]};
        for (size_t i = 0; i < c.ops.size(); ++i) {
            if (c.ops[i]->text == "/" && v[i + 1].is_zero()) throw SourceError(c.ops[i]->pos, "division by zero");
            factors.push_back(c.ops[i]->text == "/" ? GiNaC::pow(v[i + 1], -1) : v[i + 1]);
        }
        return GiNaC::mul(factors);
    }
    ex acc = v[0];
    for (size_t i = 0; i < c.ops.size(); ++i)
        acc = c.ops[i]->text == "/" ? divide(*c.ops[i], acc, v[i + 1]) : multiply(*c.ops[i], acc, v[i + 1]);
    return acc;
}

ex list_value(const Expr &e, const std::vector<ex> &items)
{
    if (std::all_of(items.begin(), items.end(), [](const ex &x) { return is_scalar(x); })) {
        matrix v(static_cast<unsigned>(items.size()), 1);
        for (size_t i = 0; i < items.size(); ++i) v(static_cast<unsigned>(i), 0) = items[i];
        return v;
    }
    // a list of equally long row lists is a matrix
    unsigned cols = 0;
    for (size_t i = 0; i < items.size(); ++i) {
        if (!is_matrix(items[i], 0, 1) || (i > 0 && GiNaC::ex_to<matrix>(items[i]).rows() != cols))
            throw SourceError(e.args[i]->pos, "a matrix is written as a list of equally long rows: [[a, b], [c, d]]");
        cols = GiNaC::ex_to<matrix>(items[i]).rows();
    }
    matrix m(static_cast<unsigned>(items.size()), cols);
    for (size_t i = 0; i < items.size(); ++i)
        for (unsigned j = 0; j < cols; ++j) m(static_cast<unsigned>(i), j) = GiNaC::ex_to<matrix>(items[i])(j, 0);
    return m;
}

// What a number in the model must be: real, and a finite double once rounded.
void check_number(const GiNaC::numeric &n, const Expr &at)
{
    if (!n.is_real())
        throw SourceError(at.pos, "this constant has no real value (e.g. sqrt or log of a negative number, asin(2))");
    const double d = n.to_double();
    if (!std::isfinite(d))
        throw SourceError(at.pos, "this constant is outside the range of a double (|value| > 1.8e308)");
    if (!n.is_zero() && std::fabs(d) < DBL_MIN)
        throw SourceError(at.pos, "this constant is not zero but smaller than the smallest normal double "
                                  "(about 2.2e-308): it would be emitted as 0 or lose its precision");
}

// The numbers a built expression holds directly and in its terms (GiNaC keeps the folded
// constants there); deeper ones were checked where they were built.
void check_numbers(const ex &e, const Expr &at)
{
    auto check = [&](const ex &x) {
        if (GiNaC::is_exactly_a<GiNaC::numeric>(x)) check_number(GiNaC::ex_to<GiNaC::numeric>(x), at);
    };
    check(e);
    if (!GiNaC::is_exactly_a<GiNaC::add>(e) && !GiNaC::is_exactly_a<GiNaC::mul>(e) && !GiNaC::is_exactly_a<GiNaC::power>(e))
        return;
    for (size_t i = 0; i < e.nops(); ++i) {
        const ex term = e.op(i);
        check(term);
        if (GiNaC::is_exactly_a<GiNaC::mul>(term))
            for (size_t j = 0; j < term.nops(); ++j) check(term.op(j));
    }
}

// A power of two numbers is computed exactly: bound its exponent before GiNaC tries.
void check_constant_power(const Expr &at, const ex &base, const ex &exponent)
{
    if (!GiNaC::is_exactly_a<GiNaC::numeric>(base) || !GiNaC::is_exactly_a<GiNaC::numeric>(exponent)) return;
    const GiNaC::numeric &b = GiNaC::ex_to<GiNaC::numeric>(base), &x = GiNaC::ex_to<GiNaC::numeric>(exponent);
    if (b.is_zero() || b.is_equal(1) || !x.is_real()) return;
    if (abs(x) > kMaxConstantExponent)
        throw SourceError(at.pos, "the exponent of this power of constants is larger than " +
                                      std::to_string(kMaxConstantExponent) +
                                      " in magnitude: its exact value cannot be computed (write the power with a parameter)");
}

bool is_large_integer(const ex &x)
{
    return GiNaC::is_exactly_a<GiNaC::numeric>(x) && x.info(GiNaC::info_flags::integer) &&
           abs(GiNaC::ex_to<GiNaC::numeric>(x)) > kMaxIntegerExponent;
}

[[noreturn]] void integer_exponent_error(const SourcePos &at)
{
    throw SourceError(at, "an integer exponent larger than " + std::to_string(kMaxIntegerExponent) +
                              " in magnitude is not allowed (powers of powers and products of powers count folded)");
}

// The integer exponents of a built power or product, and of its factors: GiNaC folds (x^a)^b and
// x^a*x^b, so a let chain can reach any exponent from small ones.
void check_integer_exponents(const ex &e, const SourcePos &at)
{
    auto check = [&](const ex &f) {
        if (GiNaC::is_exactly_a<GiNaC::power>(f) && is_large_integer(f.op(1))) integer_exponent_error(at);
    };
    check(e);
    if (GiNaC::is_exactly_a<GiNaC::mul>(e))
        for (size_t i = 0; i < e.nops(); ++i) check(e.op(i));
}

SourcePos start_of(const Expr &e)
{
    const Expr *at = &e;
    while (at->kind == Expr::Kind::Binary) at = at->args[0].get();
    return at->pos;
}

std::string what_is_undefined(const Expr &e)
{
    if (e.kind == Expr::Kind::Number) return "this number is outside the range of a double (|value| > 1.8e308)";
    if (e.kind == Expr::Kind::Call) return e.text + "() is undefined at this constant argument";
    if (e.kind == Expr::Kind::Binary && e.text == "^") return "'^' is undefined for these constant operands (0^0, or 0 to a negative power)";
    return "this constant expression is undefined";
}

}  // namespace

// Post-order over the expression tree with an explicit stack (models are long: sums of thousands
// of terms), one frame per node; a chain of + - or * / is one node.
ex Scope::build(const Expr &root) const
{
    ex approx;
    bool constant = false;
    return build(root, &approx, &constant);
}

ex Scope::build(const Expr &root, ex *approx_out, bool *constant_out) const
{
    struct Frame {
        const Expr *e;
        Operands kids;
        size_t next = 0;    // kids built so far
        size_t base = 0;    // where this frame's kids start on the value stack
    };
    struct Value {
        ex exact;
        bool constant;  // no symbol in it: its approximation is known
        ex approx;      // the numeric value (evalf) of a constant scalar
    };
    std::vector<Frame> frames;
    std::vector<Value> values;
    auto push = [&](const Expr *e) {
        Frame f;
        f.e = e;
        f.base = values.size();
        if (is_additive(*e)) {
            f.kids = chain_of(*e, is_additive);
        } else if (is_multiplicative(*e)) {
            f.kids = chain_of(*e, is_multiplicative);
        } else if (e->kind == Expr::Kind::Call) {
            if (e->text != "der" && !is_mechanical_call(*e)) {
                check_call(*e);
                for (const auto &a : e->args) f.kids.operands.push_back(a.get());
            }
        } else {
            for (const auto &a : e->args) f.kids.operands.push_back(a.get());
        }
        frames.push_back(std::move(f));
    };
    push(&root);
    while (true) {
        Frame &f = frames.back();
        if (f.next < f.kids.operands.size()) {
            push(f.kids.operands[f.next++]);
            continue;
        }
        const Expr &e = *f.e;
        std::vector<ex> exact, approx;
        bool constant = true;
        for (size_t i = f.base; i < values.size(); ++i) {
            exact.push_back(values[i].exact);
            approx.push_back(values[i].approx);
            constant = constant && values[i].constant;
        }
        Value v;
        try {
            if (e.kind == Expr::Kind::Name) {
                const ScopeEntry *entry = find(e.text);
                if (!entry) throw SourceError(e.pos, "unknown identifier '" + e.text + "'");
                v.exact = entry->value;
                constant = GiNaC::is_exactly_a<GiNaC::numeric>(v.exact) || GiNaC::is_exactly_a<GiNaC::constant>(v.exact) ||
                           entry->has_approx;
                if (constant) approx = {entry->has_approx ? entry->approx : v.exact.evalf()};
            } else if (e.kind == Expr::Kind::Call && e.text == "der") {
                v.exact = build_der(e);
                constant = false;
            } else if (is_mechanical_call(e)) {
                v.exact = mechanical_(e);
                constant = false;
            } else {
                v.exact = combine(e, f.kids, exact);
            }
            v.constant = constant && is_scalar(v.exact);
            if (v.constant) {
                // an exact rational is its own approximation: as a float, an operand such as the
                // exponent of (-2)^2 would take the power through the complex logarithm
                const bool rational = GiNaC::is_exactly_a<GiNaC::numeric>(v.exact) &&
                                      GiNaC::ex_to<GiNaC::numeric>(v.exact).is_rational();
                v.approx = rational ? v.exact
                           : e.kind == Expr::Kind::Name ? approx[0]
                                                        : combine(e, f.kids, approx).evalf();
                if (GiNaC::is_exactly_a<GiNaC::numeric>(v.approx)) check_number(GiNaC::ex_to<GiNaC::numeric>(v.approx), e);
            }
            if (is_scalar(v.exact)) check_numbers(v.exact, e);
        } catch (const SourceError &) {
            throw;
        } catch (const std::exception &) {  // GiNaC's pole_error, domain_error, ... on constants
            throw SourceError(e.pos, what_is_undefined(e));
        }
        if (e.parenthesized) v.exact = grouped(v.exact);
        values.resize(f.base);
        values.push_back(std::move(v));
        frames.pop_back();
        if (frames.empty()) break;
    }
    *constant_out = values.back().constant;
    if (*constant_out) *approx_out = values.back().approx;
    return values.back().exact;
}

void Scope::check_call(const Expr &e) const
{
    size_t lo = 0, hi = 0;
    if (!is_language_function(e.text, &lo, &hi)) {
        if (find(e.text)) throw SourceError(e.pos, "'" + e.text + "' is not a function");
        throw SourceError(e.pos, "unknown function '" + e.text + "' (known: " + language_function_list() + ")");
    }
    if (e.args.size() < lo || e.args.size() > hi) {
        std::string count = lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi);
        throw SourceError(e.pos, "function '" + e.text + "' takes " + count + " argument" + (hi == 1 ? "" : "s") +
                                     ", not " + std::to_string(e.args.size()));
    }
}

// The value of one node from the values of its operands (all exact, or all approximations).
ex Scope::combine(const Expr &e, const Operands &kids, const std::vector<ex> &v) const
{
    switch (e.kind) {
    case Expr::Kind::Number: return parse_number(e.text);
    case Expr::Kind::Negate: return is_scalar(v[0]) ? -v[0] : ex(GiNaC::ex_to<matrix>(v[0]).mul_scalar(-1));
    case Expr::Kind::List: return list_value(e, v);
    case Expr::Kind::Binary:
        if (is_additive(e)) return sum_chain(kids, v);
        if (is_multiplicative(e)) {
            ex p = product_chain(kids, v);
            check_integer_exponents(p, e.pos);
            return p;
        }
        if (e.text == "^") {
            if (!is_scalar(v[0]) || !is_scalar(v[1]))
                shape_error(e, "'^' takes scalars, not a " + shape_name(is_scalar(v[0]) ? v[1] : v[0]));
            check_constant_power(e, v[0], v[1]);
            // before GiNaC distributes the power over a product's numeric factor: (2*x)^(10^9)
            const SourcePos exponent_at = start_of(*e.args[1]);
            if (!GiNaC::is_exactly_a<GiNaC::numeric>(v[0]) && is_large_integer(v[1])) integer_exponent_error(exponent_at);
            ex p = GiNaC::pow(v[0], v[1]);
            check_integer_exponents(p, exponent_at);
            return p;
        }
        throw SourceError(e.pos, "operator '" + e.text + "' is not allowed here");
    case Expr::Kind::Call:
        try {
            return apply_language_function(e.text, v);
        } catch (const ShapeError &err) {
            throw SourceError(e.pos, err.what());
        }
    case Expr::Kind::Name: break;
    }
    throw SourceError(e.pos, "internal error: unknown expression kind");
}

}  // namespace eomgen
