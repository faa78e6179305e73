// ode_model.h - a model resolved into symbols and GiNaC expressions: the explicit first-order system
// xdot = f(t, x, u, p) with outputs y = g(t, x, u, p). Every derivation method ends here.
#ifndef EOMGEN_ODE_MODEL_H
#define EOMGEN_ODE_MODEL_H

#include <ginac/ginac.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "symbolic/scope.h"

namespace eomgen {

struct Variable {
    std::string name;
    GiNaC::symbol sym;
    GiNaC::numeric value;  // initial state, nominal input or default parameter value
    SourcePos pos;
    std::string unit;  // as written on its line ([..], docs/language.md), "" when none
};

struct Output {
    std::string name;
    GiNaC::ex value;
    std::string unit;
};

// The `operating_point` line: every state's and input's value there, in the parameters (states
// and inputs the line leaves out at their initial and nominal values).
struct ModelOperatingPoint {
    SourcePos pos;     // of the line
    std::string text;  // the line as written
    std::vector<GiNaC::ex> x, u;
};

// What the emitted C exposes of any model: names, variables in order, defaults, outputs.
struct SystemInterface {
    std::string name, description;
    std::string source_text;  // the model's text, for the regeneration cache
    SourcePos pos;
    GiNaC::symbol time{"t"};
    std::vector<Variable> states, inputs, params;
    std::vector<Output> outputs;
    int nq = 0;  // mechanical models: the coordinates; ODE models: > 0 when x = [q; qdot] (nq of each)
    std::optional<ModelOperatingPoint> operating_point;
};

struct OdeSystem : SystemInterface {
    std::vector<GiNaC::ex> rhs;  // rhs[i] = d states[i] / dt
};

// Name, description, text and position of the model.
void init_interface(SystemInterface &m, const ModelAst &ast);

// e, or a SourceError at pos if e is a vector or matrix.
GiNaC::ex scalar_value(const GiNaC::ex &e, SourcePos pos, const std::string &what);

// The innermost subexpression of e whose value satisfies `uses` while none of its operands' does
// (a name, or a call such as der(q)), for an error positioned at the culprit; e if none does.
const Expr &first_use(const Expr &e, const Scope &scope, const std::function<bool(const GiNaC::ex &)> &uses);

// The exact value of `constant name = e`: numbers, pi and earlier constants, combined by any
// operator or function (folded by GiNaC). Throws SourceError at the first name that is not a
// constant, or if the value is not a finite real number. *approx: its value as a float (the
// exact value if rational), for Scope::declare_constant.
GiNaC::ex constant_value(const Expr &e, const Scope &scope, const std::string &name, GiNaC::ex *approx);

// Resolves a model of explicit first-order equations (`der(x) = ...`). Throws SourceError.
OdeSystem build_ode_model(const ModelAst &ast);

}  // namespace eomgen

#endif
