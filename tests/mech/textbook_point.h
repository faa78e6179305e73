// textbook_point.h - random points (coordinates, speeds, inputs, parameters, time) of a mechanical
// model for the textbook checks, drawn in the ranges of the expect checks (docs/language.md) from
// a fixed-seed SplitMix64, so every run draws the same points.
#ifndef EOMGEN_TEXTBOOK_POINT_H
#define EOMGEN_TEXTBOOK_POINT_H

#include <ginac/ginac.h>

#include <cstdint>
#include <string>
#include <vector>

#include "model/mech_model.h"

namespace eomgen {

class Random {
public:
    double uniform(double lo, double hi);

private:
    uint64_t state_ = 20261221;
};

struct ModelPoint {
    std::vector<double> q, qd, u, p;  // in the model's order of coordinates, inputs, parameters
    double t = 0;
};

// coordinates [-3, 3], speeds [-2, 2], inputs c +- (1 + |c|) about the nominal c, parameters
// [0.5, 1.5] times the default (a zero default: [-1, 1]), t in [0, 10]
ModelPoint draw_point(const MechModel &m, Random &rnd);

// The symbols of a point: coordinates, speeds, accelerations, inputs, parameters, t.
std::vector<GiNaC::symbol> point_symbols(const MechModel &m);
// Their values, in that order, with the accelerations qdd (zero where not given).
std::vector<long double> point_values(const MechModel &m, const ModelPoint &pt, const std::vector<double> &qdd = {});

// "q=0.5 q_dot=..." with every value to 17 digits, for messages.
std::string describe(const MechModel &m, const ModelPoint &pt);

}  // namespace eomgen

#endif
