// kane.h - Kane's method: the equations of motion of a mechanical model in generalized speeds u.
//
// Speed lines define u = Y(q, t) qdot + z(q, t); inverting Y gives the kinematic differential
// equations qdot = W u + w, block by block (linear_blocks.h; kinematic lines may give them instead:
// the check stage proves them against the speed lines).
// Constraint lines, linear in the speeds, are solved for the dependent speeds, u_dep = A u_ind + b,
// and substituted into qdot, so that qdot = rates(q, u_ind, t) in the independent speeds alone.
// With that speed map (kinematics.h), the chain kinematics give every velocity in u_ind and their
// coefficients are the nonholonomic partial velocities V~_r = V_r + V_dep A_dep,r; the mass sums
// are then the generalized inertia forces, F*_r = -(M udot)_r + ..., which is C^T M C and
// C^T (f - M c) with C = [I; A] and c = Adot u_ind + bdot. The generalized active forces
// F_r are V~_r.F and W~_r.tau of the forces and torques, m V~_r.g of gravity, and
// sum_j Q_j dqdot_j/du_r of the coordinate-space forces Q_j = -dU/dq_j - dD/dqdot_j + genforce_j.
// Kane's equations F_r + F*_r = 0 are M udot = f. A model without speed lines has u = qdot.
//
// Orientations (mech_model.h): the speed lines are linear in the rates of the other coordinates
// and in each orientation's relative angular velocity w; the solved w gives the orientation
// states' rows of qdot (orientation_rates, kinematics.h) and the orientation factors' steps in the
// chain kinematics in u. A speed line that is exactly angular_velocity(F) or body_velocity(F) is
// F's link motion in those kinematics (speed_map_of): exact, since qdot is solved from that line.
#ifndef EOMGEN_KANE_H
#define EOMGEN_KANE_H

#include <ginac/ginac.h>

#include <vector>

#include "mechanics/equations_of_motion.h"
#include "mechanics/kinematics.h"
#include "model/mech_model.h"

namespace eomgen {

// The speed lines' side of the kinematics, before the constraints.
struct SpeedKinematics {
    // u_r(q, qdot, t) of every speed line's speed, velocity() and angular_velocity() replaced
    std::vector<GiNaC::ex> definitions;
    // qdot_j(q, u, t) in every declared speed, by inverting the definitions block by block
    // (linear_blocks.h; a numeric block's rates hold the W of its inverse)
    std::vector<GiNaC::ex> derived;
    // each orientation's w (three entries per orientation) in every declared speed: the speed
    // lines' unknowns are the rates of the coordinates that are not orientation states and the
    // orientations' w; derived holds the orientation states' rates from these
    std::vector<GiNaC::ex> relative;
};

// k: the kinematics in the coordinate rates (ModelKinematics(m)). Throws SourceError for a speed
// not linear in the rates (at its expression) and for Y singular at the initial state (at the
// first speed line).
SpeedKinematics speed_kinematics(const MechModel &m, ModelKinematics &k);

// k: the kinematics in the coordinate rates (ModelKinematics(m)), shared with the caller. Throws
// SourceError for what the language cannot derive (kane.cpp lists it).
// defer_mass_forcing: as derive_lagrange's, where the speeds are the rates (elsewhere ignored).
EquationsOfMotion derive_kane(const MechModel &m, ModelKinematics &k, bool defer_mass_forcing = false);

// The speed map of derived equations: the independent speeds and qdot = s.kinematic.
SpeedMap speed_map_of(const MechModel &m, const EquationsOfMotion &s);

// Everything in e that the model writes in the coordinate rates or the dependent speeds, in the
// independent speeds of s (the identity for speeds that are the rates).
GiNaC::ex in_independent_speeds(const MechModel &m, const EquationsOfMotion &s, const GiNaC::ex &e);

// The generalized active force F_r per independent speed of everything applied: gravity,
// potentials, dissipation, genforces, forces and torques.
std::vector<GiNaC::ex> active_forces(const MechModel &m, const EquationsOfMotion &s);

}  // namespace eomgen

#endif
