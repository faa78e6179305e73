// skeleton.h - what a drawing of the mechanism connects: for each named point, the named point
// (or the inertial origin) it hangs from along its frame chain; the model's joints (the places
// where its frames turn) and what each joint and point hangs from.
#ifndef EOMGEN_SKELETON_H
#define EOMGEN_SKELETON_H

#include <string>
#include <vector>

#include "model/mech_model.h"

namespace eomgen {

// Values of point_parents besides a point index.
enum { SKELETON_ORIGIN = -1, SKELETON_NONE = -2 };

// parents[k] for point k of m.points: the frame chain of the point (the frame its offset is given
// in) passes through joints, the origins of its prefixes; the deepest joint other than the point
// itself at which another named point sits gives that point's index, else SKELETON_ORIGIN when a
// joint is the inertial origin (a chain that starts with a rotation), else SKELETON_NONE (a free
// body: its chain starts with a translation in the states). Among named points that coincide, an
// earlier point is preferred, and a parent walk that would return to its start is cut with
// SKELETON_NONE, so following parents always ends.
std::vector<int> point_parents(const MechModel &m);

// Values of Joint::parent besides a joint index.
enum { JOINT_FIXED = -1, JOINT_FREE = -2 };

// A joint: the origin of a frame at which a rotation that moves (its angle depends on a coordinate,
// an input or t; an orientation's states) acts, in base-frame coordinates. Joints that coincide
// at every state (the axes of a gimbal, z-x-z angles) are one joint.
struct Joint {
    // the first named frame whose last moving rotation acts here, else "frame of <point>" for a
    // point's own chain, else "joint <index>"
    std::string name;
    GiNaC::matrix r;   // 3x1
    // the joint it hangs from: the previous joint along the chain when only fixed translations lie
    // between; JOINT_FIXED when none lies before it and the chain moves nothing before it (a pivot
    // fixed in the base frame); JOINT_FREE when a moving translation lies between (a free body's
    // or a driven pivot's joint)
    int parent;
};

struct Joints {
    std::vector<Joint> joints;      // parent < index: walking parents ends
    std::vector<int> point_joints;  // per named point: the joint it hangs from, -1 when point_parents says
};

// The joints of the named frames' and points' chains, in declaration order (frames first). A joint
// whose position involves a cyclic coordinate (removed from the states by Routh's method) is left
// out, and what hangs below it is JOINT_FREE. point_joints[k]: the joint that point k's chain
// ends on through fixed translations only, unless a named point other than k sits on one of the
// chain's prefix origins (point_parents' joints) below that joint (then -1: point_parents
// connects it); -1 when the chain ends on no joint.
Joints joints_of(const MechModel &m);

}  // namespace eomgen

#endif
