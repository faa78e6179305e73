// textbook_lagrange.h - Lagrange's equations of a mechanical model the textbook way, as a second
// derivation the generator's is checked against (tests/mech/test_textbook.cpp).
//
// From the parsed model (gen/mech_model.h: positions, orientations, masses, inertias, forces) and
// nothing the generator derives: velocities v = dr/dt and body angular velocities w = vee(R^T dR/dt)
// by the total time derivative d/dt = sum_j (qdot_j d/dq_j + qddot_j d/dqdot_j) + d/dt, the kinetic
// energy T = sum m v.v/2 + w.I w/2 with m and I as the model gives them (they may depend on q and
// t), and then GiNaC's own diff on T:
//   d/dt dT/dqdot_i - dT/dq_i + dU/dq_i + dD/dqdot_i - Q_i = 0.
// No link recursion, no partial velocities, no Jacobians: slow and simple on purpose.
//
// Gravity enters as the applied force m g on each particle and body centre (its virtual work
// m g . dr/dq), not as a potential -m g.r: the two agree for a constant mass, and for a mass that
// depends on q the potential form would depend on where the origin is.
#ifndef EOMGEN_TEXTBOOK_LAGRANGE_H
#define EOMGEN_TEXTBOOK_LAGRANGE_H

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "model/mech_model.h"

namespace eomgen {

struct TextbookEquations {
    size_t n = 0;
    // d2T/dqdot_i dqdot_j (n*n row-major): the coefficient of qddot_j in d/dt dT/dqdot_i.
    std::vector<GiNaC::ex> M;
    // Row i of the equation with every term not proportional to an acceleration moved to the right:
    // M qddot = f with f_i the sum of forcing[i]. The addends are kept apart (one per qdot_j of
    // d/dt dT/dqdot_i, the explicit time part, dT/dq_i, each potential, dissipation, force,
    // torque, genforce and mass element's weight) so that a check can weigh a residual against
    // the size of the terms it is made of.
    std::vector<std::vector<GiNaC::ex>> forcing;
    GiNaC::ex kinetic;                   // T
    std::vector<std::pair<std::string, GiNaC::ex>> kinetic_of;  // T of each particle and body, by name
    std::vector<GiNaC::ex> potential;    // U as its addends: each -m g.r and each potential
};

TextbookEquations textbook_lagrange(const MechModel &m);

}  // namespace eomgen

#endif
