// skeleton.h - what a drawing of the mechanism connects: for each named point, the named point
// (or the inertial origin) it hangs from along its frame chain.
#ifndef EOMGEN_SKELETON_H
#define EOMGEN_SKELETON_H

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

}  // namespace eomgen

#endif
