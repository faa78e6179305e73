// newton_euler.h - f - M a by the recursive Newton-Euler method, with the accelerations a as symbols.
//
// The residual of M(q) qdd = f at qdd = a is what the state Jacobian differentiates:
// d qdd/dx = M^-1 d(f - M a)/dx. Spelled as lagrange.cpp spells f and M, it is a sum over every
// pair (coordinate, body): O(n^2) terms on an n-link chain, and its Jacobian O(n^3). Here the
// accelerations go out along the chains (one step per factor), the inertial loads come back from
// the tips as one force and one moment per link, and each coordinate takes the load of its own
// factor(s): O(n) terms, O(n^2) in the Jacobian.
#ifndef EOMGEN_NEWTON_EULER_H
#define EOMGEN_NEWTON_EULER_H

#include <ginac/ginac.h>

#include <vector>

#include "mechanics/kinematics.h"
#include "mechanics/lagrange.h"

namespace eomgen {

// s.residual = f - M a (genforces, potentials and dissipation included), for the state Jacobian
// and the Newton-Euler spelling of M and f (spelling.h).
void add_newton_euler_residual(const MechModel &m, ModelKinematics &k, EquationsOfMotion &s);

// sum over the masses, forces and torques of their virtual work per coordinate, with the masses'
// full accelerations at qdd = qdd_values (m.accelerations: f - M a; zeros: f): less the genforce,
// potential and dissipation terms, which do not involve the accelerations.
std::vector<GiNaC::ex> newton_euler_residual(const MechModel &m, Derivatives &d, ChainKinematics &kin,
                                             const std::vector<GiNaC::ex> &qdd_values);

}  // namespace eomgen

#endif
