// lagrange.h - Lagrange's equations of a mechanical model in mass-matrix form M(q) qdd = f, as an
// EquationsOfMotion whose speeds are the coordinate rates.
//
// From each particle's and body's Jacobians (velocities v = J qdot + dr/dt, body angular velocity
// from R^T dR/dt):  M = sum m Jv^T Jv + Jw^T I Jw,  and
//   f = sum Jv^T (F + m g - m abar) + Jw^T (tau - I alphabar - w x I w) - dU/dq - dD/dqdot + Q,
// where abar and alphabar are the accelerations at qdd = 0, plus, for a mass or inertia that changes
// with q or t, the terms of changing_mass_forcing (kinematics.h). This is d/dt dT/dqdot - dT/dq written
// through the Jacobians, so T is never differentiated twice (the cost of textbook Lagrange).
#ifndef EOMGEN_LAGRANGE_H
#define EOMGEN_LAGRANGE_H

#include <ginac/ginac.h>

#include <vector>

#include "mechanics/kinematics.h"
#include "mechanics/equations_of_motion.h"
#include "model/mech_model.h"

namespace eomgen {

// k: the model's kinematics, shared with add_newton_euler_residual. With defer_mass_forcing, M
// and f are computed on their first read (DeferredExprs, equations_of_motion.h), on kinematics of
// their own, so that k need not outlive s.
EquationsOfMotion derive_lagrange(const MechModel &m, ModelKinematics &k, bool defer_mass_forcing = false);

// Makes s.M and s.f the mass sums (kinematics.h) of *s.model in the rates, f plus rest (what f
// holds besides the mass sums), computed on the first read of either. The derivations'
// (derive_lagrange, derive_kane with the speeds the rates).
void defer_mass_sums(EquationsOfMotion &s, const std::vector<GiNaC::ex> &rest);

// Velocity-level helpers shared with the expect checks.
GiNaC::matrix point_velocity(const MechModel &m, const GiNaC::matrix &r);           // 3x1
GiNaC::matrix point_jacobian(const MechModel &m, const GiNaC::matrix &r);           // 3xn
GiNaC::matrix body_angular_velocity(const MechModel &m, const GiNaC::matrix &R);    // 3x1, body axes

// Symbolic explicit form qdd = M^-1 f (only for `option explicit`, n <= 3).
std::vector<GiNaC::ex> explicit_accelerations(const EquationsOfMotion &s);

}  // namespace eomgen

#endif
