// operating_point.h - the model line `operating_point NAME = EXPR, ...`: the point `eomgen
// linearize` and the emitted <model>_linearization linearize about.
#ifndef EOMGEN_OPERATING_POINT_H
#define EOMGEN_OPERATING_POINT_H

#include <optional>

#include "lang/ast.h"
#include "model/ode_model.h"
#include "symbolic/scope.h"

namespace eomgen {

// The model's operating point (at most one line), once its states and inputs are known: names are
// states and inputs, each at most once; values are expressions in parameters, constants and
// literals. `operating_point equilibrium` is refused (docs/language.md). Throws SourceError.
std::optional<ModelOperatingPoint> resolve_operating_point(const ModelAst &ast, const SystemInterface &m, const Scope &scope);

}  // namespace eomgen

#endif
