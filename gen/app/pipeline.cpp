#include "app/pipeline.h"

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
    if (!is_mechanical(ast)) {
        OdeSystem m = build_ode_model(ast);
        lap("model");
        EmittedModel e = emit_model(m, tpl);
        lap("jacobians+cse+emit");
        return e;
    }
    MechModel m = build_mech_model(ast);
    lap("model");
    ModelKinematics kinematics(m);
    const bool kane = m.method == Method::kane;
    EquationsOfMotion s = kane ? derive_kane(m, kinematics) : derive_lagrange(m, kinematics);
    lap("derive");
    // Kane's residual is left to the emission, which forms f - M a from M and f
    if (!m.explicit_form && !kane) add_newton_euler_residual(m, kinematics, s);
    lap("residual");
    *proved = check_expects(m, s);
    lap("expects");
    // The emission of Kane's equations (kinematic rows, udot = M^-1 f, dependent speeds) belongs
    // to gen/emit and is merged separately; until then a Kane model is derived and checked
    // (--check, which loads no templates) but never emitted in a form that assumes u = qdot.
    if (kane) {
        if (!tpl.model_c.empty())
            throw SourceError(m.pos, "model '" + m.name + "' uses method kane, which this eomgen derives and checks "
                                                          "(--check) but does not emit");
        EmittedModel none;
        none.name = m.name;
        return none;
    }
    EmittedModel e = emit_mechanical(m, s, tpl);
    lap("jacobians+cse+emit");
    return e;
}

}  // namespace eomgen
