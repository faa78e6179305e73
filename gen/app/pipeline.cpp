#include "app/pipeline.h"

#include "check/routh.h"
#include "mechanics/kane.h"
#include "mechanics/lagrange.h"
#include "model/mech_model.h"
#include "mechanics/newton_euler.h"
#include "model/ode_model.h"

namespace eomgen {

EmittedModel generate_model(const ModelAst &ast, const Templates &tpl, const std::function<void(const char *)> &lap,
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
    EquationsOfMotion s = kane ? derive_kane(m, kinematics) : derive_lagrange(m, kinematics);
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

}  // namespace eomgen
