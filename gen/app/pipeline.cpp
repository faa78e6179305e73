#include "app/pipeline.h"

#include "check/routh.h"
#include "emit/spelling.h"
#include "mechanics/kane.h"
#include "mechanics/lagrange.h"
#include "model/mech_model.h"
#include "mechanics/newton_euler.h"
#include "model/ode_model.h"
#include "symbolic/scope.h"

#include <cmath>

namespace eomgen {

namespace {

// The literals of the model's lines but its expect lines (which are checked, not emitted), in
// the order of the text.
std::vector<const Expr *> emitted_literals(const ModelAst &ast)
{
    std::vector<const Expr *> found, pending;
    for (const Decl &d : ast.decls) {
        if (d.keyword == "expect") continue;
        for (auto it = d.values.rbegin(); it != d.values.rend(); ++it) pending.push_back(it->get());
        if (d.values.empty() && d.value) pending.push_back(d.value.get());
        while (!pending.empty()) {
            const Expr *e = pending.back();
            pending.pop_back();
            if (e->kind == Expr::Kind::Number) found.push_back(e);
            for (auto it = e->args.rbegin(); it != e->args.rend(); ++it) pending.push_back(it->get());
        }
    }
    return found;
}

// A constant of the emitted C that float cannot hold, as an error at the model's text: at the
// literal of that value, else at the first literal that does not fit float itself (the constant
// is formed from it), else at the model's line (the derivation formed it from constants that fit).
SourceError float_range_error(const ModelAst &ast, const FloatRangeError &err)
{
    const std::string value = PrintContext().literal(err.value);
    const std::string why =
        std::isinf(static_cast<float>(err.value))
            ? " is outside the range of a float (|value| > 3.4e38)"
            : " is not zero but below the normal floats (about 1.2e-38): as a float it would be 0 or lose its precision";
    const std::string advice = " (emit the model in double)";
    const std::vector<const Expr *> literals = emitted_literals(ast);
    for (const Expr *e : literals)
        if (std::fabs(parse_number(e->text).to_double()) == std::fabs(err.value))
            return SourceError(e->pos, "the constant " + value + why + advice);
    for (const Expr *e : literals)
        if (!fits_float(parse_number(e->text).to_double()))
            return SourceError(e->pos, "the constant " + value + " of the emitted C, formed from this one," + why + advice);
    return SourceError(ast.pos, "the constant " + value + " of the emitted C, formed from the model's constants," + why + advice);
}

EmittedModel generate(const ModelAst &ast, const Templates &tpl, const std::function<void(const char *)> &lap,
                      ExpectSummary *proved)
{
    *proved = ExpectSummary();
    // --real for every model, else the model's `real` line, else double
    const RealType real = tpl.real ? *tpl.real : ast.real.empty() ? RealType::Double : *real_type_named(ast.real);
    if (!is_mechanical(ast)) {
        OdeSystem m = build_ode_model(ast);
        lap("model");
        EmittedModel e = emit_model(m, tpl, real);
        lap("jacobians+cse+emit");
        return e;
    }
    MechModel m = build_mech_model(ast);
    lap("model");
    ModelKinematics kinematics(m);
    const bool kane = m.method == Method::kane;
    // M and f on demand where the emission spells them from the Newton-Euler residual alone
    const bool defer = m.speeds.size() > kNestedMaxCoordinates;
    EquationsOfMotion s = kane ? derive_kane(m, kinematics, defer) : derive_lagrange(m, kinematics, defer);
    lap("derive");
    // f - M a by Newton-Euler when the speeds are the rates (Lagrange's, or Kane's without speed
    // lines: the same equations); otherwise the emission forms it from M and f. A Routh model
    // emits its reduced equations, which the residual of the full model does not give.
    const auto routh = reduce_cyclic(m, s);
    if (!m.explicit_form && (!kane || s.speeds_are_rates) && !routh) add_newton_euler_residual(m, kinematics, s);
    lap("residual");
    *proved = check_expects(m, s, routh.get());
    lap("expects");
    EmittedModel e = routh ? emit_mechanical(*routh->model, routh->eom, tpl, real) : emit_mechanical(m, s, tpl, real);
    lap("jacobians+cse+emit");
    return e;
}

}  // namespace

EmittedModel generate_model(const ModelAst &ast, const Templates &tpl, const std::function<void(const char *)> &lap,
                            ExpectSummary *proved)
{
    try {
        return generate(ast, tpl, lap, proved);
    } catch (const FloatRangeError &err) {
        throw float_range_error(ast, err);
    }
}

}  // namespace eomgen
