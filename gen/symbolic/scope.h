// scope.h - names visible inside one model and what they stand for, and the conversion of parsed
// expressions into GiNaC using them.
#ifndef EOMGEN_SCOPE_H
#define EOMGEN_SCOPE_H

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/c_names.h"

namespace eomgen {

struct ScopeEntry {
    std::string kind;  // "state", "parameter", "constant", "input", "let", "time", ...
    GiNaC::ex value;   // the symbol, or the folded value / definition
    SourcePos pos;     // where it was declared (line 0 for built-ins)
};

class Scope {
public:
    struct Operands;  // the operands of one node as build() walks them
    Scope();
    // Throws SourceError if the name is already declared (or is reserved).
    void declare(const std::string &name, SourcePos pos, const std::string &kind, const GiNaC::ex &value);
    const ScopeEntry *find(const std::string &name) const;
    // der(name) and der(der(name)) of a coordinate: its speed and acceleration symbols.
    void declare_derivatives(const std::string &coordinate, const GiNaC::ex &speed, const GiNaC::ex &acceleration);
    // der(der(q)) is an error unless allowed (only the right side of an expect may use it).
    void allow_accelerations(bool allowed) { accelerations_allowed_ = allowed; }
    // Parsed expression to GiNaC; throws SourceError for unknown names, wrong arities and shapes,
    // and constants without a finite real value (log(0), sqrt(-1), 1e400). A parenthesized sum
    // is kept as one group (eom_group).
    GiNaC::ex build(const Expr &e) const;

private:
    std::map<std::string, ScopeEntry> entries_;
    std::map<std::string, std::pair<GiNaC::ex, GiNaC::ex>> derivatives_;
    bool accelerations_allowed_ = false;
    void check_call(const Expr &e) const;  // a known function with a fitting number of arguments
    GiNaC::ex combine(const Expr &e, const Operands &kids, const std::vector<GiNaC::ex> &values) const;
    GiNaC::ex build_der(const Expr &e) const;
};

// Exact value of a numeric literal ("0.1" is 1/10, not the nearest double).
GiNaC::numeric parse_number(const std::string &spelling);

// A default value: a numeric literal, optionally negated. Throws SourceError otherwise.
GiNaC::numeric literal_value(const Expr &e, const std::string &what);

}  // namespace eomgen

#endif
