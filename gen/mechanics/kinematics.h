// kinematics.h - what the derivations share (lagrange.cpp, newton_euler.cpp): memoized
// derivatives of the model's quantities, and link-by-link kinematics along frame chains, in each
// link's own axes.
#ifndef EOMGEN_KINEMATICS_H
#define EOMGEN_KINEMATICS_H

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <vector>

#include "symbolic/derivative.h"
#include "symbolic/matrix_ops.h"  // dot3, cross3
#include "model/mech_model.h"

namespace eomgen {


// The speeds a derivation works in: the variables `dqd` differentiates by, and the coordinate
// rates as expressions in them, qdot_j = rates[j] (one per coordinate), which `rate` follows.
// Lagrange's equations: the speeds are the rates q_dot themselves. Kane's method: the
// independent generalized speeds u and qdot = W u + w (kane.h).
// An orientation's states are coordinates whose rates follow from its relative angular velocity
// w (orientation_rates); `relative` holds each orientation's w, three entries per orientation,
// in the same speeds. `links` are links whose motion the speeds are (MotionSpeeds, kane.h).
struct LinkMotion {
    std::vector<int> key;  // the chain's factor ids
    bool angular;          // w of the link, else v (its origin's velocity in its axes)
    GiNaC::matrix value;   // 3x1
};
struct SpeedMap {
    std::vector<GiNaC::symbol> speeds;
    std::vector<GiNaC::ex> rates;
    std::vector<GiNaC::ex> relative;
    std::vector<LinkMotion> links;
};
// The coordinate rates as the speeds, and each orientation's w as its symbols NAME_w1..3.
SpeedMap rates_as_speeds(const MechModel &m);

// The rates of an orientation's states at relative angular velocity w (3 entries):
// Cdot = C [w]x (row-major), qdot = q (x) (0, w) / 2.
std::vector<GiNaC::ex> orientation_rates(const MechModel &m, const Orientation &o, const GiNaC::ex *w);

// One memoizing differentiator per coordinate, per speed and for time, shared by every quantity of
// the model, so that kinematics shared between bodies are differentiated once.
class Derivatives {
public:
    explicit Derivatives(const MechModel &m) : Derivatives(m, rates_as_speeds(m)) {}
    Derivatives(const MechModel &m, const SpeedMap &map);
    GiNaC::ex dq(size_t j, const GiNaC::ex &e) { return by_q_[j](e); }
    GiNaC::ex dqd(size_t j, const GiNaC::ex &e) { return by_qd_[j](e); }
    GiNaC::ex dt(const GiNaC::ex &e) { return time_(e); }
    GiNaC::matrix dq(size_t j, const GiNaC::matrix &A);
    GiNaC::matrix dqd(size_t j, const GiNaC::matrix &A);
    GiNaC::matrix dt(const GiNaC::matrix &A);
    // d/dt along the motion with the speeds held constant: sum_j dA/dq_j qdot_j + dA/dt
    GiNaC::ex rate(const GiNaC::ex &e);
    GiNaC::matrix rate(const GiNaC::matrix &A);
    // w of orientation i in the speeds, and the links the speeds give directly
    GiNaC::matrix relative_angular_velocity(size_t i) const;
    const std::vector<LinkMotion> &links() const { return links_; }

private:
    std::vector<GiNaC::ex> rates_, relative_;
    std::vector<LinkMotion> links_;
    std::vector<Differentiator> by_q_, by_qd_;
    Differentiator time_;
};

// Angular velocity, origin velocity and gravity of a frame, all in the frame's own axes.
struct LinkState {
    GiNaC::matrix w = GiNaC::matrix(3, 1), v = GiNaC::matrix(3, 1), g = GiNaC::matrix(3, 1);
};

// Propagates LinkState along chains, factor by factor, caching every prefix so that links shared
// by several bodies are computed once:
//   rotation R about k by theta:  w' = R^T w + k thetadot,  v' = R^T v,  g' = R^T g
//   translation by p:             w' = w,  v' = v + w x p + pdot,  g' = g
//   orientation with rotation R:  w' = R^T w + w_rel,  v' = R^T v,  g' = R^T g
// and where the speeds are a link's motion (Derivatives::links), that link's w or v is theirs.
//
// The root is the base frame. By default the kinematics are inertial: the root's w is the
// model's base_w, its g is gravity - base_a, its v is 0, so that w is the angular velocity relative
// to inertial space and v the velocity relative to a non-rotating frame at the base origin
// (with a = vdot + w x v, the accelerations hold the Coriolis, centrifugal, Euler and the base's
// translational terms). A link's motion given by speeds is relative to the base; its inertial w
// adds base_w in the link's axes, its v adds base_w x r (r: the link origin from the base origin).
// Relative kinematics (`relative`) take the root at rest with g = gravity: the motion relative
// to the base, which velocity(), angular_velocity() and body_velocity() of speed and constraint
// lines mean.
class ChainKinematics {
public:
    ChainKinematics(const MechModel &m, Derivatives &d, bool relative = false) : m_(m), d_(d), relative_(relative) {}
    const LinkState &at(const Chain &c);
    // Body-axes velocity of a point given in a frame's axes.
    GiNaC::matrix velocity(const PointRef &p);

private:
    LinkState step(const LinkState &s, const Factor &f);
    // What the base's rotation adds to the w (angular) or v of the link of c's first `length`
    // factors, in that link's axes.
    GiNaC::matrix base_transport(const Chain &c, size_t length, bool angular) const;
    const MechModel &m_;
    Derivatives &d_;
    bool relative_;
    LinkState root_;
    bool have_root_ = false;
    std::map<std::vector<int>, LinkState> cache_;
};

// The derivatives and chain kinematics of one model, built once and shared by the derivations
// (lagrange.cpp, then newton_euler.cpp) so that neither recomputes what the other has.
struct ModelKinematics {
    explicit ModelKinematics(const MechModel &m) : d(m), kin(m, d) {}
    ModelKinematics(const MechModel &m, const SpeedMap &map) : d(m, map), kin(m, d) {}
    Derivatives d;
    ChainKinematics kin;  // refers to d: declared after it
};

// The coefficients of the speeds in a vector linear in them: partial velocities.
std::vector<GiNaC::matrix> partials(Derivatives &d, size_t n, const GiNaC::matrix &v);

// One particle or body as Lagrange's equations see it: mass m and inertia I (body axes, about the
// centre of mass; null for a particle) as functions of q and t, the centre's velocity v and the
// angular velocity w in the axes of its frame.
struct MassElement {
    const GiNaC::ex &mass;
    const GiNaC::matrix *inertia;
    const GiNaC::matrix &v, &w;
};

// What a mass or inertia that changes with q or t adds to f in Lagrange's equations on
// T = m v.v/2 + w.I w/2 (zeros when both are constant), per coordinate i:
//   -mdot V_i.v + (dm/dq_i) v.v/2 - W_i.(Idot w) + w.(dI/dq_i) w/2
// with mdot = dm/dt along the motion (sum_j dm/dq_j qdot_j + dm/dt), likewise Idot, and V_i, W_i
// the partial velocities. The terms that do not differentiate m or I are the usual ones, with m
// and I at their current values.
// Gravity stays the applied force m g (its generalized force m g.V_i is among the usual terms):
// the potential -m g.r would add (dm/dq_i) g.r, which depends on where the origin is.
std::vector<GiNaC::ex> changing_mass_forcing(Derivatives &d, size_t n, const MassElement &e);

// What the particles and bodies contribute to M udot = f in the speeds of k (n of them), both
// derivations' sum over the masses: with V_r, W_r the partial velocities and angular velocities
// in each mass's frame axes, a0 and alpha0 its accelerations with the speeds' rates zero,
//   M_rs += m V_r.V_s + W_r.I W_s,   f_r += V_r.(m g - m a0) + W_r.(-I alpha0 - w x I w)
// plus changing_mass_forcing; kinetic += m v.v/2 + w.I w/2. Gravity enters as the applied force
// m g (g: the links' field, gravity - base_a); potential is its potential -m g.r. Kane's method reads this as the generalized inertia
// forces (and gravity's active force): F*_r = -(M udot)_r + (f_r less gravity).
// Without with_mass_forcing, only kinetic and potential (M and f empty).
struct MassSums {
    std::vector<GiNaC::ex> M, f;  // n*n (symmetric, both halves filled) and n
    GiNaC::ex kinetic = 0, potential = 0;
};
MassSums mass_sums(const MechModel &m, ModelKinematics &k, size_t n, bool with_mass_forcing = true);

// The generalized active forces of the applied forces and torques per speed of k: V_r.F, W_r.tau
// (F and tau in the axes of the frame they act on; to_speeds rewrites what they are written in,
// such as the coordinate rates, into k's speeds).
std::vector<GiNaC::ex> applied_forces(const MechModel &m, ModelKinematics &k, size_t n,
                                      const std::function<GiNaC::ex(const GiNaC::ex &)> &to_speeds);

}  // namespace eomgen

#endif
