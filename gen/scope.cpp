#include "scope.h"

#include "functions.h"

namespace eomgen {

using GiNaC::ex;

Scope::Scope()
{
    entries_["pi"] = {"constant", GiNaC::Pi, {}};
}

void Scope::declare(const std::string &name, SourcePos pos, const std::string &kind, const ex &value)
{
    size_t arity = 0;
    if (is_language_function(name, &arity) || name == "der")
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
    GiNaC::numeric value(digits.c_str());
    return value * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(scale));
}

GiNaC::numeric literal_value(const Expr &e, const std::string &what)
{
    if (e.kind == Expr::Kind::Number) return parse_number(e.text);
    if (e.kind == Expr::Kind::Negate && e.args[0]->kind == Expr::Kind::Number) return -parse_number(e.args[0]->text);
    throw SourceError(e.pos, what + " must be a number (a numeric literal such as 9.81 or -2e-3)");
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
    case Expr::Kind::Negate: return -build(*e.args[0]);
    case Expr::Kind::Binary: {
        ex a = build(*e.args[0]), b = build(*e.args[1]);
        switch (e.text[0]) {
        case '+': return a + b;
        case '-': return a - b;
        case '*': return a * b;
        case '/':
            if (b.is_zero()) throw SourceError(e.pos, "division by zero");
            return a / b;
        case '^': return GiNaC::pow(a, b);
        }
        throw SourceError(e.pos, "operator '" + e.text + "' is not allowed here");
    }
    case Expr::Kind::Call: {
        size_t arity = 0;
        if (!is_language_function(e.text, &arity)) {
            if (find(e.text)) throw SourceError(e.pos, "'" + e.text + "' is not a function");
            throw SourceError(e.pos, "unknown function '" + e.text + "' (known: " + language_function_list() + ")");
        }
        if (e.args.size() != arity)
            throw SourceError(e.pos, "function '" + e.text + "' takes " + std::to_string(arity) + " argument" +
                                         (arity == 1 ? "" : "s") + ", not " + std::to_string(e.args.size()));
        std::vector<ex> args;
        for (const auto &a : e.args) args.push_back(build(*a));
        return apply_language_function(e.text, args);
    }
    }
    throw SourceError(e.pos, "internal error: unknown expression kind");
}

}  // namespace eomgen
