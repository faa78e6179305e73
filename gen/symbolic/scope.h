// scope.h - names visible inside one model and what they stand for, and the conversion of parsed
// expressions into GiNaC using them.
#ifndef EOMGEN_SCOPE_H
#define EOMGEN_SCOPE_H

#include <ginac/ginac.h>

#include <functional>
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
    // A constant of numbers alone: its value as a float, so that an expression using it is
    // approximated from this instead of from its whole definition (declare_constant)
    GiNaC::ex approx;
    bool has_approx = false;
};

class Scope {
public:
    struct Operands;  // the operands of one node as build() walks them
    Scope();
    // Throws SourceError if the name is already declared (or is reserved).
    void declare(const std::string &name, SourcePos pos, const std::string &kind, const GiNaC::ex &value);
    // A constant whose value holds no symbol, with its approximation (build's *approx).
    void declare_constant(const std::string &name, SourcePos pos, const GiNaC::ex &value, const GiNaC::ex &approx);
    const ScopeEntry *find(const std::string &name) const;
    // der(name) and der(der(name)) of a coordinate: its speed and acceleration symbols.
    void declare_derivatives(const std::string &coordinate, const GiNaC::ex &speed, const GiNaC::ex &acceleration);
    // der(u) of a generalized speed u (a Kane model's speed line): its acceleration, allowed
    // where der(der(q)) is.
    void declare_speed_derivative(const std::string &speed, const GiNaC::ex &acceleration);
    const GiNaC::ex &speed_derivative(const std::string &speed) const { return speed_derivatives_.at(speed); }
    // velocity(X) and angular_velocity(F) (mechanical_functions.h) are built by this hook, which
    // the mechanical model stage sets while it builds its declarations; without one they are
    // unknown functions.
    void set_mechanical_functions(std::function<GiNaC::ex(const Expr &call)> hook) { mechanical_ = std::move(hook); }
    // der(der(q)) is an error unless allowed (only the right side of an expect may use it).
    void allow_accelerations(bool allowed) { accelerations_allowed_ = allowed; }
    // Parsed expression to GiNaC; throws SourceError for unknown names, wrong arities and shapes,
    // and constants without a finite real value (log(0), sqrt(-1), 1e400). A parenthesized sum
    // is kept as one group (eom_group).
    GiNaC::ex build(const Expr &e) const;
    // The same; where the value is a scalar of numbers alone, also its approximation (a float
    // numeric, or the exact value if rational) into *approx, and true.
    GiNaC::ex build(const Expr &e, GiNaC::ex *approx, bool *constant) const;

private:
    std::map<std::string, ScopeEntry> entries_;
    std::map<std::string, std::pair<GiNaC::ex, GiNaC::ex>> derivatives_;
    std::map<std::string, GiNaC::ex> speed_derivatives_;
    std::function<GiNaC::ex(const Expr &)> mechanical_;
    bool accelerations_allowed_ = false;
    bool is_mechanical_call(const Expr &e) const;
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
