#include "scope.h"

#include "functions.h"
#include "matrix_ops.h"

#include <algorithm>
#include <set>

namespace eomgen {

using GiNaC::ex;

Scope::Scope()
{
    entries_["pi"] = {"constant", GiNaC::Pi, {}};
}

bool is_reserved_c_name(const std::string &name)
{
    static const std::set<std::string> reserved = {
        "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
        "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
        "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while",
        "_Bool", "_Complex", "_Imaginary", "bool", "true", "false", "NULL"};
    return reserved.count(name) > 0 || name.rfind("eom_", 0) == 0 || name.rfind("EOM_", 0) == 0;
}

void Scope::declare(const std::string &name, SourcePos pos, const std::string &kind, const ex &value)
{
    if (is_reserved_c_name(name))
        throw SourceError(pos, "'" + name + "' is reserved in the emitted C (a C keyword or the eom_ prefix); choose another name");
    size_t lo = 0, hi = 0;
    if (is_language_function(name, &lo, &hi) || name == "der")
        throw SourceError(pos, "'" + name + "' is a built-in function and cannot be declared");
    auto it = entries_.find(name);
    if (it != entries_.end()) {
        if (it->second.pos.line == 0) throw SourceError(pos, "'" + name + "' is a built-in name and cannot be redeclared");
        throw SourceError(pos, "redefinition of '" + name + "' (already declared as " + it->second.kind + " on line " +
                                   std::to_string(it->second.pos.line) + ")");
    }
    entries_[name] = {kind, value, pos};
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

void Scope::declare_derivatives(const std::string &coordinate, const ex &speed, const ex &acceleration)
{
    derivatives_[coordinate] = {speed, acceleration};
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

ex Scope::build_call(const Expr &e) const
{
    if (e.text == "der") return build_der(e);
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
    std::vector<ex> args;
    for (const auto &a : e.args) args.push_back(build(*a));
    try {
        return apply_language_function(e.text, args);
    } catch (const ShapeError &err) {
        throw SourceError(e.pos, err.what());
    }
}

ex Scope::build(const Expr &e) const
{
    switch (e.kind) {
    case Expr::Kind::Number: return parse_number(e.text);
    case Expr::Kind::Name: {
        const ScopeEntry *entry = find(e.text);
        if (!entry) throw SourceError(e.pos, "unknown identifier '" + e.text + "'");
        return entry->value;
    }
    case Expr::Kind::Negate: {
        ex a = build(*e.args[0]);
        return is_scalar(a) ? -a : ex(GiNaC::ex_to<matrix>(a).mul_scalar(-1));
    }
    case Expr::Kind::List: {
        std::vector<ex> items;
        for (const auto &a : e.args) items.push_back(build(*a));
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
    case Expr::Kind::Binary: {
        ex a = build(*e.args[0]), b = build(*e.args[1]);
        switch (e.text[0]) {
        case '+': return add_or_subtract(e, a, b, false);
        case '-': return add_or_subtract(e, a, b, true);
        case '*': return multiply(e, a, b);
        case '/':
            if (!is_scalar(b)) shape_error(e, "cannot divide by a " + shape_name(b));
            if (b.is_zero()) throw SourceError(e.pos, "division by zero");
            return is_scalar(a) ? a / b : ex(GiNaC::ex_to<matrix>(a).mul_scalar(1 / b));
        case '^':
            if (!is_scalar(a) || !is_scalar(b)) shape_error(e, "'^' takes scalars, not a " + shape_name(is_scalar(a) ? b : a));
            return GiNaC::pow(a, b);
        }
        throw SourceError(e.pos, "operator '" + e.text + "' is not allowed here");
    }
    case Expr::Kind::Call: return build_call(e);
    }
    throw SourceError(e.pos, "internal error: unknown expression kind");
}

}  // namespace eomgen
