// routh.h - cyclic coordinates eliminated by Routh's method (the model's `cyclic q = C` lines).
//
// Each named coordinate is proved cyclic as expect lines are proved (expect_check.h): T and U
// free of it and its generalized active force (applied forces, torques, genforces, dissipation)
// zero; an expression holding a piecewise function (abs, sign, step, min, max, atan2) only by
// simplification, since random points prove no such expression zero (identity_proof.h). Its conjugate momentum p_c = dT/dqdot_c = M_cc qdot_c + M_cr qdot_r + g_c (g_c: the part
// of T linear in the rates, from frames that move with t) is then constant, and p_c = C is solved
// for the cyclic rates (one linear block over every cyclic line, linear_blocks.h). With the
// cyclic rows eliminated from M qdd = f,
//     (M_rr - M_rc M_cc^-1 M_cr) qdd_r = f_r - M_rc M_cc^-1 f_c,
// the cyclic rates substituted: the Euler-Lagrange equations of the Routhian R = L - C qdot_c.
// The reduced model has the remaining coordinates and their rates as its states; everything it
// emits (M, f, energy = the full T + U, positions, outputs) must be free of the cyclic coordinates.
#ifndef EOMGEN_ROUTH_H
#define EOMGEN_ROUTH_H

#include <ginac/ginac.h>

#include <memory>

#include "mechanics/equations_of_motion.h"
#include "model/mech_model.h"

namespace eomgen {

struct RouthReduction {
    std::shared_ptr<MechModel> model;  // without the cyclic coordinates; eom.model points here
    EquationsOfMotion eom;             // the reduced equations (no Newton-Euler residual)
    GiNaC::exmap rates;                // each cyclic rate q_dot -> its solution in the remaining states
    GiNaC::ex routhian;                // T - U - sum C qdot_c, the rates substituted
};

// Null when the model has no cyclic line. Throws SourceError at the cyclic line that fails.
std::shared_ptr<const RouthReduction> reduce_cyclic(const MechModel &m, const EquationsOfMotion &s);

}  // namespace eomgen

#endif
