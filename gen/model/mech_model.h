// mech_model.h - a mechanical model resolved into GiNaC: generalized coordinates, frames as 4x4
// homogeneous transforms from the inertial frame, points, particles, rigid bodies, applied forces
// and torques, potentials, a Rayleigh dissipation function, generalized forces and expect lines.
// Nothing is derived here (see lagrange.h).
#ifndef EOMGEN_MECH_MODEL_H
#define EOMGEN_MECH_MODEL_H

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "lang/ast.h"
#include "model/chain.h"
#include "model/ode_model.h"
#include "symbolic/scope.h"

namespace eomgen {

struct NamedPoint {
    std::string name;
    GiNaC::matrix r;  // inertial position, 3x1
    PointRef at;      // the frame chain it is given on (model/skeleton.h draws along it)
};

struct NamedFrame {
    std::string name;
    GiNaC::matrix R;  // rotation to inertial, 3x3
    GiNaC::matrix r;  // origin, 3x1
    Chain chain;
};

struct Particle {
    std::string name;
    GiNaC::ex mass;
    GiNaC::matrix r;  // inertial position
    PointRef at;
};

struct RigidBody {
    std::string name;
    GiNaC::ex mass;
    GiNaC::matrix R;        // body frame to inertial
    GiNaC::matrix r_com;    // inertial position of the centre of mass
    GiNaC::matrix inertia;  // about the centre of mass, in body axes
    PointRef com;           // body frame chain and the centre of mass in its axes
};

struct AppliedForce {
    std::string name;
    GiNaC::matrix point;  // inertial position of the point of application
    GiNaC::matrix F;      // inertial components
    PointRef at;
    FrameVector local;    // the same force in the axes it was given in
};

struct AppliedTorque {
    std::string name;
    GiNaC::matrix R_body;  // the frame the torque acts on
    GiNaC::matrix tau;     // inertial components
    Chain body;
    FrameVector local;
};

struct ExpectLine {
    SourcePos pos;
    ExprPtr query;          // position(P), mass(q1, q2), ... resolved after the derivation
    GiNaC::ex expected;     // the user's expression
    std::string source;     // the line's text, for messages
};

enum class Method { lagrange, kane };
// How the blocks of the speed and constraint systems larger than 1x1 are solved
// (mechanics/linear_blocks.h): automatic = cofactors up to 3x3, numerically above; numeric = all
// of them numerically.
enum class KinematicSolve { automatic, numeric };

// One generalized speed of a Kane model's `speed` line: u = value, with value linear in the
// coordinate rates (coordinate_rates), its coefficients functions of q and t.
struct SpeedDefinition {
    Variable var;          // name, symbol, initial value (0 unless given), position of the name
    GiNaC::ex value;       // velocity() and angular_velocity() as placeholders (mechanical_functions.h)
    SourcePos line;        // the speed line's keyword
    SourcePos value_pos;   // where this speed's expression begins
    SourcePos initial_pos; // where its initial value is written (line 0: not given)
    bool dependent = false;  // named by a constraint
};

// `constraint name = value, u`: value = 0, linear in the speeds, solved for the dependent speed u.
struct MotionConstraint {
    std::string name;
    SourcePos line, value_pos;
    GiNaC::ex value;   // in q, the coordinate rates, the speeds and t (placeholders as above)
    size_t dependent;  // index into MechModel::speed_definitions
};

// `kinematic q = value`: qdot of coordinate q in q, the speeds and t, proved against the derived one.
struct KinematicLine {
    SourcePos line, value_pos;
    size_t coord;
    GiNaC::ex value;
};

// `cyclic q = C`: coordinate q is eliminated by Routh's method, its conjugate momentum
// dT/d(q_dot) held at C (an expression in parameters, constants and literals; check/routh.h).
struct CyclicLine {
    SourcePos line, value_pos;
    size_t coord;  // in the model's coords (the Routh-reduced model's coords no longer hold it)
    GiNaC::ex momentum;
    GiNaC::ex symbol;  // the coordinate's symbol, which stays valid in the reduced model
};

// What velocity(X), body_velocity(X) or angular_velocity(F) names: the placeholders' id is the
// index of this.
struct MotionTarget {
    bool angular;    // angular velocity of point.chain's frame (in its axes), else the point's velocity
    PointRef point;  // velocity of this point: inertial components, or in point.chain's axes when in_axes
    bool in_axes = false;  // body_velocity()
};

// `orientation NAME = dcm(n11, ..., n33), M0` or `= quaternion(q0, q1, q2, q3), Q0`: the rotation
// of a frame factor (child axes to parent axes) held as states, the coordinates
// coords[first .. first + count) (row-major C, or q scalar first). Its three degrees of freedom
// are w, the angular velocity of the child axes relative to the parent, in child axes:
// Cdot = C [w]x, qdot = q (x) (0, w) / 2 (kinematics.h).
struct Orientation {
    std::string name;
    SourcePos pos;          // the declared name
    bool quaternion;        // else a direction cosine matrix
    size_t first, count;    // its states in MechModel::coords (count 9 or 4)
    GiNaC::symbol w[3];     // NAME_w1..3: the unknowns of the speed lines beside the coordinate rates
    GiNaC::matrix R = GiNaC::matrix(3, 3);  // in its states
};

// A speed line `speed [u1, u2, u3] = angular_velocity(F)` or `= body_velocity(F)`, exactly: the
// speeds are the link's motion, which Kane's chain kinematics take as they are (kane.h).
struct MotionSpeeds {
    size_t target;       // into MechModel::motion_targets
    size_t first;        // its speeds: speed_definitions[first .. first + 3)
};

struct MechModel : SystemInterface {
    // q and the independent speeds u (states are [coords; speeds]). Lagrange's method, and Kane's
    // without speed lines: the speeds are the coordinate rates q_dot. coords holds the
    // orientations' states too, in declaration order (Orientation::first).
    std::vector<Variable> coords, speeds;
    std::vector<GiNaC::symbol> accelerations;  // udot, one per speed: for eom() expects and the Jacobian
    Method method = Method::lagrange;
    KinematicSolve kinematic_solve = KinematicSolve::automatic;
    // q_dot (der(q)), one per coordinate: the symbols of speeds[i] when the speeds are the rates,
    // otherwise not states (speed and constraint lines are written in them). An orientation's
    // states have rate symbols too (NAME_dot of each state), which no line can write: only the
    // derived expressions use them, until the kinematic equations replace them.
    std::vector<GiNaC::symbol> coordinate_rates;
    std::vector<SpeedDefinition> speed_definitions;  // every speed line's speeds, independent and dependent
    std::vector<MotionConstraint> constraints;
    std::vector<KinematicLine> kinematic_lines;
    std::vector<CyclicLine> cyclic;
    std::vector<MotionTarget> motion_targets;
    std::vector<MotionSpeeds> motion_speeds;
    std::vector<Orientation> orientations;
    size_t orientation_states = 0;    // how many of coords are orientations' states
    std::vector<NamedFrame> frames;
    std::vector<NamedPoint> points;            // every named point, particle and body centre
    std::vector<Particle> particles;
    std::vector<RigidBody> bodies;
    std::vector<AppliedForce> forces;
    std::vector<AppliedTorque> torques;
    std::vector<GiNaC::ex> potentials, dissipations;
    std::vector<GiNaC::ex> genforces;  // per coordinate, the sum of its genforce lines
    GiNaC::matrix gravity = GiNaC::matrix(3, 1);
    // The base frame (the axes and origin everything is written in) turns with base_w and its
    // origin accelerates with base_a, both in base axes, functions of t, parameters and inputs
    // (zero: the base is inertial). See kinematics.h for how the derivations take them.
    GiNaC::matrix base_w = GiNaC::matrix(3, 1), base_a = GiNaC::matrix(3, 1);
    SourcePos base_w_pos, base_a_pos;  // their lines (line 0: not given)
    bool explicit_form = false;        // `option explicit`: solve M qdd = f symbolically (n <= 3)
    std::vector<ExpectLine> expects;
    Scope scope;                       // for resolving expect queries by name
};

bool is_mechanical(const ModelAst &ast);  // has a 'coordinate' or 'orientation' declaration
// The orientation whose states include coordinate j, or null.
const Orientation *orientation_of(const MechModel &m, size_t j);
MechModel build_mech_model(const ModelAst &ast);  // throws SourceError

}  // namespace eomgen

#endif
